import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { atgSvg, layoutAtg, massFill, nameLines, planPath, trailOf, type Atg, type Box } from "../src/atg";

describe("aspect transition graph picture", () => {
  const g: Atg = {
    format: "aspectlab.atg/1",
    model: "mallet",
    object: "mallet",
    min_probability: 0.05,
    nodes: [
      { aspect: "in-reach", prior: 0.5, plus: ["GRASP-red"], states: { "GRASP-red": "+" }, p_plus: { "GRASP-red": 0.9, LIFT: 0.1 } },
      { aspect: "held-by-handle", prior: 0, plus: ["LIFT"], states: { LIFT: "+" }, p_plus: { LIFT: 0.8 } },
      { aspect: "<odd>", prior: 0, plus: [], states: {}, p_plus: {} },
    ],
    edges: [
      { from: "in-reach", to: "held-by-handle", action: "GRASP-red", p: 0.95 },
      { from: "in-reach", to: "held-by-handle", action: "GRASP-wood", p: 0.4 },
      { from: "held-by-handle", to: "in-reach", action: "PULL", p: 1 },
      { from: "in-reach", to: "in-reach", action: "LIFT", p: 1 },
      { from: "in-reach", to: "nowhere", action: "LIFT", p: 1 },
    ],
  };

  it("draws every aspect and every transition between two drawn aspects", () => {
    const svg = atgSvg(g);
    expect(svg.match(/class="atg-node"/g)?.length).toBe(3);
    // the self-loop and the edge to an unknown aspect are left out
    expect(svg.match(/class="atg-edge"/g)?.length).toBe(3);
    expect(svg).toContain("GRASP-red 0.95");
    expect(svg).toContain("&lt;odd&gt;");
  });

  it("keeps two actions between the same aspects apart and weights arrows by probability", () => {
    const layout = layoutAtg(g);
    const [red, wood] = layout.edges.filter((e) => e.edge.from === "in-reach" && e.edge.to === "held-by-handle");
    expect(red.label.x !== wood.label.x || red.label.y !== wood.label.y).toBe(true);
    const svg = atgSvg(g);
    const width = (action: string) =>
      Number(new RegExp(`data-action="${action}"><path [^>]*stroke-width="([0-9.]+)"`).exec(svg)?.[1]);
    expect(width("GRASP-red")).toBeGreaterThan(width("GRASP-wood"));
  });

  it("names an aspect's programs one group per line", () => {
    expect(nameLines("x3:TRACK-red+TRACK-wood+GRASP-red+GRASP-wood")).toEqual([
      "x3:TRACK-red+TRACK-wood",
      "GRASP-red+GRASP-wood",
    ]);
  });

  // The learned four-objects crimper (aspectlab model atg four-objects --object crimper --format
  // json): 17 aspects with long names, 15 transitions. The old ring drew its labels into
  // unreadable clusters; laid out in layers, no label box meets an aspect's box or another label's.
  it("lays the learned crimper out with no label over an aspect or another label", () => {
    const crimper = JSON.parse(readFileSync(new URL("./fixtures/crimper-atg.json", import.meta.url), "utf8")) as Atg;
    const layout = layoutAtg(crimper);
    expect(layout.nodes.size).toBe(17);
    expect(layout.edges.length).toBe(15);
    const meets = (a: Box, b: Box) =>
      Math.abs(a.x - b.x) * 2 < a.width + b.width && Math.abs(a.y - b.y) * 2 < a.height + b.height;
    const nodes = [...layout.nodes.values()], labels = layout.edges.map((e) => e.label);
    for (const [i, l] of labels.entries()) {
      for (const n of nodes) expect(meets(l, n), `label ${l.text} over an aspect`).toBe(false);
      for (const other of labels.slice(i + 1)) expect(meets(l, other), `labels ${l.text} and ${other.text}`).toBe(false);
    }
    for (const [i, a] of nodes.entries()) for (const b of nodes.slice(i + 1)) expect(meets(a, b)).toBe(false);
  });

  it("shades a live belief: nodes by their mass, the likeliest outlined, the last action's arrows bold", () => {
    const svg = atgSvg(g, { mass: { "in-reach": 0.2, "held-by-handle": 0.7, "<odd>": 0.1 }, action: "GRASP-red", step: 3 });
    expect(svg).toContain('data-live-step="3"');
    expect(svg).toMatch(/class="atg-node likeliest" data-aspect="held-by-handle" data-mass="0.7000"/);
    expect(svg.match(/class="atg-node likeliest"/g)?.length).toBe(1);
    expect(svg).toMatch(/class="atg-edge taken"[^>]*data-action="GRASP-red"/);
    expect(svg).not.toMatch(/class="atg-edge taken"[^>]*data-action="PULL"/);
    // without an overlay the nodes show their priors and nothing is outlined
    expect(atgSvg(g)).not.toContain("likeliest");
  });

  it("says in full what an aspect means when hovered: P(+ | x) of each program, likeliest first", () => {
    const svg = atgSvg(g);
    expect(svg).toContain("<title>in-reach: + GRASP-red\nP(+ | x): GRASP-red 0.90, LIFT 0.10</title>");
  });
  it("maps the belief's mass to a fill from white to blue", () => {
    expect(massFill(0)).toBe("rgb(255,255,255)");
    expect(massFill(1)).toBe("rgb(115,175,255)");
    expect(massFill(0.5)).toBe("rgb(185,215,255)");
    expect(massFill(-1)).toBe(massFill(0));
    expect(atgSvg(g, { mass: { "in-reach": 1 }, step: 1 })).toContain(`fill="${massFill(1)}"`);
  });
  it("traces the transitions executed so far", () => {
    const trail = trailOf([
      { action: null, aspects: { "in-reach": 0.9, "held-by-handle": 0.1 } },
      { action: "GRASP-red", aspects: { "in-reach": 0.2, "held-by-handle": 0.8 } },
      { action: "LIFT", aspects: { "in-reach": 0.1, "held-by-handle": 0.9 } }, // stayed: no transition
    ]);
    expect(trail).toEqual([{ from: "in-reach", to: "held-by-handle", action: "GRASP-red" }]);
    const svg = atgSvg(g, { mass: { "held-by-handle": 0.9 }, step: 2, trail });
    expect(svg).toMatch(/class="atg-edge traced" data-from="in-reach" data-to="held-by-handle" data-action="GRASP-red"/);
    expect(svg.match(/atg-edge traced/g)).toHaveLength(1);
  });

  it("draws an ATG planner's path in red", () => {
    const path = planPath(["GRASP-red", "LIFT"], ["in-reach", "held-by-handle"]);
    expect(path).toEqual([{ from: "in-reach", to: "held-by-handle", action: "GRASP-red" }]);
    expect(planPath(["LIFT"], ["in-reach"])).toEqual([]);
    const svg = atgSvg(g, { mass: { "held-by-handle": 1 }, step: 2, plan: path });
    expect(svg).toMatch(/class="atg-edge taken" data-from="in-reach" data-to="held-by-handle" data-action="GRASP-red"><path [^>]*stroke="#c53030"/);
    expect(svg.match(/atg-edge taken/g)).toHaveLength(1);
  });
});
