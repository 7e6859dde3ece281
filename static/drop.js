// The free-fall tab: one drop (its restitution three ways, trajectory, model report, the
// frame viewer with the tracked centroid and the plate row), a series (histogram), a sweep
// over the angle, and the analysis of a user's own film (POST /api/v1/drop/analysis).

import { request } from "./api.js";
import { categoryChart, histogram, lineChart } from "./charts.js";
import { $, announce, clearPanel, csvHref, defaultsNote, escapeHtml, markError, placeProblem, reader } from "./fields.js";

let viewer = null; // { body, frames, index, cache }

function dropBody(f) {
  const body = { material: $("d-material").value, air: $("d-air").value, model: $("d-model").value };
  const h = f.num("d-height_m");
  if (h !== undefined) body.height_m = h;
  const inc = f.num("d-inclination_deg");
  if (inc !== undefined) body.target = { inclination_deg: inc };
  if ($("d-camera").value === "off") body.camera = false;
  else {
    const cam = {};
    for (const [k, id, integer] of [["fps", "d-fps"], ["pixel_size_m", "d-pixel_size_m"], ["noise", "d-noise"], ["seed", "d-seed", true]]) {
      const v = f.num(id, { integer });
      if (v !== undefined) cam[k] = v;
    }
    body.camera = cam;
  }
  return body;
}

async function dropRequest(url, body, f, button) {
  const panel = $("d-form");
  if (!f.ok()) { markError($("d-error"), "Nothing was sent: correct the marked fields."); return null; }
  button.disabled = true;
  try {
    const r = await request(url, { body });
    if (!r.ok) { placeProblem(panel, r.problem, $("d-error")); return null; }
    return r.data;
  } finally {
    button.disabled = false;
  }
}

const cell = (x, digits = 4) => (x === null || x === undefined ? "—" : Number(x).toFixed(digits));

function begin() {
  clearPanel($("d-form"), [$("d-results"), $("d-series"), $("d-sweep")]);
  return reader();
}

async function runDrop(ev) {
  ev.preventDefault();
  const f = begin();
  const body = dropBody(f);
  const data = await dropRequest("/api/v1/drop", { ...body, svg: false }, f, $("d-run"));
  if (!data) return;
  const r = data.restitution;
  const rows = [
    ["impact velocity, m/s", cell(data.impact_velocity_m_per_s)],
    ["e_n true", cell(r.true)],
    ["e_n camera ± σ", r.camera === null ? (data.camera && data.camera.error) || "—" : `${cell(r.camera)} ± ${cell(r.camera_uncertainty, 4)}`],
    ["e_n from heights √(h_R/h)", cell(r.from_heights)],
    ["e_t true", cell(r.tangential_true)],
    ["rebound angle, °", cell(data.rebound_angle_deg, 2)],
    ["angular velocity, rad/s", cell(data.angular_velocity_rad_per_s, 1)],
    ["contact time, µs", cell(data.impact.contact_time_s * 1e6, 3)],
    ["frames tracked", data.camera ? data.camera.frames_tracked : "—"],
  ];
  $("d-table").tBodies[0].innerHTML = rows.map(([k, v]) => `<tr><th scope="row">${k}</th><td>${escapeHtml(v)}</td></tr>`).join("");
  $("d-report").tBodies[0].innerHTML = data.model_report.map((l) => `<tr><td>${escapeHtml(l.effect)}</td><td>${l.included ? "included" : "left out"}</td><td>${escapeHtml(l.reason)}</td></tr>`).join("");
  $("d-warnings").textContent = data.warnings.join(" · ");
  $("d-defaults").textContent = defaultsNote(f.defaults);
  $("d-results").hidden = false;
  const t = data.trajectory;
  lineChart($("d-chart-traj"), { title: `${body.material}: height of the centre against time`, desc: "the simulated trajectory, and the camera's tracked centres",
    xLabel: "time t, ms", yLabel: "height z, mm",
    series: [{ name: "simulated", x: t.time_s.map((x) => x * 1e3), y: t.z_m.map((z) => z * 1e3) }]
      .concat(data.frames ? [{ name: "camera (tracked)", x: data.frames.map((fr) => fr.time_s * 1e3), y: data.frames.map((fr) => fr.z_m * 1e3), points: true }] : []) });
  categoryChart($("d-chart-e"), { title: "Restitution three ways", desc: "true, as the camera measures it (± σ), and from the heights",
    yLabel: "normal restitution e_n", categories: ["true", "camera ± σ", "from heights"], values: [r.true, r.camera ?? NaN, r.from_heights ?? NaN], errors: [0, r.camera_uncertainty || 0, 0], yMinSpan: 0.05 });
  $("d-csv-link").href = csvHref([["time_s", "x_m", "z_m", "vx_m_per_s", "vz_m_per_s"], ["s", "m", "m", "m/s", "m/s"], ...t.time_s.map((x, i) => [x, t.x_m[i], t.z_m[i], t.vx_m_per_s[i], t.vz_m_per_s[i]])]);
  announce(`Drop done: e_n true ${cell(r.true)}, camera ${r.camera === null ? "none" : `${cell(r.camera)} ± ${cell(r.camera_uncertainty)}`}.`);
  if (body.camera !== false) {
    const png = await request("/api/v1/drop/frames", { body: { ...body, frames_png: { around_impact: 3, tile_px: 96 } }, accept: "image/png" });
    if (png.ok) $("d-strip").src = URL.createObjectURL(png.data);
    startViewer(body, data);
  }
}

