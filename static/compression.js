// The compression tab as a testing machine's method editor: the program in lab units
// (mm/min, mm, N; sent in SI), the method saved and loaded as JSON, the specimen's results
// (F_B, s_B, the yield point, W_B, per-cycle works, e_eq and reload stiffness) exportable
// as CSV, the curve with yield and breakage marked, the series (POST
// /api/v1/compression/series) and the analysis of a user's CSV (POST
// /api/v1/compression/analysis).

import { request } from "./api.js";
import { useLaw } from "./dem.js";
import { lineChart } from "./charts.js";
import { $, announce, clearPanel, csvHref, defaultsNote, escapeHtml, fieldWords, linkErrors, markError, placeProblem, reader } from "./fields.js";

const MM_PER_MIN = 6e4; // m/s → mm/min
const MM = 1e3; // m → mm
const DEFAULT_PROGRAM = {
  steps: [{ type: "cycle", count: 5, steps: [
    { type: "load", speed_m_per_s: 2e-5, until: { force_n: 7 } },
    { type: "unload", speed_m_per_s: 2e-5, until: { force_n: 0 } },
  ] }],
};
let program = structuredClone(DEFAULT_PROGRAM);
let lastCurve = null;
let caCsv = null;
let caName = "";
let materials = [];

const show = (v, scale) => (v === undefined || v === null ? "" : String(Number((v * scale).toPrecision(6))));

function newStep(type) {
  switch (type) {
    case "load": return { type, speed_m_per_s: 2e-5, until: { force_n: 5 } };
    case "unload": return { type, speed_m_per_s: 2e-5, until: { force_n: 0 } };
    case "hold": return { type, duration_s: 5, control: "position" };
    case "cycle": return { type, count: 3, steps: [newStep("load"), newStep("unload")] };
    default: return { type };
  }
}

function field(name, value, title, scale = 1) {
  return `<label class="inline">${title} <input data-field="${name}" data-scale="${scale}" type="text" inputmode="decimal" value="${show(value, scale)}"></label>`;
}

function stepFields(step) {
  switch (step.type) {
    case "load": {
      const kind = Object.keys(step.until || { force_n: 0 })[0];
      const opt = (v, t) => `<option value="${v}"${kind === v ? " selected" : ""}>${t}</option>`;
      return field("speed_m_per_s", step.speed_m_per_s, "speed, mm/min", MM_PER_MIN) +
        `<label class="inline">until <select data-field="until-kind">${opt("force_n", "force, N")}${opt("displacement_m", "displacement, mm")}${opt("break", "break")}</select></label>` +
        (kind === "break" ? "" : `<label class="inline">${kind === "force_n" ? "force, N" : "displacement, mm"} <input data-field="until-value" data-scale="${kind === "force_n" ? 1 : MM}" type="text" inputmode="decimal" value="${show(step.until[kind], kind === "force_n" ? 1 : MM)}"></label>`);
    }
    case "unload": return field("speed_m_per_s", step.speed_m_per_s, "speed, mm/min", MM_PER_MIN) + field("until-force", (step.until || {}).force_n ?? 0, "until force, N");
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
    const name = `step ${p.map((k) => k + 1).join(".")} (${st.type})`;
    rows.push(`<tr data-path="${p.join(".")}"><th scope="row" style="padding-left:${1.2 * depth}rem">${name}</th><td>${stepFields(st)}<span class="err step-err" data-step="${p.join(".")}"></span></td><td>` +
      (st.type === "cycle" ? `<button type="button" data-act="add-inside" aria-label="add a step inside ${name}">+ step inside</button> ` : "") +
      `<button type="button" data-act="remove" aria-label="remove ${name}">✕</button></td></tr>`);
    if (st.type === "cycle") walk(st.steps || [], p, depth + 1);
  });
  walk(program.steps || [], [], 0);
  $("c-steps").tBodies[0].innerHTML = rows.join("");
  for (const tr of $("c-steps").tBodies[0].rows) {
    const err = tr.querySelector(".step-err");
    err.id = `c-step-err-${tr.dataset.path.replace(/\./g, "-")}`;
    for (const i of tr.querySelectorAll("input, select")) i.setAttribute("aria-describedby", err.id);
  }
  $("c-program").value = JSON.stringify(program, null, 2);
}

function stepAt(path) {
  let list = program.steps;
  for (let k = 0; k < path.length - 1; k++) list = list[path[k]].steps;
  return [list, path[path.length - 1]];
}

