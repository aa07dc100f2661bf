#!/usr/bin/env python3
"""N WebSocket clients that subscribe to every channel and never read, while sim tasks stream
camera frames; prints a markdown table of the server's resident memory before, during and after.
Usage: ws_flood.py PORT CLIENTS SERVER_PID   (bench/run_http_bench.sh runs it)"""
import base64
import json
import os
import socket
import struct
import sys
import time
import urllib.request

port, clients, pid = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
base = f"http://127.0.0.1:{port}"


def rss_mb():
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return 0.0


def masked_text(payload: bytes) -> bytes:
    key = os.urandom(4)
    n = len(payload)
    head = bytes([0x81])
    head += bytes([0x80 | n]) if n < 126 else bytes([0x80 | 126]) + struct.pack(">H", n)
    return head + key + bytes(b ^ key[i % 4] for i, b in enumerate(payload))


def connect():
    s = socket.create_connection(("127.0.0.1", port))
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)  # a slow reader: a small window
    key = base64.b64encode(os.urandom(16)).decode()
    s.sendall((f"GET /ws HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\n"
               f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n"
               "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n").encode())
    got = b""
    while b"\r\n\r\n" not in got:
        chunk = s.recv(1)
        if not chunk:
            raise RuntimeError("closed during the handshake")
        got += chunk
    if b" 101 " not in got.split(b"\r\n")[0]:
        raise RuntimeError(got.decode(errors="replace"))
    subs = [{"id": i, "channelId": i} for i in range(1, 8)]  # every channel
    s.sendall(masked_text(json.dumps({"op": "subscribe", "subscriptions": subs}).encode()))
    return s


def post(path, body):
    req = urllib.request.Request(base + path, data=json.dumps(body).encode(),
                                 headers={"Content-Type": "application/json"}, method="POST")
    return json.load(urllib.request.urlopen(req))


def status(task_id):
    return json.load(urllib.request.urlopen(f"{base}/api/v1/tasks/{task_id}"))["status"]


def peak_while(task_ids):
    peak = rss_mb()
    while any(status(t) in ("QUEUED", "RUNNING") for t in task_ids):
        peak = max(peak, rss_mb())
        time.sleep(0.2)
    return peak


task = {"kind": "recognize", "scenario": "two-boxes", "world": "sim", "seed": 3,
        "real_time_factor": 0, "frame_rate": 30, "max_actions": 12}
# The same two tasks first with no client, so that the baseline holds what running them leaves
# (scene caches, each worker's simulation, allocator arenas): what stays after the clients leave
# beyond it is theirs.
alone = peak_while([post("/api/v1/tasks", dict(task, seed=s))["id"] for s in (4, 5)])
time.sleep(3)
baseline = rss_mb()

socks = [connect() for _ in range(clients)]
time.sleep(1)
connected = rss_mb()
peak = peak_while([post("/api/v1/tasks", dict(task, seed=s))["id"] for s in (4, 5)])
for s in socks:
    s.close()
after = None
for _ in range(50):  # up to 10 s for the server to notice and let go
    time.sleep(0.2)
    after = rss_mb()
    if after <= baseline * 1.2:
        break

alive = 0
try:
    urllib.request.urlopen(base + "/healthz", timeout=2)
    alive = 1
except Exception:
    pass
print("| measure | server RSS |")
print("|---|---:|")
print(f"| peak while two sim tasks stream (30 frames/s), no client | {alone:.1f} MB |")
print(f"| baseline: after them | {baseline:.1f} MB |")
print(f"| {clients} clients connected and subscribed | {connected:.1f} MB |")
print(f"| peak while the same two tasks stream to them | {peak:.1f} MB |")
print(f"| after they close | {after:.1f} MB ({after / baseline:.2f}x baseline) |")
print(f"| /healthz answers afterwards | {'yes' if alive else 'no'} |")
