// The web page in a real headless Chromium (Debian's /usr/bin/chromium via
// playwright-core). Usage: node page.test.mjs http://127.0.0.1:PORT
// Prints "N passed, N failed" and exits non-zero on failure.
import { assert, baseUrl, launch } from "./harness.mjs";

const base = baseUrl("page.test.mjs");
const { check, finish } = await launch();

await check("the page loads without console errors and fills the preset", async (page, errors) => {
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready=true]", { timeout: 15000 });
  assert(errors.length === 0, "console errors: " + errors.join("; "));
  assert(await page.inputValue("#diameter_m") === "0.0018000000000000002" || Number(await page.inputValue("#diameter_m")) === 0.0018, "preset diameter filled");
  // one option per preset of the library, and "none" for a granule of one's own
  const presets = (await (await fetch(base + "/api/v1/materials")).json());
  const expected = (Array.isArray(presets) ? presets : presets.materials).length + 1;
  const options = await page.locator("#material option").count();
  assert(options === expected, `${expected} preset options, got ${options}`);
});

await check("one click runs one simulation, and draws charts that name the scene", async (page, errors) => {
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready=true]");
  const posts = [];
  page.on("request", (r) => { if (r.method() === "POST") posts.push(r.url()); });
  await page.selectOption("#law-type", "hertz");
  await page.selectOption("#target", "rigid");
  await page.fill("#velocity_m_per_s", "2");
  await page.click("#run");
  await page.waitForSelector("#chart-fs svg", { timeout: 15000 });
  await page.waitForSelector("#chart-ft svg", { timeout: 15000 });
  assert(posts.length === 1, `one request per click, got ${posts.length}`);
  const first = await page.locator("#result-table td.value").first().textContent();
  assert(Math.abs(Number(first) - 1.0) < 1e-9, `Hertz restitution 1, got ${first}`);
  assert((await page.textContent("#outcome")) === "ok", "outcome ok");
  const table = await page.textContent("#result-table");
  assert(table.includes("Rebound velocity") && table.includes("Impact energy"), "rebound velocity and impact energy in the table");
  const title = await page.textContent("#chart-fs svg");
  assert(title.includes("gamma_alumina") && title.includes("hertz") && title.includes("2 m/s"), `chart title names the scene: ${title.slice(0, 120)}`);
  assert((await page.textContent("#method")).startsWith("energy_quadrature"), "auto ran energy_quadrature");
  const href = await page.getAttribute("#csv-link", "href");
  assert(href && href.startsWith("blob:"), "CSV download link");
  // the preset's Walton–Braun law gives e = 0.73490
  await page.selectOption("#law-type", "preset");
  await page.click("#run");
  await page.waitForFunction(() => document.querySelector("#result-table td.value").textContent.startsWith("0.7349"), null, { timeout: 15000 });
  assert(posts.length === 2, `still one request per click, got ${posts.length}`);
  assert(errors.length === 0, "console errors: " + errors.join("; "));
});

await check("the form offers every law of the table with its parameters", async (page) => {
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready=true]");
  const models = await (await page.request.get(base + "/api/v1/models")).json();
  const options = await page.locator("#law-type option").evaluateAll((os) => os.map((o) => o.value));
  assert(options.length === models.laws.length + 1, `every law offered: ${options}`);
  for (const law of models.laws) {
    await page.selectOption("#law-type", law.type);
    const fields = await page.locator("#law-fields [data-param]").evaluateAll((es) => es.map((e) => e.dataset.param));
    const want = law.parameters.map((p) => p.name);
    assert(JSON.stringify(fields) === JSON.stringify(want), `${law.type}: ${fields} vs ${want}`);
  }
  // a choice of the table is offered and runs: elastic-perfectly plastic in Hertz geometry
  await page.selectOption("#law-type", "elastic_perfectly_plastic");
  await page.selectOption("#law-plastic_geometry", "hertz");
  await page.selectOption("#law-unloading", "hertzian");
  await page.fill("#velocity_m_per_s", "6");
  await page.click("#run");
  await page.waitForSelector("#chart-fs svg", { timeout: 15000 });
  const e = Number(await page.locator("#result-table td.value").first().textContent());
  assert(e > 0.5 && e < 1.0, `a plastic impact rebounds with e < 1: ${e}`);
  // Maxwell and the viscoelastic Hertz law run with their own parameters
  await page.selectOption("#law-type", "maxwell");
  await page.fill("#law-stiffness_n_per_m", "2e6");
  await page.fill("#law-damping_n_s_per_m", "20");
  await page.fill("#velocity_m_per_s", "1");
  await page.click("#run");
  await page.waitForFunction(() => document.querySelector("#method").textContent.startsWith("dop853"), null, { timeout: 15000 });
});

