// granulab web page, one tab per instrument: an impact form built from the server's law
// table (GET /api/v1/models), the compression tester's program editor, the free-fall rig
// (a drop, a series, a sweep), the work-precision charts, the DEM export and the
// reproduction report (each row's request runnable). Plain JavaScript, no library; charts
// are the server's SVG; errors are placed at the field their JSON pointer names.
"use strict";

const $ = (id) => document.getElementById(id);
let materials = [];
let laws = [];

function showTab(name) {
  for (const t of document.querySelectorAll(".tab")) t.classList.toggle("active", t.dataset.tab === name);
  $("panel-impact").hidden = name !== "impact";
  $("panel-compression").hidden = name !== "compression";
  $("panel-wp").hidden = name !== "wp";
  $("panel-drop").hidden = name !== "drop";
  $("panel-repro").hidden = name !== "repro";
  $("panel-dem").hidden = name !== "dem";
  if (name === "repro" && !$("r-tables").dataset.loaded) loadReproduction();
}

// The reproduction report: the headline (predictions), one table per section, the status
// coloured, the why visible under every row not reproduced, filters by status and class,
// and each row runnable (recomputed by the server: its request, its transform).
let reproRows = [];
function escapeHtml(t) {
  return String(t).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");
}

async function loadReproduction() {
  const doc = await fetch("/api/v1/reproduction").then((r) => r.json());
  reproRows = doc.rows;
  const p = doc.summary.predictions;
  const byClass = Object.entries(doc.summary.by_class).map(([c, m]) => `${c}: ${Object.entries(m).filter(([, n]) => n > 0).map(([s, n]) => `${n} ${s}`).join(", ")}`).join(" · ");
  $("r-summary").innerHTML = `<strong>Predictions: ${p.reproduced} reproduced, ${p.not_reproduced} not reproduced, ${p.not_reproducible} not reproducible</strong> (of ${doc.summary.rows} rows). ${escapeHtml(byClass)}`;
  const sections = [...new Set(doc.rows.map((r) => r.section))];
  const head = "<thead><tr><th>source</th><th>quantity</th><th>unit</th><th>paper</th><th>granulab</th><th>difference</th><th>tolerance</th><th>class</th><th>status</th><th></th></tr></thead>";
  const line = (r, i) => {
    const why = r.status === "reproduced" ? "" : `<tr class="r-why status-${r.status}" data-row="${i}" data-status="${r.status}" data-class="${r.class}"><td colspan="10" class="why">Why: ${escapeHtml(r.note)}</td></tr>`;
    return `<tr class="r-row status-${r.status}" data-row="${i}" data-id="${r.id}" data-status="${r.status}" data-class="${r.class}"><td>${escapeHtml(r.source)}</td><td>${escapeHtml(r.quantity)}</td><td>${r.unit}</td><td class="r-paper">${r.paper}</td><td class="r-granulab">${r.granulab}</td><td>${(100 * r.relative_difference).toFixed(2)} %</td><td>±${(100 * r.tolerance).toPrecision(3)} %</td><td class="class">${r.class}</td><td class="status">${r.status}</td><td><button type="button" class="r-run" data-row="${i}">run</button> <span class="r-value" id="r-value-${i}"></span></td></tr>${why}`;
  };
  $("r-tables").innerHTML = sections.map((s) => `<h3>${s}</h3><table class="repro">${head}<tbody>${
    doc.rows.map((r, i) => [r, i]).filter(([r]) => r.section === s).map(([r, i]) => line(r, i)).join("")
  }</tbody></table>`).join("");
  $("r-tables").dataset.loaded = "true";
  filterReproduction();
}

function filterReproduction() {
  const st = $("r-filter-status").value;
  const cl = $("r-filter-class").value;
  let shown = 0;
  for (const tr of document.querySelectorAll("#r-tables tr[data-row]")) {
    const keep = (!st || tr.dataset.status === st) && (!cl || tr.dataset.class === cl);
    tr.hidden = !keep;
    if (keep && tr.classList.contains("r-row")) shown += 1;
  }
  $("r-shown").textContent = `${shown} of ${reproRows.length} rows shown`;
}

