// The browser tests' shared harness: Debian's /usr/bin/chromium (or $CHROMIUM) via
// playwright-core, one fresh page per check with its console errors collected, and the
// "N passed, N failed" summary with a non-zero exit on failure.
import { chromium } from "playwright-core";

/** The base URL from the command line (`node X.test.mjs http://127.0.0.1:PORT`). */
export function baseUrl(script) {
  const base = process.argv[2];
  if (!base) {
    console.error(`usage: node ${script} BASE_URL`);
    process.exit(2);
  }
  return base;
}

/** A headless Chromium and the `check` / `finish` pair that run named checks on it. */
export async function launch() {
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
      "--disable-component-update", "--disable-sync"],
  });
  let passed = 0;
  let failed = 0;
  /** Runs `fn(page, consoleErrors)` on a fresh page; a throw fails the check. */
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
  async function finish() {
    await browser.close();
    console.log(`${passed} passed, ${failed} failed`);
    process.exit(failed === 0 ? 0 : 1);
  }
  return { check, finish };
}

export function assert(cond, msg) { if (!cond) throw new Error(msg); }
