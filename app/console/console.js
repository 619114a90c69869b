// walksim's browser console: the live view, its HUD and plots, the keyboard, a gamepad,
// sliders and push buttons, all through the WebSocket API (README: "The WebSocket API").
'use strict';

const $ = (id) => document.getElementById(id);
const token = new URLSearchParams(location.search).get('token');
const wsUrl = `ws://${location.host}/ws` + (token ? `?token=${encodeURIComponent(token)}` : '');

// What the page saw, for whoever watches it (a test, a curious user in the devtools).
const stats = window.walksim = {
  connected: false, client: null, driver: null, states: 0, frames: 0, errors: 0, events: 0,
  lastState: null, lastError: null, log: [], fps: 0, frameLatencyMs: NaN, frameLatencies: [],
};

let ws = null, limits = { vx_forward: 0.3, vx_backward: 0.15, vy: 0.1, wz: 0.5 };
let frameWallMs = NaN, frameUrl = null, frameTimes = [];

function send(msg) {
  if (ws && ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(msg));
}

function log(kind, text) {
  stats.log.push({ kind, text });
  if (stats.log.length > 200) stats.log.shift();
  const li = document.createElement('li');
  li.className = kind;
  li.textContent = text;
  const ol = $('log');
  ol.insertBefore(li, ol.firstChild);
  while (ol.childNodes.length > 40) ol.removeChild(ol.lastChild);
}

function connect() {
  ws = new WebSocket(wsUrl);
  ws.binaryType = 'blob';
  ws.onopen = () => {
    stats.connected = true;
    $('link').textContent = 'connected';
    $('link').className = 'good';
    send({ type: 'subscribe', state_hz: 30, frames: true, frame_hz: 30 });
  };
  ws.onclose = () => {
    stats.connected = false;
    $('link').textContent = 'disconnected (retrying)';
    $('link').className = 'bad';
    setTimeout(connect, 1000);
  };
  ws.onmessage = (e) => {
    if (typeof e.data !== 'string') return showFrame(e.data);
    const m = JSON.parse(e.data);
    if (m.type === 'state') onState(m);
    else if (m.type === 'frame') frameWallMs = m.wall_ms;
    else if (m.type === 'hello') onHello(m);
    else if (m.type === 'error') {
      stats.errors++;
      stats.lastError = m;
      log('error', `error (${m.about}): ${m.error}`);
    } else if (m.type === 'event') {
      stats.events++;
      if (m.event === 'driver') stats.driver = m.client;
      log('event', `${m.t.toFixed(2)} s ${m.event}` + (m.event === 'step' ? ` ${m.foot} (${m.x.toFixed(2)}, ${m.y.toFixed(2)})` :
        m.event === 'push' ? ` ${m.impulse.toFixed(1)} N s at ${m.direction} deg` : m.why ? `: ${m.why}` : m.client != null ? ` client ${m.client}` : ''));
    }
  };
}

function onHello(m) {
  stats.client = m.client;
  stats.driver = m.driver;
  limits = m.limits;
  $('layout').textContent = m.keys;
  for (const [axis, lo, hi] of [['vx', -limits.vx_backward, limits.vx_forward], ['vy', -limits.vy, limits.vy], ['wz', -limits.wz, limits.wz]]) {
    $('s-' + axis).min = lo;
    $('s-' + axis).max = hi;
  }
  log('event', `hello: client ${m.client}, robot ${m.robot}, deadman ${m.deadman} s`);
}

function showFrame(blob) {
  const url = URL.createObjectURL(blob);
  $('view').src = url;
  if (frameUrl) URL.revokeObjectURL(frameUrl);
  frameUrl = url;
  stats.frames++;
  const now = performance.now();
  frameTimes.push(now);
  while (frameTimes.length && frameTimes[0] < now - 1000) frameTimes.shift();
  stats.fps = frameTimes.length;
  if (isFinite(frameWallMs)) {
    stats.frameLatencyMs = Date.now() - frameWallMs;
    stats.frameLatencies.push(stats.frameLatencyMs);
    if (stats.frameLatencies.length > 1000) stats.frameLatencies.shift();
  }
}

// ---- state: the HUD and the plots
const history = [];  // {t, com, meas_com, cop, meas_cop, ref, meas_v}
function onState(s) {
  stats.states++;
  stats.lastState = s;
  stats.driver = s.driver;
  const m = s.measured;
  // sideways: in the planned trunk's heading frame, from the middle of the planned feet
  const cx = (s.feet[0].x + s.feet[1].x) / 2, cy = (s.feet[0].y + s.feet[1].y) / 2;
  const c = Math.cos(s.trunk_yaw), sn = Math.sin(s.trunk_yaw);
  const side = (p) => -sn * (p[0] - cx) + c * (p[1] - cy);
  history.push({ t: s.t, com: side(s.com), cop: side(s.cop), ref: s.ref[0],
                 mcom: m ? side(m.com) : NaN, mcop: m ? side(m.cop) : NaN, mv: m ? m.velocity[0] : NaN });
  while (history.length && history[0].t < s.t - 10) history.shift();
  const f = (x) => (x >= 0 ? '+' : '') + x.toFixed(2);
  $('hud').textContent =
    `t ${s.t.toFixed(2)} s  ${s.phase}${s.fallen ? '  FALLEN' : ''}   ref ${f(s.ref[0])} ${f(s.ref[1])} ${f(s.ref[2])}` +
    (m ? `   meas ${f(m.velocity[0])} ${f(m.velocity[1])}` : '') +
    `   QP ${s.qp_us == null ? '-' : s.qp_us.toFixed(1)} us   ${s.realtime_factor.toFixed(2)}x real time` +
    `   ${stats.fps} frames/s, ${isFinite(stats.frameLatencyMs) ? stats.frameLatencyMs.toFixed(0) : '-'} ms behind`;
  $('clock').textContent = `${s.clients} client${s.clients === 1 ? '' : 's'}`;
  $('role').textContent = s.driver == null ? 'nobody drives: press a key' :
    s.driver === stats.client ? 'you drive' : `client ${s.driver} drives, you watch`;
}

