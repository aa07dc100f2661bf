// The header: the lab's pages (the lab itself, planner comparison, model inspector) and the
// connection to the server, which reconnects by itself.
import { html, render } from "lit-html";

import type { Panel } from "./panel";
import type { Lab, LabState, Page } from "../lab";

const pages: [Page, string][] = [
  ["lab", "Lab"],
  ["compare", "Compare planners"],
  ["models", "Models"],
];

export function pagesPanel(root: HTMLElement, lab: Lab): Panel {
  let everConnected = false;
  return {
    update(s: LabState) {
      everConnected ||= s.connection.connected;
      const offline = everConnected && !s.connection.connected;
      render(
        html`<h1>aspectlab</h1>
          <span class="subtitle">skills, aspects and plans — a robot lab</span>
          <nav class="pages">
            ${pages.map(
              ([p, label]) =>
                html`<a
                  href=${p === "lab" ? "#" : `#${p}`}
                  id=${`page-${p}`}
                  aria-current=${s.page === p ? "page" : "false"}
                  @click=${(e: Event) => {
                    e.preventDefault();
                    lab.showPage(p);
                  }}
                  >${label}</a
                >`,
            )}
          </nav>
          <span id="ws-state" class="ws-state" data-state=${s.connection.connected ? "connected" : "down"}>${s.connection.text}</span>
          <p id="offline" class="offline" role="status" ?hidden=${!offline}>
            The server does not answer: live data has stopped and what is shown is as it was. Reconnecting by itself…
          </p>`,
        root,
      );
    },
  };
}
