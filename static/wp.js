// The work-precision tab: the server's chart of error against cost for every method.

import { request } from "./api.js";
import { $, announce, plainMessage } from "./fields.js";

async function run(ev) {
  ev.preventDefault();
  $("wp-error").textContent = "";
  $("wp-chart").innerHTML = "";
  $("wp-status").textContent = "computing…";
  $("wp-run").disabled = true;
  try {
    const r = await request("/api/v1/work-precision", { body: { scene: $("wp-scene").value, repeats: 1 }, accept: "image/svg+xml" });
    if (!r.ok) {
      $("wp-error").textContent = plainMessage(r.problem.detail || r.problem.title);
      $("wp-status").textContent = "";
      return;
    }
    $("wp-chart").innerHTML = r.data;
    const svg = $("wp-chart").querySelector("svg");
    if (svg) { svg.setAttribute("role", "img"); svg.setAttribute("aria-label", `work-precision of scene ${$("wp-scene").value}`); }
    $("wp-status").textContent = `scene ${$("wp-scene").value}: error against wall time and against evaluations`;
    announce($("wp-status").textContent);
  } finally {
    $("wp-run").disabled = false;
  }
}

export function init() {
  $("wp-form").addEventListener("submit", run);
}
