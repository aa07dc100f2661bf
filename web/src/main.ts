// The dashboard: start a recognition task in the model or the simulated world, watch its
// camera, belief, entropy and plan trace live over the Foxglove WebSocket, and browse stored
// trials over REST.
import { esc } from "./html";
import "./style.css";
import {
  api,
  ApiError,
  recognitionResult,
  type Scenario,
  type Step,
  type Task,
  type Trial,
  type TrialMessages,
  type TrialResult,
} from "./api";
import { barChart, boundsChart, entropyChart, type SolverBounds } from "./charts";
import { FoxgloveClient } from "./foxglove";
import { atgSvg, type Atg } from "./atg";
import { reportHtml } from "./report";
import { trialToMcap } from "./mcap_export";
import {
  atgGoalHtml,
  searchTrackHtml,
  visualRecognitionHtml,
  type AtgGoalRun,
  type RecognitionCondition,
  type SearchTrackResult,
} from "./experiments";
import { bestObject, formatScores, observedPlus, positionText } from "./trace";

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

// ------------------------------------------------------------------ the episode view
// One view renders both a live task and a stored trial, from the same step records.
interface EpisodeView {
  label: string;
  truth?: string;
  maxActions: number;
  steps: Step[];
  result: TrialResult | null;
}

let view: EpisodeView = { label: "no task yet", maxActions: 20, steps: [], result: null };
// Live belief from /belief (only the newest matters; a slow link may skip some).
let liveBelief: { step: number; objects: Record<string, number>; aspects: Record<string, number> } | null = null;
let following: number | null = null; // the live task shown, if any
let scenarios: Scenario[] = [];

function renderView(): void {
  $("view-label").textContent = view.label;
  const last = view.steps[view.steps.length - 1];
  const belief = liveBelief && (!last || liveBelief.step >= last.index) ? liveBelief : last?.belief;
  $("belief-objects").innerHTML = belief ? barChart(belief.objects, { truth: view.result?.truth }) : "";
  $("belief-aspects").innerHTML = belief ? barChart(belief.aspects, { limit: 8 }) : "";
  $("entropy").innerHTML = entropyChart(
    view.steps.map((s) => ({ step: s.index, object: s.entropy.object_bits, state: s.entropy.state_bits })),
    view.maxActions,
  );
  const rows = view.steps.map((s) => {
    const [obj, p] = bestObject(s);
    const scores = formatScores(s)
      .map((c) => `<span class="score${c.chosen ? " chosen" : ""}" title="${esc(c.action)}">${esc(c.action)} ${c.text}</span>`)
      .join(" ");
    return (
      `<tr data-step="${s.index}"><td>${s.index}</td><td class="action">${esc(s.action ?? "(observe)")}</td>` +
      `<td>${esc(observedPlus(s).join(" ") || "nothing")}${positionText(s) ? `<br><small class="position">${esc(positionText(s))}</small>` : ""}</td>` +
      `<td>${esc(obj)} ${p.toFixed(3)}</td>` +
      `<td class="scores">${s.index === 0 ? "" : scores}</td></tr>`
    );
  });
  $("trace-body").innerHTML = rows.join("");
  const r = view.result;
  const res = $("result");
  if (r) {
    res.hidden = false;
    res.dataset.recognized = r.recognized;
    res.dataset.truth = r.truth;
    res.dataset.correct = String(r.correct);
    res.className = r.correct ? "result ok" : "result wrong";
    res.textContent =
      `Recognized ${r.recognized} (truth ${r.truth}) ${r.correct ? "correctly" : "WRONGLY"} after ${r.actions} ` +
      `action${r.actions === 1 ? "" : "s"}, confidence ${r.confidence.toFixed(3)} — ${r.stop_reason.replace("_", " ")}`;
  } else {
    res.hidden = true;
    delete res.dataset.recognized;
  }
}

// ------------------------------------------------------------------ live channels
interface TraceMessage {
  task_id: number;
  trial_id: number;
  scenario: string;
  step: Step | null;
  result: TrialResult | null;
}

// Trace steps of recent live tasks, kept whether or not they are shown: a task's first steps
// can arrive before the POST that started it has answered.
const liveTasks = new Map<number, { trial: number; steps: Step[]; result: TrialResult | null }>();
// The bounds a pomdp task's solver reported, by task (the last few tasks only).
const solverRuns = new Map<number, SolverBounds[]>();