// A step field: empty removes it (the server's default runs), letters are refused here.
function onStepsInput(ev) {
  const tr = ev.target.closest("tr");
  if (!tr) return;
  const [list, i] = stepAt(tr.dataset.path.split(".").map(Number));
  const st = list[i];
  const f = ev.target.dataset.field;
  const raw = ev.target.value.trim();
  const err = tr.querySelector(".step-err");
  err.textContent = "";
  ev.target.removeAttribute("aria-invalid");
  if (f === "until-kind") { st.until = raw === "break" ? { break: true } : { [raw]: raw === "force_n" ? 1 : 1e-4 }; renderSteps(); return; }
  if (f === "control") { st.control = raw; $("c-program").value = JSON.stringify(program, null, 2); return; }
  const v = raw === "" ? undefined : Number(raw) / Number(ev.target.dataset.scale || 1);
  if (raw !== "" && !Number.isFinite(Number(raw))) {
    markError(err, `${fieldWords(f === "until-value" ? Object.keys(st.until)[0] : f === "until-force" ? "force_n" : f)}: “${raw}” is not a number.`);
    ev.target.setAttribute("aria-invalid", "true");
    tr.dataset.bad = "true";
    return;
  }
  delete tr.dataset.bad;
  const set = (obj, k) => { if (v === undefined) delete obj[k]; else obj[k] = v; };
  if (f === "until-value") { st.until = {}; set(st.until, Object.keys(stepAtKind(tr))[0] || "force_n"); }
  else if (f === "until-force") { st.until = {}; set(st.until, "force_n"); }
  else set(st, f);
  $("c-program").value = JSON.stringify(program, null, 2);
}

function stepAtKind(tr) {
  const kind = tr.querySelector('[data-field="until-kind"]');
  return { [kind ? kind.value : "force_n"]: 1 };
}

function onStepsClick(ev) {
  const act = ev.target.dataset.act;
  if (!act) return;
  const [list, i] = stepAt(ev.target.closest("tr").dataset.path.split(".").map(Number));
  if (act === "remove") list.splice(i, 1);
  if (act === "add-inside") list[i].steps.push(newStep("load"));
  renderSteps();
}

// "/program/steps/0/steps/1/speed_m_per_s" → the step row's error span and "speed: ".
function stepResolver(pointer) {
  const m = /^\/program\/steps\/((?:\d+\/steps\/)*\d+)(\/.*)?$/.exec(pointer);
  if (!m) return null;
  const path = m[1].split("/steps/").join(".");
  const span = document.querySelector(`#c-steps .step-err[data-step="${path}"]`);
  if (!span) return null;
  const rest = (m[2] || "").split("/").filter((x) => x !== "" && !/^\d+$/.test(x));
  const tr = span.closest("tr");
  const input = rest.length ? tr.querySelector(`[data-field="${rest[0]}"]`) || tr.querySelector('[data-field="until-value"], [data-field="until-force"]') : null;
  if (input) input.setAttribute("aria-invalid", "true");
  return [span, rest.length ? `${rest.map(fieldWords).join(", ")}: ` : ""];
}

function testBody(f) {
  const body = { material: $("c-material").value, plates: $("c-plates").value, program, machine: {}, breakage: { enabled: $("c-breakage").value === "on" } };
  const d = f.num("c-diameter_mm");
  if (d !== undefined) body.diameter_m = d / MM;
  const hz = f.num("c-sampling_hz");
  if (hz !== undefined) body.machine.sampling_hz = hz;
  const noise = f.num("c-force_noise_n");
  if (noise !== undefined) body.machine.force_noise_n = noise;
  return body;
}

function readProgram(panel) {
  try {
    program = JSON.parse($("c-program").value);
  } catch (e) {
    markError(panel.querySelector('.err[data-for="/program"]'), `The program is not valid JSON: ${e.message}.`);
    return false;
  }
  renderSteps();
  return true;
}

const num = (x, digits = 4, scale = 1) => (x === null || x === undefined ? "—" : (x * scale).toPrecision(digits));

