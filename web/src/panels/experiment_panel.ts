// Running an experiment of the registry from the dashboard (its progress from the task's
// status), and its findings as pictures once it has finished.
import { html, render } from "lit-html";
import { unsafeHTML } from "lit-html/directives/unsafe-html.js";

import { api, type Task } from "../api";
import { atgSvg, planPath } from "../atg";
import { esc } from "../html";
import {
  atgGoalHtml,
  learnHtml,
  searchTrackHtml,
  type LearnResult,
  visualRecognitionHtml,
  type AtgGoalRun,
  type RecognitionCondition,
  type SearchTrackResult,
} from "../experiments";
import { problemText, type Panel } from "./panel";
import type { Lab, LabState } from "../lab";

export function experimentProgressText(t: Task): string {
  const p = t.progress as Record<string, unknown>;
  const detail = p.presentation
    ? `, presentation ${p.presentation}/${p.presentations}`
    : p.runs_done
      ? `, run ${p.runs_done}/${p.runs}`
      : p.trials_done
        ? `, ${p.condition}: trial ${p.trials_done}/${p.trials}`
        : "";
  return `experiment task ${t.id}: ${t.status}${detail}`;
}

export function experimentFormPanel(root: HTMLElement, lab: Lab): Panel {
  let error = "";
  async function submit(ev: Event): Promise<void> {
    ev.preventDefault();
    const value = (id: string) => (root.querySelector(`#${id}`) as HTMLInputElement | HTMLSelectElement).value.trim();
    error = "";
    const name = value("exp-name");
    // learn explores a scene for episodes; the others run trials on a model.
    const learn = name === "learn";
    try {
      await lab.startExperiment({
        name,
        seed: Number(value("exp-seed") || 1),
        ...(value("exp-trials") ? { [learn ? "episodes" : "trials"]: Number(value("exp-trials")) } : {}),
        ...(learn ? { scene: value("exp-scene") } : value("exp-model") ? { model: value("exp-model") } : {}),
      });
    } catch (e) {
      error = problemText(e);
    }
    paint(lab.state);
  }
  let chosen = "mallet-lift";
  function paint(s: LabState): void {
    const t = s.experimentTask;
    const learn = chosen === "learn";
    render(
      html`<h2>Experiments</h2>
        <form id="exp-form" @submit=${(e: Event) => void submit(e)}>
          <label
            >Experiment
            <select
              id="exp-name"
              @change=${(e: Event) => {
                chosen = (e.target as HTMLSelectElement).value;
                paint(lab.state);
              }}
            >
              <option value="mallet-lift">mallet-lift — lift the mallet by planning on its ATG</option>
              <option value="grasp-and-place">grasp-and-place — grasp the mallet and place it on the goal (Sec. 3.3.2)</option>
              <option value="searchtrack">searchtrack — learn SEARCHTRACK on the head</option>
              <option value="visual-recognition">visual-recognition — four objects, looking only vs touching (Table 3.1)</option>
              <option value="learn">learn — explore a scene in the sim and learn its object model (Sec. 3.3)</option>
            </select>
          </label>
          <label ?hidden=${!learn}
            >Scene
            <select id="exp-scene">
              ${s.scenarios.map((x) => html`<option value=${x.name}>${x.name}</option>`)}
            </select></label
          >
          <label>Seed <input id="exp-seed" type="number" min="0" step="1" value="1" /></label>
          <label>${learn ? "Episodes" : "Trials"} <input id="exp-trials" type="number" min="1" max="1000" step="1" placeholder="default" /></label>
          <label
            ?hidden=${learn}
            title="a model under data/models (the learned defaults) or data/models/baselines (e.g. mallet-handmade), or a stored model id"
            >Model <input id="exp-model" type="text" pattern="[a-z0-9_\\-]+" placeholder="learned default"
          /></label>
          <div class="buttons"><button id="exp-run" type="submit">Run</button></div>
        </form>
        <p id="exp-status" class="task-status">${error || (t ? experimentProgressText(t) : "")}</p>`,
      root,
    );
  }
  return { update: paint };
}

export function experimentFindingsPanel(root: HTMLElement, lab: Lab): Panel {
  let shownFor = "";
  let body = "";
  let status = "";

  async function load(id: number): Promise<void> {
    const t = (await api.task(id)) as Task & { result?: unknown };
    status = t.status;
    if (t.status !== "SUCCEEDED") body = t.error ? t.error.detail : t.status;
    else {
      const result = t.result;
      const name = t.request.name;
      body =
        name === "learn"
          ? learnHtml(result as LearnResult)
          : name === "mallet-lift" || name === "grasp-and-place"
          ? atgGoalHtml(result as { runs: AtgGoalRun[] }, name === "mallet-lift" ? "lifted" : "placed")
          : name === "visual-recognition"
            ? visualRecognitionHtml(result as { model: string; visual: RecognitionCondition; manual: RecognitionCondition })
            : searchTrackHtml(result as SearchTrackResult);
    }
    paint();
    if (t.status === "SUCCEEDED" && (t.request.name === "mallet-lift" || t.request.name === "grasp-and-place"))
      await drawPlans(String(t.request.model ?? "mallet"), (t.result as { runs: AtgGoalRun[] }).runs);
  }

  // Each run's plan on the model's ATG, in red, as Figs. 3.4 and 3.5 draw it.
  async function drawPlans(modelName: string, runs: AtgGoalRun[]): Promise<void> {
    const model = (await api.models()).models.filter((m) => m.name === modelName).sort((a, b) => b.version - a.version)[0];
    if (!model) return;
    const g = await api.atg(model.id, "mallet", 5);
    body += runs
      .filter((r) => r.believed_aspects?.length)
      .map((r) => {
        const believed = r.believed_aspects!;
        const svg = atgSvg(g, { mass: { [believed[believed.length - 1]]: 1 }, step: r.plan.length, plan: planPath(r.plan, believed) });
        return `<figure class="exp-plan-atg" data-presentation="${esc(r.presentation)}"><figcaption>${esc(r.presentation)}: the plan ` +
          `${esc(r.plan.join(" → "))} on ${esc(model.name)} v${model.version}'s ATG, in red (the aspect believed before the last action outlined)</figcaption>${svg}</figure>`;
      })
      .join("");
    paint();
  }

  function paint(): void {
    render(
      html`<h2>Experiment findings</h2>
        <div
          id="exp-result"
          class="exp-result"
          data-status=${status || ""}
          @click=${(e: Event) => {
            const a = (e.target as HTMLElement).closest<HTMLElement>("a.inspect-model");
            if (!a) return;
            e.preventDefault();
            lab.inspectModel(Number(a.dataset.model));
          }}
        >
          ${body ? unsafeHTML(body) : html`<p class="task-status">run an experiment from the panel on the left</p>`}
        </div>`,
      root,
    );
  }
  paint();
  return {
    update(s: LabState) {
      const t = s.experimentTask;
      if (!t) return;
      const key = `${t.id}:${t.status}`;
      if (key === shownFor) return;
      shownFor = key;
      if (["SUCCEEDED", "FAILED", "CANCELLED"].includes(t.status)) void load(t.id);
      else {
        body = "";
        status = "";
        paint();
      }
    },
  };
}