// Maps by task id keep only the newest few tasks (a Map iterates in insertion order).
function keepNewest<V>(byTask: Map<number, V>, n = 5): void {
  for (const old of [...byTask.keys()].slice(0, -n)) byTask.delete(old);
}

function follow(taskId: number): void {
  if (following !== taskId) {
    liveBelief = null;
    cameraFrames = 0;
    $("camera-panel").hidden = true; // until this task's first frame
  }
  following = taskId;
  $("trial-export").hidden = true;
  showSolverBounds(taskId);
  const t = liveTasks.get(taskId);
  view = {
    label: t ? `live: task ${taskId}, trial ${t.trial}` : `live: task ${taskId}`,
    maxActions: view.maxActions,
    steps: t ? [...t.steps] : [],
    result: t?.result ?? null,
  };
  renderView();
}

// The newest camera frame of the followed task (JPEG, detections drawn by the server).
interface CameraMessage {
  task_id: number;
  format: string;
  data: string;
  sim_time_s: number;
  tags_detected: number[];
}
let cameraFrames = 0;

function showCamera(m: CameraMessage): void {
  const img = $("camera") as HTMLImageElement;
  img.src = `data:image/${m.format};base64,${m.data}`;
  cameraFrames++;
  img.dataset.frames = String(cameraFrames);
  $("camera-panel").hidden = false;
  const tags = m.tags_detected.length ? m.tags_detected.map((t) => `tag ${t}`).join(", ") : "no tags";
  $("camera-info").textContent = `t = ${m.sim_time_s.toFixed(2)} s simulated — perception sees ${tags}`;
}

// ------------------------------------------------------------------ report
async function loadReport(): Promise<void> {
  const el = $("report");
  const res = await fetch("/report/index.md");
  if (!res.ok) {
    el.textContent = `no report served (${res.status}): ./lab report --out docs/report writes one`;
    return;
  }
  el.innerHTML = reportHtml(await res.text());
  el.dataset.loaded = "true";
}

// ------------------------------------------------------------------ experiments
let experimentTask: number | null = null;

async function runExperiment(ev: Event): Promise<void> {
  ev.preventDefault();
  const name = ($("exp-name") as HTMLSelectElement).value;
  const seed = Number(($("exp-seed") as HTMLInputElement).value || 1);
  const trials = ($("exp-trials") as HTMLInputElement).value;
  const model = ($("exp-model") as HTMLInputElement).value.trim();
  $("exp-result").innerHTML = "";
  delete $("exp-result").dataset.status;
  try {
    const t = await api.startTask({
      kind: "experiment",
      name,
      seed,
      ...(trials ? { trials: Number(trials) } : {}),
      ...(model ? { model } : {}),
    });
    experimentTask = t.id;
    showExperimentStatus(t);
  } catch (e) {
    $("exp-status").textContent = e instanceof ApiError ? `${e.problem.detail} (${e.problem.code})` : String(e);
  }
}

function showExperimentStatus(t: Task): void {
  const p = t.progress as Record<string, unknown>;
  const detail = p.presentation
    ? `, presentation ${p.presentation}/${p.presentations}`
    : p.runs_done
      ? `, run ${p.runs_done}/${p.runs}`
      : p.trials_done
        ? `, ${p.condition}: trial ${p.trials_done}/${p.trials}`
        : "";
  $("exp-status").textContent = `experiment task ${t.id}: ${t.status}${detail}`;
  if (t.status === "SUCCEEDED" || t.status === "FAILED") void showExperimentResult(t.id);
}

async function showExperimentResult(id: number): Promise<void> {
  const t = await api.task(id);
  const el = $("exp-result");
  el.dataset.status = t.status;
  if (t.status !== "SUCCEEDED") {
    el.textContent = t.error ? t.error.detail : t.status;
    return;
  }
  const result = (t as Task & { result: unknown }).result;
  el.innerHTML =
    t.request.name === "mallet-lift" || t.request.name === "grasp-and-place"
      ? atgGoalHtml(result as { runs: AtgGoalRun[] }, t.request.name === "mallet-lift" ? "lifted" : "placed")
      : t.request.name === "visual-recognition"
        ? visualRecognitionHtml(result as { model: string; visual: RecognitionCondition; manual: RecognitionCondition })
        : searchTrackHtml(result as SearchTrackResult);
}

// ------------------------------------------------------------------ the ATG of a stored model
async function loadModels(): Promise<void> {
  const { models } = await api.models();
  const select = $("atg-model") as HTMLSelectElement;
  const current = select.value;
  select.innerHTML = models
    .map((m) => `<option value="${m.id}">${m.id}: ${esc(m.name)} v${m.version} (${esc(m.source)})</option>`)
    .join("");
  if (current && models.some((m) => String(m.id) === current)) select.value = current;
  if (!current && models.length) await onAtgModelChange();
}

