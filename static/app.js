// granulab web page: a form for one impact and a work-precision tab. Plain JavaScript,
// no library; charts are the server's SVG.
"use strict";

const $ = (id) => document.getElementById(id);
let materials = [];

function showTab(name) {
  for (const t of document.querySelectorAll(".tab")) t.classList.toggle("active", t.dataset.tab === name);
  $("panel-impact").hidden = name !== "impact";
  $("panel-wp").hidden = name !== "wp";
}

function showLawFields() {
  const law = $("law-type").value;
  for (const el of document.querySelectorAll("[data-laws]")) {
    el.hidden = !el.dataset.laws.split(" ").includes(law);
  }
}

function fillPreset() {
  const m = materials.find((x) => x.id === $("material").value);
  if (!m) return;
  $("diameter_m").value = m.diameter.value;
  $("density_kg_m3").value = m.density.value;
  if (m.youngs_modulus) $("law-youngs_modulus_pa").value = m.youngs_modulus.value;
  $("law-poisson_ratio").value = m.poisson_ratio.value;
  $("law-yield_pressure_pa").value = m.yield_pressure.value;
  const drop = m.default_laws.drop;
  if (drop.loading_stiffness_n_per_m) $("law-loading_stiffness_n_per_m").value = drop.loading_stiffness_n_per_m;
  if (drop.unloading_stiffness_n_per_m) $("law-unloading_stiffness_n_per_m").value = drop.unloading_stiffness_n_per_m;
}

function num(id) {
  const v = $(id).value.trim();
  return v === "" ? undefined : Number(v);
}

function requestBody() {
  const body = {};
  const material = $("material").value;
  if (material) body.material = material;
  for (const f of ["diameter_m", "density_kg_m3", "velocity_m_per_s", "angle_deg"]) {
    if (num(f) !== undefined) body[f] = num(f);
  }
  const law = $("law-type").value;
  if (law !== "preset") {
    body.law = { type: law };
    for (const el of document.querySelectorAll("[data-laws]")) {
      if (el.hidden) continue;
      const input = el.querySelector("input");
      const v = num(input.id);
      if (v !== undefined) body.law[input.id.slice(4)] = v;
    }
  }
  body.target = $("target").value;
  if ((body.angle_deg || 0) > 0 && num("tangential-friction_coefficient") !== undefined) {
    body.tangential = { friction_coefficient: num("tangential-friction_coefficient") };
  }
  const method = $("solver-method").value;
  body.solver = { method };
  const adaptive = method === "dop853" || method === "dopri5";
  if (adaptive && num("solver-rtol") !== undefined) body.solver.rtol = num("solver-rtol");
  if (!adaptive && num("solver-dt_s") !== undefined) body.solver.dt_s = num("solver-dt_s");
  body.curve_points = 200;
  return body;
}

function clearErrors() {
  for (const e of document.querySelectorAll(".err")) e.textContent = "";
}

function showProblem(problem) {
  let placed = false;
  for (const fe of problem.errors || []) {
    let field = fe.field;
    let target = null;
    while (field !== null) {
      target = document.querySelector(`.err[data-for="${field}"]`);
      if (target || field === "") break;
      field = field.includes("/") ? field.slice(0, field.lastIndexOf("/")) : "";
    }
    if (target) {
      target.textContent = fe.message;
      placed = true;
    }
  }
  if (!placed) $("form-error").textContent = problem.detail || problem.title || "request failed";
}

async function post(url, body, accept) {
  return fetch(url, { method: "POST", headers: { "content-type": "application/json", accept }, body: JSON.stringify(body) });
}

const fmt = (x, unit, scale = 1) => `${(x * scale).toPrecision(6)} ${unit}`;