async function runReproductionRow(ev) {
  const i = ev.target.dataset.row;
  if (i === undefined || !ev.target.classList.contains("r-run")) return;
  const row = reproRows[Number(i)];
  const out = $(`r-value-${i}`);
  out.textContent = "…";
  const resp = await fetch(`/api/v1/reproduction/rows/${encodeURIComponent(row.id)}`);
  if (!resp.ok) {
    out.textContent = `→ ${resp.status}`;
    return;
  }
  const r = await resp.json();
  out.textContent = `→ ${r.granulab} ${r.unit} (paper ${r.paper}) ${r.status}`;
  out.dataset.value = String(r.granulab);
}

function currentPreset() {
  return materials.find((x) => x.id === $("material").value);
}

// What the preset supplies for a law parameter (shown as a placeholder, sent by the
// server when the field is left empty).
function presetValue(name) {
  const m = currentPreset();
  if (!m) return undefined;
  const drop = m.default_laws.drop || {};
  switch (name) {
    case "youngs_modulus_pa": return m.youngs_modulus ? m.youngs_modulus.value : undefined;
    case "poisson_ratio": return m.poisson_ratio.value;
    case "yield_pressure_pa": return m.yield_pressure.value;
    case "loading_stiffness_n_per_m": return drop.loading_stiffness_n_per_m;
    case "unloading_stiffness_n_per_m": return $("law-type").value === "walton_braun" ? drop.unloading_stiffness_n_per_m : undefined;
    default: return undefined;
  }
}

// The fields of the chosen law, from the law table: numbers as inputs, choices as
// selects; every field starts empty (the default, stated as a placeholder).
function buildLawFields() {
  const box = $("law-fields");
  box.innerHTML = "";
  const law = laws.find((l) => l.type === $("law-type").value);
  $("law-equations").textContent = law ? `${law.title}: ${law.equations}` : "the preset's Walton–Braun law (k_L, k_U of Table 3 and §4.5.1)";
  if (!law) return;
  for (const p of law.parameters) {
    const label = document.createElement("label");
    const unit = p.unit && p.unit !== "1" ? `, ${p.unit}` : "";
    label.append(`${p.name.replace(/_(pa|n_per_m|n_s_per_m|per_m|s)$/, "")}${unit} `);
    let input;
    if (p.kind === "choice") {
      input = document.createElement("select");
      const d = document.createElement("option");
      d.value = "";
      d.textContent = `(default: ${p.default})`;
      input.append(d);
      for (const v of p.values) {
        const o = document.createElement("option");
        o.value = v;
        o.textContent = v;
        input.append(o);
      }
    } else {
      input = document.createElement("input");
      input.type = "number";
      input.step = "any";
      const pv = presetValue(p.name);
      input.placeholder = pv !== undefined ? `preset: ${Number(pv).toPrecision(4)}` : p.default.startsWith("none") ? "required" : "default";
    }
    input.id = `law-${p.name}`;
    input.dataset.param = p.name;
    input.dataset.kind = p.kind;
    input.title = `${p.description}; default: ${p.default}`;
    const err = document.createElement("span");
    err.className = "err";
    err.dataset.for = `/law/${p.name}`;
    label.append(input, err);
    box.append(label);
  }
}

// Choosing a preset fills the granule and clears every law field (the preset's values
// become the placeholders): nothing of another preset is sent without a word.
function fillPreset() {
  const m = currentPreset();
  $("diameter_m").value = m ? m.diameter.value : "";
  $("density_kg_m3").value = m ? m.density.value : "";
  buildLawFields();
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
    for (const input of $("law-fields").querySelectorAll("[data-param]")) {
      const v = input.value.trim();
      if (v === "") continue;
      body.law[input.dataset.param] = input.dataset.kind === "number" ? Number(v) : v;
    }
  }
  body.target = $("target").value;
  if ((body.angle_deg || 0) > 0 && num("tangential-friction_coefficient") !== undefined) {
    body.tangential = { friction_coefficient: num("tangential-friction_coefficient") };
  }
  const method = $("solver-method").value;
  body.solver = { method };
  const fixed = !["auto", "energy_quadrature", "dop853", "dopri5"].includes(method);
  if (["auto", "dop853", "dopri5"].includes(method) && num("solver-rtol") !== undefined) body.solver.rtol = num("solver-rtol");
  if (fixed && num("solver-dt_s") !== undefined) body.solver.dt_s = num("solver-dt_s");
  body.curve_points = 200;
  body.svg = true;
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