async function onAtgModelChange(): Promise<void> {
  const id = Number(($("atg-model") as HTMLSelectElement).value);
  if (!id) return;
  const m = await api.model(id);
  fillSelect("atg-object", m.model.objects.map((o) => o.name));
  await showAtg();
}

let shownAtg: Atg | null = null; // the graph in the ATG panel, which a live task's /atg shades

// A running task's /atg: when the panel shows the graph of the task's model and an object of
// it, the nodes take the belief's mass (Fig. 3.4: where the robot is on the graph).
interface AtgState {
  task_id: number;
  model: string;
  step: number;
  aspects: Record<string, number>;
  action?: string;
}
function shadeAtg(m: AtgState): void {
  if (!shownAtg || shownAtg.model !== m.model) return;
  $("atg").innerHTML = atgSvg(shownAtg, { mass: m.aspects, action: m.action, step: m.step });
  const who = m.task_id ? `live: task ${m.task_id}` : `stored trial ${exportedTrial}`;
  $("atg-info").textContent =
    `${who}, step ${m.step}${m.action ? ` after ${m.action}` : ""} — aspects shaded by the belief's mass, the likeliest outlined`;
}

async function showAtg(): Promise<void> {
  const id = Number(($("atg-model") as HTMLSelectElement).value);
  const object = ($("atg-object") as HTMLSelectElement).value;
  if (!id || !object) return;
  try {
    const input = $("atg-min") as HTMLInputElement;
    const minPercent = Math.min(100, Math.max(0, Math.round(Number(input.value) || 0)));
    const g = await api.atg(id, object, minPercent);
    shownAtg = g;
    $("atg").innerHTML = atgSvg(g);
    $("atg").dataset.model = String(id);
    $("atg-info").textContent = `${g.nodes.length} aspects, ${g.edges.length} transitions with P ≥ ${g.min_probability.toFixed(2)} for ${object}`;
  } catch (e) {
    $("atg-info").textContent = e instanceof ApiError ? `${e.problem.detail} (${e.problem.code})` : String(e);
  }
}

function onLive(topic: string, msg: unknown): void {
  if (topic === "/task/status" && (msg as Task).id === experimentTask) {
    const t = msg as Task;
    showExperimentStatus(t);
    if (["SUCCEEDED", "FAILED", "CANCELLED"].includes(t.status)) {
      void loadTrials(); // experiments store trials
      void loadModels(); // and the models they ran on
    }
    return;
  }
  if (topic === "/camera") {
    const m = msg as CameraMessage;
    if (m.task_id === following) showCamera(m);
    return;
  }
  if (topic === "/atg") {
    const m = msg as AtgState;
    if (m.task_id === following) shadeAtg(m);
    return;
  }
  if (topic === "/task/status") {
    const t = msg as Task;
    recordSolverBounds(t);
    if (following === t.id) showTaskStatus(t);
    if (["SUCCEEDED", "FAILED", "CANCELLED"].includes(t.status)) void loadTrials();
  } else if (topic === "/belief") {
    const b = msg as { task_id: number; step: number; objects: Record<string, number>; aspects: Record<string, number> };
    if (b.task_id !== following) return;
    liveBelief = b;
    renderView();
  } else if (topic === "/plan/trace") {
    const m = msg as TraceMessage;
    let t = liveTasks.get(m.task_id);
    if (!t) {
      t = { trial: m.trial_id, steps: [], result: null };
      liveTasks.set(m.task_id, t);
      keepNewest(liveTasks);
    }
    if (m.step) t.steps = t.steps.filter((s) => s.index < m.step!.index).concat([m.step]);
    if (m.result) t.result = m.result;
    if (following === null) following = m.task_id; // watch whatever runs until the user starts one
    if (m.task_id === following) follow(m.task_id);
  } else if (topic === "/log") {
    const m = msg as { level: string; message: string };
    const li = document.createElement("li");
    li.className = m.level;
    li.textContent = m.message;
    $("log").prepend(li);
    while ($("log").childElementCount > 50) $("log").lastElementChild!.remove();
  }
}