await check("choosing a preset clears every law field", async (page) => {
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready=true]");
  await page.selectOption("#law-type", "hertz");
  await page.fill("#law-youngs_modulus_pa", "1.45e10");
  await page.selectOption("#material", "sodium_benzoate_coarse");
  assert((await page.inputValue("#law-youngs_modulus_pa")) === "", "E1 of the previous preset cleared");
  const sent = [];
  page.on("request", (r) => { if (r.method() === "POST") sent.push(r.postDataJSON()); });
  await page.fill("#law-youngs_modulus_pa", "5e9");
  await page.click("#run");
  await page.waitForSelector("#chart-fs svg", { timeout: 15000 });
  assert(sent.length === 1 && sent[0].law.youngs_modulus_pa === 5e9 && sent[0].material === "sodium_benzoate_coarse", JSON.stringify(sent));
  assert(Math.abs(sent[0].diameter_m - 1.39e-3) < 1e-9, `the preset's diameter: ${sent[0].diameter_m}`);
});

await check("a bad value shows the server's error next to the field", async (page) => {
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready=true]");
  await page.selectOption("#law-type", "hertz");
  await page.fill("#law-poisson_ratio", "0.7");
  await page.click("#run");
  const err = page.locator('.err[data-for="/law/poisson_ratio"]');
  await err.waitFor({ state: "visible", timeout: 15000 });
  await page.waitForFunction(() => document.querySelector('.err[data-for="/law/poisson_ratio"]').textContent.includes("0.7"), null, { timeout: 15000 });
  const text = await err.textContent();
  assert(text.includes("[0, 0.5)"), `message names the range: ${text}`);
  await page.fill("#law-poisson_ratio", "0.25");
  await page.fill("#velocity_m_per_s", "-3");
  await page.click("#run");
  await page.waitForFunction(() => document.querySelector('.err[data-for="/velocity_m_per_s"]').textContent.includes("-3"), null, { timeout: 15000 });
});

await check("the work-precision tab draws the chart with its legend outside the curves", async (page, errors) => {
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready=true]");
  await page.click("#tab-wp");
  await page.selectOption("#wp-scene", "walton_braun");
  await page.click("#wp-run");
  await page.waitForSelector("#wp-chart svg", { timeout: 60000 });
  const lines = await page.locator("#wp-chart svg polyline").count();
  assert(lines >= 16, `one line per method and panel (8 methods), got ${lines}`);
  const text = await page.textContent("#wp-chart svg");
  assert(text.includes("max(|Δe|, |Δt_c|/t_c)"), "the error axis is defined");
  assert(text.includes("hollow points: inaccurate or unstable"), "the legend explains the markers");
  assert(text.includes("Walton–Braun k_L = 1819"), "the chart states its scene");
  // the legend lies below both plots: every legend label is lower than every data point
  const box = await page.locator("#wp-chart svg").first().boundingBox();
  const legendY = await page.locator("#wp-chart svg text", { hasText: "energy_quadrature" }).first().boundingBox();
  assert(legendY.y - box.y > 0.8 * box.height, `legend below the plots (${legendY.y - box.y} of ${box.height})`);
  // inaccurate points (explicit Euler) are drawn hollow
  const hollow = await page.locator('#wp-chart svg circle[fill="none"]').count();
  assert(hollow > 0, "hollow markers for inaccurate or unstable points");
  assert(errors.length === 0, "console errors: " + errors.join("; "));
});

