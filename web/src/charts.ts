// Small SVG charts, built as markup strings so they are testable without a browser.
import { esc } from "./html";

export interface Point {
  x: number;
  y: number;
}

// An SVG path through the points, scaled into a width x height box (y up), for x in
// [0, xMax] and y in [yMin, yMax] (values outside are clamped).
export function linePath(
  points: Point[],
  width: number,
  height: number,
  xMax: number,
  yMax: number,
  yMin = 0,
): string {
  if (!points.length) return "";
  const span = yMax - yMin;
  const sx = (x: number) => (xMax > 0 ? (x / xMax) * width : 0);
  const sy = (y: number) => height - (span > 0 ? ((Math.min(Math.max(y, yMin), yMax) - yMin) / span) * height : 0);
  return points.map((p, i) => `${i ? "L" : "M"}${sx(p.x).toFixed(1)},${sy(p.y).toFixed(1)}`).join(" ");
}

// Horizontal bars of a probability distribution, highest first, with the truth marked.
export function barChart(dist: Record<string, number>, opts: { truth?: string; limit?: number } = {}): string {
  const rows = Object.entries(dist)
    .sort((a, b) => b[1] - a[1])
    .slice(0, opts.limit ?? 50);
  const rowH = 26;
  const labelW = 130;
  const barW = 260;
  const h = rows.length * rowH;
  const parts = rows.map(([name, p], i) => {
    const y = i * rowH;
    const w = Math.max(0, Math.min(1, p)) * barW;
    const mark = opts.truth === name ? " (truth)" : "";
    return (
      `<g class="bar" data-name="${esc(name)}" data-p="${p.toFixed(4)}">` +
      `<text x="0" y="${y + 17}" class="bar-label">${esc(name + mark)}</text>` +
      `<rect x="${labelW}" y="${y + 4}" width="${barW}" height="${rowH - 8}" class="bar-bg"/>` +
      `<rect x="${labelW}" y="${y + 4}" width="${w.toFixed(1)}" height="${rowH - 8}" class="bar-fg${mark ? " truth" : ""}"/>` +
      `<text x="${labelW + barW + 8}" y="${y + 17}" class="bar-value">${p.toFixed(3)}</text></g>`
    );
  });
  return `<svg viewBox="0 0 ${labelW + barW + 60} ${h}" width="100%" role="img" aria-label="belief">${parts.join("")}</svg>`;
}

// Entropy over steps: object entropy and state entropy, in bits.
export function entropyChart(series: { step: number; object: number; state: number }[], maxSteps: number): string {
  const w = 420;
  const h = 140;
  const yMax = Math.max(1, ...series.map((s) => s.state));
  const xMax = Math.max(1, maxSteps, ...series.map((s) => s.step));
  const obj = linePath(series.map((s) => ({ x: s.step, y: s.object })), w, h, xMax, yMax);
  const st = linePath(series.map((s) => ({ x: s.step, y: s.state })), w, h, xMax, yMax);
  const dots = series
    .map((s) => {
      const x = (s.step / xMax) * w;
      const y = h - (s.object / yMax) * h;
      return `<circle cx="${x.toFixed(1)}" cy="${y.toFixed(1)}" r="3" class="dot-object"/>`;
    })
    .join("");
  return (
    `<svg viewBox="-30 -10 ${w + 40} ${h + 30}" width="100%" role="img" aria-label="entropy">` +
    `<line x1="0" y1="${h}" x2="${w}" y2="${h}" class="axis"/><line x1="0" y1="0" x2="0" y2="${h}" class="axis"/>` +
    `<text x="-26" y="8" class="tick">${yMax.toFixed(1)}</text><text x="-14" y="${h}" class="tick">0</text>` +
    `<text x="${w - 40}" y="${h + 18}" class="tick">step ${xMax}</text>` +
    `<path d="${st}" class="line-state"/><path d="${obj}" class="line-object"/>${dots}</svg>`
  );
}

export interface SolverBounds {
  time_s: number;
  lower: number;
  upper: number;
}

// The solver's bounds on V(b0) over time: upper and lower lines with the gap between them
// shaded, so one sees them close in (and where they stand when the solve stops).
export function boundsChart(series: SolverBounds[]): string {
  const w = 420;
  const h = 140;
  if (!series.length) return "";
  const last = series[series.length - 1];
  // The range of the last half of the solve sets the scale, so the end stays readable even
  // when the first bounds were far apart; earlier values are clamped to the box.
  const tail = series.slice(Math.floor(series.length / 2));
  let yMin = Math.min(...tail.map((s) => s.lower));
  let yMax = Math.max(...tail.map((s) => s.upper));
  const pad = Math.max(1e-6, (yMax - yMin) * 0.1, Math.abs(yMax) * 1e-4);
  yMin -= pad;
  yMax += pad;
  const xMax = Math.max(last.time_s, 1e-3);
  const lower = series.map((s) => ({ x: s.time_s, y: s.lower }));
  const upper = series.map((s) => ({ x: s.time_s, y: s.upper }));
  const up = linePath(upper, w, h, xMax, yMax, yMin);
  const down = linePath(lower.slice().reverse(), w, h, xMax, yMax, yMin).replace(/^M/, "L");
  const lo = linePath(lower, w, h, xMax, yMax, yMin);
  return (
    `<svg viewBox="-54 -10 ${w + 64} ${h + 30}" width="100%" role="img" aria-label="solver bounds" class="bounds"` +
    ` data-points="${series.length}" data-lower="${last.lower}" data-upper="${last.upper}">` +
    `<line x1="0" y1="${h}" x2="${w}" y2="${h}" class="axis"/><line x1="0" y1="0" x2="0" y2="${h}" class="axis"/>` +
    `<text x="-50" y="8" class="tick">${yMax.toPrecision(5)}</text>` +
    `<text x="-50" y="${h}" class="tick">${yMin.toPrecision(5)}</text>` +
    `<text x="${w - 60}" y="${h + 18}" class="tick">${last.time_s.toFixed(1)} s</text>` +
    `<path d="${up} ${down} Z" class="gap-band"/>` +
    `<path d="${up}" class="line-upper"/><path d="${lo}" class="line-lower"/></svg>`
  );
}
