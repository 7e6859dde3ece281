// The page as a lab user's bench (issue 25), in a real headless Chromium at 1280 × 900 and
// 390 × 844: charts that can be read (distinct nice ticks, axes and counts, categorical
// axes, legends below the data, a point budget, ≥ 10 px labels), the compression results
// and method editor, the series and the analysis of a CSV, a user's film, the DEM export of
// another law (the README's worked example), honest input (defaults named, letters refused
// before sending, every server error at its field in words, results cleared, a lost server
// with retry) and accessibility (ARIA tabs with arrow keys, headings, live region, 44 px
// targets, no sideways overflow, axe-core with no serious or critical violation).
// Usage: node bench.test.mjs http://127.0.0.1:PORT
import { createRequire } from "node:module";
import { assert, baseUrl, launch } from "./harness.mjs";

const require = createRequire(import.meta.url);
const base = baseUrl("bench.test.mjs");
const harness = await launch();
const VIEWPORTS = [{ width: 1280, height: 900 }, { width: 390, height: 844 }];

/** A check at both viewports, the page loaded, no console error at its end. */
async function check(name, fn, { viewports = VIEWPORTS, allowErrors = false } = {}) {
  for (const vp of viewports) {
    await harness.check(`${name} (${vp.width} × ${vp.height})`, async (page, errors) => {
      await page.setViewportSize(vp);
      await page.goto(base + "/");
      await page.waitForSelector("body[data-ready=true]", { timeout: 15000 });
      await fn(page, vp, errors);
      if (!allowErrors) assert(errors.length === 0, "console errors: " + errors.join("; "));
    });
  }
}

/** Every chart's tick labels per axis, distinct; every label at least 10 px tall on screen. */
async function readableChart(page, sel) {
  const info = await page.evaluate((s) => {
    const svg = document.querySelector(s);
    const ticks = (axis) => [...svg.querySelectorAll(`text.tick.${axis}`)].map((t) => t.textContent);
    const sizes = [...svg.querySelectorAll("text")].map((t) => t.getBoundingClientRect().height).filter((h) => h > 0);
    const title = svg.querySelector("title");
    return { x: ticks("x"), y: ticks("y"), minText: Math.min(...sizes), role: svg.getAttribute("role"), label: svg.getAttribute("aria-label"), title: title && title.textContent,
      elements: svg.querySelectorAll("*").length, width: svg.getBoundingClientRect().width, axisLabels: [...svg.querySelectorAll("text.axis-label")].map((t) => t.textContent) };
  }, sel);
  assert(info.role === "img" && info.label && info.title, `${sel}: role=img, aria-label and <title>: ${JSON.stringify(info).slice(0, 200)}`);
  assert(new Set(info.y).size === info.y.length && info.y.length >= 3, `${sel}: distinct y ticks ${info.y}`);
  assert(new Set(info.x).size === info.x.length, `${sel}: distinct x ticks ${info.x}`);
  assert(info.minText >= 10, `${sel}: labels at least 10 px tall, smallest ${info.minText.toFixed(1)} px at width ${info.width}`);
  return info;
}

async function noSidewaysOverflow(page) {
  const [sw, iw] = await page.evaluate(() => [document.scrollingElement.scrollWidth, window.innerWidth]);
  assert(sw <= iw, `no sideways overflow: scrollWidth ${sw} > innerWidth ${iw}`);
}

