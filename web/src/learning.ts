// Learning runs as curves: SEARCHTRACK's steps to track per presentation (Fig. 2.1's learning),
// and the aspect learner's model selection, BIC for each number of aspects tried (Sec. 3.3);
// from the task's progress events while it runs, from its findings once done.
export interface Curve {
  x: number[];
  y: number[];
  xLabel: string;
  yLabel: string;
}

export function learningCurve(experiment: string, events: Record<string, unknown>[]): Curve | null {
  if (experiment === "searchtrack") {
    const points = events.filter((e) => typeof e.presentation === "number" && typeof e.steps === "number");
    return { x: points.map((e) => e.presentation as number), y: points.map((e) => e.steps as number), xLabel: "presentation", yLabel: "steps to track" };
  }
  if (experiment === "learn") {
    const points = events.filter((e) => typeof e.aspects_tried === "number" && typeof e.bic === "number");
    // Each start (mixture, snapshots) tries the numbers again: the best BIC seen for each.
    const best = new Map<number, number>();
    for (const e of points) best.set(e.aspects_tried as number, Math.min(best.get(e.aspects_tried as number) ?? Infinity, e.bic as number));
    const x = [...best.keys()].sort((a, b) => a - b);
    return { x, y: x.map((k) => best.get(k)!), xLabel: "aspects", yLabel: "BIC" };
  }
  return null;
}

// What the run has done so far, in words.
export function learningProgressText(experiment: string, events: Record<string, unknown>[]): string {
  const last = events[events.length - 1];
  if (!last) return "";
  if (experiment === "searchtrack" && typeof last.presentation === "number")
    return `presentation ${last.presentation} of ${last.presentations}: ${last.steps} steps, ${last.tracked ? "tracked" : "not tracked"}`;
  if (experiment === "learn") {
    const episodes = [...events].reverse().find((e) => typeof e.episodes_done === "number");
    const words = [...events].reverse().find((e) => typeof e.learning === "string");
    return [
      episodes ? `explored ${episodes.episodes_done} of ${episodes.episodes} episodes, ${episodes.observations} observations` : "",
      words ? `learning: ${words.learning}` : "",
    ].filter(Boolean).join("; ");
  }
  return "";
}

// SEARCHTRACK's search distribution as its last progress event gave it (Fig. 2.1b, live).
export function liveSearchDistribution(
  experiment: string,
  events: Record<string, unknown>[],
): { counts: number[][]; prior_count_per_bin: number; presentations: number } | null {
  if (experiment !== "searchtrack") return null;
  for (let k = events.length - 1; k >= 0; k--) {
    const d = events[k].search_distribution as { counts?: number[][]; prior_count_per_bin?: number; presentations?: number } | undefined;
    if (d?.counts) return { counts: d.counts, prior_count_per_bin: d.prior_count_per_bin ?? 1, presentations: d.presentations ?? 0 };
  }
  return null;
}