function csvOf(curve) {
  const cols = ["time_s", "overlap_m", "force_n"].concat(curve.tangential_force_n ? ["tangential_force_n"] : []);
  const rows = curve.time_s.map((_, i) => cols.map((c) => curve[c][i]).join(","));
  return [cols.join(","), ...rows].join("\n") + "\n";
}

// One click, one simulation: the JSON answer carries the charts and the curve.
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
      ["Rebound velocity (normal)", fmt(data.rebound_velocity_m_per_s, "m/s")],
      ["Impact energy", fmt(data.impact_energy_j, "µJ", 1e6)],
      ["Dissipated energy", fmt(data.dissipated_energy_j, "µJ", 1e6)],
      ["Contact time", fmt(data.contact_time_s, "µs", 1e6)],
      ["Maximum force", fmt(data.max_force_n, "N")],
      ["Maximum overlap", fmt(data.max_overlap_m, "µm", 1e6)],
      ["Permanent overlap", fmt(data.permanent_overlap_m, "µm", 1e6)],
      ["Steps / evaluations", `${data.solver.steps} / ${data.solver.rhs_evaluations}`],
      ["Wall time", fmt(data.solver.wall_time_s, "µs", 1e6)],
    ];
    if (data.tangential) {
      if (data.tangential.tangential_restitution !== undefined) rows.push(["Tangential restitution (Eq. 45)", data.tangential.tangential_restitution.toFixed(6)]);
      rows.push(["Rebound angle", fmt(data.tangential.rebound_angle_deg, "°")]);
      rows.push(["Angular velocity", fmt(data.tangential.angular_velocity_rad_per_s, "rad/s")]);
    }
    $("result-table").tBodies[0].innerHTML = rows.map(([k, v]) => `<tr><td>${k}</td><td class="value">${v}</td></tr>`).join("");
    $("outcome").textContent = data.solver.outcome;
    $("warnings").textContent = data.solver.warnings.join(" ");
    $("method").textContent = `${data.solver.method} — ${data.solver.method_reason}`;
    $("results").hidden = false;
    $("chart-fs").innerHTML = data.svg.force_overlap;
    $("chart-ft").innerHTML = data.svg.force_time;
    $("csv-link").href = URL.createObjectURL(new Blob([csvOf(data.curve)], { type: "text/csv" }));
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
      // the server's message, never raw JSON in the chart's place
      const p = await resp.json().catch(() => ({ detail: `the server answered ${resp.status}` }));
      $("wp-error").textContent = p.detail;
      $("wp-status").textContent = "";
      $("wp-chart").innerHTML = "";
      return;
    }
    $("wp-chart").innerHTML = await resp.text();
    $("wp-status").textContent = `scene ${$("wp-scene").value}: error against wall time and against evaluations`;
  } finally {
    $("wp-run").disabled = false;
  }
}

// The compression tab: one request per run, the server's charts, the cycle table.
const DEFAULT_PROGRAM = {
  steps: [{ type: "cycle", count: 5, steps: [
    { type: "load", speed_m_per_s: 2e-5, until: { force_n: 7 } },
    { type: "unload", speed_m_per_s: 2e-5, until: { force_n: 0 } },
  ] }],
};

// The program editor: one row per step; a cycle's steps are rows indented below it.
let program = JSON.parse(JSON.stringify(DEFAULT_PROGRAM));

function newStep(type) {
  switch (type) {
    case "load": return { type, speed_m_per_s: 2e-5, until: { force_n: 5 } };
    case "unload": return { type, speed_m_per_s: 2e-5, until: { force_n: 0 } };
    case "hold": return { type, duration_s: 5, control: "position" };
    case "cycle": return { type, count: 3, steps: [newStep("load"), newStep("unload")] };
    default: return { type };
  }
}