function recordSolverBounds(t: Task): void {
  const s = t.progress.solver;
  if (!s) return;
  let run = solverRuns.get(t.id);
  if (!run) {
    run = [];
    solverRuns.set(t.id, run);
    keepNewest(solverRuns);
  }
  const last = run[run.length - 1];
  if (!last || s.time_s > last.time_s) run.push({ time_s: s.time_s, lower: s.lower, upper: s.upper });
}

function showSolverBounds(taskId: number): void {
  const run = solverRuns.get(taskId);
  $("solver-panel").hidden = !run;
  $("solver-chart").innerHTML = run ? boundsChart(run) : "";
  if (run) {
    const last = run[run.length - 1];
    $("solver-info").textContent =
      `${last.time_s.toFixed(1)} s: V(b₀) in [${last.lower.toFixed(4)}, ${last.upper.toFixed(4)}], ` +
      `gap ${(last.upper - last.lower).toFixed(4)}`;
  }
}

function showTaskStatus(t: Task): void {
  showSolverBounds(t.id);
  const el = $("task-status");
  el.dataset.status = t.status;
  const s = t.progress.solver;
  const bounds = s ? ` (${s.time_s.toFixed(1)} s, value in [${s.lower.toFixed(3)}, ${s.upper.toFixed(3)}])` : "";
  const phase = t.status === "RUNNING" && t.progress.phase ? `, ${t.progress.phase}${bounds}` : "";
  const progress = t.progress.step !== undefined ? `, step ${t.progress.step}/${t.progress.max_actions}${phase}` : "";
  el.textContent = `task ${t.id}: ${t.status}${progress}${t.error ? ` — ${t.error.detail}` : ""}`;
  ($("cancel") as HTMLButtonElement).disabled = !(t.status === "QUEUED" || t.status === "RUNNING");
}

// ------------------------------------------------------------------ starting a task
function fillSelect(id: string, values: string[], labels?: string[]): void {
  $(id).innerHTML = values.map((v, i) => `<option value="${esc(v)}">${esc(labels?.[i] ?? v)}</option>`).join("");
}

const worldLabels: Record<string, string> = {
  model: "model — sample the object model",
  sim: "sim — physics, robot and camera (paced to real time)",
};

function onScenarioChange(): void {
  const s = scenarios.find((x) => x.name === ($("scenario") as HTMLSelectElement).value);
  fillSelect("object", [""].concat(s?.objects ?? []), ["drawn from the seed"].concat(s?.objects ?? []));
  const worlds = s?.worlds ?? ["model"];
  fillSelect("world", worlds, worlds.map((w) => worldLabels[w] ?? w));
}

async function startTask(ev: Event): Promise<void> {
  ev.preventDefault();
  const seedText = ($("seed") as HTMLInputElement).value.trim();
  const object = ($("object") as HTMLSelectElement).value;
  const req: Record<string, unknown> = {
    kind: "recognize",
    scenario: ($("scenario") as HTMLSelectElement).value,
    planner: ($("planner") as HTMLSelectElement).value,
    step_delay_ms: Number(($("delay") as HTMLInputElement).value || 0),
  };
  if (object) req.object = object;
  if (seedText) req.seed = Number(seedText);
  const world = ($("world") as HTMLSelectElement).value;
  if (world) req.world = world;
  $("form-error").textContent = "";
  try {
    const t = await api.startTask(req);
    follow(t.id);
    showTaskStatus(t);
  } catch (e) {
    $("form-error").textContent = e instanceof ApiError ? `${e.problem.detail} (${e.problem.code})` : String(e);
  }
}

async function cancelTask(): Promise<void> {
  if (following === null) return;
  try {
    showTaskStatus(await api.cancelTask(following));
  } catch (e) {
    $("form-error").textContent = e instanceof ApiError ? e.problem.detail : String(e);
  }
}

// ------------------------------------------------------------------ stored trials
const pageTokens: (string | null)[] = [null]; // token of each page shown so far
let pageIndex = 0;
let nextToken: string | null = null;

async function loadTrials(): Promise<void> {
  const q: Record<string, string> = { page_size: "10" };
  const token = pageTokens[pageIndex];
  if (token) q.page_token = token;
  const planner = ($("filter-planner") as HTMLSelectElement).value;
  const status = ($("filter-status") as HTMLSelectElement).value;
  if (planner) q.planner = planner;
  if (status) q.status = status;
  const page = await api.trials(q);
  nextToken = page.next_page_token;
  $("trials-body").innerHTML = page.trials.map(trialRow).join("") || `<tr><td colspan="8">no trials yet</td></tr>`;
  ($("trials-newer") as HTMLButtonElement).disabled = pageIndex === 0;
  ($("trials-older") as HTMLButtonElement).disabled = !nextToken;
  $("trials-page").textContent = `page ${pageIndex + 1}`;
}

