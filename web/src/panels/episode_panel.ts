// The episode on show, live or stored: what was recognised, the belief over objects and
// aspects, entropy over the steps, the plan trace, and for a stored trial the scrubber that
// moves every panel to a step (arrow keys, space to play) and the MCAP export.
import { html, nothing, render } from "lit-html";
import { unsafeSVG } from "lit-html/directives/unsafe-svg.js";

import { api, type Step } from "../api";
import { barChart } from "../charts";
import { downloadBlob } from "../download";
import { trialToMcap } from "../mcap_export";
import { TimeChart } from "../time_chart";
import { bestObject, formatScores, observedPlus, positionText } from "../trace";
import type { Lab, LabState } from "../lab";
import type { Panel } from "./panel";

export function episodePanel(root: HTMLElement, lab: Lab): Panel {
  let exportInfo = "";
  let entropy: TimeChart | null = null;

  async function downloadMcap(id: number): Promise<void> {
    exportInfo = "writing…";
    update(lab.state);
    try {
      const messages = await api.messages(id);
      const bytes = await trialToMcap(messages);
      downloadBlob(`aspectlab-trial-${id}.mcap`, new Blob([bytes as Uint8Array<ArrayBuffer>], { type: "application/octet-stream" }));
      exportInfo = `${messages.messages.length} messages on ${messages.channels.length} channels, ${(bytes.length / 1e6).toFixed(1)} MB`;
    } catch (e) {
      exportInfo = `could not export: ${e instanceof Error ? e.message : String(e)}`;
    }
    update(lab.state);
  }

  const traceRow = (s: Step, selected: boolean, stored: boolean) => {
    const [obj, p] = bestObject(s);
    const position = positionText(s);
    return html`<tr
      data-step=${s.index}
      class=${selected ? "selected" : ""}
      @click=${() => stored && lab.selectStep(s.index)}
    >
      <td>${s.index}</td>
      <td class="action">${s.action ?? "(observe)"}</td>
      <td>${observedPlus(s).join(" ") || "nothing"}${position ? html`<br /><small class="position">${position}</small>` : nothing}</td>
      <td>${obj} ${p.toFixed(3)}</td>
      <td class="scores">
        ${s.index === 0
          ? nothing
          : formatScores(s).map((c) => html`<span class="score${c.chosen ? " chosen" : ""}" title=${c.action}>${c.action} ${c.text}</span> `)}
      </td>
    </tr>`;
  };

  function scrubber(s: LabState) {
    const steps = s.episode.steps;
    if (!s.episode.trial || !steps.length) return nothing;
    const k = Math.max(0, steps.findIndex((x) => x.index === s.selected));
    return html`<div class="scrubber" role="group" aria-label="replay">
      <button type="button" id="scrub-back" title="previous step (←)" @click=${() => lab.stepBy(-1)}>◀</button>
      <button type="button" id="scrub-play" title="play or pause (space)" @click=${() => lab.togglePlay()}>
        ${s.playing ? "⏸" : "▶"}
      </button>
      <button type="button" id="scrub-on" title="next step (→)" @click=${() => lab.stepBy(1)}>▶|</button>
      <input
        id="scrub"
        type="range"
        min="0"
        max=${steps.length - 1}
        .value=${String(k)}
        aria-label="step"
        @input=${(e: Event) => lab.selectStep(steps[Number((e.target as HTMLInputElement).value)].index)}
      />
      <span id="scrub-label">step ${steps[k].index} of ${steps[steps.length - 1].index}</span>
    </div>`;
  }

  function update(s: LabState): void {
    const e = s.episode;
    const stored = e.trial !== null;
    const belief = lab.shownBelief();
    const r = e.result;
    const resultText = r
      ? `Recognized ${r.recognized} (truth ${r.truth}) ${r.correct ? "correctly" : "WRONGLY"} after ${r.actions} ` +
        `action${r.actions === 1 ? "" : "s"}, confidence ${r.confidence.toFixed(3)} — ${r.stop_reason.replace("_", " ")}`
      : "";
    render(
      html`<h2 id="view-label">${e.label}</h2>
        <p id="trial-export" class="trial-export" ?hidden=${!stored}>
          <button
            id="trial-mcap"
            type="button"
            title="the trial's channels and schemas as streamed, timed by simulated time: open it in Foxglove or Lichtblick"
            @click=${() => e.trial && void downloadMcap(e.trial.id)}
          >Download as MCAP</button>
          <span id="trial-mcap-info" class="task-status">${exportInfo}</span>
        </p>
        ${scrubber(s)}
        <p
          id="result"
          class=${r ? (r.correct ? "result ok" : "result wrong") : "result"}
          ?hidden=${!r}
          data-recognized=${r?.recognized ?? nothing}
          data-truth=${r?.truth ?? nothing}
          data-correct=${r ? String(r.correct) : nothing}
        >${resultText}</p>
        <div class="charts">
          <figure>
            <figcaption>Belief over objects${s.selected !== null ? ` at step ${s.selected}` : ""}</figcaption>
            <div id="belief-objects" data-step=${s.selected ?? nothing}>
              ${belief ? unsafeSVG(barChart(belief.objects, { truth: r?.truth })) : nothing}
            </div>
          </figure>
          <figure>
            <figcaption>Entropy (bits) over steps</figcaption>
            <div id="entropy" class="time-chart"></div>
          </figure>
          <figure>
            <figcaption>Belief over aspects (top 8)</figcaption>
            <div id="belief-aspects">${belief ? unsafeSVG(barChart(belief.aspects, { limit: 8 })) : nothing}</div>
          </figure>
        </div>
        <h2>Plan trace</h2>
        <table class="trace">
          <thead>
            <tr>
              <th>step</th>
              <th>action</th>
              <th>observed +</th>
              <th>best object</th>
              <th>score of each candidate: MI in bits (mi), value Q(b,a) (pomdp); chosen in bold</th>
            </tr>
          </thead>
          <tbody id="trace-body">
            ${e.steps.map((x) => traceRow(x, x.index === s.selected, stored))}
          </tbody>
        </table>`,
      root,
    );
    entropy ??= new TimeChart(root.querySelector<HTMLElement>("#entropy")!, "step", [
      { label: "objects", stroke: "#2b6cb0" },
      { label: "object × aspect", stroke: "#dd6b20" },
    ]);
    // Up to the step on show: the scrubber replays the curve too.
    const upTo = e.steps.filter((x) => s.selected === null || x.index <= s.selected);
    entropy.setData(
      upTo.map((x) => x.index),
      [upTo.map((x) => x.entropy.object_bits), upTo.map((x) => x.entropy.state_bits)],
    );
  }

  document.addEventListener("keydown", (ev) => {
    if (!lab.state.episode.trial || (ev.target as HTMLElement).closest("input, select, textarea, button")) return;
    if (ev.key === "ArrowLeft" || ev.key === "ArrowRight") {
      if (lab.stepBy(ev.key === "ArrowRight" ? 1 : -1)) ev.preventDefault();
    } else if (ev.key === " ") {
      ev.preventDefault();
      lab.togglePlay();
    }
  });
  return { update };
}
