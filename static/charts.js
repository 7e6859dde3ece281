// The page's charts, drawn from the JSON data in one style: ticks from a nice-number
// algorithm whose labels never repeat, axes with their quantities and units, categorical
// axes for categories, legends below the data, sampled curves as polylines with a point
// budget, 12 px labels at the width the chart is shown (drawn to its box), and every chart
// a role="img" with a <title> and an aria-label.

import { escapeHtml } from "./fields.js";

const COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"];
const FONT = 12;

/** Nice ticks covering [lo, hi]: steps 1, 2 or 5 × 10^k and labels that are all distinct. */
export function niceTicks(lo, hi, count = 5) {
  if (!Number.isFinite(lo) || !Number.isFinite(hi)) return { lo: 0, hi: 1, ticks: [0, 1], labels: ["0", "1"] };
  if (hi < lo) [lo, hi] = [hi, lo];
  if (hi === lo) {
    const pad = lo === 0 ? 1 : Math.abs(lo) * 1e-3;
    lo -= pad; hi += pad;
  }
  const raw = (hi - lo) / Math.max(1, count);
  const mag = 10 ** Math.floor(Math.log10(raw));
  const f = raw / mag;
  const step = (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * mag;
  const start = Math.floor(lo / step + 1e-9) * step;
  const end = Math.ceil(hi / step - 1e-9) * step;
  const ticks = [];
  for (let v = start, k = 0; v <= end + step * 1e-6 && k < 40; k++, v = start + k * step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  const decimals = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
  const big = Math.max(Math.abs(start), Math.abs(end));
  const useExp = big >= 1e6 || (big > 0 && big < 1e-3);
  let labels = ticks.map((v) => (useExp ? v.toExponential(Math.max(0, Math.floor(Math.log10(big)) - Math.floor(Math.log10(step)))) : v.toFixed(decimals)));
  for (let p = 1; new Set(labels).size < labels.length && p < 15; p++) labels = ticks.map((v) => v.toPrecision(p + 1));
  return { lo: start, hi: end, ticks, labels };
}

/** Ticks at whole decades of log10 values [lo, hi], labelled 1e-6 … (distinct by construction). */
export function logTicks(lo, hi, count = 6) {
  let a = Math.floor(lo + 1e-9), b = Math.ceil(hi - 1e-9);
  if (b === a) b = a + 1;
  const step = Math.max(1, Math.ceil((b - a) / count));
  a = Math.floor(a / step) * step;
  b = Math.ceil(b / step) * step;
  const ticks = [];
  for (let k = a; k <= b; k += step) ticks.push(k);
  return { lo: a, hi: b, ticks, labels: ticks.map((k) => (k >= 0 && k <= 3 ? String(10 ** k) : `1e${k}`)) };
}

/** Whether positive data span at least `decades` powers of ten (draw them on a log axis). */
export function spansDecades(values, decades = 2) {
  const v = values.filter((x) => Number.isFinite(x) && x > 0);
  return v.length > 1 && Math.log10(Math.max(...v) / Math.min(...v)) >= decades;
}

/** At most `budget` points of a sampled curve: the min and max of each bucket, in order. */
export function decimate(xs, ys, budget = 800) {
  const n = xs.length;
  if (n <= budget) return xs.map((x, i) => [x, ys[i]]);
  const buckets = Math.floor(budget / 2);
  const out = [];
  for (let b = 0; b < buckets; b++) {
    const i0 = Math.floor((b * n) / buckets);
    const i1 = Math.floor(((b + 1) * n) / buckets);
    let lo = i0, hi = i0;
    for (let i = i0; i < i1; i++) {
      if (ys[i] < ys[lo]) lo = i;
      if (ys[i] > ys[hi]) hi = i;
    }
    for (const i of lo < hi ? [lo, hi] : lo > hi ? [hi, lo] : [lo]) out.push([xs[i], ys[i]]);
  }
  return out;
}

/** The width a chart is drawn at: its box's, 300–720 px. */
export function widthOf(el) {
  const w = el.clientWidth || (el.parentElement && el.parentElement.clientWidth) || document.documentElement.clientWidth - 32;
  return Math.max(300, Math.min(720, Math.floor(w)));
}

function frame({ width, height, title, desc }, inner) {
  const label = escapeHtml(`${title}. ${desc || ""}`.trim());
  return `<svg xmlns="http://www.w3.org/2000/svg" role="img" aria-label="${label}" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" font-family="system-ui, sans-serif" font-size="${FONT}"><title>${escapeHtml(title)}</title>${desc ? `<desc>${escapeHtml(desc)}</desc>` : ""}<text x="${width / 2}" y="16" text-anchor="middle" font-weight="bold">${escapeHtml(title)}</text>${inner}</svg>`;
}

function legend(items, width, y) {
  // items laid out in rows under the plot; returns [svg, height used]
  let x = 50, row = 0;
  const parts = [];
  for (const it of items) {
    const w = 30 + 7 * it.name.length;
    if (x + w > width - 8 && x > 50) { x = 50; row += 1; }
    const yy = y + row * 18;
    const mark = it.hollow ? `<circle cx="${x + 7}" cy="${yy - 4}" r="4" fill="none" stroke="${it.colour}"/>` : it.bar ? `<rect x="${x}" y="${yy - 9}" width="14" height="10" fill="${it.colour}"/>`
      : it.point ? `<circle cx="${x + 7}" cy="${yy - 4}" r="4" fill="${it.colour}"/>`
        : `<line x1="${x}" y1="${yy - 4}" x2="${x + 18}" y2="${yy - 4}" stroke="${it.colour}" stroke-width="2"${it.dash ? ' stroke-dasharray="5 3"' : ""}/>`;
    parts.push(`<g class="legend">${mark}<text x="${x + 22}" y="${yy}">${escapeHtml(it.name)}</text></g>`);
    x += w;
  }
  return [parts.join(""), items.length ? (row + 1) * 18 + 4 : 0];
}

function axes(box, xt, yt, xLabel, yLabel, xCategories) {
  const { l, t, r, b } = box;
  const X = (v) => l + ((v - xt.lo) / (xt.hi - xt.lo)) * (r - l);
  const Y = (v) => b - ((v - yt.lo) / (yt.hi - yt.lo)) * (b - t);
  const parts = [`<rect x="${l}" y="${t}" width="${r - l}" height="${b - t}" fill="none" stroke="#888"/>`];
  yt.ticks.forEach((v, i) => {
    const y = Y(v).toFixed(1);
    parts.push(`<line x1="${l}" x2="${r}" y1="${y}" y2="${y}" stroke="#e4e4e4"/><text class="tick y" x="${l - 4}" y="${Number(y) + 4}" text-anchor="end">${yt.labels[i]}</text>`);
  });
  if (xCategories) {
    xCategories.forEach((c, i) => parts.push(`<text class="tick x" x="${(l + ((i + 0.5) / xCategories.length) * (r - l)).toFixed(1)}" y="${b + 16}" text-anchor="middle">${escapeHtml(c)}</text>`));
  } else {
    xt.ticks.forEach((v, i) => {
      const x = X(v).toFixed(1);
      parts.push(`<line x1="${x}" x2="${x}" y1="${b}" y2="${b + 4}" stroke="#888"/><text class="tick x" x="${x}" y="${b + 16}" text-anchor="middle">${xt.labels[i]}</text>`);
    });
  }
  parts.push(`<text class="axis-label" x="${(l + r) / 2}" y="${b + 32}" text-anchor="middle">${escapeHtml(xLabel)}</text>`);
  parts.push(`<text class="axis-label" transform="translate(12 ${(t + b) / 2}) rotate(-90)" text-anchor="middle">${escapeHtml(yLabel)}</text>`);
  return { svg: parts.join(""), X, Y };
}

function leftMargin(labels) {
  return 24 + 7 * Math.max(...labels.map((s) => s.length));
}

/**
 * Lines (and optional point series and markers) on numeric axes.
 * series: [{name, x, y, points?: true, dash?}]; markers: [{x, y, name}]; yMinSpan: the
 * smallest y range drawn (so that a difference of 1e-5 in a restitution does not fill it).
 */
export function lineChart(el, { title, desc, xLabel, yLabel, series, markers = [], notes = [], height = 320, budget = 800, yFrom, yMinSpan = 0, logX = false, logY = false }) {
  if (logX || logY) {
    // log axes: the data drawn as log10 values (positive ones only), ticks at decades
    const lg = (on) => (v) => (on ? (v > 0 ? Math.log10(v) : NaN) : v);
    series = series.map((s) => ({ ...s, x: s.x.map(lg(logX)), y: s.y.map(lg(logY)) }));
  }
  const width = widthOf(el);
  const all = series.flatMap((s) => s.x.map((x, i) => [x, s.y[i]])).filter(([x, y]) => Number.isFinite(x) && Number.isFinite(y));
  const xs = all.map((p) => p[0]), ys = all.map((p) => p[1]).concat(yFrom !== undefined ? [yFrom] : []);
  const ticksX = (logX ? logTicks : niceTicks)(Math.min(...xs), Math.max(...xs), width < 420 ? 4 : 6);
  let [yLo, yHi] = [Math.min(...ys), Math.max(...ys)];
  if (yHi - yLo < yMinSpan) { const mid = (yLo + yHi) / 2; [yLo, yHi] = [mid - yMinSpan / 2, mid + yMinSpan / 2]; }
  const ticksY = (logY ? logTicks : niceTicks)(yLo, yHi, logY ? 7 : 5);
  const items = series.map((s, i) => ({ name: s.name, colour: s.colour || COLOURS[i % COLOURS.length], point: s.points, dash: s.dash }))
    .concat(markers.length ? [...new Set(markers.map((m) => m.name))].map((n) => ({ name: n, colour: "#000", point: true })) : [])
    .concat(notes.map((n) => ({ name: n, colour: "#666", hollow: true })));
  const legendRows = legend(items, width, 0)[1];
  const box = { l: leftMargin(ticksY.labels), t: 28, r: width - 12, b: height - 40 - legendRows };
  const ax = axes(box, ticksX, ticksY, xLabel, yLabel);
  const body = series.map((s, i) => {
    const colour = s.colour || COLOURS[i % COLOURS.length];
    const pts = s.points ? s.x.map((x, k) => [x, s.y[k]]) : decimate(s.x, s.y, budget);
    const ok = pts.filter(([x, y]) => Number.isFinite(x) && Number.isFinite(y));
    if (s.points) return ok.map(([x, y]) => `<circle cx="${ax.X(x).toFixed(1)}" cy="${ax.Y(y).toFixed(1)}" r="3.5" fill="${colour}"><title>${escapeHtml(s.name)}: ${x}, ${y}</title></circle>`).join("");
    // s.hollow: a flag per sample, drawn as a marker (hollow when set); few samples only
    const dots = s.hollow ? s.x.map((x, k) => [x, s.y[k], s.hollow[k]]).filter(([x, y]) => Number.isFinite(x) && Number.isFinite(y))
      .map(([x, y, h]) => `<circle cx="${ax.X(x).toFixed(1)}" cy="${ax.Y(y).toFixed(1)}" r="3" fill="${h ? "none" : colour}" stroke="${colour}"/>`).join("") : "";
    return `<polyline fill="none" stroke="${colour}" stroke-width="1.5"${s.dash ? ' stroke-dasharray="5 3"' : ""} points="${ok.map(([x, y]) => `${ax.X(x).toFixed(1)},${ax.Y(y).toFixed(1)}`).join(" ")}"><title>${escapeHtml(s.name)}</title></polyline>${dots}`;
  }).join("");
  const marks = markers.map((m) => `<g class="marker"><circle cx="${ax.X(m.x).toFixed(1)}" cy="${ax.Y(m.y).toFixed(1)}" r="5" fill="none" stroke="#000" stroke-width="2"/><text x="${(ax.X(m.x) + 7).toFixed(1)}" y="${(ax.Y(m.y) - 7).toFixed(1)}">${escapeHtml(m.label || m.name)}</text><title>${escapeHtml(m.name)}</title></g>`).join("");
  const [leg] = legend(items, width, box.b + 50);
  el.innerHTML = frame({ width, height, title, desc }, ax.svg + body + marks + leg);
}

/** A histogram: bars over bins, a count axis, the counts on the bars. */
export function histogram(el, { title, desc, xLabel, edges, width: binWidth, counts, yLabel = "count" }) {
  const width = widthOf(el), height = 300;
  const hiEdge = edges[edges.length - 1] + binWidth;
  const ticksX = niceTicks(edges[0], hiEdge, width < 420 ? 4 : 6);
  const ticksY = niceTicks(0, Math.max(1, ...counts), 4);
  ticksY.ticks = ticksY.ticks.filter((v) => Number.isInteger(v) || v.toFixed(0) === String(v));
  ticksY.labels = ticksY.ticks.map((v) => v.toFixed(0));
  const box = { l: leftMargin(ticksY.labels), t: 28, r: width - 12, b: height - 42 };
  const ax = axes(box, ticksX, ticksY, xLabel, yLabel);
  const bars = counts.map((c, i) => {
    const x0 = ax.X(edges[i]), x1 = ax.X(edges[i] + binWidth), y = ax.Y(c);
    return `<rect class="bar" x="${x0.toFixed(1)}" y="${y.toFixed(1)}" width="${Math.max(1, x1 - x0 - 1).toFixed(1)}" height="${(box.b - y).toFixed(1)}" fill="${COLOURS[0]}"><title>${edges[i].toPrecision(4)}–${(edges[i] + binWidth).toPrecision(4)}: ${c}</title></rect>` +
      (c > 0 ? `<text class="count" x="${((x0 + x1) / 2).toFixed(1)}" y="${(y - 3).toFixed(1)}" text-anchor="middle">${c}</text>` : "");
  }).join("");
  el.innerHTML = frame({ width, height, title, desc }, ax.svg + bars);
}

/** Values (with optional ± uncertainty) over named categories. */
export function categoryChart(el, { title, desc, yLabel, categories, values, errors = [], yMinSpan = 0 }) {
  const width = widthOf(el), height = 280;
  const ok = values.map((v, i) => [v, errors[i] || 0]).filter(([v]) => Number.isFinite(v));
  let [lo, hi] = [Math.min(...ok.map(([v, e]) => v - e)), Math.max(...ok.map(([v, e]) => v + e))];
  if (hi - lo < yMinSpan) { const mid = (lo + hi) / 2; [lo, hi] = [mid - yMinSpan / 2, mid + yMinSpan / 2]; }
  const ticksY = niceTicks(lo, hi, 4);
  const box = { l: leftMargin(ticksY.labels), t: 28, r: width - 12, b: height - 42 };
  const ax = axes(box, { lo: 0, hi: 1, ticks: [], labels: [] }, ticksY, "", yLabel, categories);
  const pts = values.map((v, i) => {
    if (!Number.isFinite(v)) return "";
    const x = box.l + ((i + 0.5) / categories.length) * (box.r - box.l);
    const e = errors[i] || 0;
    const bar = e > 0 ? `<line x1="${x}" x2="${x}" y1="${ax.Y(v - e).toFixed(1)}" y2="${ax.Y(v + e).toFixed(1)}" stroke="#000"/><line x1="${x - 6}" x2="${x + 6}" y1="${ax.Y(v - e).toFixed(1)}" y2="${ax.Y(v - e).toFixed(1)}" stroke="#000"/><line x1="${x - 6}" x2="${x + 6}" y1="${ax.Y(v + e).toFixed(1)}" y2="${ax.Y(v + e).toFixed(1)}" stroke="#000"/>` : "";
    return `${bar}<circle cx="${x}" cy="${ax.Y(v).toFixed(1)}" r="5" fill="${COLOURS[i % COLOURS.length]}"><title>${escapeHtml(categories[i])}: ${v}${e ? ` ± ${e}` : ""}</title></circle>`;
  }).join("");
  el.innerHTML = frame({ width, height, title, desc }, ax.svg + pts);
}
