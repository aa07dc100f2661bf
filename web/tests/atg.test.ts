import { describe, expect, it } from "vitest";
import { atgSvg, type Atg } from "../src/atg";

describe("aspect transition graph picture", () => {
  const g: Atg = {
    format: "aspectlab.atg/1",
    model: "mallet",
    object: "mallet",
    min_probability: 0.05,
    nodes: [
      { aspect: "in-reach", prior: 0.5, plus: ["GRASP-red"], states: { "GRASP-red": "+" } },
      { aspect: "held-by-handle", prior: 0, plus: ["LIFT"], states: { LIFT: "+" } },
      { aspect: "<odd>", prior: 0, plus: [], states: {} },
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

  it("bends two actions between the same aspects apart and weights arrows by probability", () => {
    const svg = atgSvg(g);
    const paths = [...svg.matchAll(/data-action="(GRASP-[a-z]+)"><path d="M[^ ]+ Q([0-9.]+),([0-9.]+)/g)];
    expect(paths.length).toBe(2);
    expect(paths[0][2] === paths[1][2] && paths[0][3] === paths[1][3]).toBe(false);
    expect(svg).toMatch(/data-action="GRASP-red"><path[^>]*stroke-width="2.88"/);
    expect(svg).toMatch(/data-action="GRASP-wood"><path[^>]*stroke-width="1.56"/);
  });

  it("shades a live belief: nodes by their mass, the likeliest outlined, the last action's arrows bold", () => {
    const svg = atgSvg(g, 560, { mass: { "in-reach": 0.2, "held-by-handle": 0.7, "<odd>": 0.1 }, action: "GRASP-red", step: 3 });
    expect(svg).toContain('data-live-step="3"');
    expect(svg).toMatch(/class="atg-node likeliest" data-aspect="held-by-handle" data-mass="0.7000"/);
    expect(svg.match(/class="atg-node likeliest"/g)?.length).toBe(1);
    expect(svg).toMatch(/class="atg-edge taken"[^>]*data-action="GRASP-red"/);
    expect(svg).not.toMatch(/class="atg-edge taken"[^>]*data-action="PULL"/);
    // without an overlay the nodes show their priors and nothing is outlined
    expect(atgSvg(g)).not.toContain("likeliest");
  });
});
