// The ground station page: wires the connection, the pilot's controls, the displays, the
// parameter panel and the recorder. Pilot input goes out at 50 Hz while the socket is open;
// the ground station passes it on only with the deadman held (docs/ground-station.md).
import { ClockSync } from './clock.js';
import { Connection } from './connection.js';
import { Controls } from './controls.js';
import { armingStatus, refusalAdvice } from './arming.js';
import { batteryStatus } from './battery.js';
import { drawHorizon } from './horizon.js';
import { ParamPanel } from './params.js';
import { Plots } from './plots.js';
import { Recorder } from './recorder.js';
import { VideoView } from './video.js';

const $ = (id) => document.getElementById(id);
const fixed = (v, digits, unit = '') => (typeof v === 'number' ? v.toFixed(digits) + unit : '–');
const CONFIRM_MS = 3000;

const connection = new Connection((open) => {
  $('connection').textContent = open ? 'connected' : 'ground station unreachable — reconnecting';
  $('connection').className = open ? 'ok' : 'bad';
});
const controls = new Controls();
const plots = new Plots($('plots'));
const clock = new ClockSync(connection);
const video = new VideoView($('video'), clock);
window.swiftlet = { plots, video, clock };  // read by the browser tests (web/tests/*.e2e.mjs)
const STALE_MS = 500;  // no telemetry (or no new video frame) for this long: say so
const recorder = new Recorder();
new ParamPanel($('params'), connection);

// Arm switch of the page: held in every pilot message, as an RC arm switch is.
let arm = false;
let mode = 'angle';
let latest = null;
let armedSeen = false;
let armAskedAt = 0;  // when the page's arm switch went on: a refusal puts it back off
const ARM_ANSWER_MS = 1000;
let latestAt = 0;  // performance.now() of the newest telemetry message

// Arm and disarm need a second click within 3 s (an inline confirmation: a modal dialog would
// block this page's 50 Hz input and so trip the failsafe in flight).
function confirmable(button, label, confirmLabel, action) {
  let timer = 0;
  button.addEventListener('click', () => {
    if (!timer) {
      button.textContent = confirmLabel;
      button.classList.add('confirming');
      timer = setTimeout(() => {
        timer = 0;
        button.textContent = label;
        button.classList.remove('confirming');
      }, CONFIRM_MS);
      return;
    }
    clearTimeout(timer);
    timer = 0;
    button.textContent = label;
    button.classList.remove('confirming');
    action();
  });
}
// Arming needs the deadman: without it nothing reaches the drone, and the first command it then
// saw would have arm already on, which it refuses ("release arm first").
confirmable($('arm'), 'Arm', 'Confirm arm', () => {
  if (!controls.deadmanHeld()) {
    $('page-error').textContent = 'hold the deadman (Space, or the gamepad\'s left bumper) and then arm';
    return;
  }
  $('page-error').textContent = '';
  arm = true;
  armedSeen = false;
  armAskedAt = performance.now();
});
confirmable($('disarm'), 'Disarm', 'Confirm disarm', () => { arm = false; });
$('kill').addEventListener('click', kill);
addEventListener('keydown', (e) => { if (e.code === 'KeyK' && !(e.target instanceof HTMLInputElement)) kill(); });
function kill() {
  arm = false;
  connection.send({ t: 'kill' });
}
$('mode').addEventListener('change', (e) => { mode = e.target.value; });

setInterval(() => {
  const s = controls.sample();
  $('input').textContent = `${s.source}: throttle ${(100 * s.throttle).toFixed(0)} %, roll ${s.roll.toFixed(2)}, ` +
    `pitch ${s.pitch.toFixed(2)}, yaw ${s.yaw.toFixed(2)}`;
  $('deadman').textContent = s.deadman ? 'deadman held' : 'deadman released (hold Space, or the gamepad\'s left bumper)';
  $('deadman').className = s.deadman ? 'ok' : 'bad';
  connection.send({ t: 'pilot', throttle: s.throttle, roll: s.roll, pitch: s.pitch, yaw: s.yaw, arm, deadman: s.deadman, mode });
}, 20);

connection.on('telemetry', (t) => {
  latest = t;
  latestAt = performance.now();
  plots.add(t);
  recorder.add(t);
  // The drone disarmed by itself (failsafe, landing, kill): put the page's switch down too, so
  // that arming again is a deliberate act.
  if (t.state !== 'DISARMED') armedSeen = true;
  if (arm && armedSeen && t.state === 'DISARMED') {
    // Disarmed by the drone (failsafe landing, kill, timeout): switch off and throttle to zero,
    // so that flying again starts from the ground state, deliberately.
    arm = false;
    controls.cutThrottle();
    $('page-error').textContent = `the drone disarmed (${t.last_disarm}): throttle set to zero, arm again to fly`;
  }
  if (t.state === 'FAILSAFE') controls.cutThrottle();  // a recovery starts from zero, not hover
  if (arm && !armedSeen && performance.now() - armAskedAt > ARM_ANSWER_MS && t.state === 'DISARMED') {
    // Refused: the switch does not stay latched on (the drone would then say "release arm first").
    arm = false;
    $('page-error').textContent = `arming refused: ${t.arm_refusal}` +
      (refusalAdvice(t.arm_refusal) ? ` — ${refusalAdvice(t.arm_refusal)}` : '');
  }
});
connection.on('hello', (m) => { if (m.log_header) recorder.setHeader(m.log_header); });
connection.on('status', (m) => {
  const li = document.createElement('li');
  li.textContent = `${new Date().toLocaleTimeString()}  ${m.text}`;
  $('messages').prepend(li);
  while ($('messages').children.length > 30) $('messages').lastChild.remove();
});
connection.on('error', (m) => { $('page-error').textContent = 'refused: ' + m.why; });