function showTest(data, f) {
  const s = data.summary;
  const r = data.results || {};
  const broke = s.breakage_force_n !== null && s.breakage_force_n !== undefined;
  const rows = [
    ["Largest force F_max", `${num(s.max_force_n, 5)} N`],
    ["Breakage force F_B", broke ? `${num(s.breakage_force_n, 5)} N` : "— (did not break)"],
    ["Breakage displacement s_B", broke ? `${num(s.breakage_displacement_m, 4, MM)} mm` : "—"],
    ["Yield force F_F", s.yield_force_n === null || s.yield_force_n === undefined ? "— (no yield)" : `${num(s.yield_force_n, 4)} N`],
    ["Yield displacement s_F", s.yield_displacement_m === null || s.yield_displacement_m === undefined ? "—" : `${num(s.yield_displacement_m, 4, MM)} mm`],
    ["F_F / s_F", s.yield_force_n && s.yield_displacement_m ? `${num(s.yield_force_n / (s.yield_displacement_m * MM), 4)} N/mm` : "—"],
    ["Work to breakage W_B", broke && s.work_to_breakage_j !== null ? `${num(s.work_to_breakage_j, 4, 1e6)} µJ` : "—"],
    ["Contact diameter at breakage", s.breakage_contact_diameter_m ? `${num(s.breakage_contact_diameter_m, 4, MM)} mm` : "—"],
    ["Elastic stiffness k_el", r.elastic_stiffness_n_per_m ? `${num(r.elastic_stiffness_n_per_m, 4, 1 / MM)} N/mm` : "—"],
    ["Elastic-plastic stiffness k_el-pl", r.elastic_plastic_stiffness_n_per_m ? `${num(r.elastic_plastic_stiffness_n_per_m, 4, 1 / MM)} N/mm` : "—"],
    ["Area coefficient κ_A at breakage", r.area_coefficient_at_breakage ? num(r.area_coefficient_at_breakage, 3) : "—"],
  ];
  $("c-summary").tBodies[0].innerHTML = rows.map(([k, v]) => `<tr><th scope="row">${k}</th><td class="value">${v}</td></tr>`).join("");
  const last = data.cycles.length - 1;
  const cyc = data.cycles.map((c, i) => {
    const brokeHere = broke && i === last;
    return [c.index, num(c.max_force_n, 5), num(c.max_displacement_m, 4, MM), num(c.loading_work_j, 4, 1e6),
      brokeHere ? "— (broke)" : num(c.elastic_work_j, 4, 1e6), brokeHere ? "— (broke)" : c.equivalent_restitution.toFixed(4),
      brokeHere ? "— (broke)" : num(c.plastic_displacement_m, 4, 1e6), c.reload_stiffness_n_per_m ? num(c.reload_stiffness_n_per_m, 4, 1 / MM) : "—"];
  });
  $("c-cycles").tBodies[0].innerHTML = cyc.map((r) => `<tr>${r.map((x) => `<td>${x}</td>`).join("")}</tr>`).join("");
  $("c-cycles-csv").href = csvHref([["quantity", "value"], ...rows.map(([k, v]) => [k, v.replace(/,/g, ";")]), [],
    ["cycle", "F_max_N", "s_max_mm", "W_L_uJ", "W_el_uJ", "e_eq", "s_pl_um", "k_reload_N_per_mm"], ...cyc]);
  $("c-end").textContent = data.end_reason;
  $("c-end-detail").textContent = data.end_detail;
  $("c-warnings").innerHTML = (data.warnings || []).map((w) => `<li>${escapeHtml(w)}</li>`).join("");
  $("c-defaults").textContent = defaultsNote(f.defaults);
  $("c-results").hidden = false;
  const c = data.curve;
  lastCurve = c;
  const sUm = c.displacement_m.map((x) => x * 1e6);
  const markers = [];
  if (s.yield_force_n) markers.push({ x: s.yield_displacement_m * 1e6, y: s.yield_force_n, name: "yield F_F", label: `yield ${s.yield_force_n.toPrecision(3)} N` });
  if (broke) markers.push({ x: s.breakage_displacement_m * 1e6, y: s.breakage_force_n, name: "breakage F_B", label: `breakage ${s.breakage_force_n.toPrecision(3)} N` });
  const m = $("c-material").value;
  lineChart($("c-chart-fs"), { title: `${m}: force against displacement`, desc: `${data.cycles.length} cycles, ${c.time_s.length} samples, end: ${data.end_reason}`,
    xLabel: "displacement s, µm", yLabel: "force F, N", series: [{ name: "measured force", x: sUm, y: c.force_n }], markers });
  const tMarks = (data.events || []).filter((e) => e.type === "yield" || e.type === "break" || e.type === "break_detected")
    .map((e) => ({ x: e.time_s, y: e.force_n, name: e.type === "yield" ? "yield F_F" : "breakage F_B", label: e.type.replace("_", " ") }));
  lineChart($("c-chart-ft"), { title: `${m}: force against time`, desc: `${c.time_s.length} samples`, xLabel: "time t, s", yLabel: "force F, N",
    series: [{ name: "measured force", x: c.time_s, y: c.force_n }], markers: tMarks });
  $("c-csv-link").href = csvHref([["time_s", "displacement_m", "force_n"], ["s", "m", "N"], ...c.time_s.map((t, i) => [t, c.displacement_m[i], c.force_n[i]])]);
  announce(`Test done (${data.end_reason}): F_max ${num(s.max_force_n, 4)} N${broke ? `, broke at ${num(s.breakage_force_n, 4)} N` : ""}.`);
}

