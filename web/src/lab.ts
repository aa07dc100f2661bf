// The dashboard's state and the actions that change it. Panels read the state and call the
// actions; none of them reaches into another's DOM. The live feed (the Foxglove channels) and
// the stored trials (REST) both end in the same episode: its steps, the step on show, and the
// camera frame, scene and ATG shading of that step.
import { api, recognitionResult, type Scenario, type NamedEntry, type Step, type Task, type Trial, type TrialResult } from "./api";
import type { AtgMessage, BeliefMessage, CameraMessage, LiveMessage, LogMessage, SceneMessage } from "./channels";
import type { SolverBounds } from "./charts";
import { Store } from "./store";
import { formatUrlState, parseUrlState, type UrlState } from "./url_state";

export type Page = UrlState["page"];

export interface Episode {
  label: string;
  maxActions: number;
  steps: Step[];
  result: TrialResult | null;
  // A live task's (its id), or a stored trial's (the trial, and its sim frames in time order).
  live: number | null;
  trial: Trial | null;
  frames: CameraMessage[];
  scenes: { time_s: number; scene: SceneMessage }[];
}

export interface LabState {
  page: Page;
  connection: { text: string; connected: boolean };
  scenarios: Scenario[];
  planners: NamedEntry[];
  episode: Episode;
  // The step on show in a stored trial (null: the newest, as live).
  selected: number | null;
  playing: boolean;
  liveBelief: BeliefMessage | null;
  camera: { frame: CameraMessage; note: string } | null;
  scene: SceneMessage | null;
  solver: SolverBounds[] | null;
  task: Task | null; // the followed task's last status
  atg: AtgMessage | null; // the shading for the ATG panel: a live task's /atg or a stored step's
  log: LogMessage[];
  experimentTask: Task | null;
  // Every distinct progress event the experiment task reported, in order: its live curves.
  experimentProgress: Record<string, unknown>[];
  tasks: Record<number, Task>; // the last status of every recent task, whoever started it
  inspected: number | null; // the model version the model inspector shows
  trialsChanged: number; // bumped when stored trials (and the models they ran on) may have changed
}

const noEpisode: Episode = {
  label: "no task yet",
  maxActions: 20,
  steps: [],
  result: null,
  live: null,
  trial: null,
  frames: [],
  scenes: [],
};

// The last frame at or before a time (the first frame when every frame is later).
export function frameAt<T>(items: T[], time: (x: T) => number, t: number): T | undefined {
  let found = items[0];
  for (const x of items) if (time(x) <= t + 1e-9) found = x;
  return found;
}

// A task's status repeats its last progress event: a new one is one that differs from the last.
export function appendProgress(seen: Record<string, unknown>[], p: unknown): Record<string, unknown>[] {
  if (!p || typeof p !== "object" || !Object.keys(p).length) return seen;
  const last = seen[seen.length - 1];
  return last && JSON.stringify(last) === JSON.stringify(p) ? seen : [...seen, p as Record<string, unknown>];
}

// Maps by task id keep only the newest few tasks (a Map iterates in insertion order).
function keepNewest<V>(byTask: Map<number, V>, n = 5): void {
  for (const old of [...byTask.keys()].slice(0, -n)) byTask.delete(old);
}

export class Lab {
  readonly store: Store<LabState>;
  // Trace steps and solver bounds of recent live tasks, kept whether or not one is followed: a
  // task's first steps can arrive before the POST that started it has answered.
  private liveTasks = new Map<number, { trial: number; steps: Step[]; result: TrialResult | null }>();
  private solverRuns = new Map<number, SolverBounds[]>();
  private following: number | null = null; // null: follow whatever runs; -1: a stored trial is on show
  private playTimer: ReturnType<typeof setInterval> | null = null;

  constructor() {
    const url = parseUrlState(location.search, location.hash);
    this.store = new Store<LabState>({
      page: url.page,
      connection: { text: "not connected", connected: false },
      scenarios: [],
      planners: [],
      episode: noEpisode,
      selected: null,
      playing: false,
      liveBelief: null,
      camera: null,
      scene: null,
      solver: null,
      task: null,
      atg: null,
      log: [],
      experimentTask: null,
      experimentProgress: [],
      tasks: {},
      inspected: null,
      trialsChanged: 0,
    });
  }

  get state(): LabState {
    return this.store.get();
  }

  async start(): Promise<void> {
    const [sc, pl] = await Promise.all([api.scenarios(), api.planners()]);
    this.store.set({ scenarios: sc.scenarios, planners: pl.planners });
    window.addEventListener("popstate", () => void this.followUrl());
    window.addEventListener("hashchange", () => this.store.set({ page: parseUrlState(location.search, location.hash).page }));
    await this.followUrl();
  }

  // ---------------------------------------------------------------- pages and addresses
  inspectModel(id: number): void {
    this.store.set({ inspected: id });
    this.showPage("models");
  }

