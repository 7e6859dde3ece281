// The impact tab: a form built from the server's law table (GET /api/v1/models), one
// request per click, the results table and the two charts of the curve (charts.js).

import { request } from "./api.js";
import { lineChart } from "./charts.js";
import { $, announce, clearPanel, csvHref, defaultsNote, linkErrors, placeProblem, reader } from "./fields.js";

let materials = [];
let laws = [];

const currentPreset = () => materials.find((x) => x.id === $("material").value);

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

// The fields of the chosen law: numbers as inputs, choices as selects; every field starts
// empty (the default, stated as a placeholder and, after a run, in the defaults note).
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
      input.type = "text";
      input.inputMode = "decimal";
      const pv = presetValue(p.name);
      input.placeholder = pv !== undefined ? `preset: ${Number(pv).toPrecision(4)}` : p.default.startsWith("none") ? "required" : "default";
      input.dataset.default = pv !== undefined ? `the preset's ${Number(pv).toPrecision(4)}` : p.default;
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
  linkErrors(box);
}

// Choosing a preset fills the granule and clears every law field (the preset's values
// become the placeholders): nothing of another preset is sent without a word.
function fillPreset() {
  const m = currentPreset();
  $("diameter_m").value = m ? m.diameter.value : "";
  $("density_kg_m3").value = m ? m.density.value : "";
  buildLawFields();
}

function requestBody(f) {
  const body = {};
  const material = $("material").value;
  if (material) body.material = material;
  for (const k of ["diameter_m", "density_kg_m3", "velocity_m_per_s", "angle_deg"]) {
    const v = f.num(k);
    if (v !== undefined) body[k] = v;
  }
  const law = $("law-type").value;
  if (law !== "preset") {
    body.law = { type: law };
    for (const input of $("law-fields").querySelectorAll("[data-param]")) {
      if (input.dataset.kind === "number") {
        const v = f.num(input.id);
        if (v !== undefined) body.law[input.dataset.param] = v;
      } else if (input.value !== "") body.law[input.dataset.param] = input.value;
    }
  }
  body.target = $("target").value;
  const mu = f.num("tangential-friction_coefficient");
  if ((body.angle_deg || 0) > 0 && mu !== undefined) body.tangential = { friction_coefficient: mu };
  const method = $("solver-method").value;
  body.solver = { method };
  const fixed = !["auto", "energy_quadrature", "dop853", "dopri5"].includes(method);
  if (["auto", "dop853", "dopri5"].includes(method)) { const v = f.num("solver-rtol"); if (v !== undefined) body.solver.rtol = v; }
  if (fixed) { const v = f.num("solver-dt_s"); if (v !== undefined) body.solver.dt_s = v; }
  body.curve_points = 200;
  return body;
}

const fmt = (x, unit, scale = 1) => `${(x * scale).toPrecision(6)} ${unit}`;

function csvRows(curve) {
  const cols = ["time_s", "overlap_m", "force_n"].concat(curve.tangential_force_n ? ["tangential_force_n"] : []);
  return [cols, ...curve.time_s.map((_, i) => cols.map((c) => curve[c][i]))];
}

async function run(ev) {
  ev.preventDefault();
  const panel = $("panel-impact");
  clearPanel(panel, [$("results")]);
  const f = reader();
  const body = requestBody(f);
  if (!f.ok()) { placeProblem(panel, { detail: "Nothing was sent: correct the marked fields.", errors: [] }, $("form-error")); return; }
  $("run").disabled = true;
  try {
    const r = await request("/api/v1/impact", { body });
    if (!r.ok) { placeProblem(panel, r.problem, $("form-error")); return; }
    const data = r.data;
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
    $("result-table").tBodies[0].innerHTML = rows.map(([k, v]) => `<tr><th scope="row">${k}</th><td class="value">${v}</td></tr>`).join("");
    $("outcome").textContent = data.solver.outcome;
    $("warnings").textContent = data.solver.warnings.join(" ");
    $("method").textContent = `${data.solver.method} — ${data.solver.method_reason}`;
    $("defaults").textContent = defaultsNote(f.defaults);
    $("results").hidden = false;
    const scene = `${body.material || "own granule"}, ${body.law ? body.law.type : "the preset's law"}, ${body.velocity_m_per_s ?? data.impact_velocity_m_per_s ?? "default"} m/s`;
    const c = data.curve;
    lineChart($("chart-fs"), { title: `${scene}: force against overlap`, desc: `${c.time_s.length} samples of the contact`, xLabel: "overlap δ, µm", yLabel: "normal force F, N",
      series: [{ name: "loading and unloading", x: c.overlap_m.map((d) => d * 1e6), y: c.force_n }] });
    lineChart($("chart-ft"), { title: `${scene}: force against time`, desc: `contact time ${fmt(data.contact_time_s, "µs", 1e6)}`, xLabel: "time t, µs", yLabel: "normal force F, N",
      series: [{ name: "normal force", x: c.time_s.map((t) => t * 1e6), y: c.force_n }].concat(c.tangential_force_n ? [{ name: "tangential force", x: c.time_s.map((t) => t * 1e6), y: c.tangential_force_n, dash: true }] : []) });
    $("csv-link").href = csvHref(csvRows(data.curve));
    announce(`Impact computed: restitution ${data.restitution.toFixed(4)}, contact time ${fmt(data.contact_time_s, "µs", 1e6)}.`);
  } finally {
    $("run").disabled = false;
  }
}

export function init(ctx) {
  materials = ctx.materials;
  laws = ctx.models.laws;
  for (const l of laws) $("law-type").append(new Option(`${l.type} — ${l.title}`, l.type));
  for (const m of ctx.models.methods.map((x) => x.method).concat(ctx.models.integrators.map((x) => x.method))) $("solver-method").append(new Option(m, m));
  for (const m of materials) $("material").append(new Option(`${m.id} — ${m.name}`, m.id));
  $("law-type").addEventListener("change", buildLawFields);
  $("material").addEventListener("change", fillPreset);
  $("impact-form").addEventListener("submit", run);
  $("material").value = "gamma_alumina";
  fillPreset();
}