async function runImpact(ev) {
  ev.preventDefault();
  clearErrors();
  const body = requestBody();
  $("run").disabled = true;
  try {
    const resp = await post("/api/v1/impact", body, "application/json");
    const data = await resp.json();
    if (!resp.ok) {
      showProblem(data);
      return;
    }
    const rows = [
      ["Restitution e (Eq. 44)", data.restitution.toFixed(6)],
      ["e from impulses", data.restitution_from_impulse.toFixed(6)],
      ["e from energies (Eq. 43)", data.restitution_from_energies.toFixed(6)],
      ["Contact time", fmt(data.contact_time_s, "µs", 1e6)],
      ["Maximum force", fmt(data.max_force_n, "N")],
      ["Maximum overlap", fmt(data.max_overlap_m, "µm", 1e6)],
      ["Permanent overlap", fmt(data.permanent_overlap_m, "µm", 1e6)],
      ["Dissipated energy", fmt(data.dissipated_energy_j, "µJ", 1e6)],
      ["Steps / RHS evaluations", `${data.solver.steps} / ${data.solver.rhs_evaluations}`],
      ["Wall time", fmt(data.solver.wall_time_s, "µs", 1e6)],
    ];
    if (data.tangential) {
      rows.push(["Tangential restitution (Eq. 45)", data.tangential.tangential_restitution.toFixed(6)]);
      rows.push(["Rebound angle", fmt(data.tangential.rebound_angle_deg, "°")]);
      rows.push(["Angular velocity", fmt(data.tangential.angular_velocity_rad_per_s, "rad/s")]);
    }
    $("result-table").tBodies[0].innerHTML = rows.map(([k, v]) => `<tr><td>${k}</td><td class="value">${v}</td></tr>`).join("");
    $("outcome").textContent = data.solver.outcome;
    $("warnings").textContent = data.solver.warnings.join(" ");
    $("results").hidden = false;
    const [fs, ft, csv] = await Promise.all([
      post("/api/v1/impact?chart=force-overlap", body, "image/svg+xml").then((r) => r.text()),
      post("/api/v1/impact?chart=force-time", body, "image/svg+xml").then((r) => r.text()),
      post("/api/v1/impact", body, "text/csv").then((r) => r.blob()),
    ]);
    $("chart-fs").innerHTML = fs;
    $("chart-ft").innerHTML = ft;
    $("csv-link").href = URL.createObjectURL(csv);
  } catch (e) {
    $("form-error").textContent = String(e);
  } finally {
    $("run").disabled = false;
  }
}

async function runWorkPrecision(ev) {
  ev.preventDefault();
  $("wp-error").textContent = "";
  $("wp-status").textContent = "computing…";
  $("wp-run").disabled = true;
  try {
    const resp = await post("/api/v1/work-precision", { scene: $("wp-scene").value, repeats: 1 }, "image/svg+xml");
    if (!resp.ok) {
      const p = await resp.json();
      $("wp-error").textContent = p.detail;
      $("wp-status").textContent = "";
      return;
    }
    $("wp-chart").innerHTML = await resp.text();
    $("wp-status").textContent = `scene ${$("wp-scene").value}: error against wall time and against RHS evaluations`;
  } finally {
    $("wp-run").disabled = false;
  }
}

async function init() {
  for (const t of document.querySelectorAll(".tab")) t.addEventListener("click", () => showTab(t.dataset.tab));
  $("law-type").addEventListener("change", showLawFields);
  $("material").addEventListener("change", fillPreset);
  $("impact-form").addEventListener("submit", runImpact);
  $("wp-form").addEventListener("submit", runWorkPrecision);
  showLawFields();
  const resp = await fetch("/api/v1/materials");
  const lib = await resp.json();
  materials = lib.materials;
  for (const m of materials) {
    const o = document.createElement("option");
    o.value = m.id;
    o.textContent = `${m.id} — ${m.name}`;
    $("material").appendChild(o);
  }
  $("material").value = "gamma-alumina";
  fillPreset();
  document.body.dataset.ready = "true";
}

init();
