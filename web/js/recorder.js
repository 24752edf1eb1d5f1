// Telemetry recording in the page: every snapshot while recording, as CSV on download. Bounded
// at one hour at 50 Hz (180 000 rows, ~30 MB); recording stops there and says so.
const MAX_ROWS = 180000;
export const CSV_COLUMNS = [
  ['time_ms', (t) => t.time_ms.toFixed(1)],
  ['state', (t) => t.state],
  ['failsafe', (t) => t.failsafe],
  ['mode', (t) => t.mode],
  ['roll_deg', (t) => t.roll_deg],
  ['pitch_deg', (t) => t.pitch_deg],
  ['yaw_deg', (t) => t.yaw_deg],
  ['p_dps', (t) => t.rate_dps[0]],
  ['q_dps', (t) => t.rate_dps[1]],
  ['r_dps', (t) => t.rate_dps[2]],
  ['target_roll', (t) => t.target_roll],
  ['target_pitch', (t) => t.target_pitch],
  ['target_yaw_rate', (t) => t.target_yaw_rate],
  ['throttle', (t) => t.throttle],
  ['m1', (t) => t.motors[0]],
  ['m2', (t) => t.motors[1]],
  ['m3', (t) => t.motors[2]],
  ['m4', (t) => t.motors[3]],
  ['height_m', (t) => t.height_m],
  ['battery_v', (t) => t.battery_v],
  ['loop_rate_hz', (t) => t.loop_rate_hz],
  ['jitter_p99_us', (t) => t.jitter_p99_us],
  ['link_rx_hz', (t) => t.gcs.link_rx_hz],
  ['command_age_ms', (t) => t.command_age_ms],
];

const cell = (v) => (v === null || v === undefined ? '' : typeof v === 'number' ? String(+v.toFixed(5)) : String(v));

export class Recorder {
  constructor() {
    this.rows = [];
    this.recording = false;
    this.full = false;
  }
  start() {
    this.rows = [];
    this.full = false;
    this.recording = true;
  }
  stop() { this.recording = false; }
  add(t) {
    if (!this.recording) return;
    if (this.rows.length >= MAX_ROWS) {
      this.recording = false;
      this.full = true;
      return;
    }
    this.rows.push(CSV_COLUMNS.map(([, pick]) => cell(pick(t))).join(','));
  }
  csv() { return [CSV_COLUMNS.map(([name]) => name).join(','), ...this.rows].join('\n') + '\n'; }
  download() {
    const blob = new Blob([this.csv()], { type: 'text/csv' });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = 'swiftlet-' + new Date().toISOString().replace(/[:.]/g, '-') + '.csv';
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }
}
