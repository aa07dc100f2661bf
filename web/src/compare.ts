// Planner comparison (issue 13): stored box-recognition experiments side by side — accuracy
// with its 95% Wilson interval, the undecided rate with its own, actions per trial as a
// distribution — as rows for a table, a CSV file, and SVG pictures.
import { esc } from "./html";

import type { components } from "./api_types.gen";

export type Experiment = components["schemas"]["Experiment"];

// The 95% Wilson score interval of k successes in n (Wilson 1927); [0, 1] when n is 0. The
// server computes the accuracy's the same way (core/experiment/recognition_experiment.hpp).
export function wilson(k: number, n: number, z = 1.959964): [number, number] {
  if (n <= 0) return [0, 1];
  const p = k / n, z2 = z * z;
  const centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const half = (z / (1 + z2 / n)) * Math.sqrt((p * (1 - p)) / n + z2 / (4 * n * n));
  return [k === 0 ? 0 : Math.max(0, centre - half), k === n ? 1 : Math.min(1, centre + half)];
}

export interface ComparisonRow {
  id: number;
  label: string; // planner, world
  planner: string;
  world: string;
  model: string;
  seed: number;
  trials: number;
  accuracy: number;
  accuracy_ci95: [number, number];
  undecided_rate: number;
  undecided_ci95: [number, number];
  accuracy_decided: number;
  mean_actions: number;
  actions_histogram: number[];
  confusion: Record<string, Record<string, number>>;
}

// A recognition experiment's findings as a row; null for one still running or of another kind.
export function comparisonRow(e: Experiment): ComparisonRow | null {
  const s = e.summary as Record<string, unknown> | null;
  if (e.status !== "SUCCEEDED" || !s || typeof s.accuracy !== "number" || !s.confusion) return null;
  const p = e.parameters as Record<string, unknown>;
  const trials = Number(s.trials ?? 0);
  const undecided = Number(s.undecided ?? 0);
  const planner = String(p.planner ?? s.planner ?? "?"), world = String(p.world ?? s.world ?? "model");
  return {
    id: e.id,
    label: `${planner}, ${world}`,
    planner,
    world,
    model: String(p.model ?? ""),
    seed: Number(p.seed ?? s.seed ?? 0),
    trials,
    accuracy: s.accuracy,
    accuracy_ci95: (s.accuracy_ci95 as [number, number]) ?? wilson(Math.round(s.accuracy * trials), trials),
    undecided_rate: trials ? undecided / trials : 0,
    undecided_ci95: wilson(undecided, trials),
    accuracy_decided: Number(s.accuracy_decided ?? s.accuracy),
    mean_actions: Number(s.mean_actions ?? 0),
    actions_histogram: (s.actions_histogram as number[]) ?? [],
    confusion: s.confusion as Record<string, Record<string, number>>,
  };
}

// The newest finished experiment of each planner and world: what the page compares unless told.
export function latestPerCondition(rows: ComparisonRow[]): ComparisonRow[] {
  const seen = new Set<string>();
  return [...rows]
    .sort((a, b) => b.id - a.id)
    .filter((r) => {
      const key = `${r.planner}|${r.world}`;
      if (seen.has(key)) return false;
      seen.add(key);
      return true;
    });
}

const csvField = (v: string | number) => {
  const s = String(v);
  return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
};

export function comparisonCsv(rows: ComparisonRow[]): string {
  const longest = Math.max(0, ...rows.map((r) => r.actions_histogram.length));
  const head = [
    "experiment_id", "planner", "world", "model", "seed", "trials", "accuracy", "accuracy_ci95_low", "accuracy_ci95_high",
    "undecided_rate", "undecided_ci95_low", "undecided_ci95_high", "accuracy_decided", "mean_actions",
    ...Array.from({ length: longest }, (_, k) => `trials_with_${k}_actions`),
  ];
  const lines = rows.map((r) =>
    [
      r.id, r.planner, r.world, r.model, r.seed, r.trials, r.accuracy, r.accuracy_ci95[0], r.accuracy_ci95[1],
      r.undecided_rate, r.undecided_ci95[0], r.undecided_ci95[1], r.accuracy_decided, r.mean_actions,
      ...Array.from({ length: longest }, (_, k) => r.actions_histogram[k] ?? 0),
    ].map(csvField).join(","),
  );
  return [head.join(","), ...lines].join("\n") + "\n";
}

