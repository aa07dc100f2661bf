// What the Sweeps panel draws of a sweep (GET /api/v1/sweeps/{id}): its tasks' states as one
// bar, and each experiment's line (its shards and, when merged, its accuracy with the 95%
// interval). Pure, so vitest checks it.
import type { components } from "./api_types.gen";

export type Sweep = components["schemas"]["Sweep"];
export type SweepSummary = components["schemas"]["SweepList"]["sweeps"][number];
export type SweepExperiment = Sweep["experiments"][number];

// Drawn in this order, left to right: done first, then what is under way, then what went wrong.
export const STATE_ORDER = ["succeeded", "running", "starting", "pending", "not run", "lost", "failed"] as const;

export interface BarSegment {
  state: string;
  tasks: number;
  fraction: number;
}

export function sweepBar(counts: Record<string, number>, total: number): BarSegment[] {
  if (total <= 0) return [];
  return STATE_ORDER.filter((s) => (counts[s] ?? 0) > 0).map((s) => ({
    state: s,
    tasks: counts[s],
    fraction: counts[s] / total,
  }));
}

export function progressText(counts: Record<string, number>, total: number): string {
  const others = STATE_ORDER.filter((s) => s !== "succeeded" && (counts[s] ?? 0) > 0).map((s) => `${counts[s]} ${s}`);
  return `${counts.succeeded ?? 0} of ${total} tasks succeeded${others.length ? `; ${others.join(", ")}` : ""}`;
}

export function experimentLine(e: SweepExperiment): string {
  const head = `${e.experiment} ${e.point}`;
  if (e.experiment_id === null || e.experiment_id === undefined) return `${head}: not started`;
  const shards = e.shards;
  let s = `${head}: experiment ${e.experiment_id}, ${e.status}, ${e.trials} trials`;
  if (!shards) return s;
  s += `, shards ${shards.succeeded.length}/${shards.count}`;
  if (shards.failed.length) s += ` (failed ${shards.failed.map((f) => f.index).join(", ")})`;
  const f = shards.findings as { accuracy?: number; accuracy_ci95?: [number, number] } | null;
  if (f && typeof f.accuracy === "number") {
    const ci = f.accuracy_ci95 ? ` [${f.accuracy_ci95[0].toFixed(3)}, ${f.accuracy_ci95[1].toFixed(3)}]` : "";
    s += `, accuracy ${f.accuracy.toFixed(3)}${ci}${shards.complete ? "" : " (shards so far)"}`;
  }
  return s;
}
