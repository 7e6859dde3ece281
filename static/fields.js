// Honest input: an empty field means the default and the page says which default ran; a
// field that is not a number is refused at the field before anything is sent; every error
// of the server is shown at its field (or program step), all of them at once, in words
// (never a JSON pointer), linked to the input with aria-invalid and aria-describedby.

export const $ = (id) => document.getElementById(id);

let serial = 0;

/** Gives every error span an id and points its label's input at it (aria-describedby). */
export function linkErrors(root) {
  for (const err of root.querySelectorAll(".err")) {
    if (!err.id) err.id = `err-${++serial}`;
    err.setAttribute("role", "status");
    const input = inputOf(err);
    if (input) input.setAttribute("aria-describedby", err.id);
  }
}

function inputOf(err) {
  const label = err.closest("label");
  if (label) return label.querySelector("input, select, textarea");
  if (err.dataset.input) return document.getElementById(err.dataset.input);
  return null;
}

/** Clears the panel's errors, invalid marks and notes, and hides its results (a new run). */
export function clearPanel(panel, results = []) {
  for (const e of panel.querySelectorAll(".err")) e.textContent = "";
  for (const e of panel.querySelectorAll("[aria-invalid]")) e.removeAttribute("aria-invalid");
  for (const r of results) r.hidden = true;
}

/** Marks one error at its span (appended: every error shows). */
export function markError(err, message) {
  err.textContent = err.textContent ? `${err.textContent} ${message}` : message;
  const input = inputOf(err);
  if (input) input.setAttribute("aria-invalid", "true");
}

const WORDS = {
  speed_m_per_s: "speed", force_n: "force", duration_s: "duration", displacement_m: "displacement",
  until: "until", count: "count", steps: "steps", control: "control", angle_deg: "angle",
};

/** A JSON pointer's last field in words ("/program/steps/0/speed_m_per_s" → "speed"). */
export function fieldWords(name) {
  if (WORDS[name]) return WORDS[name];
  return name.replace(/_(m|n|s|pa|hz|deg|kg_m3|m_per_s|n_per_m|n_s_per_m|per_m)$/, "").replace(/_/g, " ");
}

/** A server message without pointers: "/program/steps/0" and the like become words. */
export function plainMessage(message) {
  return String(message).replace(/(^|\s)(\/[A-Za-z0-9_]+)+\/?:?/g, (m, pre) => pre).replace(/^\s*:\s*/, "").trim();
}

/**
 * Places every field error of a problem: at `resolve(pointer)` when it returns [span, prefix], else
 * at the span whose data-for is the pointer or its nearest parent, else in `fallback`.
 */
export function placeProblem(panel, problem, fallback, resolve = () => null) {
  const errors = (problem && problem.errors) || [];
  let unplaced = [];
  for (const fe of errors) {
    const pointer = fe.field || "";
    const hit = resolve(pointer);
    let target = hit ? hit[0] : null;
    let prefix = hit ? hit[1] : "";
    let field = pointer;
    while (!target && field) {
      target = panel.querySelector(`.err[data-for="${CSS.escape(field)}"]`);
      if (!target) field = field.slice(0, field.lastIndexOf("/"));
    }
    if (!hit && target && field !== pointer) {
      const rest = pointer.slice(field.length).split("/").filter((x) => x !== "");
      prefix = rest.length ? `${rest.map((x) => (/^\d+$/.test(x) ? `item ${Number(x) + 1}` : fieldWords(x))).join(", ")}: ` : "";
    }
    const text = prefix + plainMessage(fe.message);
    if (target) markError(target, text);
    else unplaced.push(text);
  }
  if (errors.length === 0 || unplaced.length) {
    const head = problem && (problem.detail || problem.title) ? plainMessage(problem.detail || problem.title) : "the request failed";
    markError(fallback, unplaced.length ? unplaced.join(" ") : head);
  }
}

/**
 * Reads the number fields of one run: `num(id)` gives the number, or undefined for an empty
 * field (then the field's data-default is listed as a default that ran), and records a
 * refusal at the field for anything that is not a number.
 */
export function reader() {
  const defaults = [];
  let bad = 0;
  function num(id, { integer = false } = {}) {
    const el = $(id);
    const raw = el.value.trim();
    if (raw === "") {
      if (el.dataset.default) defaults.push(`${labelOf(el)}: ${el.dataset.default}`);
      return undefined;
    }
    const v = Number(raw.replace(/\s+/g, ""));
    const err = errorSpanOf(el);
    if (!Number.isFinite(v) || (integer && !Number.isInteger(v))) {
      bad += 1;
      if (err) markError(err, integer ? `“${raw}” is not a whole number: type one such as 1 or 42.` : `“${raw}” is not a number: type one such as 2, 0.5 or 1.5e-3.`);
      else el.setAttribute("aria-invalid", "true");
      return undefined;
    }
    return v;
  }
  return { num, defaults, ok: () => bad === 0, refuse: () => { bad += 1; } };
}

export function errorSpanOf(el) {
  const label = el.closest("label");
  const inLabel = label && label.querySelector(".err");
  if (inLabel) return inLabel;
  const id = (el.getAttribute("aria-describedby") || "").split(" ")[0];
  return id ? document.getElementById(id) : null;
}

function labelOf(el) {
  const label = el.closest("label");
  if (el.getAttribute("aria-label")) return el.getAttribute("aria-label");
  if (!label) return el.id;
  const t = [...label.childNodes].filter((n) => n.nodeType === 3).map((n) => n.textContent).join(" ").trim();
  return t || el.id;
}

/** "Defaults that ran: …" (or nothing) for the results' note. */
export function defaultsNote(defaults) {
  return defaults.length ? `Defaults that ran (empty fields): ${defaults.join("; ")}.` : "";
}

export function escapeHtml(t) {
  return String(t).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");
}

/** Announces a result in the page's live region. */
export function announce(text) {
  const live = $("live");
  if (live) live.textContent = text;
}

/** A CSV download link from rows (first row the header). */
export function csvHref(rows) {
  return URL.createObjectURL(new Blob([rows.map((r) => r.join(",")).join("\n") + "\n"], { type: "text/csv" }));
}