function trialRow(t: Trial): string {
  // A recognition trial's result names what was recognised; others (a SEARCHTRACK
  // presentation) are shown as their fields.
  const r = t.result;
  const recognition = recognitionResult(r);
  const outcome = !r
    ? ""
    : recognition
      ? `${esc(recognition.recognized)} ${recognition.correct ? "✓" : "✗"}`
      : esc(Object.entries(r).map(([k, v]) => `${k} ${v}`).join(", "));
  return (
    `<tr class="trial" data-trial="${t.id}"><td>${t.id}</td><td>${esc(t.scenario)}</td><td>${esc(t.planner)}</td>` +
    `<td>${esc(t.root_seed_text ?? String(t.root_seed))}</td><td>${esc(t.status)}${t.status_detail ? ` (${esc(t.status_detail)})` : ""}</td>` +
    `<td>${outcome}</td><td>${recognition ? esc(recognition.truth) : ""}</td><td>${recognition ? recognition.actions : ""}</td></tr>`
  );
}

let exportedTrial = -1; // the stored trial on show, which "Download as MCAP" writes
let storedMessages: TrialMessages | null = null; // its messages on the live channels, once fetched
let storedFrames: CameraMessage[] = []; // a stored sim trial's camera frames, in time order

async function trialMessages(id: number): Promise<TrialMessages> {
  if (!storedMessages || storedMessages.trial_id !== id) storedMessages = await api.messages(id);
  return storedMessages;
}

// The step of a stored trial on show: its row marked, its camera frame (a sim trial's), and the
// ATG panel, when it shows the trial's model, shaded by that step's belief.
let selectedStep: number | null = null;
let storedModelId: number | null = null;
function selectStep(stepIndex: number): void {
  const step = view.steps.find((s) => s.index === stepIndex);
  if (!step) return;
  selectedStep = stepIndex;
  for (const row of document.querySelectorAll("#trace-body tr[data-step]"))
    row.classList.toggle("selected", (row as HTMLElement).dataset.step === String(stepIndex));
  if (storedFrames.length) showStoredFrame(stepIndex);
  if (shownAtg && storedModelId !== null && $("atg").dataset.model === String(storedModelId))
    shadeAtg({
      task_id: 0,
      model: shownAtg.model,
      step: stepIndex,
      aspects: step.belief.aspects,
      action: step.action ?? undefined,
    });
}

// A stored sim trial's camera at a step: the last frame at or before the step's simulated time.
function showStoredFrame(stepIndex: number): void {
  const step = view.steps.find((s) => s.index === stepIndex);
  if (!storedFrames.length || !step) return;
  const t = step.world_time_s ?? Infinity;
  let frame = storedFrames[0];
  for (const f of storedFrames) if (f.sim_time_s <= t + 1e-9) frame = f;
  showCamera(frame);
  $("camera-info").textContent += ` (stored frame at step ${stepIndex})`;
}

async function downloadMcap(): Promise<void> {
  const id = exportedTrial;
  const info = $("trial-mcap-info");
  info.textContent = "writing…";
  try {
    const messages = await trialMessages(id);
    const bytes = await trialToMcap(messages);
    const link = document.createElement("a");
    link.href = URL.createObjectURL(new Blob([bytes as Uint8Array<ArrayBuffer>], { type: "application/octet-stream" }));
    link.download = `aspectlab-trial-${id}.mcap`;
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 60000);
    info.textContent = `${messages.messages.length} messages on ${messages.channels.length} channels, ${(bytes.length / 1e6).toFixed(1)} MB`;
  } catch (e) {
    info.textContent = `could not export: ${e instanceof Error ? e.message : String(e)}`;
  }
}