// The frame viewer: whole frames of the film around the contact, stepped, zoomed, with the
// tracked centre and the plate row drawn over them.
function startViewer(body, data) {
  const frames = data.frames || [];
  $("d-viewer").hidden = frames.length === 0;
  if (!frames.length) return;
  const lowest = frames.reduce((a, b) => (b.z_m < a.z_m ? b : a), frames[0]);
  viewer = { body, frames, index: frames.indexOf(lowest), cache: new Map(), plateRow: plateRow(frames), fits: flightFits(frames, frames.indexOf(lowest)) };
  drawFrame();
}

/** Least-squares parabola q = c0 + c1 τ + c2 τ², τ = t − t0 (normal equations, 3 × 3). */
export function parabola(t, q, t0) {
  const S = [0, 0, 0, 0, 0], R = [0, 0, 0];
  t.forEach((ti, i) => {
    const u = ti - t0;
    for (let k = 0; k < 5; k++) S[k] += u ** k;
    for (let k = 0; k < 3; k++) R[k] += q[i] * u ** k;
  });
  const A = [[S[0], S[1], S[2]], [S[1], S[2], S[3]], [S[2], S[3], S[4]]];
  const det = (M) => M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) + M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  const d = det(A);
  return [0, 1, 2].map((j) => det(A.map((row, i) => row.map((v, k) => (k === j ? R[i] : v)))) / d);
}

// The track's own fitted curves: a parabola per flight phase (the fall before the lowest
// tracked frame, the rebound after it), fitted in the page to the tracked centres in pixels
// (x and y) and in metres (z, whose τ² coefficient is −g/2 in vacuum). Each phase uses its
// FIT_FRAMES frames nearest the contact: farther ones are those where the granule enters or
// leaves the image, and their clipped centres bend the curve.
const FIT_FRAMES = 20;
function flightFits(frames, lowest) {
  const phases = [["fall", frames.slice(Math.max(0, lowest - FIT_FRAMES), lowest)], ["rebound", frames.slice(lowest + 1, lowest + 1 + FIT_FRAMES)]];
  return phases.filter(([, fs]) => fs.length >= 4).map(([name, fs]) => {
    const t = fs.map((f) => f.time_s), t0 = t[0];
    return { name, t0, t1: t[t.length - 1], n: fs.length, x: parabola(t, fs.map((f) => f.x_px), t0), y: parabola(t, fs.map((f) => f.y_px), t0), z: parabola(t, fs.map((f) => f.z_m), t0) };
  });
}

function fitPaths(fits, sw) {
  return fits.map((p) => {
    const pts = [];
    for (let k = 0; k <= 60; k++) {
      const u = ((p.t1 - p.t0) * k) / 60;
      pts.push(`${(p.x[0] + p.x[1] * u + p.x[2] * u * u).toFixed(2)},${(p.y[0] + p.y[1] * u + p.y[2] * u * u).toFixed(2)}`);
    }
    return `<polyline class="fit" data-phase="${p.name}" data-frames="${p.n}" data-gravity-m-per-s2="${(-2 * p.z[2]).toPrecision(6)}" fill="none" stroke="#06f" stroke-width="${sw}" points="${pts.join(" ")}"><title>${p.name}: least-squares parabola fitted in the page to ${p.n} tracked centres</title></polyline>`;
  }).join("");
}

// The plate surface (z = 0) in image rows, from the frame table's own pixel and metre columns.
function plateRow(frames) {
  const a = frames[0], b = frames[frames.length - 1];
  if (!a || !b || a.z_m === b.z_m) return null;
  const pxPerM = (b.y_px - a.y_px) / (a.z_m - b.z_m);
  return a.y_px + a.z_m * pxPerM;
}

