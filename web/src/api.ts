// REST calls to /api/v1. Errors arrive as RFC 9457 problem details; ApiError keeps them.
import type { components } from "./api_types.gen";

export type Problem = components["schemas"]["Problem"];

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

// The REST types, generated from server/openapi.json (src/api_types.gen.ts): they cannot drift.
type Schemas = components["schemas"];
export type Scenario = Schemas["ScenarioList"]["scenarios"][number];
export type NamedEntry = Schemas["NamedEntry"];
export type Task = Schemas["Task"];
export type TrialResult = Schemas["RecognitionResult"];
// A trial's result as a recognition or goal episode's, or null for another experiment's (or none yet).
export function recognitionResult(r: Schemas["TrialResult"] | undefined): TrialResult | null {
  return r !== null && r !== undefined && typeof r.recognized === "string" ? (r as TrialResult) : null;
}
export type Trial = Schemas["Trial"];
export type Step = Schemas["Step"];
export type ModelSummary = Schemas["ModelSummary"];
export type TrialMessages = Schemas["TrialMessages"];

export const api = {
  scenarios: () => call<Schemas["ScenarioList"]>("GET", "/api/v1/scenarios"),
  planners: () => call<Schemas["PlannerList"]>("GET", "/api/v1/planners"),
  startTask: (req: Record<string, unknown>) => call<Task>("POST", "/api/v1/tasks", req),
  task: (id: number) => call<Task>("GET", `/api/v1/tasks/${id}`),
  cancelTask: (id: number) => call<Task>("POST", `/api/v1/tasks/${id}:cancel`),
  trials: (query: Record<string, string>) =>
    call<Schemas["TrialPage"]>("GET", `/api/v1/trials?${new URLSearchParams(query)}`),
  trial: (id: number) => call<Trial>("GET", `/api/v1/trials/${id}`),
  models: () => call<Schemas["ModelList"]>("GET", "/api/v1/models"),
  // The model document's shape is aspectlab.model/1's (core/model/model_json.hpp), not the API's.
  model: (id: number) => call<ModelSummary & { model: { objects: { name: string }[] } }>("GET", `/api/v1/models/${id}`),
  atg: (id: number, object: string, minPercent = 5) =>
    call<Schemas["Atg"]>(
      "GET",
      `/api/v1/models/${id}/atg?${new URLSearchParams({ object, min_percent: String(minPercent) })}`,
    ),
  experiments: (query: Record<string, string>) =>
    call<Schemas["ExperimentPage"]>("GET", `/api/v1/experiments?${new URLSearchParams(query)}`),
  sweeps: (limit = 10) => call<Schemas["SweepList"]>("GET", `/api/v1/sweeps?limit=${limit}`),
  sweep: (id: number) => call<Schemas["Sweep"]>("GET", `/api/v1/sweeps/${id}`),
  steps: (id: number) => call<Schemas["StepList"]>("GET", `/api/v1/trials/${id}/steps`),
  messages: (id: number) => call<TrialMessages>("GET", `/api/v1/trials/${id}/messages`),
};
