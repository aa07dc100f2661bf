// The planner comparison page: box-recognition experiments, stored or run from here (one per
// planner and world), side by side — accuracy and undecided rate with 95% intervals, actions
// per trial as distributions, the confusion matrices — and exported as CSV, SVG or PNG.
import { html, render } from "lit-html";
import { unsafeHTML } from "lit-html/directives/unsafe-html.js";
import { unsafeSVG } from "lit-html/directives/unsafe-svg.js";

import { api, type Task } from "../api";
import {
  comparisonCsv,
  comparisonRow,
  comparisonSvg,
  histogramsSvg,
  intervalsSvg,
  latestPerCondition,
  type ComparisonRow,
  type Experiment,
} from "../compare";
import { downloadBlob } from "../download";
import { confusionHtml } from "../experiments";
import { problemText, type Panel } from "./panel";
import type { Lab, LabState } from "../lab";

// An SVG document drawn onto a canvas, as PNG.
async function svgToPng(svg: string): Promise<Blob> {
  const img = new Image();
  img.src = URL.createObjectURL(new Blob([svg], { type: "image/svg+xml" }));
  await img.decode();
  const canvas = document.createElement("canvas");
  canvas.width = img.naturalWidth * 2;
  canvas.height = img.naturalHeight * 2;
  const g = canvas.getContext("2d")!;
  g.scale(2, 2);
  g.drawImage(img, 0, 0);
  URL.revokeObjectURL(img.src);
  return new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error("no PNG"))), "image/png"));
}

