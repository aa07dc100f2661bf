// Pictures of an experiment's findings: the ATG goal tasks' plans (mallet-lift, grasp-and-place)
// as chains of skills, SEARCHTRACK's learned policy, its learning curve and its search
// distribution as a heat map over pan/tilt; the visual recognition experiment as confusion
// matrices (looking only, touching allowed; each thresholded and by the most probable object).
import { atgSvg, type Atg } from "./atg";
import { esc } from "./html";

// A run of an ATG goal task (mallet-lift: "lifted"; grasp-and-place: "placed").
export interface AtgGoalRun {
  presentation: string;
  plan: string[];
  believed_aspects?: string[]; // the aspect believed before each action
  replans: number;
  lifted?: boolean;
  placed?: boolean;
}

export function atgGoalHtml(result: { runs: AtgGoalRun[] }, success: "lifted" | "placed"): string {
  return (
    `<ul class="exp-runs">` +
    result.runs
      .map((r) => {
        const ok = r[success] === true;
        return (
          `<li data-presentation="${esc(r.presentation)}" data-${success}="${ok}"><b>${esc(r.presentation)}</b>: ` +
          `${r.plan.map(esc).join(" → ")} — ${ok ? `${success} ✓` : `not ${success} ✗`}` +
          `${r.replans ? ` (replanned ${r.replans}×)` : ""}</li>`
        );
      })
      .join("") +
    `</ul>`
  );
}

export const malletLiftHtml = (result: { runs: AtgGoalRun[] }): string => atgGoalHtml(result, "lifted");

// A polyline of steps per presentation, y from 0 to the largest.
export function curveSvg(values: number[], width = 300, height = 100): string {
  const top = Math.max(1, ...values);
  const dx = values.length > 1 ? width / (values.length - 1) : 0;
  const points = values.map((v, i) => `${(i * dx).toFixed(1)},${(height - (v / top) * height).toFixed(1)}`).join(" ");
  return (
    `<svg class="curve" viewBox="0 0 ${width} ${height}" width="${width}" height="${height}" role="img" ` +
    `aria-label="steps to track per presentation"><polyline fill="none" stroke="#2b6cb0" stroke-width="1.5" ` +
    `points="${points}"/></svg>`
  );
}

// counts[v][u]: darker where more of the learned mass lies (the prior count is taken off).
export function heatmapSvg(counts: number[][], prior = 1, cell = 12): string {
  const rows = counts.length, cols = counts[0]?.length ?? 0;
  const learned = counts.map((r) => r.map((c) => Math.max(0, c - prior)));
  const top = Math.max(1, ...learned.flat());
  const rects = learned
    .map((r, v) =>
      r
        .map((c, u) => {
          const shade = Math.round(255 - (c / top) * 200);
          // tilt grows downward in the image, so row 0 (lowest tilt) is drawn at the bottom
          return `<rect x="${u * cell}" y="${(rows - 1 - v) * cell}" width="${cell}" height="${cell}" fill="rgb(${shade},${shade},255)"/>`;
        })
        .join(""),
    )
    .join("");
  return `<svg class="heatmap" viewBox="0 0 ${cols * cell} ${rows * cell}" width="${cols * cell}" height="${rows * cell}" role="img" aria-label="search distribution over pan and tilt">${rects}</svg>`;
}

// Fig. 2.1a's policy graph as the experiment reports it (SearchTrackSchema::policy_graph).
export interface PolicyGraph {
  nodes: { state: string; visits: number; greedy: string }[];
  edges: { from: string; action: string; to: string; count: number; p: number }[];
}

// The policy graph drawn as the ATG is (atg.ts: layered by dagre, labels never overlapping):
// a state "[p_search p_track]" with its greedy action, shaded by its share of the visits, and an
// arrow to each state that action was seen to lead to, with how often.
export function policyGraphSvg(g: PolicyGraph): string {
  const visits = g.nodes.reduce((a, n) => a + n.visits, 0) || 1;
  const asAtg: Atg = {
    format: "aspectlab.atg/1",
    model: "searchtrack",
    object: "SEARCHTRACK",
    min_probability: 0,
    nodes: g.nodes.map((n) => ({ aspect: `${n.state} ${n.greedy}`, prior: n.visits / visits, plus: [n.greedy] })),
    edges: g.edges.map((e) => {
      const from = g.nodes.find((n) => n.state === e.from)!, to = g.nodes.find((n) => n.state === e.to);
      return { from: `${e.from} ${from.greedy}`, to: to ? `${e.to} ${to.greedy}` : e.to, action: e.action, p: e.p };
    }),
  } as Atg;
  return atgSvg(asAtg).replace('class="atg"', 'class="atg policy-graph"');
}

export interface SearchTrackResult {
  policy: Record<string, string>;
  policy_graph?: PolicyGraph;
  learning_curve: number[];
  tracked: boolean[];
  learned_mass_near_cues: number;
  search_distribution: { counts: number[][]; prior_count_per_bin: number; presentations: number };
}