function stepFields(step) {
  const field = (name, value, title) => `<label class="inline">${title} <input data-field="${name}" type="number" step="any" value="${value}"></label>`;
  switch (step.type) {
    case "load": {
      const kind = Object.keys(step.until)[0];
      return field("speed_m_per_s", step.speed_m_per_s, "speed, m/s") +
        `<label class="inline">until <select data-field="until-kind"><option value="force_n"${kind === "force_n" ? " selected" : ""}>force, N</option><option value="displacement_m"${kind === "displacement_m" ? " selected" : ""}>displacement, m</option><option value="break"${kind === "break" ? " selected" : ""}>break</option></select></label>` +
        (kind === "break" ? "" : `<input data-field="until-value" type="number" step="any" value="${step.until[kind]}">`);
    }
    case "unload": return field("speed_m_per_s", step.speed_m_per_s, "speed, m/s") + field("until-force", step.until.force_n ?? 0, "until force, N");
    case "hold": return field("duration_s", step.duration_s, "duration, s") +
      `<label class="inline">control <select data-field="control"><option${step.control === "position" ? " selected" : ""}>position</option><option${step.control === "force" ? " selected" : ""}>force</option></select></label>`;
    case "cycle": return field("count", step.count, "count");
    default: return "";
  }
}

function renderSteps() {
  const rows = [];
  const walk = (steps, path, depth) => steps.forEach((st, i) => {
    const p = path.concat(i);
    rows.push(`<tr data-path="${p.join(".")}"><td style="padding-left:${1.2 * depth}rem">${st.type}</td><td>${stepFields(st)}</td><td>` +
      (st.type === "cycle" ? `<button type="button" data-act="add-inside">+ step inside</button> ` : "") +
      `<button type="button" data-act="remove" title="remove this step">✕</button></td></tr>`);
    if (st.type === "cycle") walk(st.steps, p, depth + 1);
  });
  walk(program.steps, [], 0);
  $("c-steps").tBodies[0].innerHTML = rows.join("");
  $("c-program").value = JSON.stringify(program, null, 2);
}

function stepAt(path) {
  let list = program.steps;
  for (let k = 0; k < path.length - 1; k++) list = list[path[k]].steps;
  return [list, path[path.length - 1]];
}

function onStepsInput(ev) {
  const tr = ev.target.closest("tr");
  if (!tr) return;
  const [list, i] = stepAt(tr.dataset.path.split(".").map(Number));
  const st = list[i];
  const f = ev.target.dataset.field;
  const v = ev.target.value;
  if (f === "until-kind") st.until = v === "break" ? { break: true } : { [v]: 1 };
  else if (f === "until-value") st.until = { [Object.keys(st.until)[0]]: Number(v) };
  else if (f === "until-force") st.until = { force_n: Number(v) };
  else if (f === "control") st.control = v;
  else st[f] = Number(v);
  if (f === "until-kind") renderSteps();
  else $("c-program").value = JSON.stringify(program, null, 2);
}

function onStepsClick(ev) {
  const act = ev.target.dataset.act;
  if (!act) return;
  const [list, i] = stepAt(ev.target.closest("tr").dataset.path.split(".").map(Number));
  if (act === "remove") list.splice(i, 1);
  if (act === "add-inside") list[i].steps.push(newStep("load"));
  renderSteps();
}

