// The page's Reproduction tab in a real headless Chromium (Debian's /usr/bin/chromium via
// playwright-core): the why visible beside every row not reproduced, the filters by status
// and class, and "run" recomputing every row to the value the report prints.
// Usage: node reproduction.test.mjs http://127.0.0.1:PORT
// Prints "N passed, N failed" and exits non-zero on failure.
import { assert, baseUrl, launch } from "./harness.mjs";

const base = baseUrl("reproduction.test.mjs");
const harness = await launch();
/** A check on the Reproduction tab, opened, with the report's document. */
function check(name, fn) {
  return harness.check(name, async (page, errors) => {
    await page.goto(base + "/");
    await page.waitForSelector("body[data-ready=true]", { timeout: 15000 });
    await page.click("#tab-repro");
    await page.waitForSelector("table.repro tbody tr.r-row", { timeout: 15000 });
    const doc = await page.evaluate(() => fetch("/api/v1/reproduction").then((r) => r.json()));
    await fn(page, doc);
    assert(errors.length === 0, "console errors: " + errors.join("; "));
  });
}

const visibleRows = (page) => page.evaluate(() => [...document.querySelectorAll("tr.r-row")].filter((tr) => tr.offsetParent !== null).map((tr) => ({ status: tr.dataset.status, cls: tr.dataset.class })));

await check("the headline counts the predictions, and every row is shown", async (page, doc) => {
  const rows = await page.locator("tr.r-row").count();
  assert(rows === doc.rows.length, `${rows} rows shown of ${doc.rows.length}`);
  const p = doc.rows.filter((r) => r.class === "prediction");
  const n = (s) => p.filter((r) => r.status === s).length;
  const head = await page.textContent("#r-summary strong");
  assert(head === `Predictions: ${n("reproduced")} reproduced, ${n("not_reproduced")} not reproduced, ${n("not_reproducible")} not reproducible`, head);
});

await check("the why stands visible (not a tooltip) under every row that is not reproduced", async (page, doc) => {
  const rows = await page.evaluate(() => Object.fromEntries([...document.querySelectorAll("tr.r-row")].map((tr) => {
    const next = tr.nextElementSibling;
    const why = next && next.classList.contains("r-why") ? next : null;
    return [tr.dataset.id, { status: tr.dataset.status, title: tr.getAttribute("title"), why: why ? why.innerText : null, shown: why ? why.offsetParent !== null && why.getBoundingClientRect().height > 0 : false }];
  })));
  doc.rows.forEach((r) => {
    const got = rows[r.id];
    assert(got, `${r.id}: shown`);
    assert(got.title === null, `${r.id}: no tooltip`);
    if (r.status === "reproduced") {
      assert(got.why === null, `${r.id}: reproduced rows have no why line`);
    } else {
      assert(got.shown, `${r.id}: the why is visible`);
      assert(got.why.includes(r.note.slice(0, 60)), `${r.id}: the why is the row's note: ${got.why}`);
    }
  });
});

await check("the filters by status and by class show exactly those rows", async (page, doc) => {
  for (const s of ["reproduced", "not_reproduced", "not_reproducible", "paper_inconsistent"]) {
    await page.selectOption("#r-filter-status", s);
    const shown = await visibleRows(page);
    assert(shown.length === doc.rows.filter((r) => r.status === s).length, `${s}: ${shown.length}`);
    assert(shown.every((r) => r.status === s), `${s}: only those`);
    const why = await page.evaluate(() => [...document.querySelectorAll("tr.r-why")].filter((tr) => tr.offsetParent !== null).length);
    assert(why === (s === "reproduced" ? 0 : shown.length), `${s}: the why lines follow the filter (${why})`);
  }
  await page.selectOption("#r-filter-status", "not_reproduced");
  await page.selectOption("#r-filter-class", "calibration");
  const both = await visibleRows(page);
  assert(both.length === doc.rows.filter((r) => r.status === "not_reproduced" && r.class === "calibration").length, `both: ${both.length}`);
  assert(both.every((r) => r.cls === "calibration" && r.status === "not_reproduced"), "both filters");
  await page.selectOption("#r-filter-status", "");
  await page.selectOption("#r-filter-class", "");
  assert((await visibleRows(page)).length === doc.rows.length, "all again");
  assert((await page.textContent("#r-shown")) === `${doc.rows.length} of ${doc.rows.length} rows shown`, "the count");
});

await check("run recomputes every row to the printed value, its own quantity beside the paper's", async (page, doc) => {
  const got = await page.evaluate(async (n) => {
    const out = [];
    for (let i = 0; i < n; i++) {
      const span = document.querySelector(`#r-value-${i}`);
      document.querySelector(`button.r-run[data-row="${i}"]`).click();
      const t0 = Date.now();
      while (span.dataset.value === undefined && !span.textContent.startsWith("→ 4") && !span.textContent.startsWith("→ 5") && Date.now() - t0 < 30000) {
        await new Promise((r) => setTimeout(r, 20));
      }
      out.push({ value: span.dataset.value, text: span.textContent });
    }
    return out;
  }, doc.rows.length);
  doc.rows.forEach((r, i) => {
    assert(got[i].value === String(r.granulab), `${r.id}: run gives ${got[i].text}, the report ${r.granulab}`);
    assert(got[i].text.includes(`${r.granulab} ${r.unit} (paper ${r.paper}) ${r.status}`), `${r.id}: ${got[i].text}`);
  });
});

await harness.finish();
