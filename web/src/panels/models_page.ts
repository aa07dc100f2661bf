// The model inspector: a stored model version's objects, aspects (P(γ = + | x) as a heat map),
// each object's transition table per action, where it came from (learned: scene, episodes,
// seed, learner; or a file), and what changed from another version.
import { html, nothing, render } from "lit-html";
import { unsafeSVG } from "lit-html/directives/unsafe-svg.js";

import { api, type ModelSummary } from "../api";
import { actionsOf, modelDiff, pPlusHeatmapSvg, provenanceEntries, shade, transitionTable, type Change, type ModelDoc } from "../model_view";
import { problemText, type Panel } from "./panel";
import type { Lab, LabState } from "../lab";

export function modelsPage(root: HTMLElement, lab: Lab): Panel {
  let models: ModelSummary[] = [];
  const docs = new Map<number, ModelDoc>();
  let shown = 0, against = 0;
  let object = "", action = "";
  let error = "";
  let listed = false;
  let followed: number | null = null;

  async function list(): Promise<void> {
    listed = true;
    try {
      models = (await api.models()).models;
      if (!shown && models.length) await choose(models[models.length - 1].id);
    } catch (e) {
      error = problemText(e);
    }
    paint(lab.state);
  }

  async function doc(id: number): Promise<ModelDoc> {
    if (!docs.has(id)) docs.set(id, (await api.model(id)).model as unknown as ModelDoc);
    return docs.get(id)!;
  }

  async function choose(id: number): Promise<void> {
    try {
      const m = await doc(id);
      shown = id;
      if (!m.objects.some((o) => o.name === object)) object = m.objects[0]?.name ?? "";
      if (!actionsOf(m, object).includes(action)) action = actionsOf(m, object)[0] ?? "";
      error = "";
    } catch (e) {
      error = problemText(e);
    }
    paint(lab.state);
  }

  async function compareWith(id: number): Promise<void> {
    against = id;
    if (id) await doc(id).catch((e) => (error = problemText(e)));
    paint(lab.state);
  }

  const number = (v: number | null) => (v === null ? "—" : v.toFixed(3));
  const changes = (title: string, list: Change[], id: string) =>
    list.length
      ? html`<h4>${title} (${list.length})</h4>
          <table class="diff" id=${id}>
            <thead><tr><th></th><th>before</th><th>after</th></tr></thead>
            <tbody>${list.slice(0, 25).map((c) => html`<tr><td>${c.what}</td><td>${number(c.before)}</td><td>${number(c.after)}</td></tr>`)}</tbody>
          </table>
          ${list.length > 25 ? html`<p class="task-status">and ${list.length - 25} smaller</p>` : nothing}`
      : nothing;

  function diffView(a: ModelDoc, b: ModelDoc) {
    const d = modelDiff(a, b);
    const same =
      !d.programs.added.length && !d.programs.removed.length && !d.aspects.added.length && !d.aspects.removed.length &&
      !d.observation.length && !d.priors.length && !d.transitions.length && !d.provenance.length;
    return html`<section class="panel" id="model-diff" data-same=${String(same)}>
      <h3>From version ${against} to version ${shown}</h3>
      ${same ? html`<p>No difference of 0.01 or more.</p>` : nothing}
      ${d.aspects.added.length || d.aspects.removed.length
        ? html`<p>Aspects added: ${d.aspects.added.join(", ") || "none"}; removed: ${d.aspects.removed.join(", ") || "none"}</p>`
        : nothing}
      ${d.programs.added.length || d.programs.removed.length
        ? html`<p>Programs added: ${d.programs.added.join(", ") || "none"}; removed: ${d.programs.removed.join(", ") || "none"}</p>`
        : nothing}
      ${d.provenance.length
        ? html`<h4>Provenance</h4>
            <table class="diff"><tbody>${d.provenance.map((p) => html`<tr><td>${p.key}</td><td>${p.before ?? "—"}</td><td>${p.after ?? "—"}</td></tr>`)}</tbody></table>`
        : nothing}
      ${changes("P(+ | aspect)", d.observation, "diff-observation")} ${changes("Priors", d.priors, "diff-priors")}
      ${changes("Transitions", d.transitions, "diff-transitions")}
    </section>`;
  }

  function paint(s: LabState): void {
    if (s.page !== "models") return;
    if (!listed) {
      void list();
      return;
    }
    if (s.inspected !== null && s.inspected !== followed) {
      followed = s.inspected;
      if (s.inspected !== shown) {
        void list().then(() => choose(s.inspected!));
        return;
      }
    }
    const m = docs.get(shown);
    const summary = models.find((x) => x.id === shown);
    const other = against ? docs.get(against) : undefined;
    const table = m && object && action ? transitionTable(m, object, action) : null;
    render(
      html`<section class="panel">
          <h2>Model inspector</h2>
          <form class="inline" @submit=${(e: Event) => e.preventDefault()}>
            <label
              >Model version
              <select id="inspect-model" @change=${(e: Event) => void choose(Number((e.target as HTMLSelectElement).value))}>
                ${models.map((x) => html`<option value=${x.id} ?selected=${x.id === shown}>${x.id}: ${x.name} v${x.version} (${x.source})</option>`)}
              </select></label
            >
            <label
              >Compare with
              <select id="inspect-against" @change=${(e: Event) => void compareWith(Number((e.target as HTMLSelectElement).value))}>
                <option value="0" ?selected=${!against}>nothing</option>
                ${models.filter((x) => x.id !== shown).map((x) => html`<option value=${x.id} ?selected=${x.id === against}>${x.id}: ${x.name} v${x.version}</option>`)}
              </select></label
            >
          </form>
          <p class="error" ?hidden=${!error}>${error}</p>
          ${m && summary
            ? html`<div id="model-summary" data-model=${shown}>
                <p><b>${m.name}</b> v${summary.version}, stored ${summary.created_at}, from <code>${summary.source}</code>. ${m.description ?? ""}</p>
                <p>${m.objects.length} objects (${m.objects.map((o) => o.name).join(", ")}), ${m.aspects.length} aspects, ${m.programs.length} programs
                  (${m.programs.filter((p) => p.kind === "visual").length} visual, ${m.programs.filter((p) => p.kind !== "visual").length} manual).</p>
                <h3>Where it came from</h3>
                <table id="model-provenance" class="provenance">
                  <tbody>
                    ${m.provenance
                      ? provenanceEntries(m.provenance).map(([k, v]) => html`<tr><th>${k}</th><td>${v}</td></tr>`)
                      : html`<tr><td>written by hand (no provenance in the file)</td></tr>`}
                  </tbody>
                </table>
              </div>`
            : nothing}
        </section>
        ${other && m ? diffView(other, m) : nothing}
        ${m
          ? html`<section class="panel">
                <h3>Aspects: P(program reads + | aspect), Eq. 3.1's observation model</h3>
                <div id="model-heatmap" class="heatmap-view">${unsafeSVG(pPlusHeatmapSvg(m))}</div>
              </section>
              <section class="panel">
                <h3>Priors and transitions</h3>
                <form class="inline" @submit=${(e: Event) => e.preventDefault()}>
                  <label
                    >Object
                    <select
                      id="inspect-object"
                      @change=${(e: Event) => {
                        object = (e.target as HTMLSelectElement).value;
                        if (!actionsOf(m, object).includes(action)) action = actionsOf(m, object)[0] ?? "";
                        paint(lab.state);
                      }}
                    >
                      ${m.objects.map((o) => html`<option ?selected=${o.name === object}>${o.name}</option>`)}
                    </select></label
                  >
                  <label
                    >Action
                    <select
                      id="inspect-action"
                      @change=${(e: Event) => {
                        action = (e.target as HTMLSelectElement).value;
                        paint(lab.state);
                      }}
                    >
                      ${actionsOf(m, object).map((a) => html`<option ?selected=${a === action}>${a}</option>`)}
                    </select></label
                  >
                </form>
                ${table
                  ? html`<div class="transitions-scroll">
                      <table id="model-transitions" class="transitions" data-object=${object} data-action=${action}>
                        <thead>
                          <tr><th>P(x' | x, ${action}) for ${object}: x \\ x'</th>${table.to.map((t) => html`<th class="to" title=${t}>${t.split(":")[0]}</th>`)}</tr>
                        </thead>
                        <tbody>
                          ${table.from.map(
                            (f) => html`<tr>
                              <th title=${f}>${f}</th>
                              ${table.to.map((t) => {
                                const p = table.p(f, t);
                                return html`<td style=${`background:${shade(p)};color:${p > 0.55 ? "#fff" : "#1a202c"}`} data-p=${p.toFixed(3)}>${p >= 0.005 ? p.toFixed(2) : ""}</td>`;
                              })}
                            </tr>`,
                          )}
                        </tbody>
                      </table>
                    </div>`
                  : html`<p class="task-status">no transitions for ${object}</p>`}
              </section>`
          : nothing}`,
      root,
    );
  }

  return { update: paint };
}