async function runTest(ev) {
  ev.preventDefault();
  const panel = $("panel-compression");
  clearPanel(panel, [$("c-results"), $("c-series")]);
  if (!readProgram(panel)) return;
  const f = reader();
  const body = { ...testBody(f), svg: false };
  if (!f.ok()) { markError($("c-error"), "Nothing was sent: correct the marked fields."); return; }
  $("c-run").disabled = true;
  try {
    const r = await request("/api/v1/compression", { body });
    if (!r.ok) { placeErrors(panel, r.problem); return; }
    showTest(r.data, f);
  } finally {
    $("c-run").disabled = false;
  }
}

function placeErrors(panel, problem) {
  placeProblem(panel, problem, $("c-error"), stepResolver);
  const bad = panel.querySelectorAll("#c-steps .step-err:not(:empty)").length;
  if (bad) markError(panel.querySelector('.err[data-for="/program"]'), `${bad} step${bad > 1 ? "s have" : " has"} a problem, marked in the table.`);
}

const STAT_WORDS = { breakage_force_n: ["breakage force F_B", "N", 1], breakage_displacement_m: ["breakage displacement s_B", "mm", MM], work_to_breakage_j: ["work to breakage W_B", "µJ", 1e6],
  yield_force_n: ["yield force F_F", "N", 1], yield_displacement_m: ["yield displacement s_F", "mm", MM], max_force_n: ["largest force", "N", 1] };

async function runSeries() {
  const panel = $("panel-compression");
  clearPanel(panel, [$("c-results"), $("c-series")]);
  if (!readProgram(panel)) return;
  const f = reader();
  const body = testBody(f);
  delete body.plates;
  delete body.diameter_m;
  const n = f.num("c-repeats", { integer: true });
  if (n !== undefined) body.repeats = n;
  body.include_granules = true;
  if (!f.ok()) { markError($("c-error"), "Nothing was sent: correct the marked fields."); return; }
  $("c-series-run").disabled = true;
  try {
    const r = await request("/api/v1/compression/series", { body });
    if (!r.ok) { placeErrors(panel, r.problem); return; }
    const d = r.data;
    $("c-series-note").textContent = `${d.repeats} granules of ${d.material} (seed ${d.seed}): ${d.variability} ${defaultsNote(f.defaults)}`;
    $("c-series-stats").tBodies[0].innerHTML = Object.entries(d.statistics).map(([k, st]) => {
      const [name, unit, scale] = STAT_WORDS[k] || [k.replace(/_/g, " "), "", 1];
      return `<tr><th scope="row">${escapeHtml(name)}${unit ? `, ${unit}` : ""}</th><td>${num(st.mean, 4, scale)}</td><td>${num(st.std, 3, scale)}</td><td>${st.n}</td></tr>`;
    }).join("");
    const g = d.granules || [];
    $("c-series-granules").tHead.innerHTML = "<tr><th>granule</th><th>d, mm</th><th>F_B drawn, N</th><th>end</th><th>F_max, N</th><th>e_eq, cycle 1</th><th>s_pl cycle 1, µm</th><th>W_B, µJ</th></tr>";
    $("c-series-granules").tBodies[0].innerHTML = g.map((x) => `<tr><td>${x.index}</td><td>${num(x.diameter_m, 4, MM)}</td><td>${num(x.breakage_force_n, 4)}</td><td>${x.end_reason}</td><td>${num(x.max_force_n, 4)}</td><td>${num(x.first_cycle_equivalent_restitution, 4)}</td><td>${num(x.first_cycle_plastic_displacement_m, 4, 1e6)}</td><td>${num(x.work_to_breakage_j, 4, 1e6)}</td></tr>`).join("");
    $("c-series").hidden = false;
    announce(`Series of ${d.repeats} granules done.`);
  } finally {
    $("c-series-run").disabled = false;
  }
}

