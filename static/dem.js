// The DEM export tab: the law (the preset's, one of the law table's with the preset's
// constants, or a law as JSON such as the compression fit's), the wall and the code's
// models read from the API's document (GET /openapi.json: DemExportRequest), the code's
// parameters, the mismatch table and chart, the check input to download.

import { request } from "./api.js";
import { lineChart } from "./charts.js";
import { $, announce, clearPanel, defaultsNote, escapeHtml, markError, placeProblem, reader } from "./fields.js";

let modelsByCode = {};

/** The codes and their models as the document states them (the request's if/then rules). */
export function demModels(spec) {
  const req = spec.components.schemas.DemExportRequest;
  const out = {};
  for (const rule of req.allOf || []) {
    const code = rule.if && rule.if.properties && rule.if.properties.code && rule.if.properties.code.const;
    if (code) out[code] = rule.then.properties.model.enum;
  }
  return out;
}

function fillModels() {
  $("x-model").innerHTML = "";
  for (const m of modelsByCode[$("x-code").value] || []) $("x-model").append(new Option(m, m));
}

function lawChanged() {
  $("x-law-json-label").hidden = $("x-law-type").value !== "json";
}

function body(f) {
  const b = { material: $("x-material").value, code: $("x-code").value, model: $("x-model").value, svg: false, target: $("x-target").value, fit: $("x-fit").value, contacts: $("x-contacts").value.split(",") };
  const law = $("x-law-type").value;
  if (law === "json") {
    try {
      b.law = JSON.parse($("x-law-json").value);
    } catch (e) {
      markError($("x-law-type").closest("label").querySelector(".err"), `The law is not valid JSON: ${e.message}.`);
      f.refuse();
    }
  } else if (law !== "preset") b.law = { type: law };
  const raw = $("x-velocities").value.split(/[ ,;]+/).filter((x) => x !== "");
  const bad = raw.filter((x) => !Number.isFinite(Number(x)));
  if (bad.length) {
    markError($("x-velocities").closest("label").querySelector(".err"), `${bad.map((x) => `“${x}”`).join(", ")} ${bad.length > 1 ? "are not numbers" : "is not a number"}: list velocities such as 1, 2, 3.`);
    f.refuse();
  }
  b.velocities_m_per_s = raw.map(Number);
  const check = f.num("x-check");
  if (check !== undefined) b.check_velocity_m_per_s = check;
  const measured = f.num("x-measured");
  if (measured !== undefined) b.measured_restitution = measured;
  return b;
}