async function runCompression(ev) {
  ev.preventDefault();
  for (const e of $("panel-compression").querySelectorAll(".err")) e.textContent = "";
  try {
    program = JSON.parse($("c-program").value);
    renderSteps();
  } catch (e) {
    $("c-error").textContent = `the program is not valid JSON: ${e.message}`;
    return;
  }
  const body = { material: $("c-material").value, plates: $("c-plates").value, program, svg: true,
    machine: { sampling_hz: Number($("c-sampling_hz").value), force_noise_n: Number($("c-force_noise_n").value) },
    breakage: { enabled: $("c-breakage").value === "on" } };
  if ($("c-diameter_m").value.trim() !== "") body.diameter_m = Number($("c-diameter_m").value);
  $("c-run").disabled = true;
  try {
    const resp = await post("/api/v1/compression", body, "application/json");
    const data = await resp.json();
    if (!resp.ok) {
      const placed = (data.errors || []).map((fe) => {
        const t = $("panel-compression").querySelector(`.err[data-for="${fe.field}"]`)
          || (fe.field.startsWith("/program") ? $("panel-compression").querySelector('.err[data-for="/program"]') : null);
        if (t) t.textContent = `${fe.field}: ${fe.message}`;
        return !!t;
      });
      if (!placed.some((x) => x)) $("c-error").textContent = data.detail;
      return;
    }
    $("c-end").textContent = data.end_reason;
    $("c-end-detail").textContent = data.end_detail;
    $("c-cycles").tBodies[0].innerHTML = data.cycles.map((c) => `<tr><td>${c.index}</td><td>${c.max_force_n.toFixed(3)}</td><td>${(c.max_displacement_m * 1e6).toFixed(2)}</td><td>${(c.loading_work_j * 1e6).toFixed(3)}</td><td>${(c.elastic_work_j * 1e6).toFixed(3)}</td><td>${c.equivalent_restitution.toFixed(4)}</td><td>${(c.plastic_displacement_m * 1e6).toFixed(3)}</td></tr>`).join("");
    $("c-chart-fs").innerHTML = data.svg.force_displacement;
    $("c-chart-ft").innerHTML = data.svg.force_time;
    const rows = data.curve.time_s.map((t, i) => `${t},${data.curve.displacement_m[i]},${data.curve.force_n[i]}`);
    $("c-csv-link").href = URL.createObjectURL(new Blob([["time_s,displacement_m,force_n", "s,m,N", ...rows].join("\n") + "\n"], { type: "text/csv" }));
    $("c-results").hidden = false;
  } catch (e) {
    $("c-error").textContent = String(e);
  } finally {
    $("c-run").disabled = false;
  }
}

// The free-fall tab: one drop, a series, a sweep.
function dropBody() {
  const body = { material: $("d-material").value, height_m: Number($("d-height_m").value),
    target: { inclination_deg: Number($("d-inclination_deg").value) }, air: $("d-air").value, model: $("d-model").value };
  body.camera = $("d-camera").value === "off" ? false
    : { fps: Number($("d-fps").value), pixel_size_m: Number($("d-pixel_size_m").value), noise: Number($("d-noise").value), seed: Number($("d-seed").value) };
  return body;
}

function showDropProblem(data) {
  const panel = $("panel-drop");
  let placed = false;
  for (const fe of data.errors || []) {
    let field = fe.field;
    let t = null;
    while (!t && field) {
      t = panel.querySelector(`.err[data-for="${field}"]`);
      field = field.slice(0, field.lastIndexOf("/"));
    }
    if (t) { t.textContent = fe.message; placed = true; }
  }
  if (!placed) $("d-error").textContent = data.detail || data.title;
}

async function dropRequest(url, body) {
  for (const e of $("panel-drop").querySelectorAll(".err")) e.textContent = "";
  const resp = await post(url, body, "application/json");
  const data = await resp.json();
  if (!resp.ok) { showDropProblem(data); return null; }
  return data;
}

const cell = (x, digits = 4) => (x === null || x === undefined ? "—" : Number(x).toFixed(digits));