async function drawFrame() {
  if (!viewer) return;
  const fr = viewer.frames[viewer.index];
  let url = viewer.cache.get(fr.frame);
  if (!url) {
    const r = await request("/api/v1/drop/frames", { body: { ...viewer.body, frames_png: { frame: fr.frame } }, accept: "image/png" });
    if (!r.ok) { $("d-frame-label").textContent = `frame ${fr.frame}: ${r.problem.detail}`; return; }
    url = URL.createObjectURL(r.data);
    viewer.cache.set(fr.frame, url);
  }
  const img = new Image();
  img.src = url;
  await img.decode();
  const z = Number($("d-zoom").value);
  const w = img.naturalWidth, h = img.naturalHeight;
  // the window shown: the whole frame at 1×, a 1/z part of it centred on the granule at z×
  const vw = w / z, vh = h / z;
  const x0 = Math.max(0, Math.min(w - vw, fr.x_px - vw / 2)), y0 = Math.max(0, Math.min(h - vh, fr.y_px - vh / 2));
  const svg = $("d-frame");
  const shown = Math.min(w, Math.max(300, ($("d-viewer").clientWidth || 480) - 4));
  svg.setAttribute("width", String(Math.round(shown * z / z)));
  svg.setAttribute("height", String(Math.round((shown * vh) / vw)));
  svg.dataset.zoom = String(z);
  svg.setAttribute("viewBox", `${x0} ${y0} ${vw} ${vh}`);
  svg.setAttribute("aria-label", `frame ${fr.frame} at ${(fr.time_s * 1e3).toFixed(3)} ms, tracked centre at (${fr.x_px.toFixed(1)}, ${fr.y_px.toFixed(1)}) px`);
  const plate = viewer.plateRow;
  const sw = (1.5 * vw) / shown;
  svg.innerHTML = `<title>frame ${fr.frame}</title><image href="${url}" x="0" y="0" width="${w}" height="${h}" style="image-rendering: pixelated"/>` + fitPaths(viewer.fits, sw) +
    `<circle class="centroid" cx="${fr.x_px}" cy="${fr.y_px}" r="${4 * sw}" fill="none" stroke="#e00" stroke-width="${sw}"/>` +
    `<line x1="${fr.x_px - 8 * sw}" x2="${fr.x_px + 8 * sw}" y1="${fr.y_px}" y2="${fr.y_px}" stroke="#e00" stroke-width="${sw}"/>` +
    (plate !== null ? `<line class="plate-row" x1="0" x2="${w}" y1="${plate}" y2="${plate}" stroke="#0c0" stroke-width="${sw}" stroke-dasharray="${6 * sw} ${3 * sw}"/>` : "");
  $("d-frame-label").textContent = `frame ${fr.frame} (${viewer.index + 1} of ${viewer.frames.length} tracked), t = ${(fr.time_s * 1e3).toFixed(3)} ms, centre (${fr.x_px.toFixed(1)}, ${fr.y_px.toFixed(1)}) px${plate !== null ? `, plate row ${plate.toFixed(1)} px (dashed green)` : ""}; red: the tracked centre`;
  const g = viewer.fits.map((p) => `${p.name} ${p.n} frames, implied g ${(-2 * p.z[2]).toFixed(2)} m/s²`).join("; ");
  $("d-frame-legend").textContent = viewer.fits.length ? `Blue: a least-squares parabola per flight phase, fitted in the page to the ${FIT_FRAMES} tracked centres nearest the contact on each side (the API returns no fit coefficients): ${g}.` : "";
}

function step(d) {
  if (!viewer) return;
  viewer.index = Math.max(0, Math.min(viewer.frames.length - 1, viewer.index + d));
  drawFrame();
}

async function runSeries() {
  const f = begin();
  const data = await dropRequest("/api/v1/drop/series", dropBody(f), f, $("d-series-run"));
  if (!data) return;
  const e = data.restitution_normal;
  const paper = data.paper ? ` (paper: ${data.paper.restitution_normal.mean} ± ${data.paper.restitution_normal.std}, valid ${(100 * data.paper.valid_fraction).toFixed(0)} %)` : "";
  $("d-series-summary").textContent = `e_n = ${cell(e.mean)} ± ${cell(e.std)} over ${e.n} valid drops of ${data.drops} (valid ${(100 * data.valid_fraction).toFixed(0)} %)${paper}; ${data.end_detail}`;
  $("d-series").hidden = false;
  const hst = data.histogram;
  histogram($("d-histogram"), { title: `Normal restitution of ${e.n} valid drops`, desc: `bins of ${hst.bin_width}`, xLabel: "normal restitution e_n", yLabel: "drops",
    edges: hst.bin_lower_edges, width: hst.bin_width, counts: hst.counts });
  announce($("d-series-summary").textContent);
}

