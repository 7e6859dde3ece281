// The work-precision tab: error against cost for every method, drawn by the page from the
// route's JSON (POST /api/v1/work-precision) in the charts' one style: one line per method,
// error against wall time and against right-hand-side evaluations, log axes where the data
// span decades.

import { request } from "./api.js";
import { lineChart, spansDecades } from "./charts.js";
import { $, announce, escapeHtml, plainMessage } from "./fields.js";

/** One series per method, its points in the order of their cost. */
function bySeries(points, cost) {
  const methods = [...new Set(points.map((p) => p.method))];
  return methods.map((m, i) => {
    const ps = points.filter((p) => p.method === m && p.error > 0 && p[cost] > 0).sort((a, b) => a[cost] - b[cost]);
    return { name: m, x: ps.map((p) => p[cost]), y: ps.map((p) => p.error), hollow: ps.map((p) => p.outcome !== "ok"), dash: i >= 6 };
  }).filter((s) => s.x.length);
}

function chart(el, data, cost, xLabel, short) {
  const series = bySeries(data.points, cost);
  const xs = series.flatMap((s) => s.x), ys = series.flatMap((s) => s.y);
  const logX = spansDecades(xs), logY = spansDecades(ys);
  lineChart(el, { title: `${data.scene}: error against ${short}`, desc: data.description, series,
    xLabel: logX ? `${xLabel} (log scale)` : xLabel, yLabel: `error max(|Δe|, |Δt_c|/t_c)${logY ? ", log" : ""}`, logX, logY, height: 400,
    notes: ["hollow points: inaccurate or unstable"] });
  el.querySelector("svg").dataset.log = `${logX ? "x" : ""}${logY ? "y" : ""}`;
}

async function run(ev) {
  ev.preventDefault();
  $("wp-error").textContent = "";
  $("wp-chart").innerHTML = "";
  $("wp-status").textContent = "computing…";
  $("wp-run").disabled = true;
  try {
    const r = await request("/api/v1/work-precision", { body: { scene: $("wp-scene").value, repeats: 1 } });
    if (!r.ok) {
      $("wp-error").textContent = plainMessage(r.problem.detail || r.problem.title);
      $("wp-status").textContent = "";
      return;
    }
    const data = r.data;
    $("wp-chart").innerHTML = `<div id="wp-chart-time" class="chart"></div><div id="wp-chart-evals" class="chart"></div><p class="note">${escapeHtml(data.description)}</p>`;
    chart($("wp-chart-time"), data, "wall_time_s", "wall time, s", "wall time");
    chart($("wp-chart-evals"), data, "rhs_evaluations", "right-hand-side evaluations", "cost");
    $("wp-status").textContent = `scene ${data.scene}: error against wall time and against evaluations, ${data.points.length} runs`;
    announce($("wp-status").textContent);
  } finally {
    $("wp-run").disabled = false;
  }
}

export function init() {
  $("wp-form").addEventListener("submit", run);
}