function saveMethod() {
  const f = reader();
  clearPanel($("panel-compression"), []);
  if (!readProgram($("panel-compression"))) return;
  const method = { granulab_method: "compression", ...testBody(f) };
  if (!f.ok()) return;
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([JSON.stringify(method, null, 2)], { type: "application/json" }));
  a.download = "compression_method.json";
  document.body.append(a);
  a.click();
  a.remove();
}

async function loadMethod(ev) {
  const file = ev.target.files[0];
  $("c-load-error").textContent = "";
  if (!file) return;
  let m;
  try { m = JSON.parse(await file.text()); } catch (e) { markError($("c-load-error"), `${file.name} is not JSON: ${e.message}.`); return; }
  if (!m || !m.program || !Array.isArray(m.program.steps)) { markError($("c-load-error"), `${file.name} has no program (a "program" with "steps").`); return; }
  program = m.program;
  if (m.material) $("c-material").value = m.material;
  if (m.plates) $("c-plates").value = m.plates;
  $("c-diameter_mm").value = m.diameter_m ? String(Number((m.diameter_m * MM).toPrecision(6))) : "";
  const mach = m.machine || {};
  $("c-sampling_hz").value = mach.sampling_hz ?? "";
  $("c-force_noise_n").value = mach.force_noise_n ?? "";
  $("c-breakage").value = m.breakage && m.breakage.enabled === false ? "off" : "on";
  renderSteps();
  announce(`Method loaded from ${file.name}.`);
}

// The analysis of a user's own curve: the CSV as the machine wrote it, settings as query.
async function pickCsv(ev) {
  const file = ev.target.files[0];
  caCsv = file ? await file.text() : null;
  caName = file ? file.name : "";
}

function useSimulated() {
  if (!lastCurve) { markError($("ca-error"), "Run a test first: there is no simulated curve yet."); return; }
  const c = lastCurve;
  caCsv = ["time_s,displacement_m,force_n", "s,m,N", ...c.time_s.map((t, i) => `${t},${c.displacement_m[i]},${c.force_n[i]}`)].join("\n") + "\n";
  caName = "the simulated curve";
  const m = materials.find((x) => x.id === $("c-material").value);
  const d = $("c-diameter_mm").value.trim() || (m ? String(m.diameter.value * MM) : "");
  if (d) $("ca-diameter_mm").value = d;
  if (m && m.poisson_ratio) $("ca-poisson_ratio").value = String(m.poisson_ratio.value);
  $("ca-plates").value = $("c-plates").value;
  $("ca-error").textContent = `Using the simulated curve (${c.time_s.length} samples).`;
}

const fitted = (x, unit, scale = 1, digits = 4) => (!x || x.value === null ? "—" : `${(x.value * scale).toPrecision(digits)}${x.uncertainty !== null ? ` ± ${(x.uncertainty * scale).toPrecision(2)}` : ""} ${unit}`);
const withSe = (v, se, unit, scale = 1) => (v === null || v === undefined ? "—" : `${(v * scale).toPrecision(4)}${se !== null && se !== undefined ? ` ± ${(se * scale).toPrecision(2)}` : ""} ${unit}`);

let fittedLaw = null;

/** The elastic-plastic law (Eqs. 22–32) with the analysis's E1 and p_F (Eq. 26), or null. */
function analysisLaw(a, poisson) {
  const e = a.youngs_modulus_pa && a.youngs_modulus_pa.value, p = a.yield_pressure_eq26_pa;
  if (!e || !p) return null;
  const law = { type: "elastic_plastic", youngs_modulus_pa: e, yield_pressure_pa: p };
  if (poisson !== undefined) law.poisson_ratio = poisson;
  return law;
}

