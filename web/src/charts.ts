// Small SVG charts, built as markup strings so they are testable without a browser.
import { esc } from "./html";

export interface Point {
  x: number;
  y: number;
}


// An SVG path through the points, scaled into a width x height box (y up), for x in
// [0, xMax] and y in [0, yMax].
export function linePath(points: Point[], width: number, height: number, xMax: number, yMax: number): string {
  if (!points.length) return "";
  const sx = (x: number) => (xMax > 0 ? (x / xMax) * width : 0);
  const sy = (y: number) => height - (yMax > 0 ? (Math.min(y, yMax) / yMax) * height : 0);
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