await check("a failed chart shows the server's message, not raw JSON", async (page) => {
  await page.route("**/api/v1/work-precision", (route) => route.fulfill({
    status: 503, contentType: "application/problem+json", headers: { "retry-after": "1" },
    body: JSON.stringify({ status: 503, title: "Busy", detail: "the server is busy: retry in a moment", errors: [] }),
  }));
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready=true]");
  await page.click("#tab-wp");
  await page.click("#wp-run");
  await page.waitForFunction(() => document.querySelector("#wp-error").textContent.includes("busy"), null, { timeout: 15000 });
  assert((await page.innerHTML("#wp-chart")) === "", "no raw JSON in the chart's place");
});

await check("the compression tab runs a cyclic program and shows the cycle table", async (page, errors) => {
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready=true]");
  await page.click("#tab-compression");
  const posts = [];
  page.on("request", (r) => { if (r.method() === "POST") posts.push(r.url()); });
  await page.click("#c-run");
  await page.waitForSelector("#c-chart-fs svg", { timeout: 15000 });
  assert(posts.length === 1, `one request, got ${posts.length}`);
  assert((await page.textContent("#c-end")) === "program_complete", "end reason shown");
  const rows = await page.locator("#c-cycles tbody tr").count();
  assert(rows === 5, `5 cycles in the table, got ${rows}`);
  const title = await page.textContent("#c-chart-fs svg");
  assert(title.includes("zeolite_13x"), "chart names the material");
  assert((await page.getAttribute("#c-csv-link", "href")).startsWith("blob:"), "CSV link");
  assert(errors.length === 0, "console errors: " + errors.join("; "));
  // the editor: rows for the cycle and its two steps; a hold added as a row is sent
  assert((await page.locator("#c-steps tbody tr").count()) === 3, "a cycle row and its two steps");
  await page.click('.add-step[data-type="hold"]');
  await page.fill('#c-steps tr[data-path="1"] input[data-field="duration_s"]', "2");
  await page.locator('#c-steps tr[data-path="1"] input[data-field="duration_s"]').dispatchEvent("change");
  await page.fill('#c-steps tr[data-path="0"] input[data-field="count"]', "2");
  await page.locator('#c-steps tr[data-path="0"] input[data-field="count"]').dispatchEvent("change");
  const sent = [];
  page.on("request", (r) => { if (r.method() === "POST") sent.push(r.postDataJSON()); });
  await page.click("#c-run");
  await page.waitForFunction(() => document.querySelectorAll("#c-cycles tbody tr").length === 2, null, { timeout: 15000 });
  const last = sent[sent.length - 1].program.steps;
  assert(last.length === 2 && last[0].count === 2 && last[1].type === "hold" && last[1].duration_s === 2, JSON.stringify(last));
  // a bad program: the server's message at the step it names, the field in words, and a
  // line next to the program pointing at it (the browser logs the 422)
  await page.click("details summary");
  await page.fill("#c-program", JSON.stringify({ steps: [{ type: "load", speed_m_per_s: -1, until: { force_n: 1 } }] }));
  await page.click("#c-run");
  await page.waitForFunction(() => document.querySelector('#c-steps tr[data-path="0"] .step-err').textContent.startsWith("speed: -1 m/s is out of range"), null, { timeout: 15000 });
  assert((await page.textContent('#panel-compression .err[data-for="/program"]')).includes("1 step has a problem"), "the program says where");
});