// Telemetry and video age, distinct from "connected" (which is only the page's socket to the
// ground station): the drone may be gone while the ground station is fine.
function showFreshness(now) {
  const age = latest ? now - latestAt : Infinity;
  const stale = age > STALE_MS;
  $('telemetry-age').textContent = !latest ? 'no telemetry yet' :
    stale ? `no telemetry for ${(age / 1000).toFixed(1)} s` : `telemetry ${age.toFixed(0)} ms old`;
  $('telemetry-age').className = stale ? 'badge stale' : 'small ok';
  document.body.classList.toggle('telemetry-stale', stale);
  // Age of the newest frame this page drew (not merely received by the station).
  const videoAge = video.drawn === 0 ? Infinity : now - video.lastDrawnMs;
  $('video-age').textContent = video.drawn === 0 ? 'no video yet' :
    videoAge > STALE_MS ? `no video frame for ${(videoAge / 1000).toFixed(1)} s` : '';
  $('video-age').className = videoAge > STALE_MS ? 'bad' : 'ok';
}

// What the eye gets: frames this page drew and their camera-to-screen time (video.js), beside
// the station's receiver figures and the rate the drone sends at.
function videoText(v) {
  const fps = video.fps();
  const latency = video.latencyMs();
  let s = `video: ${fps.toFixed(1)} FPS shown, camera→screen ` +
    (Number.isFinite(latency) ? `${latency.toFixed(0)} ms` : '–') +
    `, ${v.concealed_percent.toFixed(1)} % concealed, ${v.frames_dropped} dropped`;
  if (v.sent_fps > 0) s += `, drone sends ${v.sent_fps.toFixed(1)} FPS`;
  if (v.sent_fps > 0 && fps < 0.8 * v.sent_fps && video.drawn > 0) s += ' — this page shows fewer than arrive';
  return s;
}

function render() {
  const t = latest;
  showFreshness(performance.now());
  if (t) {
    $('state').textContent = t.state + (t.failsafe !== 'none' ? ' · ' + t.failsafe : '');
    $('state').className = 'badge ' + t.state;
    $('refusal').textContent = armingStatus(t);
    $('refusal').className = t.state === 'DISARMED' && t.arm_refusal === 'none' ? 'ok' : 'bad';
    $('last-disarm').textContent = t.last_disarm;
    $('arm-switch').textContent = arm ? 'on' : 'off';
    $('flight-mode').textContent = t.mode;
    $('roll').textContent = fixed(t.roll_deg, 1, '°');
    $('pitch').textContent = fixed(t.pitch_deg, 1, '°');
    $('yaw').textContent = fixed(t.yaw_deg, 1, '°');
    $('target-roll').textContent = fixed(t.target_roll, 1, t.mode === 'angle' ? '°' : '°/s');
    $('target-pitch').textContent = fixed(t.target_pitch, 1, t.mode === 'angle' ? '°' : '°/s');
    $('target-yaw').textContent = fixed(t.target_yaw_rate, 1, '°/s');
    $('throttle').textContent = fixed(100 * t.throttle, 0, ' %');
    $('height').textContent = t.height_m === null ? 'no sensor' : fixed(t.height_m, 2, ' m');
    const battery = batteryStatus(t);
    $('battery').textContent = battery.text;
    $('battery').className = 'battery-' + battery.level;
    $('battery-warning').textContent = battery.warning;
    $('battery-warning').className = 'badge battery ' + battery.level;
    $('battery-warning').hidden = battery.warning === '';
    $('motors').textContent = t.motors.map((m) => (100 * m).toFixed(0) + ' %').join('  ');
    $('loop').textContent = fixed(t.loop_rate_hz, 1, ' Hz');
    $('jitter').textContent = t.jitter_p99_us + ' µs';
    $('wake').textContent = t.wake;
    $('sample-age').textContent = t.sample_age_p50_us === null ? 'not measured' :
      `${t.sample_age_p50_us} / ${t.sample_age_p99_us} µs`;
    $('link').textContent = `${fixed(t.gcs.link_rx_hz, 0, ' Hz')} telemetry, command age ` +
      (t.command_age_ms === 65535 ? '–' : t.command_age_ms + ' ms') + `, ${t.link_rejected} rejected`;
    const you = t.pilot.client !== 0 && t.pilot.client === connection.clientId;
    $('pilot').textContent = t.drone_pilot === 'another ground program' ?
      'another ground program (a script?) is flying the drone: this page is ignored until it stops' :
      t.pilot.client === 0 ? 'nobody is flying' :
        you ? (t.pilot.live ? 'you are flying' : 'you hold the controls (deadman released)') :
          (t.pilot.kind && t.pilot.kind !== 'page' ? `${t.pilot.kind} is flying: this page is refused until it lets go` :
            'another page is flying');
    if (t.video) $('video-stats').textContent = videoText(t.video);
    drawHorizon($('horizon'), t.roll_deg, t.pitch_deg, t.yaw_deg);
  }
  $('record').textContent = recorder.recording ? `Stop recording (${recorder.rows.length} rows)` :
    recorder.full ? 'Record (the last log is full)' : 'Record';
  $('download').disabled = recorder.rows.length === 0;
  requestAnimationFrame(render);
}
$('record').addEventListener('click', () => (recorder.recording ? recorder.stop() : recorder.start()));
$('download').addEventListener('click', () => recorder.download());
requestAnimationFrame(render);