async function runDrop(ev) {
  ev.preventDefault();
  $("d-run").disabled = true;
  try {
    const body = dropBody();
    const data = await dropRequest("/api/v1/drop", { ...body, svg: true });
    if (!data) return;
    const r = data.restitution;
    const rows = [
      ["impact velocity, m/s", cell(data.impact_velocity_m_per_s)],
      ["e_n true", cell(r.true)],
      ["e_n camera ± σ", r.camera === null ? (data.camera && data.camera.error) || "—" : `${cell(r.camera)} ± ${cell(r.camera_uncertainty, 4)}`],
      ["e_n from heights √(h_R/h)", cell(r.from_heights)],
      ["e_t true", cell(r.tangential_true)],
      ["rebound angle, °", cell(data.rebound_angle_deg, 2)],
      ["angular velocity, rad/s", cell(data.angular_velocity_rad_per_s, 1)],
      ["contact time, µs", cell(data.impact.contact_time_s * 1e6, 3)],
      ["frames tracked", data.camera ? data.camera.frames_tracked : "—"],
    ];
    $("d-table").tBodies[0].innerHTML = rows.map(([k, v]) => `<tr><th>${k}</th><td>${v}</td></tr>`).join("");
    $("d-report").tBodies[0].innerHTML = data.model_report.map((l) => `<tr><td>${l.effect}</td><td>${l.included ? "included" : "left out"}</td><td>${l.reason}</td></tr>`).join("");
    $("d-warnings").textContent = data.warnings.join(" · ");
    $("d-chart-traj").innerHTML = data.svg.trajectory;
    $("d-chart-e").innerHTML = data.svg.restitution;
    const t = data.trajectory;
    const lines = t.time_s.map((x, i) => [x, t.x_m[i], t.z_m[i], t.vx_m_per_s[i], t.vz_m_per_s[i]].join(","));
    $("d-csv-link").href = URL.createObjectURL(new Blob([["time_s,x_m,z_m,vx_m_per_s,vz_m_per_s", "s,m,m,m/s,m/s", ...lines].join("\n") + "\n"], { type: "text/csv" }));
    if (body.camera !== false) {
      const png = await post("/api/v1/drop/frames", { ...body, frames_png: { around_impact: 3, tile_px: 96 } }, "image/png");
      if (png.ok) $("d-strip").src = URL.createObjectURL(await png.blob());
    }
    $("d-results").hidden = false;
  } catch (e) {
    $("d-error").textContent = String(e);
  } finally {
    $("d-run").disabled = false;
  }
}

function barsSvg(edges, counts, width) {
  const max = Math.max(1, ...counts);
  const w = 480, h = 200, bw = w / Math.max(1, counts.length);
  const bars = counts.map((c, i) => `<rect class="bar" x="${(i * bw).toFixed(1)}" y="${(h - (c / max) * (h - 20)).toFixed(1)}" width="${(bw - 2).toFixed(1)}" height="${((c / max) * (h - 20)).toFixed(1)}" fill="#1f77b4"><title>${edges[i].toFixed(2)}–${(edges[i] + width).toFixed(2)}: ${c}</title></rect>`);
  return `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h + 20}"><text x="0" y="${h + 16}" font-size="12">e_n from ${edges[0].toFixed(2)} to ${(edges[edges.length - 1] + width).toFixed(2)} in bins of ${width}</text>${bars.join("")}</svg>`;
}

async function runSeries() {
  $("d-series-run").disabled = true;
  try {
    const data = await dropRequest("/api/v1/drop/series", dropBody());
    if (!data) return;
    const e = data.restitution_normal;
    const paper = data.paper ? ` (paper: ${data.paper.restitution_normal.mean} ± ${data.paper.restitution_normal.std}, valid ${(100 * data.paper.valid_fraction).toFixed(0)} %)` : "";
    $("d-series-summary").textContent = `e_n = ${cell(e.mean)} ± ${cell(e.std)} over ${e.n} valid drops of ${data.drops} (valid ${(100 * data.valid_fraction).toFixed(0)} %)${paper}; ${data.end_detail}`;
    $("d-histogram").innerHTML = barsSvg(data.histogram.bin_lower_edges, data.histogram.counts, data.histogram.bin_width);
    $("d-series").hidden = false;
  } catch (e) {
    $("d-error").textContent = String(e);
  } finally {
    $("d-series-run").disabled = false;
  }
}

