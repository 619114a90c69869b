// The browser console in a real browser: Debian's chromium, headless, driven by puppeteer-core.
// It opens the console that `walksim serve` serves, walks the robot with the keyboard, then
// with an emulated gamepad's stick, clicks a push button, stops with the gamepad's B button;
// the run's trace must show the robot walking, pushed and stopping, and the recorded session
// must replay to the identical trace. Screenshots and the frame statistics go to OUT_DIR.
//
// usage: node console_test.js WALKSIM OUT_DIR
'use strict';
const { spawn, spawnSync } = require('child_process');
const fs = require('fs');
const path = require('path');
const puppeteer = require('puppeteer-core');

const [walksim, out] = process.argv.slice(2);
const failures = [];
function check(ok, what) {
  console.log((ok ? 'ok   ' : 'FAIL ') + what);
  if (!ok) failures.push(what);
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

function startServer(dir, record) {
  const p = spawn(walksim, ['serve', '--listen', '127.0.0.1:0', '--out', dir, '--record', record,
                            '--max-duration', '300', '--no-plots'], { stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  p.stderr.on('data', (d) => { stderr += d; });
  p.stderrText = () => stderr;
  return new Promise((resolve, reject) => {
    let buf = '';
    p.stdout.on('data', (d) => {
      buf += d;
      const m = buf.match(/(http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) resolve({ p, url: m[1] });
    });
    p.on('exit', (code) => reject(new Error(`walksim serve exited ${code}: ${stderr}`)));
  });
}

// The trace's columns by name.
function readTrace(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const names = lines[0].split(',');
  return lines.slice(1).map((l) => {
    const v = l.split(',');
    const row = {};
    names.forEach((n, i) => { row[n] = Number(v[i]); });
    return row;
  });
}

async function main() {
  fs.rmSync(out, { recursive: true, force: true });
  fs.mkdirSync(out, { recursive: true });
  const served = path.join(out, 'served'), record = path.join(out, 'record.yaml');
  const { p, url } = await startServer(served, record);
  process.on('exit', () => { if (p.exitCode === null) p.kill('SIGKILL'); });  // never left behind
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    // as root, and quiet: no connection to the outside (this machine's network is closed)
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--window-size=1100,820'],
  });
  let stats;
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1100, height: 820 });
    // a gamepad the page's Gamepad API sees, its stick and buttons set from here
    await page.evaluateOnNewDocument(() => {
      const pad = { id: 'emulated gamepad (standard)', index: 0, connected: true, mapping: 'standard',
                    axes: [0, 0, 0, 0], buttons: Array.from({ length: 17 }, () => ({ pressed: false, touched: false, value: 0 })) };
      window.__pad = pad;
      navigator.getGamepads = () => [Object.assign({}, pad, { timestamp: performance.now() })];
    });
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(e.message));
    await page.goto(url);
    await page.waitForFunction(() => window.walksim.frames > 10 && window.walksim.states > 10, { timeout: 30000 });
    check(true, 'the console opens and shows the live view and the state');
    await page.screenshot({ path: path.join(out, 'console-standing.png') });
    const state = () => page.evaluate(() => window.walksim.lastState);

    // the keyboard: i four times, 0.05 m/s each (the ros layout)
    await page.focus('body');
    for (let k = 0; k < 4; ++k) { await page.keyboard.press('i'); await sleep(120); }
    await sleep(5000);
    let s = await state();
    check(Math.abs(s.ref[0] - 0.2) < 1e-9 && s.measured.velocity[0] > 0.12,
          `the keyboard walks it: ref vx ${s.ref[0].toFixed(2)}, measured ${s.measured.velocity[0].toFixed(3)} m/s`);
    await page.screenshot({ path: path.join(out, 'console-walking.png') });

    // the gamepad: the left stick forward and the right stick left, held
    await page.evaluate(() => { window.__pad.axes[1] = -0.8; window.__pad.axes[2] = -0.6; });
    await sleep(4000);
    s = await state();
    check(s.ref[0] > 0.18 && s.ref[2] > 0.15, `the gamepad's sticks drive it: ref vx ${s.ref[0].toFixed(3)}, wz ${s.ref[2].toFixed(3)}`);

    // a push button, while it walks: just after a foot lifts (as the page's state says), so that
    // the push acts in single support, where only the stance sole resists it
    await page.waitForFunction(() => {
      const was = window.__phase, now = window.walksim.lastState.phase;
      window.__phase = now;
      return was === 'double' && now !== 'double';
    }, { polling: 5, timeout: 10000 });
    await page.click('#push-90-10');
    await sleep(2500);
    const log = await page.evaluate(() => window.walksim.log.map((l) => l.text));
    check(log.some((t) => /push 10\.0 N s at 90 deg/.test(t)), 'the push button pushes, and the console says so');
    s = await state();
    check(!s.fallen, 'the robot is still up after the push');
    await page.screenshot({ path: path.join(out, 'console-pushed.png') });

    // the stick released, then the B button: stop
    await page.evaluate(() => { window.__pad.axes[1] = 0; window.__pad.axes[2] = 0; window.__pad.buttons[1].pressed = true; });
    await sleep(300);
    await page.evaluate(() => { window.__pad.buttons[1].pressed = false; });
    await sleep(4000);
    s = await state();
    check(s.ref.every((v) => v === 0) && Math.abs(s.measured.velocity[0]) < 0.05,
          `the B button stops it: ref ${JSON.stringify(s.ref)}, measured ${s.measured.velocity[0].toFixed(3)} m/s`);
    await page.screenshot({ path: path.join(out, 'console-stopped.png') });

    stats = await page.evaluate(() => {
      const l = window.walksim.frameLatencies.slice().sort((a, b) => a - b);
      return { frames: window.walksim.frames, states: window.walksim.states, fps: window.walksim.fps,
               latency_ms_median: l[Math.floor(l.length / 2)], latency_ms_p95: l[Math.floor(l.length * 0.95)],
               errors: window.walksim.errors, lastError: window.walksim.lastError };
    });
    console.log('console statistics:', JSON.stringify(stats));
    fs.writeFileSync(path.join(out, 'console-stats.json'), JSON.stringify(stats, null, 1));
    check(stats.errors === 0, `the server refused nothing the console sent (${JSON.stringify(stats.lastError)})`);
    check(pageErrors.length === 0, `no error in the page (${pageErrors.join('; ')})`);
    check(stats.fps >= 20, `frames delivered: ${stats.fps} a second (30 asked)`);
  } finally {
    await browser.close();
    p.kill('SIGINT');
    await new Promise((r) => p.on('exit', r));
  }
  check(p.exitCode === 0, `the server ends with exit 0 on SIGINT (${p.exitCode}) ${p.stderrText().slice(-300)}`);

  // the trace: walking, pushed, stopped
  const rows = readTrace(path.join(served, 'trace.csv'));
  const fastest = Math.max(...rows.map((r) => Math.hypot(r.meas_com_vx, r.meas_com_vy)));
  check(fastest > 0.18, `the trace shows it walking (up to ${fastest.toFixed(3)} m/s)`);
  const rec = fs.readFileSync(record, 'utf8');
  const pm = rec.match(/\{t: ([0-9.e+-]+), push: \{force: \[([^\]]+)\]/);
  check(pm !== null, 'the record has the push');
  if (pm) {
    const tp = Number(pm[1]);
    // the push in the measured CoM velocity against the planned one (the walker does not see
    // it): their difference sideways, in the heading frame, jumps across the push
    const side = (r) => {
      const dx = r.meas_com_vx - r.com_vx, dy = r.meas_com_vy - r.com_vy;
      return -Math.sin(r.meas_trunk_yaw) * dx + Math.cos(r.meas_trunk_yaw) * dy;
    };
    const at = (t) => rows.reduce((a, r) => (Math.abs(r.t - t) < Math.abs(a.t - t) ? r : a));
    const gain = (t) => side(at(t + 0.1)) - side(at(t - 0.01));
    const jump = gain(tp), before = Math.max(...[0.8, 1.6, 2.4].map((d) => Math.abs(gain(tp - d))));
    check(jump > 0.05 && jump > 3 * before,
          `the trace shows the push: the measured CoM's sideways velocity gains ${jump.toFixed(3)} m/s on the planned ` +
          `one across it (10 N s on 58.65 kg is 0.17; the stabiliser takes some back), at most ${before.toFixed(3)} ` +
          'over the same spans one to three steps before');
  }
  const last = rows[rows.length - 1];
  check(Math.hypot(last.meas_com_vx, last.meas_com_vy) < 0.05 && last.ref_vx === 0 && !last.fallen,
        'the trace ends standing, stopped');

  const replay = path.join(out, 'replayed');
  const r = spawnSync(walksim, ['run', record, '--out', replay, '--no-plots', '--quiet']);
  check(r.status === 0 && Buffer.compare(fs.readFileSync(path.join(served, 'trace.csv')),
                                         fs.readFileSync(path.join(replay, 'trace.csv'))) === 0,
        'the recorded session replays to the byte-identical trace');
  if (failures.length) {
    console.error('FAILED: ' + failures.join('; '));
    process.exit(1);
  }
  console.log('all passed');
}

main().catch((e) => { console.error(e); process.exit(1); });
