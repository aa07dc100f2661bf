// The server's /log channel and the connection's own status messages, newest first.
import { html, render } from "lit-html";

import type { Panel } from "./panel";
import type { Lab, LabState } from "../lab";

export function logPanel(root: HTMLElement, _lab: Lab): Panel {
  return {
    update(s: LabState) {
      render(
        html`<h2>Log</h2>
          <ul id="log" class="log">
            ${s.log.map((m) => html`<li class=${m.level}>${m.message}</li>`)}
          </ul>`,
        root,
      );
    },
  };
}
