// Sweeps (aspectlab sweep): each stored sweep's tasks as a bar by state, and each of its
// experiments with its shards and merged findings; polled while a sweep is unfinished.
import { html, render, svg } from "lit-html";

import { api } from "../api";
import { experimentLine, progressText, sweepBar, type Sweep, type SweepSummary } from "../sweeps";
import type { Lab } from "../lab";
import { problemText, type Panel } from "./panel";

const COLOURS: Record<string, string> = {
  succeeded: "#2e7d32",
  running: "#1565c0",
  starting: "#64b5f6",
  pending: "#bdbdbd",
  "not run": "#eeeeee",
  lost: "#ef6c00",
  failed: "#c62828",
};

export function sweepsPanel(root: HTMLElement, _lab: Lab): Panel {
  let sweeps: Sweep[] = [];
  let note = "loading";
  let timer: number | undefined;

  async function load(): Promise<void> {
    try {
      const list = await api.sweeps(10);
      sweeps = await Promise.all(list.sweeps.map((s: SweepSummary) => api.sweep(s.sweep)));
      note = sweeps.length ? "" : "no sweeps stored yet: aspectlab sweep FILE.json --db ... runs one";
    } catch (e) {
      note = `sweeps could not be read: ${problemText(e)}`;
    }
    paint();
    window.clearTimeout(timer);
    if (sweeps.some((s) => !s.finished)) timer = window.setTimeout(() => void load(), 3000);
  }

  function paint(): void {
    render(
      html`<h2>Sweeps</h2>
        <p class="hint">
          Grids of sharded experiments run by <code>aspectlab sweep</code>, here or on Slurm, into this store.
          <button id="sweeps-refresh" @click=${() => void load()}>Refresh</button>
        </p>
        ${note ? html`<p class="hint" id="sweeps-note">${note}</p>` : ""}
        <ul class="sweeps" id="sweeps-list" data-count=${sweeps.length}>
          ${sweeps.map(
            (s) =>
              html`<li class="sweep" data-sweep=${s.sweep} data-finished=${s.finished ? "true" : "false"}>
                <strong>sweep ${s.sweep}</strong> ${s.name} (${s.engine}${s.jobs.length ? `, Slurm job ${s.jobs.join(", ")}` : ""})
                <svg class="sweep-bar" viewBox="0 0 100 4" preserveAspectRatio="none" role="img"
                  aria-label=${progressText(s.counts, s.tasks.length)}>
                  ${sweepBar(s.counts, s.tasks.length).reduce(
                    (acc, seg) => {
                      acc.parts.push(
                        svgRect(acc.x, seg.fraction * 100, COLOURS[seg.state] ?? "#999", `${seg.tasks} ${seg.state}`, seg.state),
                      );
                      acc.x += seg.fraction * 100;
                      return acc;
                    },
                    { x: 0, parts: [] as unknown[] },
                  ).parts}
                </svg>
                <div class="sweep-progress">${progressText(s.counts, s.tasks.length)}</div>
                <ul>
                  ${s.experiments.map((e) => html`<li class="sweep-experiment" data-experiment=${e.experiment_id ?? ""}>${experimentLine(e)}</li>`)}
                </ul>
              </li>`,
          )}
        </ul>`,
      root,
    );
  }

  paint();
  void load();
  return { update: () => {} };
}

function svgRect(x: number, width: number, fill: string, title: string, state: string) {
  return svg`<rect x=${x} y="0" width=${width} height="4" fill=${fill} data-state=${state}><title>${title}</title></rect>`;
}