async function run(ev) {
  ev.preventDefault();
  const panel = $("panel-dem");
  clearPanel(panel, [$("x-results")]);
  const f = reader();
  const b = body(f);
  if (!f.ok()) { markError($("x-error"), "Nothing was sent: correct the marked fields."); return; }
  $("x-run").disabled = true;
  try {
    const r = await request("/api/v1/dem-export", { body: b });
    if (!r.ok) { placeProblem(panel, r.problem, $("x-error")); return; }
    const data = r.data;
    $("x-results").hidden = false;
    $("x-title").textContent = `${data.code_version}: ${data.model}`;
    $("x-defaults").textContent = `Law: ${data.calibration.law && data.calibration.law.type ? data.calibration.law.type : "the preset's"} on the ${data.calibration.target} wall. ${defaultsNote(f.defaults)}`;
    const rowsOf = (ps) => ps.map((p) => `<tr><td>${escapeHtml(p.name)}</td><td class="value">${Number(p.value).toPrecision(8)}</td><td>${escapeHtml(p.unit)}</td><td>${escapeHtml(p.meaning)}</td></tr>`).join("");
    const pair = data.particle;
    $("x-particle").hidden = !pair;
    if (pair) {
      $("x-params-particle").tBodies[0].innerHTML = rowsOf(pair.parameters);
      const pt = pair.timestep;
      $("x-particle-step").textContent = `Step to use: ${pt.timestep_s.toExponential(3)} s (stable up to ${pt.critical_timestep_s.toExponential(3)} s); ${pair.predicted.map((q) => `at ${q.velocity_m_per_s} m/s e = ${q.restitution.toFixed(4)}, t_c = ${(1e6 * q.contact_time_s).toFixed(3)} µs`).join("; ")}.`;
      $("x-particle-warnings").innerHTML = pair.warnings.map((w) => `<li>${escapeHtml(w)}</li>`).join("");
    }
    if (!data.parameters) {
      // only the granule–granule contact was asked for
      $("x-params").closest(".scroll").hidden = true;
      for (const id of ["x-step", "x-mismatch", "x-chart", "x-warnings"]) $(id).hidden = true;
      announce(`Export done: the granule–granule contact for ${data.code_version} ${data.model}.`);
      return;
    }
    $("x-params").closest(".scroll").hidden = false;
    for (const id of ["x-step", "x-mismatch", "x-chart", "x-warnings"]) $(id).hidden = false;
    $("x-params").tBodies[0].innerHTML = rowsOf(data.parameters);
    const t = data.timestep;
    $("x-step").textContent = `Step to use: ${t.timestep_s.toExponential(3)} s (velocity Verlet is stable up to ${t.critical_timestep_s.toExponential(3)} s, margin ${t.stability_margin.toFixed(1)}; at this step e changes by ${(100 * t.restitution_error_at_timestep).toFixed(3)} %).`;
    $("x-warnings").innerHTML = data.warnings.map((w) => `<li>${escapeHtml(w)}</li>`).join("");
    $("x-mismatch").tBodies[0].innerHTML = data.mismatch.map((m) => `<tr><td>${m.velocity_m_per_s}</td><td>${m.granulab.restitution.toFixed(4)}</td><td>${m.code.restitution.toFixed(4)}</td><td>${(1e6 * m.granulab.contact_time_s).toFixed(3)}</td><td>${(1e6 * m.code.contact_time_s).toFixed(3)}</td><td>${m.granulab.max_force_n.toFixed(3)}</td><td>${m.code.max_force_n.toFixed(3)}</td></tr>`).join("");
    const sorted = [...data.mismatch].sort((a, c) => a.velocity_m_per_s - c.velocity_m_per_s);
    const v = sorted.map((m) => m.velocity_m_per_s);
    lineChart($("x-chart"), { title: `Restitution: granulab's law and ${data.code} ${data.model}`, desc: "at every velocity of the range",
      xLabel: "impact velocity v, m/s", yLabel: "restitution e", yMinSpan: 0.05, series: [
        { name: "granulab's law", x: v, y: sorted.map((m) => m.granulab.restitution) },
        { name: `${data.code} ${data.model}`, x: v, y: sorted.map((m) => m.code.restitution), dash: true }] });
    $("x-input").textContent = data.input;
    $("x-command").textContent = data.check.command;
    const link = $("x-download");
    link.download = data.check.file_name;
    link.href = URL.createObjectURL(new Blob([data.input], { type: "text/plain" }));
    announce(`Export done: ${data.parameters.length} parameters for ${data.code_version} ${data.model}.`);
  } finally {
    $("x-run").disabled = false;
  }
}

/** Takes a law (e.g. the compression analysis's) into the law choice, and opens the tab. */
export function useLaw(law, material) {
  $("x-law-type").value = "json";
  $("x-law-json").value = JSON.stringify(law, null, 1);
  if ([...$("x-material").options].some((o) => o.value === material)) $("x-material").value = material;
  lawChanged();
  $("tab-dem").click();
  $("x-law-json").focus();
  announce(`The law ${law.type} is in the DEM export's law choice.`);
}

export function init(ctx) {
  modelsByCode = demModels(ctx.spec);
  const req = ctx.spec.components.schemas.DemExportRequest;
  for (const c of req.properties.code.enum) $("x-code").append(new Option({ lammps: "LAMMPS", liggghts: "LIGGGHTS", yade: "Yade" }[c] || c, c));
  const contacts = req.properties.contacts;
  const both = contacts.default.join(",");
  const words = { wall: "the granule on the wall", particle: "granule on granule" };
  $("x-contacts").append(new Option(`both: ${contacts.default.map((c) => words[c] || c).join(" and ")}`, both));
  for (const c of contacts.items.enum) $("x-contacts").append(new Option(`only ${words[c] || c}`, c));
  const target = ctx.spec.components.schemas.Target.oneOf.find((o) => o.enum);
  for (const t of target.enum) $("x-target").append(new Option(t === "steel" ? "steel plate (the rig's)" : t === "rigid" ? "rigid wall" : t, t));
  const json = $("x-law-type").querySelector('option[value="json"]');
  for (const l of ctx.models.laws) $("x-law-type").insertBefore(new Option(`${l.type} — ${l.title} (the preset's constants)`, l.type), json);
  for (const m of ctx.materials.filter((x) => x.default_laws.drop)) $("x-material").append(new Option(`${m.id} — ${m.name}`, m.id));
  $("x-material").value = "gamma_alumina";
  $("x-code").addEventListener("change", fillModels);
  $("x-law-type").addEventListener("change", lawChanged);
  $("x-form").addEventListener("submit", run);
  fillModels();
}
