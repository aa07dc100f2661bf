import { describe, expect, it } from "vitest";

import { appendProgress } from "../src/lab";
import { learningCurve, learningProgressText, liveSearchDistribution } from "../src/learning";

describe("learning curves from progress events", () => {
  it("draw SEARCHTRACK's steps per presentation", () => {
    const events = [
      { presentation: 5, presentations: 20, steps: 30, tracked: true },
      { presentation: 10, presentations: 20, steps: 8, tracked: false },
    ];
    expect(learningCurve("searchtrack", events)).toMatchObject({ x: [5, 10], y: [30, 8], xLabel: "presentation" });
    expect(learningProgressText("searchtrack", events)).toBe("presentation 10 of 20: 8 steps, not tracked");
  });
  it("draw the learner's BIC by the number of aspects, the best of its starts", () => {
    const events = [
      { episodes_done: 240, episodes: 240, observations: 1680 },
      { aspects_tried: 2, bic: 900 },
      { aspects_tried: 3, bic: 850 },
      { learning: "aspects 3: BIC 850" },
      { aspects_tried: 2, bic: 880 },
    ];
    expect(learningCurve("learn", events)).toMatchObject({ x: [2, 3], y: [880, 850], yLabel: "BIC" });
    expect(learningProgressText("learn", events)).toBe("explored 240 of 240 episodes, 1680 observations; learning: aspects 3: BIC 850");
    expect(learningCurve("mallet-lift", events)).toBeNull();
  });
  it("keep each distinct event once, in order", () => {
    let seen = appendProgress([], { presentation: 5 });
    seen = appendProgress(seen, { presentation: 5 }); // a status repeating its last progress
    seen = appendProgress(seen, {});
    seen = appendProgress(seen, { presentation: 10 });
    expect(seen).toEqual([{ presentation: 5 }, { presentation: 10 }]);
  });
});

describe("the live search distribution", () => {
  it("is the last one a SEARCHTRACK event carried", () => {
    const events = [
      { presentation: 5, search_distribution: { counts: [[1, 2]], prior_count_per_bin: 1, presentations: 3 } },
      { presentation: 10, search_distribution: { counts: [[1, 5]], prior_count_per_bin: 1, presentations: 7 } },
      { presentation: 12 },
    ];
    expect(liveSearchDistribution("searchtrack", events)).toEqual({ counts: [[1, 5]], prior_count_per_bin: 1, presentations: 7 });
    expect(liveSearchDistribution("learn", events)).toBeNull();
    expect(liveSearchDistribution("searchtrack", [])).toBeNull();
  });
});
