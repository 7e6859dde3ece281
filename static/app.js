// granulab web page (the entry module): one ES module per tab (impact.js, compression.js, drop.js, wp.js,
// dem.js, repro.js) and the shared modules api.js (requests, the lost-server banner with
// retry), fields.js (honest input, errors placed at their fields in words) and charts.js
// (the page's charts, drawn from the JSON). This module wires the tabs (ARIA tabs with
// arrow keys) and loads the library, the law table (GET /api/v1/models) and the spec's
// enums (GET /openapi.json) that the tabs offer.

import { getJson, initLostServer } from "./api.js";
import { $, linkErrors } from "./fields.js";
import * as impact from "./impact.js";
import * as compression from "./compression.js";
import * as drop from "./drop.js";
import * as wp from "./wp.js";
import * as dem from "./dem.js";
import * as repro from "./repro.js";

const tabs = () => [...document.querySelectorAll('[role="tab"]')];

function showTab(name, focus = false) {
  for (const t of tabs()) {
    const on = t.dataset.tab === name;
    t.classList.toggle("active", on);
    t.setAttribute("aria-selected", String(on));
    t.tabIndex = on ? 0 : -1;
    $(t.getAttribute("aria-controls")).hidden = !on;
    if (on && focus) t.focus();
  }
  if (name === "repro") repro.show();
}

function onTabKey(ev) {
  const list = tabs();
  const i = list.indexOf(ev.target);
  if (i < 0) return;
  const next = { ArrowRight: i + 1, ArrowLeft: i - 1, Home: 0, End: list.length - 1 }[ev.key];
  if (next === undefined) return;
  ev.preventDefault();
  showTab(list[(next + list.length) % list.length].dataset.tab, true);
}

// An empty field's default as the document states it (data-spec="Schema.property").
function specDefaults(spec) {
  for (const el of document.querySelectorAll("[data-spec]")) {
    const [schema, prop] = el.dataset.spec.split(".");
    const p = spec.components.schemas[schema] && spec.components.schemas[schema].properties[prop];
    if (p && p.default !== undefined) {
      el.dataset.default = `${p.default} (the API's default)`;
      if (!el.placeholder) el.placeholder = `default ${p.default}`;
    }
  }
}

async function init() {
  initLostServer();
  for (const t of tabs()) t.addEventListener("click", () => showTab(t.dataset.tab));
  $("tab-impact").parentElement.addEventListener("keydown", onTabKey);
  const [lib, models, spec] = await Promise.all([getJson("/api/v1/materials"), getJson("/api/v1/models"), getJson("/openapi.json")]);
  if (!lib.ok || !models.ok || !spec.ok) {
    $("live").textContent = "The page could not load the material library or the model table: reload to try again.";
    return;
  }
  const ctx = { materials: lib.data.materials, models: models.data, spec: spec.data };
  specDefaults(spec.data);
  impact.init(ctx);
  compression.init(ctx);
  drop.init(ctx);
  wp.init(ctx);
  dem.init(ctx);
  repro.init(ctx);
  linkErrors(document);
  document.body.dataset.ready = "true";
}

init();