function linesSvg(points, keys) {
  const w = 480, h = 240, colours = ["#1f77b4", "#ff7f0e", "#2ca02c"];
  const xs = points.map((p) => p.angle_deg);
  const x = (v) => 30 + (v / 80) * (w - 40);
  const y = (v) => h - 20 - v * (h - 40);
  const paths = keys.map((k, i) => `<polyline fill="none" stroke="${colours[i]}" stroke-width="2" points="${points.filter((p) => p[k] !== null).map((p) => `${x(p.angle_deg).toFixed(1)},${y(p[k]).toFixed(1)}`).join(" ")}"><title>${k}</title></polyline>`);
  const legend = keys.map((k, i) => `<text x="${40 + 140 * i}" y="14" font-size="12" fill="${colours[i]}">${k}</text>`);
  return `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}"><line x1="30" y1="${h - 20}" x2="${w - 10}" y2="${h - 20}" stroke="#888"/><text x="${w - 60}" y="${h - 4}" font-size="12">Θ to ${Math.max(...xs)}°</text>${paths.join("")}${legend.join("")}</svg>`;
}

async function runSweep() {
  $("d-sweep-run").disabled = true;
  try {
    const body = dropBody();
    delete body.target;
    body.camera = false;
    const angles = [0, 10, 20, 30, 40, 50, 60, 70, 80];
    const data = await dropRequest("/api/v1/drop/sweep", { ...body, sweep: { angles_deg: angles } });
    if (!data) return;
    $("d-sweep-table").tBodies[0].innerHTML = data.points.map((p) => `<tr><td>${p.angle_deg.toFixed(0)}</td><td>${cell(p.restitution_normal)}</td><td>${cell(p.restitution_tangential)}</td><td>${cell(p.rebound_angle_deg, 2)}</td><td>${cell(p.angular_velocity_rad_per_s, 1)}</td></tr>`).join("");
    $("d-sweep-chart").innerHTML = linesSvg(data.points, ["restitution_normal", "restitution_tangential"]);
    $("d-sweep").hidden = false;
  } catch (e) {
    $("d-error").textContent = String(e);
  } finally {
    $("d-sweep-run").disabled = false;
  }
}

// The DEM export tab: one request, the code's parameters, the mismatch table and chart,
// the check input to download.
const demModels = { lammps: ["hertz_tsuji", "hertz_viscoelastic", "hooke"], liggghts: ["hertz", "hooke", "thornton_ning", "hooke_hysteresis"], yade: ["viscoelastic", "hertz_mindlin"] };
function fillDemModels() {
  $("x-model").innerHTML = demModels[$("x-code").value].map((m) => `<option value="${m}">${m}</option>`).join("");
}

async function runDemExport(ev) {
  ev.preventDefault();
  $("x-run").disabled = true;
  try {
    for (const e of $("panel-dem").querySelectorAll(".err")) e.textContent = "";
    const body = { material: $("x-material").value, code: $("x-code").value, model: $("x-model").value, svg: true,
      velocities_m_per_s: $("x-velocities").value.split(/[ ,;]+/).filter((x) => x !== "").map(Number) };
    if ($("x-measured").value !== "") body.measured_restitution = Number($("x-measured").value);
    const resp = await post("/api/v1/dem-export", body, "application/json");
    const data = await resp.json();
    if (!resp.ok) {
      let placed = false;
      for (const fe of data.errors || []) {
        let field = fe.field;
        let t = null;
        while (!t && field) {
          t = $("panel-dem").querySelector(`.err[data-for="${field}"]`);
          field = field.slice(0, field.lastIndexOf("/"));
        }
        if (t) { t.textContent = fe.message; placed = true; }
      }
      if (!placed) $("x-error").textContent = data.detail || data.title;
      return;
    }
    $("x-results").hidden = false;
    $("x-title").textContent = `${data.code_version}: ${data.model}`;
    $("x-params").tBodies[0].innerHTML = data.parameters.map((p) => `<tr><td>${p.name}</td><td class="value">${Number(p.value).toPrecision(8)}</td><td>${p.unit}</td><td>${p.meaning}</td></tr>`).join("");
    const t = data.timestep;
    $("x-step").textContent = `Step to use: ${t.timestep_s.toExponential(3)} s (velocity Verlet is stable up to ${t.critical_timestep_s.toExponential(3)} s, margin ${t.stability_margin.toFixed(1)}; at this step e changes by ${(100 * t.restitution_error_at_timestep).toFixed(3)} %).`;
    $("x-warnings").innerHTML = data.warnings.map((w) => `<li>${w}</li>`).join("");
    $("x-mismatch").tBodies[0].innerHTML = data.mismatch.map((m) => `<tr><td>${m.velocity_m_per_s}</td><td>${m.granulab.restitution.toFixed(4)}</td><td>${m.code.restitution.toFixed(4)}</td><td>${(1e6 * m.granulab.contact_time_s).toFixed(3)}</td><td>${(1e6 * m.code.contact_time_s).toFixed(3)}</td><td>${m.granulab.max_force_n.toFixed(3)}</td><td>${m.code.max_force_n.toFixed(3)}</td></tr>`).join("");
    $("x-chart").innerHTML = data.chart_svg || "";
    $("x-input").textContent = data.input;
    $("x-command").textContent = data.check.command;
    const link = $("x-download");
    link.download = data.check.file_name;
    link.href = URL.createObjectURL(new Blob([data.input], { type: "text/plain" }));
  } finally {
    $("x-run").disabled = false;
  }
}