export function comparePage(root: HTMLElement, lab: Lab): Panel {
  let rows: ComparisonRow[] = [];
  let running: Experiment[] = []; // stored but not finished
  let chosen: Set<number> | null = null; // null: the newest of each planner and world
  let started: number[] = []; // tasks this page started
  let error = "";
  let loaded = false;
  let loading = false;

  async function load(): Promise<void> {
    loading = true;
    try {
      const page = await api.experiments({ name: "box-recognition", page_size: "200" });
      rows = page.experiments.map(comparisonRow).filter((r): r is ComparisonRow => r !== null);
      running = page.experiments.filter((e) => e.status === "RUNNING");
      error = "";
    } catch (e) {
      error = problemText(e);
    }
    loaded = true;
    loading = false;
    paint(lab.state);
  }

  async function run(ev: Event): Promise<void> {
    ev.preventDefault();
    const form = ev.target as HTMLFormElement;
    const checked = (name: string) => [...form.querySelectorAll<HTMLInputElement>(`input[name=${name}]:checked`)].map((i) => i.value);
    const trials = Number((form.querySelector("#cmp-trials") as HTMLInputElement).value || 100);
    const simTrials = Number((form.querySelector("#cmp-sim-trials") as HTMLInputElement).value || 10);
    const seed = Number((form.querySelector("#cmp-seed") as HTMLInputElement).value || 1);
    error = "";
    try {
      for (const world of checked("cmp-world"))
        for (const planner of checked("cmp-planner")) {
          const t = await api.startTask({
            kind: "experiment",
            name: "box-recognition",
            planner,
            world,
            seed,
            trials: world === "sim" ? simTrials : trials,
          });
          started.push(t.id);
        }
      chosen = null; // show what is being run, once done
    } catch (e) {
      error = problemText(e);
    }
    paint(lab.state);
  }

  const shown = () => (chosen ? rows.filter((r) => chosen!.has(r.id)) : latestPerCondition(rows)).sort((a, b) =>
    a.world === b.world ? a.planner.localeCompare(b.planner) : a.world.localeCompare(b.world),
  );

  function toggle(id: number, on: boolean): void {
    chosen ??= new Set(shown().map((r) => r.id));
    if (on) chosen.add(id);
    else chosen.delete(id);
    paint(lab.state);
  }

  const progress = (t: Task | undefined) => {
    if (!t) return "queued";
    const p = t.progress as Record<string, unknown>;
    return `${t.status}${p.trials_done ? `, trial ${p.trials_done}/${p.trials}` : ""}`;
  };

  function paint(s: LabState): void {
    if (s.page !== "compare") return;
    if (!loaded && !loading) void load();
    const picked = shown();
    const planners = s.planners.map((p) => p.name);
    const mine = started.map((id) => ({ id, task: s.tasks[id] }));
    render(
      html`<section class="panel">
          <h2>Compare planners on the two boxes (box-recognition)</h2>
          <form id="cmp-form" class="inline" @submit=${(e: Event) => void run(e)}>
            <fieldset>
              <legend>Planners</legend>
              ${planners.map(
                (p) => html`<label><input type="checkbox" name="cmp-planner" value=${p} ?checked=${["mi", "pomdp", "random"].includes(p)} /> ${p}</label>`,
              )}
            </fieldset>
            <fieldset>
              <legend>Worlds</legend>
              <label><input type="checkbox" name="cmp-world" value="model" checked /> model</label>
              <label><input type="checkbox" name="cmp-world" value="sim" /> sim</label>
            </fieldset>
            <label>Trials (model) <input id="cmp-trials" type="number" min="1" max="5000" value="100" /></label>
            <label>Trials (sim) <input id="cmp-sim-trials" type="number" min="1" max="500" value="10" /></label>
            <label>Seed <input id="cmp-seed" type="number" min="0" value="1" /></label>
            <button id="cmp-run" type="submit">Run</button>
            <button id="cmp-reload" type="button" @click=${() => void load()}>Reload stored</button>
          </form>
          <p class="error" ?hidden=${!error}>${error}</p>
          <ul id="cmp-tasks" class="task-status">
            ${mine.map(({ id, task }) => html`<li data-task=${id} data-status=${task?.status ?? "QUEUED"}>task ${id}: ${task?.request.planner ?? ""} ${task?.request.world ?? ""} — ${progress(task)}</li>`)}
          </ul>
        </section>
        <section class="panel">
          <h2>Side by side</h2>
          ${picked.length
            ? html`<div class="cmp-export">
                  <button id="cmp-csv" type="button" @click=${() => downloadBlob("aspectlab-comparison.csv", new Blob([comparisonCsv(picked)], { type: "text/csv" }))}>CSV</button>
                  <button id="cmp-svg" type="button" @click=${() => downloadBlob("aspectlab-comparison.svg", new Blob([comparisonSvg(picked)], { type: "image/svg+xml" }))}>SVG</button>
                  <button id="cmp-png" type="button" @click=${async () => downloadBlob("aspectlab-comparison.png", await svgToPng(comparisonSvg(picked)))}>PNG</button>
                </div>
                <div id="cmp-intervals" class="cmp-figure">${unsafeSVG(intervalsSvg(picked))}</div>
                <div id="cmp-histograms" class="cmp-figure">${unsafeSVG(histogramsSvg(picked))}</div>
                <div id="cmp-confusions" class="cmp-confusions">
                  ${picked.map(
                    (r) => html`<figure data-experiment=${r.id}>
                      <figcaption>${r.label}: ${r.trials} trials, accuracy ${r.accuracy.toFixed(3)}
                        [${r.accuracy_ci95[0].toFixed(3)}, ${r.accuracy_ci95[1].toFixed(3)}], undecided ${(100 * r.undecided_rate).toFixed(1)}%,
                        accuracy when decided ${r.accuracy_decided.toFixed(3)}</figcaption>
                      ${unsafeHTML(confusionHtml(r.confusion))}
                    </figure>`,
                  )}
                </div>`
            : html`<p class="task-status">no finished box-recognition experiment stored yet: run some above</p>`}
        </section>
        <section class="panel">
          <h2>Stored experiments</h2>
          <table id="cmp-stored" class="trial-list">
            <thead><tr><th></th><th>id</th><th>planner</th><th>world</th><th>model</th><th>seed</th><th>trials</th><th>accuracy</th><th>mean actions</th></tr></thead>
            <tbody>
              ${rows.map(
                (r) => html`<tr data-experiment=${r.id}>
                  <td><input type="checkbox" aria-label=${`compare experiment ${r.id}`} .checked=${picked.some((x) => x.id === r.id)} @change=${(e: Event) => toggle(r.id, (e.target as HTMLInputElement).checked)} /></td>
                  <td>${r.id}</td><td>${r.planner}</td><td>${r.world}</td><td>${r.model}</td><td>${r.seed}</td><td>${r.trials}</td>
                  <td>${r.accuracy.toFixed(3)}</td><td>${r.mean_actions.toFixed(2)}</td>
                </tr>`,
              )}
              ${running.map((e) => html`<tr class="running"><td></td><td>${e.id}</td><td colspan="7">running (${e.trials} trials stored so far)</td></tr>`)}
            </tbody>
          </table>
        </section>`,
      root,
    );
  }

  let doneSeen = 0;
  return {
    update(s: LabState) {
      // Reload once more of the tasks this page started have ended.
      const done = started.filter((id) => ["SUCCEEDED", "FAILED", "CANCELLED"].includes(s.tasks[id]?.status ?? "")).length;
      if (done !== doneSeen) {
        doneSeen = done;
        void load();
      }
      paint(s);
    },
  };
}
