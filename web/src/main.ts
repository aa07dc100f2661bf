// The dashboard: panels mounted on their own parts of the page, one Lab holding the state and
// the actions, the live channels (Foxglove WebSocket) and REST feeding it. See docs/architecture.md.
import "./style.css";

import { liveMessage, TOPICS } from "./channels";
import { FoxgloveClient } from "./foxglove";
import { Lab } from "./lab";
import { atgPanel } from "./panels/atg_panel";
import { cameraPanel } from "./panels/camera_panel";
import { comparePage } from "./panels/compare_page";
import { episodePanel } from "./panels/episode_panel";
import { experimentFindingsPanel, experimentFormPanel } from "./panels/experiment_panel";
import { learningPanel } from "./panels/learning_panel";
import { logPanel } from "./panels/log_panel";
import { modelsPage } from "./panels/models_page";
import { pagesPanel } from "./panels/pages_panel";
import type { PanelFactory } from "./panels/panel";
import { reportPanel } from "./panels/report_panel";
import { scenePanel } from "./panels/scene_panel";
import { solverPanel } from "./panels/solver_panel";
import { sweepsPanel } from "./panels/sweeps_panel";
import { taskPanel } from "./panels/task_panel";
import { trialsPanel } from "./panels/trials_panel";

const layout: [string, PanelFactory][] = [
  ["pages", pagesPanel],
  ["task", taskPanel],
  ["experiment", experimentFormPanel],
  ["log", logPanel],
  ["episode", episodePanel],
  ["camera", cameraPanel],
  ["scene", scenePanel],
  ["solver", solverPanel],
  ["atg", atgPanel],
  ["learning", learningPanel],
  ["findings", experimentFindingsPanel],
  ["trials", trialsPanel],
  ["sweeps", sweepsPanel],
  ["report", reportPanel],
  ["compare", comparePage],
  ["models", modelsPage],
];

const lab = new Lab();
const panels = layout.map(([name, mount]) => mount(document.querySelector<HTMLElement>(`[data-panel=${name}]`)!, lab));
// The page on show (lab, comparison, models) is the body's: the style sheet shows its <main>.
lab.store.subscribe((s) => {
  document.body.dataset.page = s.page;
  panels.forEach((p) => p.update(s));
});
document.body.dataset.page = lab.state.page;
panels.forEach((p) => p.update(lab.state));

void lab.start().then(() => {
  const wsUrl = `${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws`;
  new FoxgloveClient(
    wsUrl,
    TOPICS,
    (topic, message) => {
      const m = liveMessage(topic, message);
      if (m) lab.onLive(m);
    },
    (state) => lab.setConnection(state),
    (s) => lab.onLive({ topic: "/log", message: { level: s.level >= 2 ? "error" : s.level === 1 ? "warning" : "info", message: s.message } }),
  ).connect();
});
