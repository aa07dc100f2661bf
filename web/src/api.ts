// REST calls to /api/v1. Errors arrive as RFC 9457 problem details; ApiError keeps them.
import type { Atg } from "./atg";

export interface Problem {
  status: number;
  title: string;
  detail: string;
  code: string;
  pointer?: string;
}

export class ApiError extends Error {
  constructor(public problem: Problem) {
    super(`${problem.title}: ${problem.detail}`);
  }
}

async function call<T>(method: string, path: string, body?: unknown): Promise<T> {
  const res = await fetch(path, {
    method,
    headers: body === undefined ? {} : { "Content-Type": "application/json" },
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const text = await res.text();
  const data = text ? JSON.parse(text) : {};
  if (!res.ok) throw new ApiError(data as Problem);
  return data as T;
}

export interface Scenario {
  name: string;
  description: string;
  model_id: number;
  objects: string[];
  actions: { name: string; kind: string }[];
  worlds: string[];
}
export interface NamedEntry {
  name: string;
  description: string;
}
export interface Task {
  id: number;
  status: "QUEUED" | "RUNNING" | "SUCCEEDED" | "FAILED" | "CANCELLED";
  trial_id: number | null;
  request: Record<string, unknown>;
  progress: {
    step?: number;
    max_actions?: number;
    phase?: string;
    solver?: { time_s: number; lower: number; upper: number; alpha_vectors: number };
  };
  error: Problem | null;
}
export interface TrialResult {
  truth: string;
  recognized: string;
  confidence: number;
  correct: boolean;
  actions: number;
  stop_reason: string;
}
export interface Trial {
  id: number;
  scenario: string;
  planner: string;
  root_seed: number;
  root_seed_text?: string; // exact: a 64-bit seed does not fit a JS number
  status: string;
  status_detail: string | null;
  started_at: string;
  ended_at: string | null;
  result: TrialResult | null;
  steps: number;
  parameters: Record<string, unknown>;
}
export interface Step {
  index: number;
  action: string | null;
  scores: Record<string, number | null>;
  observation: Record<string, "+" | "-">;
  observation_explained: boolean;
  belief: { objects: Record<string, number>; aspects: Record<string, number> };
  entropy: { object_bits: number; state_bits: number };
  true_aspect: string;
  measured_xy?: [number, number]; // where the sim world's perception put the object (m)
  pose?: { mean_xy: [number, number]; sd_xy: [number, number] }; // the particle filter's estimate
}

export interface ModelSummary {
  id: number;
  name: string;
  version: number;
  source: string;
}

export const api = {
  scenarios: () => call<{ scenarios: Scenario[] }>("GET", "/api/v1/scenarios"),
  planners: () => call<{ planners: NamedEntry[]; filters: NamedEntry[] }>("GET", "/api/v1/planners"),
  startTask: (req: Record<string, unknown>) => call<Task>("POST", "/api/v1/tasks", req),
  task: (id: number) => call<Task>("GET", `/api/v1/tasks/${id}`),
  cancelTask: (id: number) => call<Task>("POST", `/api/v1/tasks/${id}:cancel`),
  trials: (query: Record<string, string>) =>
    call<{ trials: Trial[]; next_page_token: string | null }>("GET", `/api/v1/trials?${new URLSearchParams(query)}`),
  trial: (id: number) => call<Trial>("GET", `/api/v1/trials/${id}`),
  models: () => call<{ models: ModelSummary[] }>("GET", "/api/v1/models"),
  model: (id: number) => call<ModelSummary & { model: { objects: { name: string }[] } }>("GET", `/api/v1/models/${id}`),
  atg: (id: number, object: string) => call<Atg>("GET", `/api/v1/models/${id}/atg?${new URLSearchParams({ object })}`),
  steps: (id: number) => call<{ trial_id: number; steps: Step[] }>("GET", `/api/v1/trials/${id}/steps`),
};
