// The Aspect Transition Graph of a stored model (Sec. 3.2), and where the robot is on it: a
// live task's /atg or the stored step on show shades each aspect by the belief's mass, outlines
// the likeliest, draws the action just taken bold and marks the aspects it was expected to lead
// to. While a task runs on another model, the panel turns to that model.
import { html, render } from "lit-html";
import { unsafeSVG } from "lit-html/directives/unsafe-svg.js";

import { api, type ModelSummary } from "../api";
import { atgSvg, trailOf, type Atg } from "../atg";
import { problemText, type Panel } from "./panel";
import type { Lab, LabState } from "../lab";

export function atgPanel(root: HTMLElement, lab: Lab): Panel {
  let models: ModelSummary[] = [];
  let objects: string[] = [];
  let modelId = 0;
  let object = "";
  let minPercent = 5;
  let graph: Atg | null = null;
  let graphModel = 0; // the stored model the graph on show is of
  let info = "";
  let loadedFor = -1;

  async function loadModels(): Promise<void> {
    models = (await api.models()).models;
    if (!modelId && models.length) await chooseModel(models[0].id);
    else paint();
  }

  // A choice made while an earlier one is still loading wins: the earlier one's answers are
  // dropped, so a graph is never asked of a model for another model's object.
  async function chooseModel(id: number, wantObject = ""): Promise<void> {
    modelId = id;
    const m = await api.model(id);
    if (modelId !== id) return;
    objects = m.model.objects.map((o) => o.name);
    object = objects.includes(wantObject) ? wantObject : objects.includes(object) ? object : (objects[0] ?? "");
    await showGraph();
  }

  async function showGraph(): Promise<void> {
    const id = modelId, obj = object, cut = minPercent;
    if (!id || !obj) return paint();
    try {
      const g = await api.atg(id, obj, cut);
      if (id !== modelId || obj !== object || cut !== minPercent) return;
      graph = g;
      graphModel = id;
      info = `${g.nodes.length} aspects, ${g.edges.length} transitions with P ≥ ${g.min_probability.toFixed(2)} for ${obj}`;
    } catch (e) {
      if (id !== modelId || obj !== object) return;
      graph = null;
      info = problemText(e);
    }
    paint();
  }

  // The shading applies to the graph of the episode's own model only.
  function overlayFor(s: LabState) {
    const a = s.atg;
    if (!a || !graph) return null;
    const stored = s.episode.trial;
    const sameModel = stored ? stored.model_id === graphModel : a.model === graph.model;
    return sameModel ? a : null;
  }

  // A stored trial's model, or a live task's when another is shown: the newest stored version
  // of that model's name.
  let followed = "";
  function followEpisodeModel(s: LabState): void {
    const a = s.atg;
    const trialModel = s.episode.trial?.model_id;
    if (trialModel) {
      const key = `trial:${s.episode.trial!.id}`;
      if (followed !== key && models.some((m) => m.id === trialModel)) {
        followed = key;
        if (trialModel !== modelId) void chooseModel(trialModel);
      }
      return;
    }
    if (!a || !a.model || (graph && graph.model === a.model)) return;
    const match = models.filter((m) => m.name === a.model).sort((x, y) => y.version - x.version)[0];
    if (match && match.id !== modelId) void chooseModel(match.id);
  }

  // The transitions executed up to the step shown, from the episode's trace.
  const trailUpTo = (s: LabState, step: number) =>
    trailOf(s.episode.steps.filter((x) => x.index <= step).map((x) => ({ action: x.action, aspects: x.belief.aspects })));

  function paint(s: LabState = lab.state): void {
    const a = overlayFor(s);
    const who = a ? (a.task_id ? `live: task ${a.task_id}` : `stored trial ${s.episode.trial?.id}`) : "";
    const liveText = a
      ? `${who}, step ${a.step}${a.action ? ` after ${a.action}` : ""} — aspects shaded by the belief's mass, the likeliest outlined` +
        (a.expected ? `, those ${a.action} was expected to lead to dashed in red` : "")
      : "";
    const svg = graph
      ? atgSvg(
          graph,
          a ? { mass: a.aspects, action: a.action, step: a.step, expected: a.expected, from: a.from, trail: trailUpTo(s, a.step) } : undefined,
        )
      : "";
    render(
      html`<h2>Aspect Transition Graph</h2>
        <form id="atg-form" class="inline" @submit=${(e: Event) => e.preventDefault()}>
          <label
            >Model
            <select id="atg-model" @change=${(e: Event) => void chooseModel(Number((e.target as HTMLSelectElement).value))}>
              ${models.map(
                (m) => html`<option value=${m.id} ?selected=${m.id === modelId}>${m.id}: ${m.name} v${m.version} (${m.source})</option>`,
              )}
            </select></label
          >
          <label
            >Object
            <select
              id="atg-object"
              @change=${(e: Event) => {
                object = (e.target as HTMLSelectElement).value;
                void showGraph();
              }}
            >
              ${objects.map((o) => html`<option ?selected=${o === object}>${o}</option>`)}
            </select></label
          >
          <label title="transitions less likely than this are hidden"
            >P ≥
            <input
              id="atg-min"
              type="number"
              min="0"
              max="100"
              step="1"
              .value=${String(minPercent)}
              @change=${(e: Event) => {
                minPercent = Math.min(100, Math.max(0, Math.round(Number((e.target as HTMLInputElement).value) || 0)));
                void showGraph();
              }}
            />%</label
          >
        </form>
        <p id="atg-info" class="task-status">${a ? liveText : info}</p>
        <div id="atg" class="atg-view" data-model=${graph ? graphModel : ""}>${unsafeSVG(svg)}</div>`,
      root,
    );
  }

  void loadModels();
  return {
    update(s: LabState) {
      if (s.trialsChanged !== loadedFor) {
        loadedFor = s.trialsChanged;
        if (loadedFor > 0) void loadModels(); // experiments store the models they ran on
      }
      followEpisodeModel(s);
      paint(s);
    },
  };
}
