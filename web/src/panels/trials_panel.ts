// Stored trials over REST, newest first, a page at a time (AIP-158 page tokens), filtered by
// planner and status; a row opens the trial in the episode view.
import { html, render } from "lit-html";

import { api, recognitionResult, type Trial } from "../api";
import { problemText, type Panel } from "./panel";
import type { Lab, LabState } from "../lab";

export function trialsPanel(root: HTMLElement, lab: Lab): Panel {
  const pageTokens: (string | null)[] = [null]; // the token of each page shown so far
  let pageIndex = 0;
  let nextToken: string | null = null;
  let trials: Trial[] = [];
  let planner = "";
  let status = "";
  let error = "";
  let loadedFor = -1;

  async function load(): Promise<void> {
    const q: Record<string, string> = { page_size: "10" };
    const token = pageTokens[pageIndex];
    if (token) q.page_token = token;
    if (planner) q.planner = planner;
    if (status) q.status = status;
    try {
      const page = await api.trials(q);
      trials = page.trials;
      nextToken = page.next_page_token;
      error = "";
    } catch (e) {
      error = problemText(e);
    }
    paint(lab.state);
  }

  const row = (t: Trial, open: number | undefined) => {
    // A recognition trial's result names what was recognised; others (a SEARCHTRACK
    // presentation) are shown as their fields.
    const r = t.result;
    const rec = recognitionResult(r);
    const outcome = !r ? "" : rec ? `${rec.recognized} ${rec.correct ? "✓" : "✗"}` : Object.entries(r).map(([k, v]) => `${k} ${v}`).join(", ");
    return html`<tr class="trial${t.id === open ? " open" : ""}" data-trial=${t.id} @click=${() => void lab.openTrial(t.id)}>
      <td>${t.id}</td>
      <td>${t.scenario}</td>
      <td>${t.planner}</td>
      <td>${t.root_seed_text ?? String(t.root_seed)}</td>
      <td>${t.status}${t.status_detail ? ` (${t.status_detail})` : ""}</td>
      <td>${outcome}</td>
      <td>${rec?.truth ?? ""}</td>
      <td>${rec ? rec.actions : ""}</td>
    </tr>`;
  };

  function paint(s: LabState): void {
    render(
      html`<h2>Stored trials</h2>
        <div class="filters">
          <select
            id="filter-planner"
            @change=${(e: Event) => {
              planner = (e.target as HTMLSelectElement).value;
              pageIndex = 0;
              void load();
            }}
          >
            <option value="">any planner</option>
            ${s.planners.map((p) => html`<option ?selected=${p.name === planner}>${p.name}</option>`)}
          </select>
          <select
            id="filter-status"
            @change=${(e: Event) => {
              status = (e.target as HTMLSelectElement).value;
              pageIndex = 0;
              void load();
            }}
          >
            <option value="">any status</option>
            ${["SUCCEEDED", "RUNNING", "FAILED", "CANCELLED"].map((x) => html`<option ?selected=${x === status}>${x}</option>`)}
          </select>
        </div>
        <p class="error" ?hidden=${!error}>${error}</p>
        <table class="trial-list">
          <thead>
            <tr><th>id</th><th>scenario</th><th>planner</th><th>seed</th><th>status</th><th>recognized</th><th>truth</th><th>actions</th></tr>
          </thead>
          <tbody id="trials-body">
            ${trials.length ? trials.map((t) => row(t, s.episode.trial?.id)) : html`<tr><td colspan="8">no trials yet</td></tr>`}
          </tbody>
        </table>
        <div class="pager">
          <button
            id="trials-newer"
            type="button"
            ?disabled=${pageIndex === 0}
            @click=${() => {
              if (pageIndex > 0) pageIndex--;
              void load();
            }}
          >
            ‹ newer
          </button>
          <span id="trials-page">page ${pageIndex + 1}</span>
          <button
            id="trials-older"
            type="button"
            ?disabled=${!nextToken}
            @click=${() => {
              if (!nextToken) return;
              pageTokens[++pageIndex] = nextToken;
              void load();
            }}
          >
            older ›
          </button>
        </div>`,
      root,
    );
  }

  return {
    update(s: LabState) {
      if (s.trialsChanged !== loadedFor) {
        loadedFor = s.trialsChanged;
        void load();
      }
      paint(s);
    },
  };
}
