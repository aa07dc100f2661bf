// The latest `./lab report` (served at /report/), rendered when first opened.
import { html, render } from "lit-html";
import { unsafeHTML } from "lit-html/directives/unsafe-html.js";

import { reportHtml } from "../report";
import type { Panel } from "./panel";
import type { Lab } from "../lab";

export function reportPanel(root: HTMLElement, _lab: Lab): Panel {
  let body: string | null = null;
  let note = "not loaded";

  async function load(): Promise<void> {
    const res = await fetch("/report/index.md");
    if (res.ok) body = reportHtml(await res.text());
    else note = `no report served (${res.status}): ./lab report --out docs/report writes one`;
    paint();
  }

  function paint(): void {
    render(
      html`<h2>Report: the dissertation's results, reproduced</h2>
        <p class="hint">
          The latest <code>./lab report</code> (<a href="/report/index.md">index.md</a>,
          <a href="/report/results.json">results.json</a>): each figure and table of the dissertation beside what the lab gets
          from the models it learned.
        </p>
        <details id="report-details" @toggle=${() => body === null && void load()}>
          <summary>Show the report</summary>
          <div id="report" class="report-body" data-loaded=${body !== null ? "true" : "false"}>
            ${body !== null ? unsafeHTML(body) : note}
          </div>
        </details>`,
      root,
    );
  }
  paint();
  return { update: () => {} };
}