  showPage(page: Page): void {
    this.store.set({ page });
    this.remember();
  }

  private async followUrl(): Promise<void> {
    const url = parseUrlState(location.search, location.hash);
    this.store.set({ page: url.page });
    if (url.trial !== null && url.trial !== this.state.episode.trial?.id) await this.openTrial(url.trial, url.step, false);
    else if (url.trial !== null && url.step !== null) this.selectStep(url.step, false);
  }

  // The address of what is on show, as a new history entry when it names another trial.
  private remember(replace = false): void {
    const s = this.state;
    const url = formatUrlState(
      { trial: s.episode.trial?.id ?? null, step: s.episode.trial ? s.selected : null, page: s.page },
      location.pathname,
    );
    if (url === `${location.search || location.pathname}${location.hash}`) return;
    const sameTrial = parseUrlState(location.search).trial === (s.episode.trial?.id ?? null);
    if (replace || sameTrial) history.replaceState(null, "", url);
    else history.pushState(null, "", url);
  }

  // ---------------------------------------------------------------- the live feed
  onLive(m: LiveMessage): void {
    switch (m.topic) {
      case "/task/status": {
        const t = m.message;
        this.store.set((s) => {
          const tasks = { ...s.tasks, [t.id]: t };
          for (const id of Object.keys(tasks).map(Number).sort((a, b) => a - b).slice(0, -30)) delete tasks[id];
          return { tasks };
        });
        if (t.id === this.state.experimentTask?.id) {
          this.store.set((s) => ({ experimentTask: t, experimentProgress: appendProgress(s.experimentProgress, t.progress) }));
        } else {
          this.recordSolverBounds(t);
          if (this.following === t.id) this.store.set({ task: t, solver: this.solverRuns.get(t.id) ?? null });
        }
        if (["SUCCEEDED", "FAILED", "CANCELLED"].includes(t.status))
          this.store.set((s) => ({ trialsChanged: s.trialsChanged + 1 }));
        return;
      }
      case "/belief":
        if (m.message.task_id === this.following) this.store.set({ liveBelief: m.message });
        return;
      case "/camera":
        if (m.message.task_id === this.following) this.store.set({ camera: { frame: m.message, note: "" } });
        return;
      case "/scene":
        if (m.message.task_id === this.following) this.store.set({ scene: m.message });
        return;
      case "/atg": {
        if (m.message.task_id !== this.following) return;
        const before = this.state.atg;
        const from = before && before.task_id === m.message.task_id && before.step === m.message.step - 1 ? before.aspects : undefined;
        this.store.set({ atg: { ...m.message, ...(from ? { from } : {}) } });
        return;
      }
      case "/plan/trace": {
        const msg = m.message;
        let t = this.liveTasks.get(msg.task_id);
        if (!t) {
          t = { trial: msg.trial_id, steps: [], result: null };
          this.liveTasks.set(msg.task_id, t);
          keepNewest(this.liveTasks);
        }
        if (msg.step) t.steps = t.steps.filter((s) => s.index < msg.step!.index).concat([msg.step]);
        if (msg.result) t.result = msg.result;
        if (this.following === null) this.following = msg.task_id; // watch whatever runs until the user starts one
        if (msg.task_id === this.following) this.follow(msg.task_id);
        return;
      }
      case "/log":
        this.store.set((s) => ({ log: [m.message, ...s.log].slice(0, 50) }));
        return;
    }
  }

  setConnection(text: string): void {
    this.store.set({ connection: { text, connected: text.startsWith("connected") } });
  }

  private recordSolverBounds(t: Task): void {
    const s = t.progress.solver;
    if (!s) return;
    let run = this.solverRuns.get(t.id);
    if (!run) {
      run = [];
      this.solverRuns.set(t.id, run);
      keepNewest(this.solverRuns);
    }
    const last = run[run.length - 1];
    if (!last || s.time_s > last.time_s) run.push({ time_s: s.time_s, lower: s.lower, upper: s.upper });
  }

  follow(taskId: number): void {
    const fresh = this.following !== taskId;
    this.following = taskId;
    this.stopPlaying();
    const t = this.liveTasks.get(taskId);
    const s = this.state;
    this.store.set({
      episode: {
        ...noEpisode,
        label: t ? `live: task ${taskId}, trial ${t.trial}` : `live: task ${taskId}`,
        maxActions: s.episode.maxActions,
        steps: t ? [...t.steps] : [],
        result: t?.result ?? null,
        live: taskId,
      },
      selected: null,
      solver: this.solverRuns.get(taskId) ?? null,
      ...(fresh ? { liveBelief: null, camera: null, scene: null, atg: null, task: null } : {}),
    });
    if (fresh && s.episode.trial) this.remember();
  }

  async startTask(req: Record<string, unknown>): Promise<Task> {
    const t = await api.startTask(req);
    this.follow(t.id);
    this.store.set({ task: t });
    return t;
  }

