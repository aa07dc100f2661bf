// Starting a recognition task (scenario, planner, world, object, seed, pace), cancelling it,
// and the followed task's status.
import { html, render } from "lit-html";

import type { Task } from "../api";
import { problemText, type Panel } from "./panel";
import type { Lab, LabState } from "../lab";

const worldLabels: Record<string, string> = {
  model: "model — sample the object model",
  sim: "sim — physics, robot and camera (paced to real time)",
};

export function taskStatusText(t: Task | null): string {
  if (!t) return "no task started";
  const s = t.progress.solver;
  const bounds = s ? ` (${s.time_s.toFixed(1)} s, value in [${s.lower.toFixed(3)}, ${s.upper.toFixed(3)}])` : "";
  const phase = t.status === "RUNNING" && t.progress.phase ? `, ${t.progress.phase}${bounds}` : "";
  const progress = t.progress.step !== undefined ? `, step ${t.progress.step}/${t.progress.max_actions}${phase}` : "";
  return `task ${t.id}: ${t.status}${progress}${t.error ? ` — ${t.error.detail}` : ""}`;
}

export function taskPanel(root: HTMLElement, lab: Lab): Panel {
  let scenario = "";
  let error = "";

  async function submit(ev: Event): Promise<void> {
    ev.preventDefault();
    const f = root.querySelector("form")!;
    const value = (id: string) => (f.querySelector(`#${id}`) as HTMLInputElement | HTMLSelectElement).value.trim();
    const req: Record<string, unknown> = {
      kind: "recognize",
      scenario: value("scenario"),
      planner: value("planner"),
      step_delay_ms: Number(value("delay") || 0),
    };
    if (value("object")) req.object = value("object");
    if (value("seed")) req.seed = Number(value("seed"));
    if (value("world")) req.world = value("world");
    error = "";
    try {
      await lab.startTask(req);
    } catch (e) {
      error = problemText(e);
    }
    paint(lab.state);
  }

  async function cancel(): Promise<void> {
    try {
      await lab.cancelTask();
    } catch (e) {
      error = problemText(e);
      paint(lab.state);
    }
  }

  function paint(s: LabState): void {
    const sc = s.scenarios.find((x) => x.name === scenario) ?? s.scenarios[0];
    const worlds = sc?.worlds ?? ["model"];
    const t = s.task;
    render(
      html`<h2>New recognition task</h2>
        <form id="task-form" @submit=${(e: Event) => void submit(e)}>
          <label
            >Scenario
            <select
              id="scenario"
              @change=${(e: Event) => {
                scenario = (e.target as HTMLSelectElement).value;
                paint(lab.state);
              }}
            >
              ${s.scenarios.map((x) => html`<option ?selected=${x.name === sc?.name}>${x.name}</option>`)}
            </select></label
          >
          <label
            >Planner
            <select id="planner">
              ${s.planners.map((p) => html`<option value=${p.name}>${p.name} — ${p.description}</option>`)}
            </select></label
          >
          <label
            >World
            <select id="world">
              ${worlds.map((w) => html`<option value=${w}>${worldLabels[w] ?? w}</option>`)}
            </select></label
          >
          <label
            >Object
            <select id="object">
              <option value="">drawn from the seed</option>
              ${(sc?.objects ?? []).map((o) => html`<option value=${o}>${o}</option>`)}
            </select></label
          >
          <label>Seed <input id="seed" type="number" min="0" step="1" placeholder="random" /></label>
          <label>Pause per step (ms) <input id="delay" type="number" min="0" max="10000" step="50" value="300" /></label>
          <div class="buttons">
            <button id="start" type="submit">Start</button>
            <button id="cancel" type="button" ?disabled=${!(t && (t.status === "QUEUED" || t.status === "RUNNING"))} @click=${() => void cancel()}>
              Cancel
            </button>
          </div>
          <p id="form-error" class="error" role="alert">${error}</p>
        </form>
        <p id="task-status" class="task-status" data-status=${t?.status ?? ""}>${taskStatusText(t)}</p>`,
      root,
    );
  }
  return { update: paint };
}
