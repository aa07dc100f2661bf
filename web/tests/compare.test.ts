import { describe, expect, it } from "vitest";

import { comparisonCsv, comparisonRow, comparisonSvg, histogramsSvg, intervalsSvg, latestPerCondition, wilson, type Experiment } from "../src/compare";

const experiment = (id: number, planner: string, world: string, summary: Record<string, unknown> | null, status = "SUCCEEDED"): Experiment => ({
  id,
  key: null,
  shards: null,
  name: "box-recognition",
  parameters: { planner, world, seed: 1, model: "two-boxes", trials: 10 },
  status: status as Experiment["status"],
  summary,
  created_at: "2026-12-18T00:00:00Z",
  ended_at: null,
  trials: 10,
  links: { self: `/api/v1/experiments/${id}`, trials: `/api/v1/trials?experiment_id=${id}` },
});

const summary = (correct: number, undecided: number, histogram: number[]) => ({
  trials: 10,
  accuracy: correct / 10,
  accuracy_ci95: wilson(correct, 10),
  undecided,
  accuracy_decided: correct / (10 - undecided),
  mean_actions: histogram.reduce((a, n, k) => a + n * k, 0) / 10,
  actions_histogram: histogram,
  confusion: { box1: { box1: 5, box2: 0, undecided: 0 }, box2: { box1: 0, box2: correct - 5, undecided } },
});

describe("Wilson intervals", () => {
  it("match hand-computed values", () => {
    // 8 of 10: centre (0.8 + 1.96²/20) / (1 + 1.96²/10) = 0.7167, half-width 0.2266.
    const [lo, hi] = wilson(8, 10);
    expect(lo).toBeCloseTo(0.4902, 4);
    expect(hi).toBeCloseTo(0.9433, 4);
    expect(wilson(0, 50)[0]).toBe(0);
    expect(wilson(0, 50)[1]).toBeCloseTo(0.0713, 4);
    expect(wilson(50, 50)[1]).toBe(1);
    expect(wilson(0, 0)).toEqual([0, 1]);
  });
});

describe("comparison rows", () => {
  it("take a finished recognition experiment's findings and leave out the rest", () => {
    const r = comparisonRow(experiment(3, "mi", "model", summary(9, 1, [0, 0, 6, 3, 1])))!;
    expect(r).toMatchObject({ id: 3, label: "mi, model", trials: 10, accuracy: 0.9, undecided_rate: 0.1, mean_actions: 2.5 });
    expect(r.undecided_ci95).toEqual(wilson(1, 10));
    expect(comparisonRow(experiment(4, "mi", "model", null, "RUNNING"))).toBeNull();
    expect(comparisonRow(experiment(5, "mi", "model", { success_rate: 1 }))).toBeNull(); // not a recognition batch
  });
  it("keep the newest of each planner and world", () => {
    const rows = [
      comparisonRow(experiment(1, "mi", "model", summary(10, 0, [0, 0, 10])))!,
      comparisonRow(experiment(2, "mi", "model", summary(9, 0, [0, 0, 10])))!,
      comparisonRow(experiment(3, "mi", "sim", summary(9, 0, [0, 0, 10])))!,
      comparisonRow(experiment(4, "random", "model", summary(6, 3, [0, 0, 10])))!,
    ];
    expect(latestPerCondition(rows).map((r) => r.id)).toEqual([4, 3, 2]);
  });
});

describe("exports", () => {
  const rows = [
    comparisonRow(experiment(1, "mi", "model", summary(10, 0, [0, 0, 7, 3])))!,
    comparisonRow(experiment(2, "random", "model", summary(6, 3, [0, 1, 2, 3, 4])))!,
  ];
  it("write one CSV row per experiment with the histogram padded to the longest", () => {
    const lines = comparisonCsv(rows).trim().split("\n");
    expect(lines).toHaveLength(3);
    const head = lines[0].split(",");
    expect(head.slice(0, 3)).toEqual(["experiment_id", "planner", "world"]);
    expect(head.filter((h) => h.startsWith("trials_with_"))).toHaveLength(5);
    const first = Object.fromEntries(head.map((h, i) => [h, lines[1].split(",")[i]]));
    expect(first.accuracy).toBe("1");
    expect(first.accuracy_ci95_high).toBe("1");
    expect(first.trials_with_4_actions).toBe("0");
  });
  it("draw an interval per experiment and a bar per number of actions", () => {
    const svg = intervalsSvg(rows);
    expect(svg.match(/class="cmp-row"/g)).toHaveLength(2);
    expect(svg).toContain('data-accuracy="0.6"');
    const bars = histogramsSvg(rows);
    expect(bars.match(/<rect x=[^>]*data-actions=/g)).toHaveLength(10); // 5 bins each
    expect(bars).toContain('data-actions="4" data-trials="4"');
    const both = comparisonSvg(rows);
    expect(both.startsWith('<svg xmlns="http://www.w3.org/2000/svg"')).toBe(true);
    expect(both.match(/<svg /g)).toHaveLength(3);
  });
  it("escape labels", () => {
    const odd = { ...rows[0], label: "<mi>" };
    expect(intervalsSvg([odd])).toContain("&lt;mi&gt;");
  });
});
