// The belief as bars, built as SVG markup so it is testable without a browser (time series are
// drawn by uPlot: time_chart.ts).
import { esc } from "./html";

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

export interface SolverBounds {
  time_s: number;
  lower: number;
  upper: number;
}
