// Conformance with the tools robotics people use: the official Foxglove WebSocket client
// (@foxglove/ws-protocol) against a real server. Every advertised schema keeps to what
// Foxglove Studio's and Lichtblick's schema parsers take; every message validates (ajv) against
// its channel's schema, and /camera and /scene against the official schemas (@foxglove/schemas);
// a client that reads loses no /belief or /plan/trace step; unsubscribing stops delivery; a bad
// client message gets a status and leaves the connection open.
import { mkdtempSync, rmSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import test from "node:test";
import assert from "node:assert/strict";
import wsProtocol from "@foxglove/ws-protocol";
import foxgloveSchemas from "@foxglove/schemas/jsonschema.js";
import Ajv from "ajv";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol; // a CommonJS package

import { freePort, startServer } from "./lab_server.mjs";

// The JSON Schema subset those parsers take, as rules: every property has one `type` (a
// string, not a list: nullable fields are left out instead), arrays say their `items`, and an
// enum says its `type`. Returns what breaks them, by path.
function schemaProblems(schema, where = "") {
  const problems = [];
  if (typeof schema.type !== "string") problems.push(`${where || "/"}: type must be one string`);
  if (schema.enum && typeof schema.type !== "string") problems.push(`${where}: an enum needs its type`);
  if (schema.type === "array") {
    if (!schema.items) problems.push(`${where}: an array needs items`);
    else problems.push(...schemaProblems(schema.items, `${where}[]`));
  }
  for (const [name, sub] of Object.entries(schema.properties ?? {})) problems.push(...schemaProblems(sub, `${where}/${name}`));
  if (typeof schema.additionalProperties === "object")
    problems.push(...schemaProblems(schema.additionalProperties, `${where}/*`));
  return problems;
}

const ajv = new Ajv({ strict: false, allErrors: true });
const { CompressedImage, SceneUpdate } = foxgloveSchemas;
const official = { "/camera": ajv.compile(CompressedImage), "/scene": ajv.compile(SceneUpdate) };

function waitFor(predicate, what, ms = 60000) {
  return new Promise((resolve, reject) => {
    const started = Date.now();
    const tick = () => {
      if (predicate()) return resolve();
      if (Date.now() - started > ms) return reject(new Error(`timed out waiting for ${what}`));
      setTimeout(tick, 20);
    };
    tick();
  });
}

test("the official Foxglove client reads every channel, and every message follows its schema", async () => {
  const dir = mkdtempSync(path.join(os.tmpdir(), "aspectlab-foxglove-"));
  const port = await freePort();
  const server = await startServer(port, dir);
  const base = `http://127.0.0.1:${port}`;
  const post = async (body) => {
    const r = await fetch(`${base}/api/v1/tasks`, {
      method: "POST",
      headers: { "Content-Type": "application/json" },
      body: JSON.stringify(body),
    });
    const text = await r.text();
    assert.equal(r.status, 202, text);
    return JSON.parse(text).id;
  };
  const ws = new WebSocket(`ws://127.0.0.1:${port}/ws`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  try {
    const channels = new Map(); // id -> channel
    const validators = new Map(); // channel id -> ajv validator of its advertised schema
    const bySubscription = new Map(); // subscription id -> topic
    const received = []; // { topic, payload }
    const statuses = [];
    let serverInfo;
    client.on("serverInfo", (info) => (serverInfo = info));
    client.on("status", (s) => statuses.push(s));
    client.on("advertise", (list) => {
      for (const c of list) {
        channels.set(c.id, c);
        assert.equal(c.encoding, "json", c.topic);
        const schema = JSON.parse(c.schema);
        assert.deepEqual(schemaProblems(schema), [], `${c.topic}'s schema breaks the parsers' rules`);
        validators.set(c.id, ajv.compile(schema));
      }
    });
    client.on("message", ({ subscriptionId, data }) => {
      const topic = bySubscription.get(subscriptionId);
      const payload = JSON.parse(new TextDecoder().decode(data));
      received.push({ topic, payload });
    });
    await waitFor(() => channels.size >= 7, "the advertised channels", 10000);
    assert.ok(serverInfo && serverInfo.name === "aspectlab");
    const topics = [...channels.values()].map((c) => c.topic).sort();
    assert.deepEqual(topics, ["/atg", "/belief", "/camera", "/log", "/plan/trace", "/scene", "/task/status"]);
    assert.equal(channels.get([...channels.keys()].find((id) => channels.get(id).topic === "/camera")).schemaName,
      "foxglove.CompressedImage");
    const subscriptions = [];
    for (const c of channels.values()) {
      const sub = client.subscribe(c.id);
      bySubscription.set(sub, c.topic);
      subscriptions.push(sub);
    }

    const ended = (id) => received.some((m) => m.topic === "/task/status" && m.payload.id === id &&
      ["SUCCEEDED", "FAILED", "CANCELLED"].includes(m.payload.status));
    // A model-world task at full speed, then a sim-world task with camera frames and the scene.
    const model = await post({ kind: "recognize", scenario: "two-boxes", seed: 7, step_delay_ms: 0 });
    await waitFor(() => ended(model), "the model-world task");
    const sim = await post({ kind: "recognize", scenario: "two-boxes", world: "sim", seed: 3, real_time_factor: 0,
      frame_rate: 5 });
    await waitFor(() => ended(sim), "the sim-world task", 120000);

    // Every message follows its channel's schema; /camera and /scene the official ones too.
    const topicId = new Map([...channels.values()].map((c) => [c.topic, c.id]));
    for (const { topic, payload } of received) {
      const validate = validators.get(topicId.get(topic));
      assert.ok(validate(payload), `${topic}: ${ajv.errorsText(validate.errors)}`);
      if (official[topic]) assert.ok(official[topic](payload), `${topic} (official): ${ajv.errorsText(official[topic].errors)}`);
    }
    assert.ok(received.some((m) => m.topic === "/camera"), "no camera frame arrived");
    assert.ok(received.some((m) => m.topic === "/scene"), "no scene arrived");
    // Frames name their task, so a latched one can be told apart.
    for (const topic of ["/camera", "/scene"])
      assert.ok(received.filter((m) => m.topic === topic).every((m) => m.payload.task_id === sim), topic);

    // A client that keeps up loses no step: one /belief and one /plan/trace step per stored step.
    for (const task of [model, sim]) {
      const t = await (await fetch(`${base}/api/v1/tasks/${task}`)).json();
      assert.equal(t.status, "SUCCEEDED", JSON.stringify(t));
      const trial = await (await fetch(`${base}/api/v1/trials/${t.trial_id}`)).json();
      const beliefSteps = received.filter((m) => m.topic === "/belief" && m.payload.task_id === task)
        .map((m) => m.payload.step);
      const traceSteps = received.filter((m) => m.topic === "/plan/trace" && m.payload.task_id === task && m.payload.step)
        .map((m) => m.payload.step.index);
      const all = [...Array(trial.steps).keys()];
      assert.deepEqual(beliefSteps, all, `task ${task}: /belief steps`);
      assert.deepEqual(traceSteps, all, `task ${task}: /plan/trace steps`);
      // The ATG and where the belief is on it, each step: one graph per object, the aspects'
      // mass, and after an action the aspects it was expected to lead to.
      const atg = received.filter((m) => m.topic === "/atg" && m.payload.task_id === task).map((m) => m.payload);
      assert.deepEqual(atg.map((m) => m.step), all, `task ${task}: /atg steps`);
      const sum = (o) => Object.values(o).reduce((a, b) => a + b, 0);
      for (const m of atg) {
        assert.equal(m.graphs.length, 2, "one graph per box");
        assert.ok(Math.abs(sum(m.aspects) - 1) < 1e-6, `step ${m.step}: aspect mass ${sum(m.aspects)}`);
        if (m.step > 0) {
          assert.equal(typeof m.action, "string");
          assert.ok(Math.abs(sum(m.expected) - 1) < 1e-6, `step ${m.step}: expected mass ${sum(m.expected)}`);
        }
      }
    }

    // Unsubscribed, nothing more comes.
    for (const sub of subscriptions) client.unsubscribe(sub);
    await new Promise((r) => setTimeout(r, 300)); // what was in flight lands
    const before = received.length;
    const after = await post({ kind: "recognize", scenario: "two-boxes", seed: 8, step_delay_ms: 0 });
    for (let i = 0; i < 200; ++i) {
      const t = await (await fetch(`${base}/api/v1/tasks/${after}`)).json();
      if (t.status === "SUCCEEDED") break;
      await new Promise((r) => setTimeout(r, 20));
    }
    await new Promise((r) => setTimeout(r, 300));
    assert.equal(received.length, before, "messages arrived after unsubscribing");

    // A bad client message: an error status, and the connection still serves.
    const statusesBefore = statuses.length;
    ws.send("{not json");
    await waitFor(() => statuses.length > statusesBefore, "a status for the bad message", 5000);
    assert.equal(statuses.at(-1).level, 2, JSON.stringify(statuses.at(-1))); // error
    const statusChannel = topicId.get("/task/status");
    const again = client.subscribe(statusChannel);
    bySubscription.set(again, "/task/status");
    await waitFor(() => received.length > before, "the latched /task/status after subscribing again", 5000);
  } finally {
    client.close();
    server.kill("SIGTERM");
    rmSync(dir, { recursive: true, force: true });
  }
});
