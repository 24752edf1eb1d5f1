// Rolling plots of the last 20 s with uPlot (vendored into the build from npm): attitude vs
// set-points, motor outputs and throttle, height, the roll controller's terms, loop rate and
// jitter, link quality. Redrawn
// at 10 Hz, not per sample.
const WINDOW_S = 20;
const MAX_POINTS = 50 * WINDOW_S + 50;

const SERIES = {
  attitude: [
    ['roll °', '#d62728', (t) => t.roll_deg],
    ['roll set-point', '#ff9896', (t) => (t.mode === 'angle' ? t.target_roll : null)],
    ['pitch °', '#1f77b4', (t) => t.pitch_deg],
    ['pitch set-point', '#aec7e8', (t) => (t.mode === 'angle' ? t.target_pitch : null)],
  ],
  yaw: [
    ['yaw rate °/s', '#2ca02c', (t) => t.rate_dps[2]],
    ['yaw rate set-point', '#98df8a', (t) => t.target_yaw_rate],
  ],
  'motors %': [
    ['m1', '#9467bd', (t) => 100 * t.motors[0]],
    ['m2', '#8c564b', (t) => 100 * t.motors[1]],
    ['m3', '#e377c2', (t) => 100 * t.motors[2]],
    ['m4', '#7f7f7f', (t) => 100 * t.motors[3]],
    ['throttle', '#000000', (t) => 100 * t.throttle],
  ],
  'height m': [
    ['height', '#17becf', (t) => t.height_m],
  ],
  loop: [
    ['loop Hz', '#bcbd22', (t) => t.loop_rate_hz],
    ['jitter p99 µs', '#ff7f0e', (t) => t.jitter_p99_us],
  ],
  // The controller's terms for roll (telemetry "pid"[0]): the outer loop in °/s, then the loop
  // feeding the mixer in normalised torque with the angle loop's selective factor S(e), 0 … 1.
  'roll angle loop °/s': [
    ['P', '#d62728', (t) => t.pid?.[0].angle_p],
    ['I', '#2ca02c', (t) => t.pid?.[0].angle_i],
    ['D', '#1f77b4', (t) => t.pid?.[0].angle_d],
    ['brake', '#ff7f0e', (t) => t.pid?.[0].angle_brake],
  ],
  'roll torque, S(e)': [
    ['P', '#d62728', (t) => t.pid?.[0].p],
    ['I', '#2ca02c', (t) => t.pid?.[0].i],
    ['D', '#1f77b4', (t) => t.pid?.[0].d],
    ['FF', '#9467bd', (t) => t.pid?.[0].ff],
    ['brake', '#ff7f0e', (t) => t.pid?.[0].brake],
    ['torque', '#000000', (t) => t.pid?.[0].torque],
    ['S(e)', '#8c564b', (t) => t.pid?.[0].selective],
  ],
  link: [
    ['telemetry rx Hz', '#17becf', (t) => t.gcs.link_rx_hz],
    ['command age ms', '#d62728', (t) => (t.command_age_ms === 65535 ? null : t.command_age_ms)],
  ],
};

export class Plots {
  constructor(container) {
    this.available = typeof window.uPlot === 'function';
    this.data = {};
    this.charts = {};
    this.dirty = false;
    this.t0 = null;  // the first sample's time: the x axis is seconds since the page opened
    if (!this.available) {
      container.textContent = 'Plots unavailable: uPlot was not vendored (run scripts/install-deps.sh, then rebuild).';
      return;
    }
    for (const [name, series] of Object.entries(SERIES)) {
      const div = document.createElement('div');
      div.className = 'plot';
      container.appendChild(div);
      this.data[name] = [[], ...series.map(() => [])];
      const opts = {
        title: name,
        width: Math.min(520, container.clientWidth || 520),
        height: 150,
        scales: { x: { time: false } },
        axes: [{ label: 's' }, {}],
        series: [{ label: 't' }, ...series.map(([label, stroke]) => ({ label, stroke, width: 1.5, spanGaps: false }))],
        legend: { live: false },
      };
      this.charts[name] = new window.uPlot(opts, this.data[name], div);
    }
    setInterval(() => this.redraw(), 100);
  }

  add(t) {
    if (!this.available) return;
    if (this.t0 === null) this.t0 = t.time_ms;
    const time = (t.time_ms - this.t0) / 1000;
    for (const [name, series] of Object.entries(SERIES)) {
      const d = this.data[name];
      d[0].push(time);
      series.forEach(([, , pick], i) => {
        const v = pick(t);
        d[i + 1].push(typeof v === 'number' ? v : null);
      });
    }
    // One excess for every column, computed before any is trimmed (trimming x first used to
    // leave the y columns growing forever and the plots frozen after 21 s).
    const excess = this.data.attitude[0].length - MAX_POINTS;
    if (excess > 0) {
      for (const d of Object.values(this.data)) for (const column of d) column.splice(0, excess);
    }
    this.dirty = true;
  }

  // For the browser test: points kept, whether every column has as many, the newest x (s).
  summary() {
    const lengths = Object.values(this.data).flatMap((d) => d.map((c) => c.length));
    const x = this.data.attitude ? this.data.attitude[0] : [];
    return { points: x.length, max: MAX_POINTS, aligned: lengths.every((n) => n === x.length),
             newest_s: x.length ? x[x.length - 1] : null };
  }

  redraw() {
    if (!this.dirty) return;
    this.dirty = false;
    for (const [name, chart] of Object.entries(this.charts)) chart.setData(this.data[name]);
  }
}