function plot(canvas, series, lo, hi) {
  const c = canvas.getContext('2d'), w = canvas.width, h = canvas.height;
  c.clearRect(0, 0, w, h);
  if (history.length < 2) return;
  const t1 = history[history.length - 1].t, t0 = t1 - 10;
  const x = (t) => (t - t0) / 10 * w, y = (v) => h - (v - lo) / (hi - lo) * h;
  c.strokeStyle = '#333';
  c.beginPath();
  c.moveTo(0, y(0));
  c.lineTo(w, y(0));
  c.stroke();
  for (const [key, color] of series) {
    c.strokeStyle = color;
    c.beginPath();
    let pen = false;
    for (const p of history) {
      if (!isFinite(p[key])) { pen = false; continue; }
      if (pen) c.lineTo(x(p.t), y(p[key])); else c.moveTo(x(p.t), y(p[key]));
      pen = true;
    }
    c.stroke();
  }
}
const colors = ['#58a6ff', '#f0883e', '#7ee787', '#d2a8ff'];
function drawPlots() {
  if (history.length) {
    plot($('plot-y'), [['com', colors[0]], ['mcom', colors[1]], ['cop', colors[2]], ['mcop', colors[3]]], -0.15, 0.15);
    plot($('plot-v'), [['ref', colors[0]], ['mv', colors[1]]], -0.2, 0.4);
  }
  requestAnimationFrame(drawPlots);
}
requestAnimationFrame(drawPlots);

// ---- the keyboard: the teleop layouts' keys, as their names
const named = { ArrowUp: 'up', ArrowDown: 'down', ArrowLeft: 'left', ArrowRight: 'right', ' ': 'space' };
document.addEventListener('keydown', (e) => {
  if (e.target.tagName === 'INPUT' && e.key !== ' ') return;
  const key = named[e.key] || (e.key.length === 1 ? e.key : null);
  if (!key || e.ctrlKey || e.metaKey || e.altKey) return;
  e.preventDefault();
  send({ type: 'key', key });
});

// ---- sliders, stop, pushes
function sliders() { return ['vx', 'vy', 'wz'].map((a) => parseFloat($('s-' + a).value)); }
for (const a of ['vx', 'vy', 'wz']) {
  $('s-' + a).addEventListener('input', () => {
    const [vx, vy, wz] = sliders();
    for (const b of ['vx', 'vy', 'wz']) $('o-' + b).textContent = parseFloat($('s-' + b).value).toFixed(2);
    send({ type: 'command', vx, vy, wz });
  });
}
function zeroSliders() {
  for (const a of ['vx', 'vy', 'wz']) { $('s-' + a).value = 0; $('o-' + a).textContent = '0.00'; }
}
$('zero').onclick = () => { zeroSliders(); send({ type: 'command', vx: 0, vy: 0, wz: 0 }); };
$('stop').onclick = () => { zeroSliders(); send({ type: 'stop' }); };
const directions = [[0, 'fwd'], [45, 'fwd-left'], [90, 'left'], [135, 'back-left'], [180, 'back'], [225, 'back-right'], [270, 'right'], [315, 'fwd-right']];
for (const impulse of [10, 20]) {
  for (const [deg, label] of directions) {
    const b = document.createElement('button');
    b.textContent = `${label} ${impulse}`;
    b.title = `${impulse} N s over 0.1 s, ${deg} degrees in the robot's frame`;
    b.id = `push-${deg}-${impulse}`;
    b.onclick = () => send({ type: 'push', impulse, direction: deg, duration: 0.1 });
    $('pushes').appendChild(b);
  }
}

// ---- a gamepad (the standard mapping): left stick vx/vy, right stick wz, B stops
const DEAD = 0.15;
const shaped = (v) => (Math.abs(v) < DEAD ? 0 : Math.sign(v) * (Math.abs(v) - DEAD) / (1 - DEAD));
let padActive = false, padStopHeld = false;
setInterval(() => {
  const pads = navigator.getGamepads ? Array.from(navigator.getGamepads()).filter((p) => p) : [];
  if (!pads.length) { $('pad').textContent = 'no gamepad'; return; }
  const p = pads[0];
  $('pad').textContent = `gamepad: ${p.id}`;
  const fwd = -shaped(p.axes[1] || 0), side = -shaped(p.axes[0] || 0), turn = -shaped(p.axes[2] || 0);
  const stop = !!(p.buttons[1] && p.buttons[1].pressed);
  if (stop && !padStopHeld) { zeroSliders(); send({ type: 'stop' }); }
  padStopHeld = stop;
  const moving = fwd !== 0 || side !== 0 || turn !== 0;
  if (moving || padActive) {
    send({ type: 'command', vx: fwd * (fwd >= 0 ? limits.vx_forward : limits.vx_backward), vy: side * limits.vy, wz: turn * limits.wz });
  }
  padActive = moving;
}, 50);

// ---- the deadman: a visible page that drives says it is there
setInterval(() => {
  if (!document.hidden && stats.driver != null && stats.driver === stats.client) send({ type: 'heartbeat' });
}, 150);

connect();
