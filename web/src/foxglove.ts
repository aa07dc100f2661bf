// A minimal Foxglove WebSocket protocol (v1) client: JSON control messages and the binary
// Message Data frame (opcode 0x01, u32 subscription id, u64 log time ns, payload; little-endian).

export const SUBPROTOCOLS = ["foxglove.websocket.v1", "foxglove.sdk.v1"];
export const OP_MESSAGE_DATA = 0x01;

export interface Channel {
  id: number;
  topic: string;
  encoding: string;
  schemaName: string;
  schema: string;
}

export interface MessageData {
  subscriptionId: number;
  logTimeNs: bigint;
  payload: Uint8Array;
}

export function decodeMessageData(buf: ArrayBuffer): MessageData {
  const view = new DataView(buf);
  if (buf.byteLength < 13) throw new Error(`message frame too short: ${buf.byteLength} bytes`);
  const op = view.getUint8(0);
  if (op !== OP_MESSAGE_DATA) throw new Error(`unexpected binary opcode 0x${op.toString(16)}`);
  return {
    subscriptionId: view.getUint32(1, true),
    logTimeNs: view.getBigUint64(5, true),
    payload: new Uint8Array(buf, 13),
  };
}

export function encodeMessageData(subscriptionId: number, logTimeNs: bigint, payload: Uint8Array): ArrayBuffer {
  const out = new ArrayBuffer(13 + payload.byteLength);
  const view = new DataView(out);
  view.setUint8(0, OP_MESSAGE_DATA);
  view.setUint32(1, subscriptionId, true);
  view.setBigUint64(5, logTimeNs, true);
  new Uint8Array(out, 13).set(payload);
  return out;
}

export interface StatusMessage {
  level: number;
  message: string;
}

type Handler = (topic: string, message: unknown) => void;

// Connects, subscribes to every advertised topic in `topics`, and hands each decoded JSON
// message to onMessage. Reconnects with a growing delay if the connection drops.
export class FoxgloveClient {
  private ws?: WebSocket;
  private channels = new Map<number, Channel>();
  private subscriptions = new Map<number, string>(); // subscription id -> topic
  private nextSubscriptionId = 1;
  private retryMs = 500;
  private decoder = new TextDecoder();
  closed = false;

  constructor(
    private url: string,
    private topics: string[],
    private onMessage: Handler,
    private onState: (state: string) => void,
    private onStatus: (s: StatusMessage) => void = () => {},
  ) {}

  connect(): void {
    const ws = new WebSocket(this.url, SUBPROTOCOLS);
    ws.binaryType = "arraybuffer";
    this.ws = ws;
    this.onState("connecting");
    ws.onopen = () => {
      this.retryMs = 500;
      this.onState(`connected (${ws.protocol})`);
    };
    ws.onclose = () => {
      this.channels.clear();
      this.subscriptions.clear();
      if (this.closed) return;
      this.onState("disconnected; retrying");
      setTimeout(() => this.connect(), this.retryMs);
      this.retryMs = Math.min(this.retryMs * 2, 8000);
    };
    ws.onmessage = (ev) => {
      if (typeof ev.data === "string") this.onControl(JSON.parse(ev.data));
      else this.onData(ev.data as ArrayBuffer);
    };
  }

  close(): void {
    this.closed = true;
    this.ws?.close();
  }

  private onControl(msg: { op: string; channels?: Channel[]; level?: number; message?: string }): void {
    if (msg.op === "advertise" && msg.channels) {
      const subs: { id: number; channelId: number }[] = [];
      for (const c of msg.channels) {
        this.channels.set(c.id, c);
        if (this.topics.includes(c.topic)) {
          const id = this.nextSubscriptionId++;
          this.subscriptions.set(id, c.topic);
          subs.push({ id, channelId: c.id });
        }
      }
      if (subs.length) this.ws?.send(JSON.stringify({ op: "subscribe", subscriptions: subs }));
    } else if (msg.op === "status") {
      this.onStatus({ level: msg.level ?? 0, message: msg.message ?? "" });
    }
  }

  private onData(buf: ArrayBuffer): void {
    const m = decodeMessageData(buf);
    const topic = this.subscriptions.get(m.subscriptionId);
    if (!topic) return;
    this.onMessage(topic, JSON.parse(this.decoder.decode(m.payload)));
  }
}