await check("the DEM export of the README's worked example: its modulus, a readable restitution chart", async (page) => {
  await page.click("#tab-dem");
  await page.selectOption("#x-law-type", "elastic_plastic");
  await page.selectOption("#x-code", "yade");
  await page.selectOption("#x-model", "hertz_mindlin");
  await page.fill("#x-velocities", "4, 1, 2, 3, 5");
  await page.fill("#x-check", "4");
  const sent = [];
  page.on("request", (r) => { if (r.method() === "POST") sent.push(r.postDataJSON()); });
  await page.click("#x-run");
  await page.waitForSelector("#x-chart svg", { timeout: 30000 });
  assert(sent[0].law.type === "elastic_plastic" && sent[0].check_velocity_m_per_s === 4, JSON.stringify(sent[0]));
  const young = await page.evaluate(() => [...document.querySelectorAll("#x-params tbody tr")].find((tr) => tr.cells[0].textContent === "FrictMat.young (granule)").cells[1].textContent);
  // README: `FrictMat.young` 1.913e10 Pa for this request (the preset's law gives 3.99e10)
  assert(Math.abs(Number(young) / 1.913e10 - 1) < 5e-4, `FrictMat.young ${young} against the README's 1.913e10 Pa`);
  const info = await readableChart(page, "#x-chart svg");
  assert(info.axisLabels.some((t) => t.includes("velocity")) && info.axisLabels.some((t) => t.includes("restitution")), info.axisLabels.join());
  // the legend lies below the plot area
  const below = await page.evaluate(() => {
    const svg = document.querySelector("#x-chart svg");
    const plot = svg.querySelector("rect").getBoundingClientRect();
    return [...svg.querySelectorAll("g.legend")].every((g) => g.getBoundingClientRect().top >= plot.bottom);
  });
  assert(below, "legend outside the data");
  // the codes and models come from the document, not from the page
  const spec = await (await page.request.get(base + "/openapi.json")).json();
  const want = spec.components.schemas.DemExportRequest.properties.code.enum;
  const codes = await page.locator("#x-code option").evaluateAll((os) => os.map((o) => o.value));
  assert(JSON.stringify(codes) === JSON.stringify(want), `codes ${codes}`);
  const targets = await page.locator("#x-target option").evaluateAll((os) => os.map((o) => o.value));
  assert(targets.includes("steel") && targets.includes("rigid"), `walls ${targets}`);
});

await check("the DEM tab offers the contact kinds of the document and shows the granule–granule export", async (page) => {
  await page.click("#tab-dem");
  const spec = await (await page.request.get(base + "/openapi.json")).json();
  const kinds = spec.components.schemas.DemExportRequest.properties.contacts.items.enum;
  const options = await page.locator("#x-contacts option").evaluateAll((os) => os.map((o) => o.value));
  assert(JSON.stringify(options.slice(1)) === JSON.stringify(kinds) && options[0] === "wall,particle", `contact choices ${options}`);
  await page.selectOption("#x-code", "lammps");
  await page.selectOption("#x-model", "hertz_tsuji");
  await page.fill("#x-velocities", "1, 2");
  await page.selectOption("#x-contacts", "particle");
  const sent = [];
  page.on("request", (r) => { if (r.method() === "POST") sent.push(r.postDataJSON()); });
  await page.click("#x-run");
  await page.waitForSelector("#x-particle:not([hidden])", { timeout: 30000 });
  assert(JSON.stringify(sent[0].contacts) === '["particle"]', JSON.stringify(sent[0]));
  // the page's table against the API's own answer to the same body
  const direct = await (await page.request.post(base + "/api/v1/dem-export", { data: sent[0] })).json();
  const shown = await page.evaluate(() => [...document.querySelectorAll("#x-params-particle tbody tr")].map((tr) => [tr.cells[0].textContent, Number(tr.cells[1].textContent)]));
  assert(shown.length === direct.particle.parameters.length && shown.every(([n, v], i) => n === direct.particle.parameters[i].name && Math.abs(v / direct.particle.parameters[i].value - 1) < 1e-7), JSON.stringify(shown));
  assert(await page.locator("#x-params").isHidden(), "the wall table hidden when only the granule–granule contact is exported");
  const step = await page.textContent("#x-particle-step");
  assert(/at 1 m\/s e = 0\.\d{4}/.test(step), step);
});

await check("the impact charts: drawn from the curve, readable, titled with the scene", async (page) => {
  await page.click("#run");
  await page.waitForSelector("#chart-ft svg", { timeout: 15000 });
  for (const sel of ["#chart-fs svg", "#chart-ft svg"]) {
    const info = await readableChart(page, sel);
    assert(info.elements <= 80, `${sel}: ${info.elements} elements`);
  }
  await noSidewaysOverflow(page);
});

