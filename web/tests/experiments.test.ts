import { describe, expect, it } from "vitest";
import {
  atgGoalHtml,
  confusionHtml,
  curveSvg,
  heatmapSvg,
  learnHtml,
  malletLiftHtml,
  policyGraphSvg,
  searchTrackHtml,
  visualRecognitionHtml,
} from "../src/experiments";

describe("experiment pictures", () => {
  it("writes each mallet plan as a chain of skills", () => {
    const html = malletLiftHtml({
      runs: [
        { presentation: "in-reach", plan: ["GRASP-red", "LIFT"], lifted: true, replans: 0 },
        { presentation: "handle-out-of-reach", plan: ["GRASP-red", "GRASP-wood", "PULL", "GRASP-red", "LIFT"], lifted: false, replans: 1 },
      ],
    });
    expect(html).toContain("GRASP-red → LIFT — lifted ✓");
    expect(html).toContain('data-lifted="false"');
    expect(html).toContain("replanned 1×");
  });

  it("says of a grasp-and-place run whether the mallet was placed", () => {
    const html = atgGoalHtml(
      { runs: [{ presentation: "in-reach", plan: ["GRASP-red", "PLACE"], placed: true, replans: 0 },
               { presentation: "handle-out-of-reach", plan: ["GRASP-red"], placed: false, replans: 1 }] },
      "placed",
    );
    expect(html).toContain("GRASP-red → PLACE — placed ✓");
    expect(html).toContain('data-placed="false"');
    expect(html).toContain("not placed ✗");
  });

  it("draws the learning curve and the heat map to scale", () => {
    expect(curveSvg([10, 5, 0], 100, 50)).toContain('points="0.0,0.0 50.0,25.0 100.0,50.0"');
    const svg = heatmapSvg([[1, 1], [1, 11]], 1, 10);
    expect(svg.match(/<rect/g)?.length).toBe(4);
    expect(svg).toContain('fill="rgb(55,55,255)"'); // the one cell with learned mass is the darkest
    expect(svg).toContain('fill="rgb(255,255,255)"');
  });

  it("shows the SEARCHTRACK policy states as Fig. 2.1 writes them", () => {
    const html = searchTrackHtml({
      policy: { "[X X]": "S◁T", "[0 -]": "S" },
      learning_curve: [3, 2],
      tracked: [true, false],
      learned_mass_near_cues: 0.97,
      search_distribution: { counts: [[1, 2]], prior_count_per_bin: 1, presentations: 2 },
    });
    expect(html).toContain("<td>[X X]</td><td>S◁T</td>");
    expect(html).toContain("1/2 tracked");
    expect(html).toContain("97% of the learned mass");
  });

  it("gives undecided trials their own last column, never on the diagonal", () => {
    const html = confusionHtml({ crimper: { crimper: 1, toy: 0, undecided: 16 }, toy: { crimper: 0, toy: 3, undecided: 14 } });
    expect([...html.matchAll(/<th[^>]*>([^<]*)<\/th>/g)].map((m) => m[1]).slice(0, 4)).toEqual([
      "shown \\ recognised",
      "crimper",
      "toy",
      "undecided",
    ]);
    expect(html).toContain('<td class="undecided" data-recognised="undecided">16</td>');
    expect(html).toContain('<td class="diag" data-recognised="crimper">1</td>');
  });

  it("lays out a confusion matrix with the object shown in rows and the diagonal marked", () => {
    const html = confusionHtml({ crimper: { crimper: 19, toy: 16 }, toy: { crimper: 14, toy: 21 } });
    expect(html.match(/<tr data-truth=/g)?.length).toBe(2);
    expect(html).toContain('<td class="diag" data-recognised="crimper">19</td>');
    expect(html).toContain('<td class="" data-recognised="toy">16</td>');
  });

  it("shows both recognition conditions with their accuracy", () => {
    const c = (accuracy: number, allowed: string) => ({
      trials: 4,
      accuracy,
      mean_actions: 2,
      actions_allowed: allowed,
      confusion: { a: { a: 2, b: 0 }, b: { a: 1, b: 1 } },
    });
    const html = visualRecognitionHtml({ model: "four-objects", visual: c(0.75, "visual programs only"), manual: c(1, "visual and manual programs") });
    expect(html).toContain('data-condition="visual" data-accuracy="0.75"');
    expect(html).toContain("visual and manual programs: accuracy 1.000 over 4 trials");
    expect(html).not.toContain("exp-most-probable");
    const looked = { ...c(0, "visual programs only"), most_probable: { accuracy: 1, confusion: { a: { a: 2, b: 0 }, b: { a: 0, b: 2 } } } };
    const both = visualRecognitionHtml({ model: "four-objects", visual: looked, manual: c(1, "visual and manual programs") });
    expect(both).toContain('class="exp-most-probable" data-accuracy="1"');
    expect(both.match(/<table class="confusion">/g)?.length).toBe(3);
  });
});


describe("the SEARCHTRACK policy as a state graph", () => {
  it("draws each visited state with its greedy action and the arrows that action took", () => {
    const svg = policyGraphSvg({
      nodes: [
        { state: "[X X]", visits: 25, greedy: "S◁T" },
        { state: "[0 0]", visits: 75, greedy: "S◁T" },
      ],
      edges: [
        { from: "[X X]", action: "S◁T", to: "[0 0]", count: 20, p: 0.8 },
        { from: "[X X]", action: "S◁T", to: "[X X]", count: 5, p: 0.2 },
      ],
    });
    expect(svg).toContain('class="atg policy-graph"');
    expect(svg.match(/class="atg-node/g)).toHaveLength(2);
    expect(svg).toContain('data-aspect="[X X] S◁T" data-mass="0.2500"');
    expect(svg.match(/class="atg-edge/g)).toHaveLength(1); // the self-loop is left out, as on the ATG
  });
});

describe("a learn run's findings", () => {
  it("say what was learned, link the model and draw the BIC curve", () => {
    const html = learnHtml({ model: "two-boxes-learned", aspects: 5, observations: 100, episodes: 20, bic: 500.66, bic_by_k: [[2, 568], [3, 540]], model_id: 7 });
    expect(html).toContain('data-model="7"');
    expect(html).toContain("5 aspects from 100 observations over 20 episodes");
    expect(html).toContain("<svg");
    expect(learnHtml({ model: "m", aspects: 2, observations: 1, episodes: 1, bic: 1, model_id: null })).not.toContain("inspect-model");
  });
});
