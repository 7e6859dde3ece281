// The reproduction report: the headline (predictions), one table per section, the status
// coloured, the why visible under every row not reproduced, filters by status and class,
// and each row runnable (recomputed by the server: its request, its transform).

import { getJson } from "./api.js";
import { $, escapeHtml } from "./fields.js";

let rows = [];

async function load() {
  $("r-tables").dataset.loaded = "loading";
  const r = await getJson("/api/v1/reproduction");
  if (!r.ok) { $("r-summary").textContent = `The report could not be loaded: ${r.problem.detail}`; delete $("r-tables").dataset.loaded; return; }
  const doc = r.data;
  rows = doc.rows;
  const p = doc.summary.predictions;
  const byClass = Object.entries(doc.summary.by_class).map(([c, m]) => `${c}: ${Object.entries(m).filter(([, n]) => n > 0).map(([s, n]) => `${n} ${s}`).join(", ")}`).join(" · ");
  $("r-summary").innerHTML = `<strong>Predictions: ${p.reproduced} reproduced, ${p.not_reproduced} not reproduced, ${p.not_reproducible} not reproducible</strong> (of ${doc.summary.rows} rows). ${escapeHtml(byClass)}`;
  const sections = [...new Set(doc.rows.map((x) => x.section))];
  const head = "<thead><tr><th>source</th><th>quantity</th><th>unit</th><th>paper</th><th>granulab</th><th>difference</th><th>tolerance</th><th>class</th><th>status</th><th>recompute</th></tr></thead>";
  const line = (x, i) => {
    const why = x.status === "reproduced" ? "" : `<tr class="r-why status-${x.status}" data-row="${i}" data-status="${x.status}" data-class="${x.class}"><td colspan="10" class="why">Why: ${escapeHtml(x.note)}</td></tr>`;
    return `<tr class="r-row status-${x.status}" data-row="${i}" data-id="${x.id}" data-status="${x.status}" data-class="${x.class}"><td>${escapeHtml(x.source)}</td><td>${escapeHtml(x.quantity)}</td><td>${x.unit}</td><td class="r-paper">${x.paper}</td><td class="r-granulab">${x.granulab}</td><td>${(100 * x.relative_difference).toFixed(2)} %</td><td>±${(100 * x.tolerance).toPrecision(3)} %</td><td class="class">${x.class}</td><td class="status">${x.status}</td><td><button type="button" class="r-run" data-row="${i}" aria-label="run ${escapeHtml(x.id)}">run</button> <span class="r-value" id="r-value-${i}" aria-live="polite"></span></td></tr>${why}`;
  };
  $("r-tables").innerHTML = sections.map((s) => `<h3>${escapeHtml(s)}</h3><div class="scroll" tabindex="0"><table class="repro">${head}<tbody>${
    doc.rows.map((x, i) => [x, i]).filter(([x]) => x.section === s).map(([x, i]) => line(x, i)).join("")
  }</tbody></table></div>`).join("");
  $("r-tables").dataset.loaded = "true";
  filter();
}

function filter() {
  const st = $("r-filter-status").value;
  const cl = $("r-filter-class").value;
  let shown = 0;
  for (const tr of document.querySelectorAll("#r-tables tr[data-row]")) {
    const keep = (!st || tr.dataset.status === st) && (!cl || tr.dataset.class === cl);
    tr.hidden = !keep;
    if (keep && tr.classList.contains("r-row")) shown += 1;
  }
  $("r-shown").textContent = `${shown} of ${rows.length} rows shown`;
}

async function runRow(ev) {
  const i = ev.target.dataset.row;
  if (i === undefined || !ev.target.classList.contains("r-run")) return;
  const row = rows[Number(i)];
  const out = $(`r-value-${i}`);
  out.textContent = "…";
  const r = await getJson(`/api/v1/reproduction/rows/${encodeURIComponent(row.id)}`);
  if (!r.ok) { out.textContent = `→ not computed: ${r.problem.detail}`; return; }
  out.textContent = `→ ${r.data.granulab} ${r.data.unit} (paper ${r.data.paper}) ${r.data.status}`;
  out.dataset.value = String(r.data.granulab);
}

export function show() {
  if (!$("r-tables").dataset.loaded) load();
}

export function init() {
  $("r-tables").addEventListener("click", runRow);
  $("r-filter-status").addEventListener("change", filter);
  $("r-filter-class").addEventListener("change", filter);
}