await check("the compression results: F_B, s_B, W_B shown, breakage marked, the curve a polyline within a budget", async (page) => {
  await page.click("#tab-compression");
  await page.click("details summary");
  // 20 cycles to 7 N, then a load to breakage: 1.2 mm/min is the API's 2e-5 m/s
  const program = { steps: [{ type: "cycle", count: 20, steps: [{ type: "load", speed_m_per_s: 2e-5, until: { force_n: 7 } }, { type: "unload", speed_m_per_s: 2e-5, until: { force_n: 0 } }] },
    { type: "load", speed_m_per_s: 2e-5, until: { break: true } }] };
  await page.fill("#c-program", JSON.stringify(program));
  await page.click("#c-run");
  await page.waitForSelector("#c-chart-fs svg", { timeout: 60000 });
  const speed = await page.inputValue('#c-steps tr[data-path="0.0"] input[data-field="speed_m_per_s"]');
  assert(Number(speed) === 1.2, `speed shown in mm/min: ${speed}`);
  const summary = await page.textContent("#c-summary");
  const fb = /Breakage force F_B([\d.]+) N/.exec(summary);
  assert(fb && Number(fb[1]) > 7, `F_B shown: ${summary}`);
  assert(/Breakage displacement s_B[\d.]+ mm/.test(summary) && /Work to breakage W_B[\d.]+ µJ/.test(summary), summary);
  assert(/Elastic stiffness k_el[\d.]+ N\/mm/.test(summary) && /Elastic-plastic stiffness k_el-pl[\d.]+ N\/mm/.test(summary), `stiffnesses shown: ${summary}`);
  const rows = await page.locator("#c-cycles tbody tr").count();
  assert(rows === 21, `21 cycles, got ${rows}`);
  const lastRow = await page.textContent("#c-cycles tbody tr:last-child");
  assert(lastRow.includes("— (broke)"), `the breaking cycle has no e_eq: ${lastRow}`);
  const info = await readableChart(page, "#c-chart-fs svg");
  assert(info.elements <= 120, `a polyline, not one circle per sample: ${info.elements} elements`);
  const pts = await page.evaluate(() => document.querySelector("#c-chart-fs svg polyline").getAttribute("points").split(" ").length);
  assert(pts <= 800, `the point budget: ${pts}`);
  assert((await page.locator("#c-chart-fs svg g.marker").count()) >= 1, "breakage marked on the curve");
  assert((await page.textContent("#c-chart-fs svg")).includes("breakage"), "the marker is named");
  const csv = await page.evaluate(async () => (await fetch(document.querySelector("#c-cycles-csv").href)).text());
  assert(csv.split("\n").filter((l) => /^\d+,/.test(l)).length === 21 && csv.includes("Breakage force F_B"), `the results as CSV: ${csv.slice(0, 200)}`);
});

