// A pomdp task's solve: the upper and lower bounds on V(b0) as they close in (uPlot).
import { html, render } from "lit-html";

import { TimeChart } from "../time_chart";
import type { Panel } from "./panel";
import type { Lab, LabState } from "../lab";

// The range of the last half of the solve sets the scale, so the end stays readable even when
// the first bounds were far apart.
export function boundsRange(series: { lower: number; upper: number }[]): { min: number; max: number } {
  const tail = series.slice(Math.floor(series.length / 2));
  const lo = Math.min(...tail.map((s) => s.lower)), hi = Math.max(...tail.map((s) => s.upper));
  const pad = Math.max(1e-6, (hi - lo) * 0.1, Math.abs(hi) * 1e-4);
  return { min: lo - pad, max: hi + pad };
}

export function solverPanel(root: HTMLElement, _lab: Lab): Panel {
  let chart: TimeChart | null = null;
  return {
    update(s: LabState) {
      const run = s.solver;
      const last = run?.[run.length - 1];
      const infoText = last
        ? `${last.time_s.toFixed(1)} s: V(b₀) in [${last.lower.toFixed(4)}, ${last.upper.toFixed(4)}], gap ${(last.upper - last.lower).toFixed(4)}`
        : "";
      render(
        html`<figure id="solver-panel" class="solver" ?hidden=${!run}>
          <figcaption>Solving the POMDP: upper and lower bound on V(b₀) over time (s)</figcaption>
          <div
            id="solver-chart"
            class="time-chart"
            data-lower=${last ? String(last.lower) : ""}
            data-upper=${last ? String(last.upper) : ""}
          ></div>
          <p id="solver-info" class="task-status">${infoText}</p>
        </figure>`,
        root,
      );
      chart ??= new TimeChart(root.querySelector<HTMLElement>("#solver-chart")!, "time (s)", [
        { label: "upper", stroke: "#c53030" },
        { label: "lower", stroke: "#2f855a" },
      ]);
      if (!run || !run.length) return chart.setData([], []);
      chart.setData(
        run.map((p) => p.time_s),
        [run.map((p) => p.upper), run.map((p) => p.lower)],
        boundsRange(run),
      );
    },
  };
}