async function init() {
  for (const t of document.querySelectorAll(".tab")) t.addEventListener("click", () => showTab(t.dataset.tab));
  $("law-type").addEventListener("change", buildLawFields);
  $("material").addEventListener("change", fillPreset);
  $("impact-form").addEventListener("submit", runImpact);
  $("wp-form").addEventListener("submit", runWorkPrecision);
  $("c-form").addEventListener("submit", runCompression);
  $("d-form").addEventListener("submit", runDrop);
  $("r-tables").addEventListener("click", runReproductionRow);
  $("r-filter-status").addEventListener("change", filterReproduction);
  $("r-filter-class").addEventListener("change", filterReproduction);
  $("d-series-run").addEventListener("click", runSeries);
  $("d-sweep-run").addEventListener("click", runSweep);
  $("x-form").addEventListener("submit", runDemExport);
  $("x-code").addEventListener("change", fillDemModels);
  fillDemModels();
  renderSteps();
  $("c-steps").addEventListener("change", onStepsInput);
  $("c-steps").addEventListener("click", onStepsClick);
  for (const b of document.querySelectorAll(".add-step")) b.addEventListener("click", () => { program.steps.push(newStep(b.dataset.type)); renderSteps(); });
  const [lib, models] = await Promise.all([fetch("/api/v1/materials").then((r) => r.json()), fetch("/api/v1/models").then((r) => r.json())]);
  materials = lib.materials;
  laws = models.laws;
  for (const l of laws) {
    const o = document.createElement("option");
    o.value = l.type;
    o.textContent = `${l.type} — ${l.title}`;
    $("law-type").appendChild(o);
  }
  for (const m of models.methods.map((x) => x.method).concat(models.integrators.map((x) => x.method))) {
    const o = document.createElement("option");
    o.value = m;
    o.textContent = m;
    $("solver-method").appendChild(o);
  }
  for (const m of materials) {
    const o = document.createElement("option");
    o.value = m.id;
    o.textContent = `${m.id} — ${m.name}`;
    $("material").appendChild(o);
  }
  for (const m of materials) {
    const o = document.createElement("option");
    o.value = m.id;
    o.textContent = `${m.id} — ${m.name}`;
    $("c-material").appendChild(o);
  }
  for (const m of materials.filter((x) => x.default_laws.drop)) {
    const o = document.createElement("option");
    o.value = m.id;
    o.textContent = `${m.id} — ${m.name}`;
    $("d-material").appendChild(o);
  }
  for (const m of materials.filter((x) => x.default_laws.drop)) {
    const o = document.createElement("option");
    o.value = m.id;
    o.textContent = `${m.id} — ${m.name}`;
    $("x-material").appendChild(o);
  }
  $("x-material").value = "gamma_alumina";
  $("d-material").value = "gamma_alumina";
  $("c-material").value = "zeolite_13x";
  $("material").value = "gamma_alumina";
  fillPreset();
  document.body.dataset.ready = "true";
}

init();