  async cancelTask(): Promise<Task | null> {
    if (this.following === null || this.following < 0) return null;
    const t = await api.cancelTask(this.following);
    this.store.set({ task: t });
    return t;
  }

  async startExperiment(req: Record<string, unknown>): Promise<Task> {
    const t = await api.startTask({ kind: "experiment", ...req });
    this.store.set({ experimentTask: t, experimentProgress: [] });
    return t;
  }

  // ---------------------------------------------------------------- stored trials
  async openTrial(id: number, step: number | null = null, remember = true): Promise<void> {
    const [trial, steps] = await Promise.all([api.trial(id), api.steps(id)]);
    this.following = -1; // stop following live tasks until the user starts one
    this.stopPlaying();
    const episode: Episode = {
      ...noEpisode,
      label: `stored trial ${trial.id}: ${trial.scenario}, ${trial.planner}, seed ${trial.root_seed_text ?? trial.root_seed}`,
      maxActions: Number(trial.parameters.max_actions ?? 20),
      steps: steps.steps,
      result: recognitionResult(trial.result),
      trial,
    };
    this.store.set({ episode, liveBelief: null, camera: null, scene: null, solver: null, task: null, atg: null });
    if (trial.parameters.world === "sim") {
      const messages = await api.messages(id);
      if (this.state.episode.trial?.id !== id) return; // another trial was opened meanwhile
      const frames: CameraMessage[] = [];
      const scenes: Episode["scenes"] = [];
      for (const m of messages.messages) {
        if (m.topic === "/camera") frames.push(m.data as unknown as CameraMessage);
        else if (m.topic === "/scene") scenes.push({ time_s: m.time_ns / 1e9, scene: m.data as unknown as SceneMessage });
      }
      this.store.set({ episode: { ...this.state.episode, frames, scenes } });
    }
    const last = episode.steps[episode.steps.length - 1];
    const wanted = step !== null && episode.steps.some((s) => s.index === step) ? step : last?.index;
    if (wanted !== undefined) this.selectStep(wanted, false);
    if (remember) this.remember();
    else this.remember(true);
  }

  // The step of a stored trial on show: every panel follows it (trace row, belief, camera,
  // scene, ATG shading).
  selectStep(index: number, remember = true): void {
    const e = this.state.episode;
    const k = e.steps.findIndex((s) => s.index === index);
    const step = e.steps[k];
    if (!step || !e.trial) return;
    const before = e.steps[k - 1];
    const t = step.world_time_s ?? Infinity;
    const frame = e.frames.length ? frameAt(e.frames, (f) => f.sim_time_s, t) : undefined;
    const scene = e.scenes.length ? frameAt(e.scenes, (s) => s.time_s, t) : undefined;
    this.store.set({
      selected: index,
      camera: frame ? { frame, note: ` (stored frame at step ${index})` } : null,
      scene: scene?.scene ?? null,
      atg: {
        task_id: 0,
        model: "",
        step: index,
        aspects: step.belief.aspects,
        ...(step.predicted_aspects && step.action ? { expected: step.predicted_aspects, action: step.action } : {}),
        ...(before ? { from: before.belief.aspects } : {}),
      },
    });
    if (remember) this.remember();
  }

  // One step back or on (within the stored trial); false at either end.
  stepBy(delta: number): boolean {
    const { episode: e, selected } = this.state;
    const k = e.steps.findIndex((s) => s.index === selected) + delta;
    if (!e.trial || k < 0 || k >= e.steps.length) return false;
    this.selectStep(e.steps[k].index);
    return true;
  }

  // Replays the stored trial from the step on show (from the start when at the end).
  togglePlay(intervalMs = 700): void {
    if (this.playTimer) return this.stopPlaying();
    const { episode: e, selected } = this.state;
    if (!e.trial || !e.steps.length) return;
    if (selected === e.steps[e.steps.length - 1].index) this.selectStep(e.steps[0].index);
    this.store.set({ playing: true });
    this.playTimer = setInterval(() => {
      if (!this.stepBy(1)) this.stopPlaying();
    }, intervalMs);
  }

  private stopPlaying(): void {
    if (this.playTimer) clearInterval(this.playTimer);
    this.playTimer = null;
    if (this.state.playing) this.store.set({ playing: false });
  }

  // The belief on show: the selected step's, or the newest (live /belief when it is ahead).
  shownStep(): Step | undefined {
    const { episode: e, selected } = this.state;
    return selected !== null ? e.steps.find((s) => s.index === selected) : e.steps[e.steps.length - 1];
  }
  shownBelief(): { objects: Record<string, number>; aspects: Record<string, number> } | undefined {
    const s = this.state;
    const step = this.shownStep();
    if (s.selected === null && s.liveBelief && (!step || s.liveBelief.step >= step.index)) return s.liveBelief;
    return step?.belief;
  }
}
