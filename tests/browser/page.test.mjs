// The web page in a real headless Chromium (Debian's /usr/bin/chromium via
// playwright-core). Usage: node page.test.mjs http://127.0.0.1:PORT
// Prints "N passed, N failed" and exits non-zero on failure.
import { chromium } from "playwright-core";

const base = process.argv[2];
if (!base) {
  console.error("usage: node page.test.mjs BASE_URL");
  process.exit(2);
}
const executablePath = process.env.CHROMIUM || "/usr/bin/chromium";
const browser = await chromium.launch({
  executablePath,
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
    "--disable-component-update", "--disable-sync"],
});
let passed = 0;
let failed = 0;
async function check(name, fn) {
  const page = await browser.newPage();
  const consoleErrors = [];
  page.on("console", (m) => { if (m.type() === "error") consoleErrors.push(m.text()); });
  page.on("pageerror", (e) => consoleErrors.push(String(e)));
  try {
    await fn(page, consoleErrors);
    console.log(`ok - ${name}`);
    passed++;
  } catch (e) {
    console.log(`FAILED - ${name}: ${e.message}`);
    failed++;
  } finally {
    await page.close();
  }
}
function assert(cond, msg) { if (!cond) throw new Error(msg); }

await check("the page loads without console errors and fills the preset", async (page, errors) => {
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready=true]", { timeout: 15000 });
  assert(errors.length === 0, "console errors: " + errors.join("; "));
  assert(await page.inputValue("#diameter_m") === "0.0018000000000000002" || Number(await page.inputValue("#diameter_m")) === 0.0018, "preset diameter filled");
  const options = await page.locator("#material option").count();
  assert(options === 6, `6 preset options, got ${options}`);
});

await check("submitting the form draws the charts and shows the restitution", async (page, errors) => {
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready=true]");
  await page.selectOption("#law-type", "hertz");
  await page.fill("#velocity_m_per_s", "2");
  await page.click("#run");
  await page.waitForSelector("#chart-fs svg", { timeout: 15000 });
  await page.waitForSelector("#chart-ft svg", { timeout: 15000 });
  const first = await page.locator("#result-table td.value").first().textContent();
  assert(Math.abs(Number(first) - 1.0) < 1e-6, `Hertz restitution 1, got ${first}`);
  assert((await page.textContent("#outcome")) === "ok", "outcome ok");
  const href = await page.getAttribute("#csv-link", "href");
  assert(href && href.startsWith("blob:"), "CSV download link");
  // the preset's Walton–Braun law gives e = 0.73490
  await page.selectOption("#law-type", "preset");
  await page.click("#run");
  await page.waitForFunction(() => document.querySelector("#result-table td.value").textContent.startsWith("0.7349"), null, { timeout: 15000 });
  assert(errors.length === 0, "console errors: " + errors.join("; "));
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

await check("the work-precision tab draws the chart", async (page, errors) => {
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready=true]");
  await page.click("#tab-wp");
  await page.selectOption("#wp-scene", "walton-braun");
  await page.click("#wp-run");
  await page.waitForSelector("#wp-chart svg", { timeout: 60000 });
  const lines = await page.locator("#wp-chart svg polyline").count();
  assert(lines >= 7, `one line per method, got ${lines}`);
  assert(errors.length === 0, "console errors: " + errors.join("; "));
});

await browser.close();
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
