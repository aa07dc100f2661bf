import { describe, expect, it } from "vitest";

import { actionsOf, aspectKeys, modelDiff, pPlusHeatmapSvg, provenanceEntries, shade, transitionTable, type ModelDoc } from "../src/model_view";

const model = (): ModelDoc => ({
  name: "two-boxes",
  programs: [
    { name: "TRACK-tag1", kind: "visual" },
    { name: "PULL", kind: "manual" },
  ],
  aspects: [
    { name: "x0:TRACK-tag1", p_plus: { "TRACK-tag1": 0.98, PULL: 0.1 } },
    { name: "x1:PULL", p_plus: { "TRACK-tag1": 0.02, PULL: 0.95 } },
  ],
  objects: [
    {
      name: "box1",
      prior: { "x0:TRACK-tag1": 0.7, "x1:PULL": 0.3 },
      transitions: { PULL: { "x0:TRACK-tag1": { "x1:PULL": 0.9, "x0:TRACK-tag1": 0.1 } } },
    },
  ],
  provenance: { method: "learned", scene: "two-boxes", seed: 1, learner: { restarts: 4 } },
});

describe("the model inspector", () => {
  it("draws a cell per aspect and program, valued P(+ | x)", () => {
    const svg = pPlusHeatmapSvg(model());
    expect(svg.match(/<rect [^>]*data-program=/g)).toHaveLength(4);
    expect(svg).toContain('data-program="PULL" data-p="0.950"');
    expect(shade(0)).toBe("rgb(255,255,255)");
    expect(shade(1)).toBe("rgb(40,90,180)");
    expect(shade(2)).toBe(shade(1)); // clamped
  });
  it("tabulates one object's transitions for one action", () => {
    const m = model();
    expect(actionsOf(m, "box1")).toEqual(["PULL"]);
    expect(actionsOf(m, "nobody")).toEqual([]);
    const t = transitionTable(m, "box1", "PULL");
    expect(t.from).toEqual(["x0:TRACK-tag1"]);
    expect(t.to).toEqual(["x0:TRACK-tag1", "x1:PULL"]);
    expect(t.p("x0:TRACK-tag1", "x1:PULL")).toBe(0.9);
    expect(t.p("x1:PULL", "x1:PULL")).toBe(0); // an aspect the action never left
  });
  it("names aspects by what they mean unless two mean the same", () => {
    const m = model();
    m.aspects.push({ name: "x5:PULL", p_plus: {} });
    expect([...aspectKeys(m).values()]).toEqual(["TRACK-tag1", "x1:PULL", "x5:PULL"]);
  });
  it("flattens where the model came from", () => {
    expect(provenanceEntries(model().provenance)).toEqual([
      ["method", "learned"],
      ["scene", "two-boxes"],
      ["seed", "1"],
      ["learner.restarts", "4"],
    ]);
    expect(provenanceEntries(undefined)).toEqual([]);
  });
  it("says what changed between two versions, the largest change first", () => {
    const a = model(), b = model();
    b.aspects.push({ name: "x2:nothing", p_plus: {} });
    b.aspects[1].p_plus.PULL = 0.5;
    b.objects[0].transitions.PULL["x0:TRACK-tag1"] = { "x1:PULL": 0.6, "x0:TRACK-tag1": 0.395, "x2:nothing": 0.005 };
    b.provenance = { ...a.provenance, seed: 2 };
    const d = modelDiff(a, b);
    expect(d.aspects).toEqual({ added: ["nothing"], removed: [] });
    expect(d.observation).toEqual([{ what: "PULL: P(PULL = +)", before: 0.95, after: 0.5 }]);
    expect(d.transitions.map((c) => c.what)).toEqual(["box1: PULL TRACK-tag1 → PULL", "box1: PULL TRACK-tag1 → TRACK-tag1"]);
    expect(d.provenance).toEqual([{ key: "seed", before: "1", after: "2" }]);
    // Two learning runs number their aspects differently: matched by meaning, nothing changed.
    const renumbered = model();
    renumbered.aspects[0].name = "x7:TRACK-tag1";
    renumbered.objects[0].prior = { "x7:TRACK-tag1": 0.7, "x1:PULL": 0.3 };
    renumbered.objects[0].transitions.PULL = { "x7:TRACK-tag1": { "x1:PULL": 0.9, "x7:TRACK-tag1": 0.1 } };
    const moved = modelDiff(a, renumbered);
    expect(moved.aspects).toEqual({ added: [], removed: [] });
    expect(moved.transitions).toEqual([]);
    const same = modelDiff(a, model());
    expect([same.observation, same.priors, same.transitions, same.provenance].every((x) => x.length === 0)).toBe(true);
  });
});