export function searchTrackHtml(r: SearchTrackResult): string {
  const policy = Object.entries(r.policy)
    .map(([s, a]) => `<tr><td>${esc(s)}</td><td>${esc(a)}</td></tr>`)
    .join("");
  const tracked = r.tracked.filter(Boolean).length;
  return (
    `<div class="exp-searchtrack"><table class="policy"><thead><tr><th>[p_search p_track]</th><th>action</th></tr></thead>` +
    `<tbody>${policy}</tbody></table>` +
    (r.policy_graph
      ? `<figure><figcaption>The policy as a state graph (Fig. 2.1a): each visited state with its greedy action, ` +
        `shaded by its share of the visits; arrows where that action led, with how often</figcaption>${policyGraphSvg(r.policy_graph)}</figure>`
      : "") +
    `<figure><figcaption>Steps to track per presentation (${tracked}/${r.tracked.length} tracked)</figcaption>${curveSvg(r.learning_curve)}</figure>` +
    `<figure><figcaption>Search distribution from ${r.search_distribution.presentations} convergences of TRACK ` +
    `(pan across, tilt up): ${(100 * r.learned_mass_near_cues).toFixed(0)}% of the learned mass near the cues</figcaption>` +
    `${heatmapSvg(r.search_distribution.counts, r.search_distribution.prior_count_per_bin)}</figure></div>`
  );
}

// One confusion matrix, rows the object shown, columns the object recognised (and, last, the
// trials that spent their budget undecided); the diagonal shaded.
export function confusionHtml(confusion: Record<string, Record<string, number>>): string {
  const names = Object.keys(confusion);
  const undecided = names.some((t) => confusion[t]?.undecided !== undefined);
  const columns = undecided ? [...names, "undecided"] : names;
  const head = columns.map((n) => `<th${n === "undecided" ? ' class="undecided"' : ""}>${esc(n)}</th>`).join("");
  const rows = names
    .map(
      (t) =>
        `<tr data-truth="${esc(t)}"><th>${esc(t)}</th>` +
        columns
          .map((r) => `<td class="${r === t ? "diag" : r === "undecided" ? "undecided" : ""}" data-recognised="${esc(r)}">${confusion[t]?.[r] ?? 0}</td>`)
          .join("") +
        `</tr>`,
    )
    .join("");
  return `<table class="confusion"><thead><tr><th>shown \\ recognised</th>${head}</tr></thead><tbody>${rows}</tbody></table>`;
}

export interface RecognitionCondition {
  trials: number;
  accuracy: number;
  undecided?: number;
  accuracy_ci95?: [number, number];
  mean_actions: number;
  actions_allowed: string;
  confusion: Record<string, Record<string, number>>;
  // Table 3.1's inference: the most probable object when the trial ends (a tie counts undecided).
  most_probable?: { accuracy: number; confusion: Record<string, Record<string, number>> };
}

export function visualRecognitionHtml(r: { model: string; visual: RecognitionCondition; manual: RecognitionCondition }): string {
  const part = (name: string, c: RecognitionCondition) =>
    `<figure class="exp-condition" data-condition="${name}" data-accuracy="${c.accuracy}">` +
    `<figcaption>${esc(c.actions_allowed)}: accuracy ${c.accuracy.toFixed(3)}` +
    (c.accuracy_ci95 ? ` [${c.accuracy_ci95[0].toFixed(2)}, ${c.accuracy_ci95[1].toFixed(2)}]` : "") +
    ` over ${c.trials} trials${c.undecided !== undefined ? ` (${c.undecided} undecided)` : ""}, ` +
    `${c.mean_actions.toFixed(2)} actions on average</figcaption>${confusionHtml(c.confusion)}` +
    (c.most_probable
      ? `<p class="exp-most-probable" data-accuracy="${c.most_probable.accuracy}">the most probable object at the end ` +
        `(Table 3.1's inference): accuracy ${c.most_probable.accuracy.toFixed(3)}</p>${confusionHtml(c.most_probable.confusion)}`
      : "") +
    `</figure>`;
  return `<div class="exp-visual-recognition">${part("visual", r.visual)}${part("manual", r.manual)}<p>model ${esc(r.model)}</p></div>`;
}

// A learn run's findings: what was learned, and the model-selection curve it chose by.
export interface LearnResult {
  model: string;
  aspects: number;
  observations: number;
  episodes: number;
  bic: number;
  bic_by_k?: [number, number][];
  model_id: number | null;
}

export function learnHtml(r: LearnResult): string {
  const curve = r.bic_by_k?.length
    ? `<figure><figcaption>BIC for each number of aspects the mixture tried (lower is better; ${r.bic_by_k[0][0]} to ` +
      `${r.bic_by_k[r.bic_by_k.length - 1][0]})</figcaption>${curveSvg(r.bic_by_k.map(([, b]) => b))}</figure>`
    : "";
  const link = r.model_id !== null ? ` <a class="inspect-model" href="#models" data-model="${r.model_id}">inspect model ${r.model_id}</a>` : "";
  return (
    `<div class="exp-learn" data-aspects="${r.aspects}"><p>learned <b>${esc(r.model)}</b>: ${r.aspects} aspects from ` +
    `${r.observations} observations over ${r.episodes} episodes (BIC ${r.bic.toFixed(1)}).${link}</p>${curve}</div>`
  );
}
