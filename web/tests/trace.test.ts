import { describe, expect, it } from "vitest";
import type { Step } from "../src/api";
import { bestObject, chosenIsBest, formatScores, observedPlus, positionText } from "../src/trace";

const step = (over: Partial<Step>): Step => ({
  index: 1,
  action: "PULL",
  scores: { PULL: 0.5, GRASP: 0.1, "TRACK-tag1": 0.0 },
  observation: { "TRACK-tag1": "+", "TRACK-tag2": "-", PULL: "+" },
  observation_explained: true,
  belief: { objects: { box1: 0.3, box2: 0.7 }, aspects: {} },
  entropy: { object_bits: 0.88, state_bits: 2.1 },
  true_aspect: "near:tag1+tag2",
  ...over,
});

describe("plan trace formatting", () => {
  it("lists candidates best first and marks the chosen one", () => {
    const f = formatScores(step({}));
    expect(f.map((c) => c.action)).toEqual(["PULL", "GRASP", "TRACK-tag1"]);
    expect(f[0]).toEqual({ action: "PULL", text: "0.500", chosen: true });
  });
  it("shows a planner without scores as dashes", () => {
    const f = formatScores(step({ scores: { PULL: null, GRASP: null } }));
    expect(f.every((c) => c.text === "-")).toBe(true);
  });
  it("knows whether the chosen action scored best", () => {
    expect(chosenIsBest(step({}))).toBe(true);
    expect(chosenIsBest(step({ action: "GRASP" }))).toBe(false);
    expect(chosenIsBest(step({ action: null }))).toBe(false);
  });
  it("reads the programs observed '+' and the most probable object", () => {
    expect(observedPlus(step({}))).toEqual(["TRACK-tag1", "PULL"]);
    expect(bestObject(step({}))).toEqual(["box2", 0.7]);
  });

  it("writes where the object was seen and estimated, in cm, and nothing without a pose", () => {
    expect(positionText(step({}))).toBe("");
    expect(positionText(step({ measured_xy: [0.1, 0.456] }))).toBe("seen at (10.0, 45.6) cm");
    expect(positionText(step({ measured_xy: [0.1, 0.456], pose: { mean_xy: [0.098, 0.46], sd_xy: [0.012, 0.03] } }))).toBe(
      "seen at (10.0, 45.6) cm; estimated (9.8 ± 1.2, 46.0 ± 3.0) cm",
    );
  });
});