// Accuracy and undecided rate per experiment as points with their 95% intervals, one row each.
export function intervalsSvg(rows: ComparisonRow[]): string {
  const rowH = 34, labelW = 170, plotW = 320, gap = 40, top = 28;
  const x = (v: number) => (labelW + v * plotW).toFixed(1);
  const x2 = (v: number) => (labelW + plotW + gap + v * plotW).toFixed(1);
  const h = top + rows.length * rowH + 10;
  const grid = [0, 0.25, 0.5, 0.75, 1]
    .map(
      (v) =>
        `<line x1="${x(v)}" y1="${top - 6}" x2="${x(v)}" y2="${h - 6}" stroke="#e2e8f0"/>` +
        `<text x="${x(v)}" y="${top - 10}" font-size="10" text-anchor="middle">${v}</text>` +
        `<line x1="${x2(v)}" y1="${top - 6}" x2="${x2(v)}" y2="${h - 6}" stroke="#e2e8f0"/>` +
        `<text x="${x2(v)}" y="${top - 10}" font-size="10" text-anchor="middle">${v}</text>`,
    )
    .join("");
  const marks = rows
    .map((r, i) => {
      const y = top + i * rowH + rowH / 2;
      return (
        `<g class="cmp-row" data-experiment="${r.id}" data-accuracy="${r.accuracy}" data-low="${r.accuracy_ci95[0]}" data-high="${r.accuracy_ci95[1]}">` +
        `<text x="0" y="${y + 4}" font-size="12">${esc(r.label)} (${r.trials})</text>` +
        `<line x1="${x(r.accuracy_ci95[0])}" y1="${y}" x2="${x(r.accuracy_ci95[1])}" y2="${y}" stroke="#2b6cb0" stroke-width="2"/>` +
        `<circle cx="${x(r.accuracy)}" cy="${y}" r="4.5" fill="#2b6cb0"/>` +
        `<line x1="${x2(r.undecided_ci95[0])}" y1="${y}" x2="${x2(r.undecided_ci95[1])}" y2="${y}" stroke="#dd6b20" stroke-width="2"/>` +
        `<circle cx="${x2(r.undecided_rate)}" cy="${y}" r="4.5" fill="#dd6b20"/></g>`
      );
    })
    .join("");
  const w = labelW + 2 * plotW + gap + 10;
  return (
    `<svg xmlns="http://www.w3.org/2000/svg" class="cmp-intervals" viewBox="0 0 ${w} ${h}" width="${w}" height="${h}" font-family="sans-serif" role="img" aria-label="accuracy and undecided rate with 95% intervals">` +
    `<rect width="100%" height="100%" fill="#fff"/>` +
    `<text x="${x(0.5)}" y="12" font-size="12" text-anchor="middle" font-weight="bold">accuracy (95% Wilson interval)</text>` +
    `<text x="${x2(0.5)}" y="12" font-size="12" text-anchor="middle" font-weight="bold">undecided rate (95%)</text>` +
    `${grid}${marks}</svg>`
  );
}

// Actions per trial: one small bar chart per experiment on a shared scale.
export function histogramsSvg(rows: ComparisonRow[]): string {
  const bins = Math.max(1, ...rows.map((r) => r.actions_histogram.length));
  const cellW = Math.max(8, Math.min(22, 420 / bins)), chartH = 60, rowH = chartH + 34, labelW = 170;
  const share = (r: ComparisonRow, k: number) => (r.trials ? (r.actions_histogram[k] ?? 0) / r.trials : 0);
  const tallest = Math.max(0.01, ...rows.flatMap((r) => r.actions_histogram.map((_, k) => share(r, k))));
  const parts = rows
    .map((r, i) => {
      const base = 10 + i * rowH + chartH;
      const bars = Array.from({ length: bins }, (_, k) => {
        const hgt = (share(r, k) / tallest) * chartH;
        return `<rect x="${(labelW + k * cellW).toFixed(1)}" y="${(base - hgt).toFixed(1)}" width="${(cellW - 2).toFixed(1)}" height="${hgt.toFixed(1)}" fill="#4a5568" data-actions="${k}" data-trials="${r.actions_histogram[k] ?? 0}"><title>${r.actions_histogram[k] ?? 0} trials with ${k} actions</title></rect>`;
      }).join("");
      const ticks = Array.from({ length: bins }, (_, k) => k)
        .filter((k) => bins <= 12 || k % 2 === 0)
        .map((k) => `<text x="${(labelW + k * cellW + cellW / 2 - 1).toFixed(1)}" y="${base + 12}" font-size="9" text-anchor="middle">${k}</text>`)
        .join("");
      return (
        `<g class="cmp-histogram" data-experiment="${r.id}"><text x="0" y="${base - chartH / 2}" font-size="12">${esc(r.label)}</text>` +
        `<text x="0" y="${base - chartH / 2 + 15}" font-size="10" fill="#4a5568">mean ${r.mean_actions.toFixed(2)} actions</text>` +
        `<line x1="${labelW}" y1="${base}" x2="${(labelW + bins * cellW).toFixed(1)}" y2="${base}" stroke="#a0aec0"/>${bars}${ticks}</g>`
      );
    })
    .join("");
  const w = labelW + bins * cellW + 20, h = 10 + rows.length * rowH + 10;
  return (
    `<svg xmlns="http://www.w3.org/2000/svg" class="cmp-histograms" viewBox="0 0 ${w.toFixed(0)} ${h}" width="${w.toFixed(0)}" height="${h}" font-family="sans-serif" role="img" aria-label="actions per trial">` +
    `<rect width="100%" height="100%" fill="#fff"/>${parts}` +
    `<text x="${labelW}" y="${h - 2}" font-size="10" fill="#4a5568">actions per trial (bar height: share of the trials)</text></svg>`
  );
}

// Both pictures in one SVG document, one above the other: what "Download SVG" and "PNG" write.
export function comparisonSvg(rows: ComparisonRow[]): string {
  const size = (svg: string) => {
    const m = /width="([\d.]+)" height="([\d.]+)"/.exec(svg)!;
    return [Number(m[1]), Number(m[2])];
  };
  const a = intervalsSvg(rows), b = histogramsSvg(rows);
  const [wa, ha] = size(a), [wb, hb] = size(b);
  const w = Math.max(wa, wb), h = ha + hb + 10;
  const at = (svg: string, y: number) => svg.replace("<svg ", `<svg x="0" y="${y}" `);
  return `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}"><rect width="100%" height="100%" fill="#fff"/>${at(a, 0)}${at(b, ha + 10)}</svg>`;
}
