// Requests to the API. A request that cannot reach the server (stopped, network gone) is
// shown as such in the banner at the top with a retry button that sends the same request
// again; nothing stays at "computing…" and no "Failed to fetch" escapes uncaught.

const banner = () => document.getElementById("lost-server");

/** The server's answer: `ok`, `status`, `data` (parsed JSON, text or blob) and `problem`. */
export async function request(url, { body, accept = "application/json", method, form, csv } = {}) {
  const init = { method: method || (body !== undefined || form || csv !== undefined ? "POST" : "GET"), headers: { accept } };
  if (form) init.body = form;
  else if (csv !== undefined) { init.body = csv; init.headers["content-type"] = "text/csv"; }
  else if (body !== undefined) { init.body = JSON.stringify(body); init.headers["content-type"] = "application/json"; }
  let resp;
  try {
    resp = await fetch(url, init);
  } catch (e) {
    return lost(url, { body, accept, method, form, csv });
  }
  hideLost();
  const type = resp.headers.get("content-type") || "";
  if (!resp.ok) {
    const problem = type.includes("json") ? await resp.json().catch(() => null) : null;
    return { ok: false, status: resp.status, problem: problem || { detail: `the server answered ${resp.status} ${resp.statusText}`.trim(), errors: [] } };
  }
  const data = type.includes("json") ? await resp.json() : type.startsWith("image/png") ? await resp.blob() : await resp.text();
  return { ok: true, status: resp.status, data };
}

/** GET a JSON document. */
export const getJson = (url) => request(url);

let retryWith = null;

function lost(url, opts) {
  const b = banner();
  return new Promise((resolve) => {
    retryWith = () => resolve(request(url, opts));
    if (!b) { resolve({ ok: false, status: 0, lost: true, problem: { detail: "the server cannot be reached", errors: [] } }); return; }
    b.querySelector(".what").textContent = `The server cannot be reached (${url}); it may be stopped or the network is down. Nothing was computed.`;
    b.hidden = false;
    const cancel = b.querySelector("#lost-cancel");
    cancel.onclick = () => { hideLost(); resolve({ ok: false, status: 0, lost: true, problem: { detail: "the server could not be reached: nothing was computed", errors: [] } }); };
  });
}

function hideLost() {
  const b = banner();
  if (b) b.hidden = true;
}

/** Wires the banner's retry button (once, at start). */
export function initLostServer() {
  const b = banner();
  b.querySelector("#lost-retry").addEventListener("click", () => {
    if (retryWith) { const r = retryWith; retryWith = null; b.querySelector(".what").textContent = "Retrying…"; r(); }
  });
}