async function runAnalysis(ev) {
  ev.preventDefault();
  const panel = $("c-analysis-form");
  clearPanel(panel, [$("ca-results")]);
  if (!caCsv) { markError(panel.querySelector('.err[data-for="/curve"]'), "Choose a CSV file of your curve (or use the simulated one)."); return; }
  const f = reader();
  const q = new URLSearchParams();
  const d = f.num("ca-diameter_mm");
  if (d !== undefined) q.set("diameter_m", String(d / MM));
  const nu = f.num("ca-poisson_ratio");
  if (nu !== undefined) q.set("poisson_ratio", String(nu));
  q.set("plates", $("ca-plates").value);
  const c = f.num("ca-compliance_mm_per_n");
  if (c !== undefined) q.set("frame_compliance_m_per_n", String(c / MM));
  if (!f.ok()) { markError($("ca-error"), "Nothing was sent: correct the marked fields."); return; }
  $("ca-run").disabled = true;
  try {
    const r = await request(`/api/v1/compression/analysis?${q}`, { csv: caCsv });
    if (!r.ok) { placeProblem(panel, r.problem, $("ca-error")); return; }
    const a = r.data, se = a.standard_errors || {};
    const rows = [
      ["Curve", `${caName} (${a.input.format}${a.input.separator ? `, separator “${a.input.separator}”` : ""})`],
      ["Young's modulus E1", fitted(a.youngs_modulus_pa, "GPa", 1e-9)],
      ["Contact point", fitted(a.contact_displacement_m, "µm", 1e6)],
      ["Yield force F_F", withSe(a.yield_force_n, se.yield_force_n, "N")],
      ["Yield displacement s_F", withSe(a.yield_displacement_m, se.yield_displacement_m, "mm", MM)],
      ["Yield pressure p_F (Eq. 26)", withSe(a.yield_pressure_eq26_pa, se.yield_pressure_eq26_pa, "MPa", 1e-6)],
      ["Elastic stiffness k_el = 3F_F/s_F", withSe(a.stiffness_elastic_n_per_m, se.stiffness_elastic_n_per_m, "N/mm", 1 / MM)],
      ["Elastic-plastic stiffness k_el-pl", withSe(a.stiffness_elastic_plastic_n_per_m, se.stiffness_elastic_plastic_n_per_m, "N/mm", 1 / MM)],
      ["Breakage force F_B", a.breakage_force_n === null ? "— (no breakage found)" : `${a.breakage_force_n.toPrecision(4)} N`],
    ];
    $("ca-table").tBodies[0].innerHTML = rows.map(([k, v]) => `<tr><th scope="row">${k}</th><td class="value">${escapeHtml(v)}</td></tr>`).join("");
    $("ca-cycles").tBodies[0].innerHTML = a.cycles.map((x) => `<tr><td>${x.index}</td><td>${num(x.max_force_n, 4)}</td><td>${num(x.loading_work_j, 4, 1e6)}</td><td>${num(x.elastic_work_j, 4, 1e6)}</td><td>${x.equivalent_restitution.toFixed(4)}</td><td>${num(x.plastic_displacement_m, 4, 1e6)}</td></tr>`).join("");
    $("ca-warnings").innerHTML = a.warnings.map((w) => `<li>${escapeHtml(w)}</li>`).join("");
    fittedLaw = analysisLaw(a, nu);
    $("ca-to-dem").disabled = !fittedLaw;
    $("ca-law").textContent = fittedLaw ? `the analysis's law: ${JSON.stringify(fittedLaw)}` : "no law: the analysis found no modulus and yield pressure";
    $("ca-results").hidden = false;
    announce(`Curve analysed: E1 ${fitted(a.youngs_modulus_pa, "GPa", 1e-9)}.`);
  } finally {
    $("ca-run").disabled = false;
  }
}

export function init(ctx) {
  materials = ctx.materials;
  for (const m of ctx.materials) $("c-material").append(new Option(`${m.id} — ${m.name}`, m.id));
  $("c-material").value = "zeolite_13x";
  renderSteps();
  $("c-form").addEventListener("submit", runTest);
  $("c-series-run").addEventListener("click", runSeries);
  $("c-steps").addEventListener("change", onStepsInput);
  $("c-steps").addEventListener("click", onStepsClick);
  for (const b of document.querySelectorAll(".add-step")) b.addEventListener("click", () => { program.steps.push(newStep(b.dataset.type)); renderSteps(); });
  $("c-save").addEventListener("click", saveMethod);
  $("c-load").addEventListener("change", loadMethod);
  $("ca-file").addEventListener("change", pickCsv);
  $("ca-sample").addEventListener("click", useSimulated);
  $("c-analysis-form").addEventListener("submit", runAnalysis);
  $("ca-to-dem").addEventListener("click", () => { if (fittedLaw) useLaw(fittedLaw, $("c-material").value); });
  linkErrors($("panel-compression"));
}