async function openTrial(id: number, remember = true): Promise<void> {
  const [trial, steps] = await Promise.all([api.trial(id), api.steps(id)]);
  // A link to what is on show (/?trial=ID), and the browser's back and forward between trials.
  if (remember && new URLSearchParams(location.search).get("trial") !== String(id))
    history.pushState({ trial: id }, "", `?trial=${id}`);
  following = -1; // stop following live tasks until the user starts one
  liveBelief = null;
  $("camera-panel").hidden = true; // a stored trial's frames replay in the MCAP export
  exportedTrial = trial.id;
  $("trial-export").hidden = false;
  $("trial-mcap-info").textContent = "";
  $("solver-panel").hidden = true; // nor the solver's bounds
  view = {
    label: `stored trial ${trial.id}: ${trial.scenario}, ${trial.planner}, seed ${trial.root_seed_text ?? trial.root_seed}`,
    maxActions: Number(trial.parameters.max_actions ?? 20),
    steps: steps.steps,
    result: recognitionResult(trial.result),
  };
  renderView();
  storedFrames = [];
  storedModelId = trial.model_id ?? null;
  if (trial.parameters.world === "sim") {
    const messages = await trialMessages(id);
    if (exportedTrial !== id) return; // another trial was opened meanwhile
    storedFrames = messages.messages.filter((m) => m.topic === "/camera").map((m) => m.data as unknown as CameraMessage);
  }
  const last = view.steps[view.steps.length - 1];
  if (last) selectStep(last.index);
}

// ------------------------------------------------------------------ start-up
async function init(): Promise<void> {
  $("task-form").addEventListener("submit", (e) => void startTask(e));
  $("exp-form").addEventListener("submit", (e) => void runExperiment(e));
  $("cancel").addEventListener("click", () => void cancelTask());
  $("trial-mcap").addEventListener("click", () => void downloadMcap());
  // In a stored sim trial, a trace row shows the camera as it was at that step.
  $("trace-body").addEventListener("click", (e) => {
    const row = (e.target as HTMLElement).closest("tr[data-step]") as HTMLElement | null;
    if (row && following === -1) selectStep(Number(row.dataset.step));
  });
  // In a stored trial, the arrow keys step through it.
  document.addEventListener("keydown", (e) => {
    if (following !== -1 || selectedStep === null || (e.key !== "ArrowLeft" && e.key !== "ArrowRight")) return;
    if ((e.target as HTMLElement).closest("input, select, textarea")) return;
    const k = view.steps.findIndex((s) => s.index === selectedStep) + (e.key === "ArrowRight" ? 1 : -1);
    if (k >= 0 && k < view.steps.length) {
      e.preventDefault();
      selectStep(view.steps[k].index);
    }
  });
  window.addEventListener("popstate", () => {
    const trial = Number(new URLSearchParams(location.search).get("trial"));
    if (trial > 0) void openTrial(trial, false);
  });
  $("scenario").addEventListener("change", onScenarioChange);
  $("atg-model").addEventListener("change", () => void onAtgModelChange());
  $("atg-object").addEventListener("change", () => void showAtg());
  $("atg-min").addEventListener("change", () => void showAtg());
  $("trials-older").addEventListener("click", () => {
    if (!nextToken) return;
    pageTokens[++pageIndex] = nextToken;
    void loadTrials();
  });
  $("trials-newer").addEventListener("click", () => {
    if (pageIndex > 0) pageIndex--;
    void loadTrials();
  });
  for (const id of ["filter-planner", "filter-status"])
    $(id).addEventListener("change", () => {
      pageIndex = 0;
      void loadTrials();
    });
  $("trials-body").addEventListener("click", (e) => {
    const row = (e.target as HTMLElement).closest("tr[data-trial]") as HTMLElement | null;
    if (row) void openTrial(Number(row.dataset.trial));
  });

  const [sc, pl] = await Promise.all([api.scenarios(), api.planners()]);
  scenarios = sc.scenarios;
  fillSelect("scenario", scenarios.map((s) => s.name));
  fillSelect("planner", pl.planners.map((p) => p.name), pl.planners.map((p) => `${p.name} — ${p.description}`));
  fillSelect("filter-planner", [""].concat(pl.planners.map((p) => p.name)), ["any planner"].concat(pl.planners.map((p) => p.name)));
  onScenarioChange();
  renderView();
  await Promise.all([loadTrials(), loadModels()]);
  const linked = Number(new URLSearchParams(location.search).get("trial"));
  if (linked > 0) await openTrial(linked, false);
  $("report-details").addEventListener("toggle", () => void loadReport(), { once: true });

  const wsUrl = `${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws`;
  new FoxgloveClient(
    wsUrl,
    ["/task/status", "/belief", "/plan/trace", "/log", "/camera", "/atg"],
    onLive,
    (state) => {
      const el = $("ws-state");
      el.textContent = state;
      el.dataset.state = state.startsWith("connected") ? "connected" : "down";
    },
    (s) => onLive("/log", { level: s.level >= 2 ? "error" : s.level === 1 ? "warning" : "info", message: s.message }),
  ).connect();
}

void init();
