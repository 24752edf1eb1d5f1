// Telemetry recording in the page: every snapshot while recording, as CSV on download, in the
// one flight-log format (docs/flight-log.md) that `swiftlet link record` writes too: the ground
// station sends the header in its hello and each snapshot's fields with its telemetry, and the
// page only adds the recording's own time, from 0. Bounded at one hour at 50 Hz (180 000 rows,
// ~30 MB); recording stops there and says so.
const MAX_ROWS = 180000;

export class Recorder {
  constructor() {
    this.rows = [];
    this.recording = false;
    this.full = false;
    this.header = 'time_s';
    this.t0 = null;
  }
  setHeader(header) { this.header = header; }
  start() {
    this.rows = [];
    this.full = false;
    this.recording = true;
    this.t0 = null;
  }
  stop() { this.recording = false; }
  add(t) {
    if (!this.recording || typeof t.log !== 'string') return;
    if (this.rows.length >= MAX_ROWS) {
      this.recording = false;
      this.full = true;
      return;
    }
    if (this.t0 === null) this.t0 = t.time_ms;
    this.rows.push(((t.time_ms - this.t0) / 1000).toFixed(3) + ',' + t.log);
  }
  csv() { return [this.header, ...this.rows].join('\n') + '\n'; }
  download() {
    const blob = new Blob([this.csv()], { type: 'text/csv' });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = 'swiftlet-' + new Date().toISOString().replace(/[:.]/g, '-') + '.csv';
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }
}
