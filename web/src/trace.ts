// Formatting of plan-trace steps: which candidate the planner chose and how each scored.
import type { Step } from "./api";

export function chosenIsBest(step: Step): boolean {
  if (!step.action) return false;
  const scores = Object.values(step.scores).filter((v): v is number => v !== null);
  if (!scores.length) return false;
  return (step.scores[step.action] ?? -Infinity) >= Math.max(...scores) - 1e-12;
}

// Programs observed '+' (e.g. "TRACK-tag1 TRACK-tag3 GRASP").
export function observedPlus(step: Step): string[] {
  return Object.entries(step.observation)
    .filter(([, g]) => g === "+")
    .map(([p]) => p);
}

export function bestObject(step: Step): [string, number] {
  let best: [string, number] = ["", -1];
  for (const [o, p] of Object.entries(step.belief.objects)) if (p > best[1]) best = [o, p];
  return best;
}

// Candidate scores, highest first, formatted to 3 decimals; null scores (a planner without
// a criterion, e.g. random) read "-".
export function formatScores(step: Step): { action: string; text: string; chosen: boolean }[] {
  return Object.entries(step.scores)
    .sort((a, b) => (b[1] ?? -1) - (a[1] ?? -1))
    .map(([action, v]) => ({ action, text: v === null ? "-" : v.toFixed(3), chosen: action === step.action }));
}

// Where the object was measured and where the particle filter puts it, in cm; "" without either.
export function positionText(step: Step): string {
  const cm = (v: number) => (100 * v).toFixed(1);
  const parts: string[] = [];
  if (step.measured_xy) parts.push(`seen at (${cm(step.measured_xy[0])}, ${cm(step.measured_xy[1])}) cm`);
  if (step.pose) {
    const [x, y] = step.pose.mean_xy, [sx, sy] = step.pose.sd_xy;
    parts.push(`estimated (${cm(x)} ± ${cm(sx)}, ${cm(y)} ± ${cm(sy)}) cm`);
  }
  return parts.join("; ");
}
