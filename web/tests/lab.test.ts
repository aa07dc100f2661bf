import { describe, expect, it } from "vitest";

import { atgSvg } from "../src/atg";
import { frameAt } from "../src/lab";
import { boundsRange } from "../src/panels/solver_panel";
import { Store } from "../src/store";
import crimper from "./fixtures/crimper-atg.json";

describe("replaying a stored trial", () => {
  it("shows the last frame at or before a step's time", () => {
    const frames = [{ t: 0.5 }, { t: 1.0 }, { t: 2.0 }];
    expect(frameAt(frames, (f) => f.t, 1.2)).toEqual({ t: 1.0 });
    expect(frameAt(frames, (f) => f.t, 1.0)).toEqual({ t: 1.0 });
    expect(frameAt(frames, (f) => f.t, 0.1)).toEqual({ t: 0.5 }); // before the first: the first
    expect(frameAt(frames, (f) => f.t, Infinity)).toEqual({ t: 2.0 });
    expect(frameAt([], (f: { t: number }) => f.t, 1)).toBeUndefined();
  });
});

describe("the store", () => {
  it("tells its listeners once per burst of changes, with the merged state", async () => {
    const s = new Store({ a: 1, b: 2 });
    const seen: { a: number; b: number }[] = [];
    s.subscribe((x) => seen.push(x));
    s.set({ a: 3 });
    s.set((x) => ({ b: x.a + 1 }));
    expect(s.get()).toEqual({ a: 3, b: 4 });
    await Promise.resolve();
    expect(seen).toEqual([{ a: 3, b: 4 }]);
  });
});

describe("the solver chart's scale", () => {
  it("is set by the last half of the solve, padded", () => {
    const r = boundsRange([
      { lower: -100, upper: 100 },
      { lower: 1, upper: 3 },
      { lower: 1.5, upper: 2.5 },
      { lower: 2, upper: 2.2 },
    ]);
    expect(r.min).toBeCloseTo(1.5 - 0.1);
    expect(r.max).toBeCloseTo(2.5 + 0.1);
  });
  it("survives a single converged point", () => {
    const r = boundsRange([{ lower: 1, upper: 1 }]);
    expect(r.min).toBeLessThan(1);
    expect(r.max).toBeGreaterThan(1);
  });
});

describe("the plan on the ATG", () => {
  const g = crimper as Parameters<typeof atgSvg>[0];
  const first = g.nodes[0].aspect;
  const edge = g.edges.find((e) => e.from !== e.to)!;
  it("draws the action taken in red only from where the belief was", () => {
    const mass = Object.fromEntries(g.nodes.map((n) => [n.aspect, 0]));
    const from = { ...mass, [edge.from]: 1 };
    const svg = atgSvg(g, { mass, action: edge.action, step: 1, from });
    const taken = [...svg.matchAll(/<g class="atg-edge taken" data-from="([^"]*)"/g)].map((m) => m[1]);
    expect(taken.length).toBeGreaterThan(0);
    expect(new Set(taken)).toEqual(new Set([edge.from.replace(/&/g, "&amp;")]));
    expect(svg).toContain('stroke="#c53030"');
  });
  it("marks the aspects the action was expected to reach", () => {
    const mass = Object.fromEntries(g.nodes.map((n) => [n.aspect, 0]));
    const svg = atgSvg(g, { mass, action: edge.action, step: 1, expected: { [first]: 0.5, [g.nodes[1].aspect]: 0.01 } });
    expect((svg.match(/class="atg-node[^"]*expected/g) ?? []).length).toBe(1);
  });
});