async function runSweep() {
  const f = begin();
  const body = dropBody(f);
  delete body.target;
  body.camera = false;
  const angles = [0, 10, 20, 30, 40, 50, 60, 70, 80];
  const data = await dropRequest("/api/v1/drop/sweep", { ...body, sweep: { angles_deg: angles } }, f, $("d-sweep-run"));
  if (!data) return;
  $("d-sweep-table").tBodies[0].innerHTML = data.points.map((p) => `<tr><td>${p.angle_deg.toFixed(0)}</td><td>${cell(p.restitution_normal)}</td><td>${cell(p.restitution_tangential)}</td><td>${cell(p.rebound_angle_deg, 2)}</td><td>${cell(p.angular_velocity_rad_per_s, 1)}</td></tr>`).join("");
  $("d-sweep").hidden = false;
  const pick = (k) => data.points.map((p) => (p[k] === null ? NaN : p[k]));
  const x = data.points.map((p) => p.angle_deg);
  lineChart($("d-sweep-chart"), { title: `${body.material}: restitution against the impact angle`, desc: "normal and tangential restitution",
    xLabel: "impact angle Θ from the normal, °", yLabel: "restitution", yMinSpan: 0.05, series: [
      { name: "normal e_n", x, y: pick("restitution_normal") }, { name: "tangential e_t", x, y: pick("restitution_tangential"), dash: true }] });
  announce("Sweep done.");
}

// A user's film: PNG frames (in order) or ZIPs, with the camera's settings.
async function runFilm(ev) {
  ev.preventDefault();
  const panel = $("f-form");
  clearPanel(panel, [$("f-results")]);
  const files = [...$("f-files").files];
  if (!files.length) { markError(panel.querySelector('.err[data-for="/frame"]'), "Choose the film's PNG frames or a ZIP of them."); return; }
  const f = reader();
  const form = new FormData();
  for (const [k, id, integer] of [["fps", "f-fps"], ["pixel_size_m", "f-pixel_size_m"], ["plate_row_px", "f-plate_row_px", true]]) {
    const v = f.num(id, { integer });
    if (v !== undefined) form.append(k, String(v));
  }
  if (!f.ok()) { markError($("f-error"), "Nothing was sent: correct the marked fields."); return; }
  for (const file of files) form.append(/\.zip$/i.test(file.name) ? "frames_zip" : "frame", file, file.name);
  $("f-run").disabled = true;
  try {
    const r = await request("/api/v1/drop/analysis", { form });
    if (!r.ok) { placeProblem(panel, r.problem, $("f-error")); return; }
    const a = r.data, m = a.measurement;
    $("f-e").innerHTML = m ? `<strong>e_n = ${m.restitution.toFixed(4)} ± ${m.restitution_uncertainty.toFixed(4)}</strong> (${escapeHtml(a.evaluated)})` : `No restitution: ${escapeHtml(a.error || "the film could not be measured")}`;
    const rows = [["frames", `${a.frames_tracked} tracked, ${a.frames_without_granule} without the granule`], ["frame times", a.frame_times],
      ["tracked diameter", a.tracked_diameter_m ? `${(a.tracked_diameter_m * 1e3).toPrecision(4)} mm` : "—"]];
    if (m) rows.push(["rebound angle", `${m.rebound_angle_deg.toFixed(2)} ± ${m.rebound_angle_uncertainty_deg.toFixed(2)} °`], ["RMS residual", `${(m.rms_residual_m * 1e6).toPrecision(3)} µm`]);
    if (a.implied_gravity_m_per_s2) rows.push(["implied gravity", `${a.implied_gravity_m_per_s2.value.toPrecision(4)} ± ${a.implied_gravity_m_per_s2.std.toPrecision(2)} m/s²`]);
    $("f-table").tBodies[0].innerHTML = rows.map(([k, v]) => `<tr><th scope="row">${k}</th><td>${escapeHtml(v)}</td></tr>`).join("");
    $("f-warnings").innerHTML = a.warnings.map((w) => `<li>${escapeHtml(w)}</li>`).join("");
    $("f-results").hidden = false;
    announce(m ? `Film measured: e_n ${m.restitution.toFixed(4)} ± ${m.restitution_uncertainty.toFixed(4)}.` : "The film gave no restitution.");
  } finally {
    $("f-run").disabled = false;
  }
}

export function init(ctx) {
  for (const m of ctx.materials.filter((x) => x.default_laws.drop)) $("d-material").append(new Option(`${m.id} — ${m.name}`, m.id));
  $("d-material").value = "gamma_alumina";
  $("d-form").addEventListener("submit", runDrop);
  $("d-series-run").addEventListener("click", runSeries);
  $("d-sweep-run").addEventListener("click", runSweep);
  $("d-prev").addEventListener("click", () => step(-1));
  $("d-next").addEventListener("click", () => step(1));
  $("d-zoom").addEventListener("change", drawFrame);
  $("f-form").addEventListener("submit", runFilm);
}
