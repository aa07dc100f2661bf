import { describe, expect, it } from "vitest";
import { decodeMessageData, encodeMessageData, OP_MESSAGE_DATA } from "../src/foxglove";

describe("Foxglove Message Data frames", () => {
  it("lays out opcode, u32 subscription id and u64 time little-endian before the payload", () => {
    const payload = new TextEncoder().encode('{"a":1}');
    const buf = encodeMessageData(0x01020304, 0x0a0b0c0d0e0f1011n, payload);
    const bytes = new Uint8Array(buf);
    expect(bytes[0]).toBe(OP_MESSAGE_DATA);
    expect(Array.from(bytes.slice(1, 5))).toEqual([0x04, 0x03, 0x02, 0x01]);
    expect(Array.from(bytes.slice(5, 13))).toEqual([0x11, 0x10, 0x0f, 0x0e, 0x0d, 0x0c, 0x0b, 0x0a]);
    expect(new TextDecoder().decode(bytes.slice(13))).toBe('{"a":1}');
  });

  it("decodes what it encodes", () => {
    const m = decodeMessageData(encodeMessageData(7, 1234567890123n, new Uint8Array([1, 2, 3])));
    expect(m.subscriptionId).toBe(7);
    expect(m.logTimeNs).toBe(1234567890123n);
    expect(Array.from(m.payload)).toEqual([1, 2, 3]);
  });

  it("refuses a short frame and an unknown opcode", () => {
    expect(() => decodeMessageData(new ArrayBuffer(5))).toThrow(/too short/);
    const bad = new Uint8Array(13);
    bad[0] = 0x02;
    expect(() => decodeMessageData(bad.buffer)).toThrow(/opcode 0x2/);
  });
});
