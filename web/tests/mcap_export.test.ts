import { McapIndexedReader, TempBuffer } from "@mcap/core";
import { describe, expect, it } from "vitest";
import { trialToMcap, type TrialMessages } from "../src/mcap_export";

const belief = { type: "object", properties: { step: { type: "integer" } } };
const trial: TrialMessages = {
  trial_id: 7,
  channels: [
    { topic: "/belief", schema_name: "aspectlab.Belief", schema_encoding: "jsonschema", schema: belief, message_encoding: "json" },
    { topic: "/camera", schema_name: "foxglove.CompressedImage", schema_encoding: "jsonschema", schema: { type: "object" }, message_encoding: "json" },
  ],
  messages: [
    { topic: "/belief", time_ns: 0, data: { step: 0 } },
    { topic: "/camera", time_ns: 500_000_000, data: { format: "jpeg", data: "/9j/" } },
    { topic: "/belief", time_ns: 1_000_000_000, data: { step: 1 } },
  ],
};

describe("a stored trial as MCAP", () => {
  it("reads back with its channels, schemas, metadata and every message in time order", async () => {
    const bytes = await trialToMcap(trial, { scenario: "two-boxes" });
    const reader = await McapIndexedReader.Initialize({ readable: new TempBuffer(bytes) });
    const topics = [...reader.channelsById.values()].map((c) => c.topic).sort();
    expect(topics).toEqual(["/belief", "/camera"]);
    const beliefChannel = [...reader.channelsById.values()].find((c) => c.topic === "/belief")!;
    const schema = reader.schemasById.get(beliefChannel.schemaId)!;
    expect(schema.name).toBe("aspectlab.Belief");
    expect(schema.encoding).toBe("jsonschema");
    expect(JSON.parse(new TextDecoder().decode(schema.data))).toEqual(belief);
    const read = [];
    for await (const m of reader.readMessages()) read.push({ t: m.logTime, data: JSON.parse(new TextDecoder().decode(m.data)) });
    expect(read.map((m) => m.t)).toEqual([0n, 500_000_000n, 1_000_000_000n]);
    expect(read[2].data).toEqual({ step: 1 });
    expect(reader.statistics?.messageCount).toBe(3n);
    const meta = [];
    for await (const m of reader.readMetadata({ name: "aspectlab.trial" })) meta.push(Object.fromEntries(m.metadata));
    expect(meta).toEqual([{ trial_id: "7", scenario: "two-boxes" }]);
  });

  it("refuses a message on a channel the trial does not list", async () => {
    await expect(trialToMcap({ ...trial, messages: [{ topic: "/scene", time_ns: 0, data: {} }] })).rejects.toThrow(/\/scene/);
  });
});