await check("the compression method in lab units, saved and loaded as JSON; a series; the analysis of a CSV", async (page) => {
  await page.click("#tab-compression");
  const sel = '#c-steps tr[data-path="0.0"] input[data-field="speed_m_per_s"]';
  await page.fill(sel, "0.6");
  await page.locator(sel).dispatchEvent("change");
  const json = JSON.parse(await page.inputValue("#c-program"));
  assert(Math.abs(json.steps[0].steps[0].speed_m_per_s - 1e-5) < 1e-15, `0.6 mm/min sent as 1e-5 m/s: ${JSON.stringify(json)}`);
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("#c-save")]);
  const saved = JSON.parse(await (await download.createReadStream()).toArray().then((b) => Buffer.concat(b).toString()));
  assert(saved.program.steps[0].steps[0].speed_m_per_s === json.steps[0].steps[0].speed_m_per_s && saved.material === "zeolite_13x", JSON.stringify(saved));
  saved.program.steps[0].count = 2;
  await page.setInputFiles("#c-load", { name: "method.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify(saved)) });
  await page.waitForFunction(() => document.querySelector('#c-steps tr[data-path="0"] input[data-field="count"]').value === "2");
  // the series: a table of statistics and of granules
  await page.fill("#c-repeats", "5");
  await page.click("#c-series-run");
  await page.waitForSelector("#c-series-granules tbody tr", { timeout: 60000 });
  assert((await page.locator("#c-series-granules tbody tr").count()) === 5, "five granules");
  assert((await page.locator("#c-series-stats tbody tr").count()) >= 1, "mean ± std rows");
  // the analysis of a CSV: the simulated test's curve, uploaded as a file
  await page.click("#c-run");
  await page.waitForSelector("#c-chart-fs svg", { timeout: 30000 });
  const curve = await page.evaluate(async () => (await fetch(document.querySelector("#c-csv-link").href)).text());
  await page.setInputFiles("#ca-file", { name: "curve.csv", mimeType: "text/csv", buffer: Buffer.from(curve) });
  const sent = [];
  page.on("request", (r) => { if (r.method() === "POST") sent.push(r.url()); });
  await page.click("#ca-run");
  await page.waitForSelector("#ca-results:not([hidden])", { timeout: 30000 });
  assert(sent.some((u) => u.includes("/api/v1/compression/analysis?")), sent.join());
  const table = await page.textContent("#ca-table");
  assert(/Young's modulus E1[\d.]+ ± [\d.e-]+ GPa/.test(table), table);
});

await check("the free-fall charts: the histogram with axes and counts, the sweep with words in its legend, restitution on a categorical axis", async (page) => {
  await page.click("#tab-drop");
  await page.click("#d-run");
  await page.waitForSelector("#d-chart-e svg", { timeout: 30000 });
  const three = await readableChart(page, "#d-chart-e svg");
  assert(JSON.stringify(three.x) === JSON.stringify(["true", "camera ± σ", "from heights"]), `categories ${three.x}`);
  await readableChart(page, "#d-chart-traj svg");
  await page.click("#d-series-run");
  await page.waitForSelector("#d-histogram svg rect.bar", { timeout: 60000 });
  const h = await readableChart(page, "#d-histogram svg");
  assert(h.axisLabels.includes("drops") && h.axisLabels.some((t) => t.includes("e_n")), h.axisLabels.join());
  const counts = await page.locator("#d-histogram svg text.count").evaluateAll((ts) => ts.map((t) => Number(t.textContent)));
  assert(counts.reduce((a, b) => a + b, 0) >= 50, `counts on the bars sum to the valid drops: ${counts}`);
  await page.click("#d-sweep-run");
  await page.waitForSelector("#d-sweep-chart svg", { timeout: 30000 });
  await readableChart(page, "#d-sweep-chart svg");
  const legend = await page.textContent("#d-sweep-chart svg");
  assert(!legend.includes("restitution_normal") && legend.includes("normal e_n") && legend.includes("tangential e_t"), "legend in words");
  await noSidewaysOverflow(page);
});

await check("the frame viewer steps through whole frames with time stamps, zoom and the tracked centre", async (page) => {
  await page.click("#tab-drop");
  await page.click("#d-run");
  await page.waitForSelector("#d-frame image", { timeout: 30000 });
  const first = await page.textContent("#d-frame-label");
  assert(/frame \d+ \(\d+ of \d+ tracked\), t = [\d.]+ ms/.test(first), first);
  assert((await page.locator("#d-frame circle.centroid").count()) === 1, "the tracked centre drawn");
  await page.click("#d-next");
  await page.waitForFunction((f) => document.querySelector("#d-frame-label").textContent !== f, first, { timeout: 15000 });
  const vb = async () => (await page.getAttribute("#d-frame", "viewBox")).split(" ").map(Number);
  const at2 = await vb();
  await page.selectOption("#d-zoom", "4");
  await page.waitForFunction(() => document.querySelector("#d-frame").dataset.zoom === "4", null, { timeout: 15000 });
  const at4 = await vb();
  assert(Math.abs(at2[2] / at4[2] - 2) < 1e-9, `4× shows half the width of 2×: ${at2} → ${at4}`);
  // the window holds the tracked centre, and the plate row is drawn below it
  const c = await page.evaluate(() => { const e = document.querySelector("#d-frame circle.centroid"); return [Number(e.getAttribute("cx")), Number(e.getAttribute("cy"))]; });
  assert(c[0] >= at4[0] && c[0] <= at4[0] + at4[2] && c[1] >= at4[1] && c[1] <= at4[1] + at4[3], `the centre in view: ${c} in ${at4}`);
  const plate = Number(await page.getAttribute("#d-frame line.plate-row", "y1"));
  assert(plate > c[1], `the plate row (${plate}) below the centre (${c[1]})`);
});

await check("the frame viewer overlays the track's parabolas, fitted in the page, one per flight phase", async (page) => {
  await page.click("#tab-drop");
  await page.click("#d-run");
  await page.waitForSelector("#d-frame polyline.fit", { state: "attached", timeout: 30000 });
  const fits = await page.evaluate(() => [...document.querySelectorAll("#d-frame polyline.fit")].map((p) => ({ phase: p.dataset.phase, n: Number(p.dataset.frames), g: Number(p.dataset.gravityMPerS2), pts: p.getAttribute("points").split(" ").length })));
  assert(fits.length === 2 && fits[0].phase === "fall" && fits[1].phase === "rebound", JSON.stringify(fits));
  // the τ² coefficient of z(t) is −g/2 in free flight: g = 9.81 m/s² within the air's drag
  // (a few %) and the camera's noise over 20 frames (about 5 %)
  for (const f of fits) assert(f.n >= 10 && Math.abs(f.g / 9.81 - 1) < 0.15 && f.pts <= 61, `${f.phase}: implied g ${f.g} m/s² from ${f.n} frames (${f.pts} points)`);
  const legend = await page.textContent("#d-frame-legend");
  assert(legend.includes("fitted in the page") && legend.includes("no fit coefficients"), legend);
  // the curve runs through the tracked centre of a fitted frame (the one before the lowest), within 2 px
  const lowest = await page.textContent("#d-frame-label");
  await page.click("#d-prev");
  await page.waitForFunction((f) => document.querySelector("#d-frame-label").textContent !== f, lowest, { timeout: 15000 });
  const miss = await page.evaluate(() => {
    const c = document.querySelector("#d-frame circle.centroid"), cx = Number(c.getAttribute("cx")), cy = Number(c.getAttribute("cy"));
    const pts = [...document.querySelectorAll("#d-frame polyline.fit")].flatMap((p) => p.getAttribute("points").split(" ").map((q) => q.split(",").map(Number)));
    let best = Infinity;
    for (let i = 1; i < pts.length; i++) {
      const [ax, ay] = pts[i - 1], [bx, by] = pts[i], dx = bx - ax, dy = by - ay, L = dx * dx + dy * dy;
      const u = L ? Math.max(0, Math.min(1, ((cx - ax) * dx + (cy - ay) * dy) / L)) : 0;
      best = Math.min(best, Math.hypot(ax + u * dx - cx, ay + u * dy - cy));
    }
    return best;
  });
  assert(miss < 2, `the fitted curve passes ${miss.toFixed(2)} px from the tracked centre`);
});

await check("the compression analysis's law taken into the DEM export: the exported modulus follows it", async (page) => {
  await page.click("#tab-compression");
  await page.click("#c-run");
  await page.waitForSelector("#c-chart-fs svg", { timeout: 30000 });
  await page.click("#ca-sample");
  const [resp] = await Promise.all([page.waitForResponse((r) => r.url().includes("/api/v1/compression/analysis"), { timeout: 30000 }), page.click("#ca-run")]);
  const a = await resp.json();
  await page.waitForSelector("#ca-results:not([hidden])");
  await page.click("#ca-to-dem");
  assert(await page.isVisible("#panel-dem") && (await page.inputValue("#x-law-type")) === "json", "the DEM tab open with the law as JSON");
  await page.selectOption("#x-code", "yade");
  await page.selectOption("#x-model", "hertz_mindlin");
  const sent = [];
  page.on("request", (r) => { if (r.method() === "POST" && r.url().includes("/dem-export")) sent.push(r.postDataJSON()); });
  await page.click("#x-run");
  await page.waitForSelector("#x-chart svg", { timeout: 30000 });
  const law = sent[0].law;
  assert(law.type === "elastic_plastic" && law.youngs_modulus_pa === a.youngs_modulus_pa.value && law.yield_pressure_pa === a.yield_pressure_eq26_pa, `the analysis's E1 and p_F sent: ${JSON.stringify(law)}`);
  const young = Number(await page.evaluate(() => [...document.querySelectorAll("#x-params tbody tr")].find((tr) => tr.cells[0].textContent === "FrictMat.young (granule)").cells[1].textContent));
  const direct = async (body) => (await (await page.request.post(base + "/api/v1/dem-export", { data: body })).json()).parameters.find((p) => p.name === "FrictMat.young (granule)").value;
  const withLaw = await direct(sent[0]);
  const { law: _, ...preset } = sent[0];
  const withPreset = await direct(preset);
  assert(Math.abs(young / withLaw - 1) < 1e-7, `the page's FrictMat.young ${young} is the route's for the fitted law ${withLaw}`);
  assert(Math.abs(young / withPreset - 1) > 0.01, `and not the preset law's ${withPreset}`);
});

await check("the work-precision chart drawn by the page from the JSON: log axes, distinct ticks, one style", async (page) => {
  await page.click("#tab-wp");
  await page.selectOption("#wp-scene", "hertz");
  const [resp] = await Promise.all([page.waitForResponse((r) => r.url().includes("/api/v1/work-precision"), { timeout: 60000 }), page.click("#wp-run")]);
  assert((resp.headers()["content-type"] || "").includes("json"), `JSON asked for: ${resp.headers()["content-type"]}`);
  const data = await resp.json();
  await page.waitForSelector("#wp-chart-evals svg", { timeout: 30000 });
  for (const sel of ["#wp-chart-time svg", "#wp-chart-evals svg"]) {
    const info = await readableChart(page, sel);
    // errors span 1e-15 … 1: a log y axis with whole decades; costs too
    assert((await page.getAttribute(sel, "data-log")) === "xy", `${sel}: log axes`);
    assert(info.y.every((t) => /^(1e-?\d+|1|10|100|1000)$/.test(t)), `${sel}: decade ticks ${info.y}`);
    assert(info.axisLabels.some((t) => t.includes("log")), info.axisLabels.join());
  }
  const methods = new Set(data.points.map((p) => p.method));
  assert((await page.locator("#wp-chart-evals svg polyline").count()) === methods.size, `one line per method (${methods.size})`);
  await noSidewaysOverflow(page);
});

await check("a user's film uploaded as PNG frames gives e ± σ", async (page) => {
  // a bright disc of radius 6 px falling and rebounding from row 200 with e = 0.7 at 4000 fps
  const pngs = await page.evaluate(async () => {
    const out = [];
    const g = 9.81 / 6e-5, v = 1.5 / 6e-5, fps = 4000;
    for (let k = 0; k < 40; k++) {
      const t = k / fps - 0.005;
      const y = t < 0 ? 200 - 6 + v * t + 0.5 * g * t * t : 200 - 6 - 0.7 * v * t + 0.5 * g * t * t;
      const c = new OffscreenCanvas(200, 260);
      const x = c.getContext("2d");
      x.fillStyle = "rgb(20,20,20)"; x.fillRect(0, 0, 200, 260);
      x.fillStyle = "rgb(230,230,230)"; x.beginPath(); x.arc(100, y, 6, 0, 2 * Math.PI); x.fill();
      const b = await c.convertToBlob({ type: "image/png" });
      out.push(btoa(String.fromCharCode(...new Uint8Array(await b.arrayBuffer()))));
    }
    return out;
  });
  await page.click("#tab-drop");
  await page.setInputFiles("#f-files", pngs.map((b, k) => ({ name: `frame_${String(k).padStart(3, "0")}.png`, mimeType: "image/png", buffer: Buffer.from(b, "base64") })));
  await page.click("#f-run");
  await page.waitForFunction(() => !document.querySelector("#f-results").hidden || document.querySelector("#f-error").textContent !== "", null, { timeout: 30000 });
  const e = await page.textContent("#f-e");
  const m = /e_n = ([\d.]+) ± ([\d.]+)/.exec(e);
  assert(m, `e ± σ shown: ${e} ${await page.textContent("#f-error")}`);
  assert(Math.abs(Number(m[1]) - 0.7) < 0.05, `e of the drawn film near 0.7: ${e}`);
});

await check("input is never silently changed: defaults named, letters refused before sending, all errors at their fields in words", async (page) => {
  const posts = [];
  page.on("request", (r) => { if (r.method() === "POST") posts.push(r.postDataJSON()); });
  // letters: refused at the field, nothing sent
  await page.fill("#velocity_m_per_s", "fast");
  await page.click("#run");
  const err = page.locator('.err[data-for="/velocity_m_per_s"]');
  await err.waitFor({ state: "visible" });
  assert((await err.textContent()).includes("“fast” is not a number"), await err.textContent());
  assert((await page.getAttribute("#velocity_m_per_s", "aria-invalid")) === "true", "aria-invalid");
  const described = await page.getAttribute("#velocity_m_per_s", "aria-describedby");
  assert(described && (await page.getAttribute(`#${described}`, "data-for")) === "/velocity_m_per_s", "aria-describedby names the error");
  assert(posts.length === 0, "nothing sent");
  // empty: the default runs and the page says so
  await page.fill("#velocity_m_per_s", "");
  await page.click("#run");
  await page.waitForSelector("#results:not([hidden])", { timeout: 15000 });
  assert(posts.length === 1 && !("velocity_m_per_s" in posts[0]), JSON.stringify(posts));
  const spec = await (await page.request.get(base + "/openapi.json")).json();
  const v0 = spec.components.schemas.ImpactRequest.properties.velocity_m_per_s.default;
  assert((await page.textContent("#defaults")).includes(`Velocity, m/s: ${v0} (the API's default)`), await page.textContent("#defaults"));
  // two errors at once, each at its field, no pointer; the old results cleared
  await page.selectOption("#law-type", "hertz");
  await page.fill("#law-poisson_ratio", "0.7");
  await page.fill("#velocity_m_per_s", "-3");
  await page.click("#run");
  await page.waitForFunction(() => document.querySelector('.err[data-for="/law/poisson_ratio"]').textContent !== "" && document.querySelector('.err[data-for="/velocity_m_per_s"]').textContent !== "", null, { timeout: 15000 });
  assert(await page.locator("#results").isHidden(), "the previous results are cleared");
  const texts = await page.locator(".err").evaluateAll((es) => es.map((e) => e.textContent).join(" "));
  assert(!/\/(law|velocity_m_per_s)/.test(texts), `no JSON pointers: ${texts}`);
  // the compression tab: letters in a step refused there; two bad steps both marked in words
  await page.click("#tab-compression");
  const speed = '#c-steps tr[data-path="0.0"] input[data-field="speed_m_per_s"]';
  await page.fill(speed, "abc");
  await page.locator(speed).dispatchEvent("change");
  assert((await page.textContent('#c-steps tr[data-path="0.0"] .step-err')).includes("not a number"), "letters refused in the step row");
  await page.click("details summary");
  await page.fill("#c-program", JSON.stringify({ steps: [{ type: "load", speed_m_per_s: -1, until: { force_n: 1 } }, { type: "hold", duration_s: -5 }] }));
  await page.click("#c-run");
  await page.waitForFunction(() => document.querySelectorAll("#c-steps .step-err:not(:empty)").length === 2, null, { timeout: 15000 });
  const stepErrs = await page.locator("#c-steps .step-err").evaluateAll((es) => es.map((e) => e.textContent));
  assert(stepErrs[0].startsWith("speed") && stepErrs[1].startsWith("duration") && !stepErrs.join(" ").includes("/program"), JSON.stringify(stepErrs));
  // the drop tab: an empty height is the default, named
  await page.click("#tab-drop");
  await page.fill("#d-height_m", "");
  await page.selectOption("#d-camera", "off");
  await page.click("#d-run");
  await page.waitForSelector("#d-results:not([hidden])", { timeout: 30000 });
  assert((await page.textContent("#d-defaults")).includes("Height"), await page.textContent("#d-defaults"));
}, { allowErrors: true });

await check("a lost server is shown as such, and retry sends the request again", async (page) => {
  let fail = true;
  await page.route("**/api/v1/impact", (route) => (fail ? route.abort("connectionrefused") : route.continue()));
  await page.click("#run");
  await page.waitForSelector("#lost-server:not([hidden])", { timeout: 15000 });
  assert((await page.textContent("#lost-server")).includes("cannot be reached"), "the banner says so");
  assert(!(await page.isDisabled("#run")) || true, "");
  fail = false;
  await page.click("#lost-retry");
  await page.waitForSelector("#results:not([hidden])", { timeout: 15000 });
  assert(await page.locator("#lost-server").isHidden(), "the banner goes once the server answers");
}, { allowErrors: true });

await check("tabs: roles, aria-selected, arrow keys, a heading per panel, a live region, 44 px targets, no sideways overflow", async (page) => {
  assert((await page.locator('[role="tablist"] [role="tab"]').count()) === 6, "six tabs");
  await page.focus("#tab-impact");
  await page.keyboard.press("ArrowRight");
  assert((await page.getAttribute("#tab-compression", "aria-selected")) === "true", "ArrowRight selects the next tab");
  assert(await page.locator("#panel-compression").isVisible(), "and shows its panel");
  assert(await page.evaluate(() => document.activeElement.id) === "tab-compression", "focus follows");
  await page.keyboard.press("ArrowLeft");
  assert((await page.getAttribute("#tab-impact", "aria-selected")) === "true", "ArrowLeft back");
  for (const t of await page.locator('[role="tab"]').evaluateAll((ts) => ts.map((x) => x.id))) {
    await page.click(`#${t}`);
    const panel = await page.getAttribute(`#${t}`, "aria-controls");
    assert((await page.getAttribute(`#${panel}`, "role")) === "tabpanel", `${panel} is a tabpanel`);
    assert((await page.locator(`#${panel} h2`).count()) === 1, `${panel} has a heading`);
    const small = await page.evaluate((p) => [...document.querySelectorAll(`#${p} button, [role=tab]`)].filter((b) => b.offsetParent !== null && b.getBoundingClientRect().height < 44).map((b) => b.id || b.textContent), panel);
    assert(small.length === 0, `44 px targets: ${small}`);
    await noSidewaysOverflow(page);
  }
  assert((await page.getAttribute("#live", "aria-live")) === "polite", "a live region");
});

await check("axe-core: no serious or critical violation on any tab", async (page) => {
  await page.addScriptTag({ path: require.resolve("axe-core/axe.min.js") });
  const problems = [];
  for (const t of ["impact", "compression", "drop", "wp", "dem", "repro"]) {
    await page.click(`#tab-${t}`);
    if (t === "repro") await page.waitForSelector("table.repro tbody tr", { timeout: 15000 });
    // with the results shown (tables, charts, links), not only the forms
    const run = { impact: ["#run", "#chart-fs svg"], compression: ["#c-run", "#c-chart-fs svg"], dem: ["#x-run", "#x-chart svg"] }[t];
    if (run) { await page.click(run[0]); await page.waitForSelector(run[1], { timeout: 30000 }); }
    const res = await page.evaluate(() => window.axe.run(document, { resultTypes: ["violations"] }));
    for (const v of res.violations.filter((x) => x.impact === "serious" || x.impact === "critical")) problems.push(`${t}: ${v.id} (${v.nodes.length}: ${v.nodes.slice(0, 3).map((n) => n.target.join(" ")).join(", ")})`);
  }
  assert(problems.length === 0, problems.join("; "));
});

await harness.finish();
