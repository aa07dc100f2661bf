import { describe, expect, it } from "vitest";

import { experimentLine, progressText, sweepBar, type SweepExperiment } from "../src/sweeps";

describe("sweep bar", () => {
  it("draws each state present in order, as fractions of all tasks", () => {
    const bar = sweepBar({ failed: 1, succeeded: 5, pending: 2 }, 8);
    expect(bar.map((b) => b.state)).toEqual(["succeeded", "pending", "failed"]);
    expect(bar.map((b) => b.fraction)).toEqual([5 / 8, 2 / 8, 1 / 8]);
    expect(sweepBar({}, 0)).toEqual([]);
  });
  it("says how far the sweep is", () => {
    expect(progressText({ succeeded: 8 }, 8)).toBe("8 of 8 tasks succeeded");
    expect(progressText({ succeeded: 2, running: 2, failed: 1 }, 8)).toBe("2 of 8 tasks succeeded; 2 running, 1 failed");
  });
});

describe("experiment line", () => {
  const base: SweepExperiment = {
    key: "sweep-1/0/planner=mi",
    experiment: "box-recognition",
    point: "planner=mi",
    experiment_id: 4,
    status: "RUNNING",
    trials: 100,
    shards: {
      count: 4,
      succeeded: [0, 1],
      running: [2],
      failed: [{ index: 3, detail: "interrupted" }],
      missing: [],
      complete: false,
      findings: { accuracy: 0.99, accuracy_ci95: [0.9455, 0.9982] },
    },
  };
  it("names the shards that failed and marks a partial merge", () => {
    expect(experimentLine(base)).toBe(
      "box-recognition planner=mi: experiment 4, RUNNING, 100 trials, shards 2/4 (failed 3), accuracy 0.990 [0.946, 0.998] (shards so far)",
    );
  });
  it("says when an experiment has not started", () => {
    expect(experimentLine({ ...base, experiment_id: null, status: null, shards: null, trials: 0 })).toBe(
      "box-recognition planner=mi: not started",
    );
  });
});
