// A stored trial as an MCAP file (@mcap/core), for Foxglove and Lichtblick to open and scrub:
// the channels and JSON schemas of the live stream, one message per stored step per channel and
// the stored camera frames, stamped with the world's clock (GET /api/v1/trials/{id}/messages).
import { McapWriter, TempBuffer } from "@mcap/core";
import type { components } from "./api_types.gen";

export type TrialMessages = components["schemas"]["TrialMessages"];

export async function trialToMcap(trial: TrialMessages, about: Record<string, string> = {}): Promise<Uint8Array> {
  const out = new TempBuffer();
  const writer = new McapWriter({ writable: out, useStatistics: true, useChunks: true, useSummaryOffsets: true });
  const text = new TextEncoder();
  await writer.start({ profile: "", library: "aspectlab dashboard (@mcap/core)" });
  const channelOf = new Map<string, number>();
  for (const c of trial.channels) {
    const schemaId = await writer.registerSchema({
      name: c.schema_name,
      encoding: c.schema_encoding,
      data: text.encode(JSON.stringify(c.schema)),
    });
    channelOf.set(
      c.topic,
      await writer.registerChannel({ schemaId, topic: c.topic, messageEncoding: c.message_encoding, metadata: new Map() }),
    );
  }
  const sequence = new Map<number, number>();
  for (const m of trial.messages) {
    const channelId = channelOf.get(m.topic);
    if (channelId === undefined) throw new Error(`message on ${m.topic}, which the trial's channels do not list`);
    const n = sequence.get(channelId) ?? 0;
    sequence.set(channelId, n + 1);
    const time = BigInt(m.time_ns);
    await writer.addMessage({ channelId, sequence: n, logTime: time, publishTime: time, data: text.encode(JSON.stringify(m.data)) });
  }
  await writer.addMetadata({ name: "aspectlab.trial", metadata: new Map(Object.entries({ trial_id: String(trial.trial_id), ...about })) });
  await writer.end();
  return out.get();
}
