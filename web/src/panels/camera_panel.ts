// The camera of a sim task, live or at the stored step on show: the rendered image perception
// reads, with the tags it detected outlined by the server.
import { html, render } from "lit-html";

import type { Panel } from "./panel";
import type { Lab, LabState } from "../lab";

export function cameraPanel(root: HTMLElement, _lab: Lab): Panel {
  let frames = 0;
  let lastData = "";
  return {
    update(s: LabState) {
      const c = s.camera;
      if (c && c.frame.data !== lastData) {
        frames++;
        lastData = c.frame.data;
      }
      const tags = c?.frame.tags_detected.length ? c.frame.tags_detected.map((t) => `tag ${t}`).join(", ") : "no tags";
      const caption = c ? `t = ${c.frame.sim_time_s.toFixed(2)} s simulated — perception sees ${tags}${c.note}` : "";
      render(
        html`<figure id="camera-panel" class="camera" ?hidden=${!c}>
          <figcaption>Camera (sim world): the rendered image perception reads, detected tags outlined in green</figcaption>
          <img
            id="camera"
            alt="the simulated camera"
            width="640"
            height="480"
            data-frames=${frames}
            src=${c ? `data:image/${c.frame.format};base64,${c.frame.data}` : ""}
          />
          <p id="camera-info" class="camera-info">${caption}</p>
        </figure>`,
        root,
      );
    },
  };
}
