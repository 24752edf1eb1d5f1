// Polls the ground station's telemetry (the WebSocket replaces this with the command path).
'use strict';
const $ = (id) => document.getElementById(id);
const deg = (v) => (typeof v === 'number' ? v.toFixed(1) + '°' : '–');

async function poll() {
  try {
    const r = await fetch('/api/telemetry', { cache: 'no-store' });
    const t = await r.json();
    if (t.state) {
      $('state').textContent = t.state;
      $('state').className = 'badge ' + t.state;
      $('refusal').textContent = t.state === 'DISARMED' ? 'arming: ' + t.arm_refusal : '';
      $('roll').textContent = deg(t.roll_deg);
      $('pitch').textContent = deg(t.pitch_deg);
      $('yaw').textContent = deg(t.yaw_deg);
      $('target-roll').textContent = deg(t.target_roll);
      $('target-pitch').textContent = deg(t.target_pitch);
      $('target-yaw').textContent = deg(t.target_yaw_rate) + '/s';
      $('throttle').textContent = (100 * t.throttle).toFixed(0) + ' %';
      $('battery').textContent = t.battery_v.toFixed(2) + ' V';
      $('motors').textContent = t.motors.map((m) => (100 * m).toFixed(0) + ' %').join('  ');
      $('loop').textContent = t.loop_rate_hz.toFixed(1) + ' Hz';
      $('jitter').textContent = t.jitter_p99_us + ' µs';
      const v = t.video;
      $('video-stats').textContent = `video: ${v.frames_shown} frames, ${v.concealed_percent.toFixed(1)} % concealed, ` +
        `${v.frames_dropped} dropped, latency ${v.latency_p50_ms.toFixed(1)} ms`;
    }
  } catch (e) {
    $('state').textContent = 'ground station unreachable';
    $('state').className = 'badge';
  }
}
setInterval(poll, 100);
poll();
