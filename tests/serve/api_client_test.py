#!/usr/bin/python3
"""walksim serve through its WebSocket API alone, from another language than the server's:
a client walks the robot, a second one watches, a third sends every kind of bad input it can
think of (a 1 MB message, 10,000 messages in a second among them) and is answered with errors
while the simulation keeps real time; the deadman stops the robot when the driver goes silent;
the door refuses a non-loopback bind without a token, a missing or wrong token and a foreign
page's origin; the recorded session replays to the byte-identical trace.

usage: api_client_test.py WALKSIM OUT_DIR   (Debian's python3-websockets)"""
import asyncio
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import websockets

WALKSIM, OUT = sys.argv[1], sys.argv[2]
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def start(*args):
    p = subprocess.Popen([WALKSIM, "serve", "--no-plots", *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = p.stdout.readline()
    m = re.search(r"http://([0-9.]+):(\d+)/", line)
    if not m:
        p.kill()
        raise SystemExit("walksim serve did not say where it listens: " + line + p.stderr.read())
    return p, f"{m.group(1)}:{m.group(2)}"


class Watcher:
    """A connection that keeps every message it is sent."""

    def __init__(self, ws):
        self.ws, self.states, self.errors, self.events, self.hello, self.frames = ws, [], [], [], None, 0
        self.task = asyncio.create_task(self.read())

    async def read(self):
        try:
            async for m in self.ws:
                if isinstance(m, bytes):
                    self.frames += 1
                    continue
                j = json.loads(m)
                j["_wall"] = time.monotonic()
                {"state": self.states, "error": self.errors, "event": self.events}.get(j["type"], []).append(j)
                if j["type"] == "hello":
                    self.hello = j
        except websockets.ConnectionClosed:
            pass


async def settle(seconds):
    await asyncio.sleep(seconds)


async def drive_and_watch(addr):
    url = f"ws://{addr}/ws"
    a = Watcher(await websockets.connect(url))
    b = Watcher(await websockets.connect(url))
    await a.ws.send(json.dumps({"type": "subscribe", "state_hz": 50}))
    await b.ws.send(json.dumps({"type": "subscribe", "state_hz": 10}))
    await settle(0.3)
    check(a.hello is not None and a.hello["client"] != b.hello["client"], "each client is greeted with its id and the limits")

    # A drives: a joystick held forward, sent every 0.1 s
    async def hold(vx, seconds, ws=a.ws):
        end, sent = time.monotonic() + seconds, 0
        while time.monotonic() < end:
            await ws.send(json.dumps({"type": "command", "vx": vx, "vy": 0, "wz": 0}))
            sent = time.monotonic()
            await asyncio.sleep(0.1)
        return sent

    await hold(0.25, 1.0)
    await b.ws.send(json.dumps({"type": "command", "vx": -0.1}))
    await hold(0.25, 0.5)
    check(any("drives" in e["error"] for e in b.errors), "a second client's command is refused while the first drives")

    # the third client's bad input, while A keeps driving
    c = Watcher(await websockets.connect(url, max_size=None))
    await settle(0.2)
    bad = [
        "not json", "[1, 2, 3]", '"a string"', "42", "null", "{}", '{"type": 7}', '{"type": "teleport"}',
        '{"type": "command", "vx": "fast"}', '{"type": "command", "vx": 1e308}', '{"type": "command", "vx": NaN}',
        '{"type": "command", "vx": Infinity}', '{"type": "command", "speed": 0.2}', '{"type": "key", "key": "F13"}',
        '{"type": "key", "key": 5}', '{"type": "push", "impulse": 10, "force": 100, "direction": 0}',
        '{"type": "push", "impulse": 10}', '{"type": "push", "impulse": -5, "direction": 0}',
        '{"type": "push", "impulse": 1e6, "direction": 0}', '{"type": "push", "impulse": 10, "direction": 0, "duration": 0}',
        '{"type": "subscribe", "state_hz": 1e9}', '{"type": "subscribe", "frames": "yes"}', '{"type": "stop", "now": true}',
        '{"type": "heartbeat", "x": 1}', "[" * 5000 + "]" * 5000, "", '{"type": "command", "vx": 0.1',
        '{"type": "command", "vx": 0.1}{"type": "stop"}',
    ]
    for m in bad:
        await c.ws.send(m)
    await c.ws.send(b"\x00\x01binary")
    await c.ws.send('{"type": "command", "vx": "' + "x" * (1 << 20) + '"}')  # 1 MB
    await hold(0.25, 0.6)
    kinds = len(bad) + 2
    check(len(c.errors) == kinds, f"{kinds} kinds of bad input each answered with an error ({len(c.errors)} errors)")
    check(all(e["error"] and e["about"] for e in c.errors), "every error names what and why")
    sizes = [e for e in c.errors if "bytes" in e["error"]]
    check(len(sizes) == 1, "the 1 MB message is refused for its size: " + (sizes[0]["error"] if sizes else "none"))

    # the flood: 10,000 messages within a second, while A drives and B watches the clock
    before = len(b.states)
    t0 = time.monotonic()
    for i in range(10000):
        await c.ws.send('{"type": "heartbeat"}' if i % 2 else '{"type": "bogus"}')
        if i % 500 == 0:
            await asyncio.sleep(0.04)
            await a.ws.send(json.dumps({"type": "command", "vx": 0.25, "vy": 0, "wz": 0}))
    flood = time.monotonic() - t0
    await hold(0.25, 2.0)
    limited = [e for e in c.errors if e["about"] == "rate"]
    check(flood < 1.5 and len(limited) >= 1, f"10,000 messages in {flood:.2f} s: rate-limited ({len(limited)} rate errors)")
    s = [x for x in b.states[before:]]  # the server's own clock: the client's may lag behind its socket
    sim_dt, wall_dt = s[-1]["t"] - s[0]["t"], (s[-1]["wall_ms"] - s[0]["wall_ms"]) / 1000
    check(abs(sim_dt / wall_dt - 1) < 0.05, f"the simulation kept real time through the flood ({sim_dt:.2f} s in {wall_dt:.2f} s wall)")
    last = a.states[-1]
    check(not last["fallen"] and last["measured"]["velocity"][0] > 0.15,
          f"the driver walks the robot forward ({last['measured']['velocity'][0]:.3f} m/s measured, ref {last['ref'][0]:.2f})")
    check(all(x["driver"] == a.hello["client"] for x in a.states[-10:]), "the driver is still the first client")

    # a push through the API, then the driver goes silent: the deadman stops the robot
    await a.ws.send(json.dumps({"type": "push", "impulse": 10, "direction": 90, "duration": 0.1}))
    silent = await hold(0.25, 1.5)
    check(any(e["event"] == "push" for e in b.events), "a push is an event every client sees")
    await settle(4.0)
    dead = [e for e in b.events if e["event"] == "deadman"]
    check(len(dead) == 1, "the driver's silence is a deadman event")
    if dead:
        check(0.45 < dead[0]["_wall"] - silent < 0.8, f"the deadman acted {dead[0]['_wall'] - silent:.2f} s after the last message")
    last = b.states[-1]
    check(last["ref"] == [0, 0, 0] and abs(last["measured"]["velocity"][0]) < 0.05 and not last["fallen"],
          f"the robot stopped walking ({last['measured']['velocity'][0]:.3f} m/s, ref {last['ref']})")
    check(last["driver"] is None, "nobody drives after the deadman")
    await b.ws.send(json.dumps({"type": "key", "key": "i"}))  # the watcher may drive now
    await settle(0.3)
    check(any(e["event"] == "driver" and e["client"] == b.hello["client"] for e in b.events), "the watcher drives once the driver is gone")
    await b.ws.send(json.dumps({"type": "stop"}))
    await settle(0.3)
    for w in (a, b, c):
        await w.ws.close()


async def door(addr, token):
    async def refused(url, **kw):
        try:
            async with websockets.connect(url, **kw):
                return None
        except websockets.InvalidStatusCode as e:
            return e.status_code

    check(await refused(f"ws://{addr}/ws") == 401, "no token: refused (401)")
    check(await refused(f"ws://{addr}/ws?token=wrong{token}") == 401, "a wrong token: refused (401)")
    check(await refused(f"ws://{addr}/ws?token={token}", origin="http://evil.example") == 403,
          "another site's page: refused (403)")
    async with websockets.connect(f"ws://{addr}/ws?token={token}") as ws:
        hello = json.loads(await ws.recv())
        check(hello["type"] == "hello", "the right token: taken")


def main():
    shutil.rmtree(OUT, ignore_errors=True)
    os.makedirs(OUT)
    served, record = os.path.join(OUT, "served"), os.path.join(OUT, "record.yaml")
    p, addr = start("--listen", "127.0.0.1:0", "--out", served, "--record", record, "--max-duration", "120")
    try:
        asyncio.run(drive_and_watch(addr))
    finally:
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
    check(p.returncode == 0, f"SIGINT ends the server with exit 0 (got {p.returncode}): {err.strip()[-300:]}")
    summary = json.load(open(os.path.join(served, "run.json")))["summary"]
    srv = summary["serve"]
    print("serve summary:", json.dumps(srv))
    lat = srv["command_latency_ticks"]
    check(lat["count"] >= 3 and lat["max"] <= 1, f"a command acts on the walker's next tick ({lat})")
    mpc = srv["mpc_latency_ticks"]
    check(mpc["count"] >= 3 and mpc["max"] <= 101, f"and on its plan at the next MPC sample, 100 ticks apart ({mpc})")

    replay = os.path.join(OUT, "replayed")
    r = subprocess.run([WALKSIM, "run", record, "--out", replay, "--no-plots", "--quiet"], capture_output=True, text=True)
    check(r.returncode == 0, "walksim run replays the record: " + r.stderr.strip()[-300:])
    same = open(os.path.join(served, "trace.csv"), "rb").read() == open(os.path.join(replay, "trace.csv"), "rb").read()
    check(same, "the replay's trace is byte-identical to the served run's")

    r = subprocess.run([WALKSIM, "serve", "--listen", "0.0.0.0:0", "--out", os.path.join(OUT, "open")], capture_output=True, text=True, timeout=60)
    check(r.returncode == 2 and "--token" in r.stderr, "a non-loopback bind without a token is refused: " + r.stderr.strip())
    p, addr = start("--listen", "127.0.0.1:0", "--token", "s3cret-token", "--out", os.path.join(OUT, "token"), "--max-duration", "30")
    try:
        asyncio.run(door(addr, "s3cret-token"))
    finally:
        p.send_signal(signal.SIGINT)
        p.communicate(timeout=60)
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    print("all passed")


main()
