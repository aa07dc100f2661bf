// The REST contract, checked against a real server: every response of every route (and the
// problems it answers with) validates (ajv, JSON Schema 2020-12 as OpenAPI 3.1 uses) against
// what server/openapi.json says for that route and status. A stored sim trial's replayed
// messages (/messages) validate against the schemas their channels advertise, and /camera and
// /scene against the official Foxglove schemas, as the live stream's do.
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import test from "node:test";
import assert from "node:assert/strict";
import Ajv2020 from "ajv/dist/2020.js";
import Ajv from "ajv";
import foxgloveSchemas from "@foxglove/schemas/jsonschema.js";

import { freePort, repo, runLab, startServer } from "./lab_server.mjs";

const spec = JSON.parse(readFileSync(path.join(repo, "server", "openapi.json"), "utf8"));
const ajv = new Ajv2020({ strict: false, allErrors: true });
ajv.addSchema(spec, "openapi.json");

// The schema the spec gives a route's response with this status, its references made absolute.
function responseValidator(route, method, status) {
  const op = spec.paths[route]?.[method.toLowerCase()];
  assert.ok(op, `${method} ${route} is not in the spec`);
  let response = op.responses[String(status)];
  assert.ok(response, `${method} ${route} answered ${status}, which the spec does not list`);
  if (response.$ref) response = spec.components.responses[response.$ref.split("/").pop()];
  const [mediaType, content] = Object.entries(response.content)[0];
  const absolute = JSON.parse(JSON.stringify(content.schema).replaceAll('"#/components/', '"openapi.json#/components/'));
  return { mediaType, validate: ajv.compile(absolute) };
}

let checked = 0;
const covered = new Set();
async function call(base, method, route, url, { body, raw, status } = {}) {
  const sent = raw ?? (body === undefined ? undefined : JSON.stringify(body));
  const res = await fetch(base + url, {
    method,
    headers: sent === undefined ? {} : { "Content-Type": "application/json" },
    body: sent,
  });
  const text = await res.text();
  if (status !== undefined) assert.equal(res.status, status, `${method} ${url}: ${text.slice(0, 300)}`);
  const { mediaType, validate } = responseValidator(route, method, res.status);
  assert.equal(res.headers.get("content-type")?.split(";")[0], mediaType, `${method} ${url}'s media type`);
  const data = JSON.parse(text);
  assert.ok(validate(data), `${method} ${url} -> ${res.status} breaks the spec: ${ajv.errorsText(validate.errors)}`);
  checked++;
  covered.add(`${method} ${route}`);
  return data;
}

async function waitTask(base, id) {
  for (let i = 0; i < 600; i++) {
    const t = await call(base, "GET", "/api/v1/tasks/{id}", `/api/v1/tasks/${id}`);
    if (["SUCCEEDED", "FAILED", "CANCELLED"].includes(t.status)) return t;
    await new Promise((r) => setTimeout(r, 200));
  }
  throw new Error(`task ${id} did not end`);
}