await check("the free-fall tab drops, films, runs a series and a sweep", async (page, errors) => {
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready=true]");
  await page.click("#tab-drop");
  await page.click("#d-run");
  await page.waitForSelector("#d-chart-traj svg", { timeout: 20000 });
  const table = await page.textContent("#d-table");
  assert(table.includes("e_n true") && table.includes("0.7349"), "the true e of γ-Al₂O₃: " + table);
  assert(/e_n camera ± σ0\.7\d+ ± 0\.00/.test(table), "the camera's e with its uncertainty: " + table);
  assert(table.includes("from heights"), "e from heights");
  await page.waitForFunction(() => document.querySelector("#d-strip").naturalWidth > 0, null, { timeout: 20000 });
  const w = await page.evaluate(() => document.querySelector("#d-strip").naturalWidth);
  assert(w === 6 * 96 + 5 * 2, `a strip of 6 frames, got ${w} px`);
  assert((await page.locator("#d-report tbody tr").count()) >= 7, "the model report");
  assert((await page.getAttribute("#d-csv-link", "href")).startsWith("blob:"), "CSV link");
  await page.click("#d-series-run");
  await page.waitForSelector("#d-histogram svg rect", { timeout: 30000 });
  const summary = await page.textContent("#d-series-summary");
  assert(summary.includes("over 50 valid drops") && summary.includes("paper: 0.735"), summary);
  await page.click("#d-sweep-run");
  await page.waitForFunction(() => document.querySelectorAll("#d-sweep-table tbody tr").length === 9, null, { timeout: 20000 });
  assert(errors.length === 0, "console errors: " + errors.join("; "));
  // a bad height: the server's message next to the field
  await page.fill("#d-height_m", "-1");
  await page.click("#d-run");
  await page.waitForFunction(() => document.querySelector('#panel-drop .err[data-for="/height_m"]').textContent.includes("out of range"), null, { timeout: 15000 });
});

await check("the reproduction tab shows every row coloured by its status and runs a row's request", async (page, errors) => {
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready=true]");
  await page.click("#tab-repro");
  await page.waitForSelector("table.repro tbody tr", { timeout: 15000 });
  const doc = await page.evaluate(() => fetch("/api/v1/reproduction").then((r) => r.json()));
  const rows = await page.locator("table.repro tbody tr.r-row").count();
  assert(rows === doc.rows.length, `${rows} rows shown of ${doc.rows.length}`);
  const bg = await page.evaluate(() => getComputedStyle(document.querySelector("tr.status-reproduced td.status")).backgroundColor);
  assert(bg === "rgb(212, 237, 218)", "reproduced rows are green: " + bg);
  assert((await page.locator("tr.status-paper_inconsistent").count()) > 0, "inconsistent rows shown");
  // run the Table 7 e_n row of γ-Al₂O₃: the value comes back from the drop route
  const i = doc.rows.findIndex((r) => r.id === "table7-gamma-alumina-e-n");
  await page.click(`button.r-run[data-row="${i}"]`);
  await page.waitForFunction((k) => document.querySelector(`#r-value-${k}`).textContent.includes("0.7349"), i, { timeout: 15000 });
  assert(errors.length === 0, "console errors: " + errors.join("; "));
});

await check("the DEM export tab fits a Yade model, shows the mismatch and offers the check input", async (page, errors) => {
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready=true]");
  await page.click("#tab-dem");
  await page.selectOption("#x-code", "yade");
  await page.selectOption("#x-model", "hertz_mindlin");
  await page.click("#x-run");
  await page.waitForFunction(() => document.querySelectorAll("#x-mismatch tbody tr").length === 5, null, { timeout: 15000 });
  const params = await page.textContent("#x-params");
  assert(params.includes("FrictMat.young (granule)") && params.includes("Ip2_FrictMat_FrictMat_MindlinPhys.en"), params);
  const warnings = await page.textContent("#x-warnings");
  assert(warnings.includes("R* = R/2"), "the wall-radius convention is warned: " + warnings);
  const first = await page.textContent("#x-mismatch tbody tr td:nth-child(2)");
  const code = await page.textContent("#x-mismatch tbody tr td:nth-child(3)");
  assert(first === code && first === "0.7349", `the check velocity reproduces granulab's e: ${first} / ${code}`);
  assert((await page.textContent("#x-input")).includes("granulab_check e="), "the check input");
  assert((await page.getAttribute("#x-download", "href")).startsWith("blob:"), "download link");
  assert((await page.getAttribute("#x-download", "download")) === "granulab_check.py", "Yade's file name");
  assert((await page.locator("#x-chart svg").count()) === 1, "the chart");
  assert(errors.length === 0, "console errors: " + errors.join("; "));
  // a bad velocity: the server's message next to the field
  await page.fill("#x-velocities", "1, -2");
  await page.click("#x-run");
  await page.waitForFunction(() => document.querySelector('#panel-dem .err[data-for="/velocities_m_per_s"]').textContent.includes("out of range"), null, { timeout: 15000 });
});

await finish();
