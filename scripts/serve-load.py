#!/usr/bin/python3
"""What serving costs the simulation: `walksim serve` for SECONDS of walking (a driver holding
0.2 m/s forward) with 0, then N watching clients each asking for the state and frames at 30 Hz.
Prints, for each, the real-time factor, the ticks that finished more than a tick late and the
worst lateness, the frames each watcher got a second, and the server's frame costs.

usage: scripts/serve-load.py [WALKSIM] [--watchers N] [--seconds S]   (python3-websockets)"""
import argparse
import asyncio
import json
import os
import re
import signal
import subprocess
import tempfile
import time

import websockets

ap = argparse.ArgumentParser()
ap.add_argument("walksim", nargs="?", default=os.path.join(os.path.dirname(__file__), "..", "build", "app", "walksim"))
ap.add_argument("--watchers", type=int, default=4)
ap.add_argument("--seconds", type=float, default=20)
args = ap.parse_args()


async def session(addr, watchers, seconds):
    frames = [0] * watchers

    async def watch(k):
        async with websockets.connect(f"ws://{addr}/ws", max_size=None) as ws:
            await ws.send(json.dumps({"type": "subscribe", "state_hz": 30, "frames": True, "frame_hz": 30}))
            end = time.monotonic() + seconds
            while time.monotonic() < end:
                try:
                    m = await asyncio.wait_for(ws.recv(), timeout=1)
                except asyncio.TimeoutError:
                    continue
                if isinstance(m, bytes):
                    frames[k] += 1

    async def drive():
        async with websockets.connect(f"ws://{addr}/ws") as ws:
            end = time.monotonic() + seconds
            while time.monotonic() < end:
                await ws.send(json.dumps({"type": "command", "vx": 0.2}))
                await asyncio.sleep(0.1)

    await asyncio.gather(drive(), *[watch(k) for k in range(watchers)])
    return [f / seconds for f in frames]


def run(watchers):
    out = tempfile.mkdtemp(prefix="walksim-serve-load-")
    p = subprocess.Popen([args.walksim, "serve", "--listen", "127.0.0.1:0", "--out", out, "--no-plots"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    addr = re.search(r"http://([0-9.]+:\d+)/", p.stdout.readline()).group(1)
    fps = asyncio.run(session(addr, watchers, args.seconds))
    p.send_signal(signal.SIGINT)
    stdout, _ = p.communicate()
    serve = json.load(open(os.path.join(out, "run.json")))["summary"]["serve"]
    per_tick = re.search(r"mean per tick: (.*)", stdout)
    simulated = float(re.search(r"serve: ([0-9.]+) s simulated", stdout).group(1))
    print(f"{watchers} watchers: real-time factor {serve['realtime_factor']:.4f}; {serve['late_ticks']} of "
          f"{round(simulated / 0.001)} ticks finished more than a tick late, the worst by "
          f"{serve['worst_lateness_ms']:.1f} ms; frames a second per watcher "
          f"{', '.join(f'{f:.1f}' for f in fps) or '-'}; frames rendered {serve.get('frames_rendered', 0)}, "
          f"skipped while drawing {serve.get('frames_skipped_busy', 0)}, dropped for slow clients {serve['frames_dropped']}; "
          f"render {serve.get('frame_render_ms_mean', float('nan')):.1f} ms, JPEG {serve.get('frame_encode_ms_mean', float('nan')):.1f} ms "
          f"a frame; {per_tick.group(1) if per_tick else ''}")
    print("   ", re.search(r"serve: .*", stdout).group(0))


for n in (0, args.watchers):
    run(n)
