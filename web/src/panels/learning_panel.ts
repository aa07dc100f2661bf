// A learning run, live: the curve its progress events draw as they come (uPlot), beside the
// words of its last event. Shown while the experiment task is a searchtrack or a learn run.
import { html, render } from "lit-html";

import { unsafeSVG } from "lit-html/directives/unsafe-svg.js";

import { heatmapSvg } from "../experiments";
import { learningCurve, learningProgressText, liveSearchDistribution } from "../learning";
import { TimeChart } from "../time_chart";
import type { Panel } from "./panel";
import type { Lab, LabState } from "../lab";

export function learningPanel(root: HTMLElement, _lab: Lab): Panel {
  let chart: TimeChart | null = null;
  let chartFor = "";
  return {
    update(s: LabState) {
      const t = s.experimentTask;
      const name = String(t?.request.name ?? "");
      const curve = t ? learningCurve(name, s.experimentProgress) : null;
      const search = t ? liveSearchDistribution(name, s.experimentProgress) : null;
      render(
        html`<figure id="learning-panel" class="learning" ?hidden=${!curve} data-experiment=${name}>
          <figcaption>Learning, live (task ${t?.id ?? ""}, ${name}): ${curve ? `${curve.yLabel} by ${curve.xLabel}` : ""}</figcaption>
          <div id="learning-chart" class="time-chart"></div>
          <p id="learning-info" class="task-status">${t ? learningProgressText(name, s.experimentProgress) : ""}</p>
          ${search
            ? html`<figcaption>Search distribution after ${search.presentations} convergences of TRACK (pan across, tilt up)</figcaption>
                <div id="learning-search" data-presentations=${search.presentations}>${unsafeSVG(heatmapSvg(search.counts, search.prior_count_per_bin))}</div>`
            : ""}
        </figure>`,
        root,
      );
      if (!curve) return;
      const key = `${t!.id}:${curve.yLabel}`;
      if (chartFor !== key) {
        chartFor = key;
        const el = root.querySelector<HTMLElement>("#learning-chart")!;
        chart?.destroy();
        el.replaceChildren();
        chart = new TimeChart(el, curve.xLabel, [{ label: curve.yLabel, stroke: "#2b6cb0" }]);
      }
      chart!.setData(curve.x, [curve.y]);
    },
  };
}