test("every REST response validates against server/openapi.json", { timeout: 300000 }, async () => {
  const dir = mkdtempSync(path.join(os.tmpdir(), "aspectlab-rest-"));
  const port = await freePort();
  const server = await startServer(port, dir);
  const base = `http://127.0.0.1:${port}`;
  try {
    await call(base, "GET", "/healthz", "/healthz", { status: 200 });
    await call(base, "GET", "/api/openapi.json", "/api/openapi.json", { status: 200 });
    const { scenarios } = await call(base, "GET", "/api/v1/scenarios", "/api/v1/scenarios", { status: 200 });
    await call(base, "GET", "/api/v1/planners", "/api/v1/planners", { status: 200 });

    // A model-world task, a sim-world task that stores its frames, and an experiment.
    const model = await call(base, "POST", "/api/v1/tasks", "/api/v1/tasks", {
      body: { kind: "recognize", scenario: "two-boxes", planner: "mi", seed: 3 },
      status: 202,
    });
    const sim = await call(base, "POST", "/api/v1/tasks", "/api/v1/tasks", {
      body: { kind: "recognize", scenario: "two-boxes", world: "sim", seed: 5, frame_rate: 5, real_time_factor: 0 },
      status: 202,
    });
    const exp = await call(base, "POST", "/api/v1/tasks", "/api/v1/tasks", {
      body: { kind: "experiment", name: "box-recognition", planner: "mi", trials: 3 },
      status: 202,
    });
    for (const t of [model, sim, exp]) assert.equal((await waitTask(base, t.id)).status, "SUCCEEDED");
    await call(base, "GET", "/api/v1/tasks", "/api/v1/tasks", { status: 200 });
    await call(base, "POST", "/api/v1/tasks/{id}:cancel", `/api/v1/tasks/${model.id}:cancel`, { status: 409 });

    const page = await call(base, "GET", "/api/v1/trials", "/api/v1/trials?page_size=2", { status: 200 });
    assert.ok(page.next_page_token, "5 trials, pages of 2: another page");
    await call(base, "GET", "/api/v1/trials", `/api/v1/trials?page_size=2&page_token=${page.next_page_token}`, { status: 200 });
    await call(base, "GET", "/api/v1/trials", `/api/v1/trials?page_token=${page.next_page_token}&planner=mi`, { status: 400 });
    const simTrial = (await call(base, "GET", "/api/v1/tasks/{id}", `/api/v1/tasks/${sim.id}`)).trial_id;
    for (const id of [(await call(base, "GET", "/api/v1/tasks/{id}", `/api/v1/tasks/${model.id}`)).trial_id, simTrial]) {
      await call(base, "GET", "/api/v1/trials/{id}", `/api/v1/trials/${id}`, { status: 200 });
      await call(base, "GET", "/api/v1/trials/{id}/steps", `/api/v1/trials/${id}/steps`, { status: 200 });
      await call(base, "GET", "/api/v1/trials/{id}/messages", `/api/v1/trials/${id}/messages`, { status: 200 });
    }
    // The experiment's record, with its findings, and the trials it stored.
    const exps = await call(base, "GET", "/api/v1/experiments", "/api/v1/experiments?name=box-recognition", { status: 200 });
    assert.equal(exps.experiments.length, 1);
    const stored = await call(base, "GET", "/api/v1/experiments/{id}", `/api/v1/experiments/${exps.experiments[0].id}`, { status: 200 });
    assert.equal(stored.trials, 3);
    assert.deepEqual(stored.summary, (await waitTask(base, exp.id)).result, "the stored findings are the task's");
    await call(base, "GET", "/api/v1/experiments/{id}", "/api/v1/experiments/999999", { status: 404 });
    await call(base, "GET", "/api/v1/experiments", "/api/v1/experiments?page_token=x", { status: 400 });

    // A sweep (box-recognition in two shards, two local workers) into the server's own store.
    writeFileSync(path.join(dir, "sweep.json"), JSON.stringify({
      name: "contract",
      experiments: [{ experiment: "box-recognition", shards: 2, parameters: { trials: 4, seed: 1 } }],
    }));
    const swept = runLab(["sweep", path.join(dir, "sweep.json"), "--engine", "local", "--workers", "2",
                          "--db", path.join(dir, "e2e.db"), "--out", path.join(dir, "sweeps")]);
    assert.equal(swept.status, 0, swept.stderr);
    const { sweeps } = await call(base, "GET", "/api/v1/sweeps", "/api/v1/sweeps", { status: 200 });
    assert.equal(sweeps.length, 1);
    assert.equal(sweeps[0].finished, true);
    const sweep = await call(base, "GET", "/api/v1/sweeps/{id}", `/api/v1/sweeps/${sweeps[0].sweep}`, { status: 200 });
    assert.equal(sweep.experiments[0].shards.complete, true);
    assert.equal(sweep.experiments[0].shards.findings.trials, 4);
    const merged = await call(base, "GET", "/api/v1/experiments/{id}", `/api/v1/experiments/${sweep.experiments[0].experiment_id}`, { status: 200 });
    assert.equal(merged.shards.count, 2);
    await call(base, "GET", "/api/v1/sweeps/{id}", "/api/v1/sweeps/999999", { status: 404 });
    await call(base, "GET", "/api/v1/sweeps", "/api/v1/sweeps?limit=0", { status: 400 });
    const { models } = await call(base, "GET", "/api/v1/models", "/api/v1/models", { status: 200 });
    await call(base, "GET", "/api/v1/models/{id}", `/api/v1/models/${models[0].id}`, { status: 200 });
    await call(base, "GET", "/api/v1/models/{id}/atg", `/api/v1/models/${scenarios[0].model_id}/atg`, { status: 200 });

    // Problems, as the spec lists them.
    await call(base, "GET", "/api/v1/trials/{id}", "/api/v1/trials/999999", { status: 404 });
    await call(base, "GET", "/api/v1/trials/{id}/messages", "/api/v1/trials/999999/messages", { status: 404 });
    await call(base, "GET", "/api/v1/models/{id}/atg", `/api/v1/models/${models[0].id}/atg?object=nothing`, { status: 400 });
    await call(base, "POST", "/api/v1/tasks", "/api/v1/tasks", { body: { kind: "recognize", scenario: "none" }, status: 422 });
    await call(base, "POST", "/api/v1/tasks", "/api/v1/tasks", { body: { kind: "recognize", scenario: "two-boxes", extra: 1 }, status: 422 });
    await call(base, "POST", "/api/v1/tasks", "/api/v1/tasks", { raw: '{"kind": "recognize",', status: 400 });

    // Every route of the spec was called.
    const routes = Object.entries(spec.paths).flatMap(([route, ops]) => Object.keys(ops).map((m) => `${m.toUpperCase()} ${route}`));
    assert.deepEqual(routes.filter((r) => !covered.has(r)), [], "routes of the spec no test called");

    // The replayed sim trial: every message against its channel's schema, the frames against
    // the official ones, one /belief per stored step.
    const replay = await (await fetch(`${base}/api/v1/trials/${simTrial}/messages`)).json();
    const steps = (await (await fetch(`${base}/api/v1/trials/${simTrial}/steps`)).json()).steps;
    const plain = new Ajv({ strict: false, allErrors: true });
    const validators = Object.fromEntries(replay.channels.map((c) => [c.topic, plain.compile(c.schema)]));
    const official = { "/camera": plain.compile(foxgloveSchemas.CompressedImage), "/scene": plain.compile(foxgloveSchemas.SceneUpdate) };
    const count = {};
    for (const m of replay.messages) {
      count[m.topic] = (count[m.topic] ?? 0) + 1;
      assert.ok(validators[m.topic](m.data), `${m.topic}: ${plain.errorsText(validators[m.topic].errors)}`);
      if (official[m.topic]) assert.ok(official[m.topic](m.data), `${m.topic} (official): ${plain.errorsText(official[m.topic].errors)}`);
    }
    assert.equal(count["/belief"], steps.length);
    assert.equal(count["/atg"], steps.length);
    assert.ok(count["/camera"] >= steps.length, `${count["/camera"]} frames for ${steps.length} steps`);
    console.log(`# ${checked} responses checked against the spec; sim trial ${simTrial}: ${JSON.stringify(count)}`);
  } finally {
    server.kill("SIGTERM");
    rmSync(dir, { recursive: true, force: true });
  }
});
