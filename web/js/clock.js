// The ground station's clock as seen from the page, for timing the video the page draws. Every
// 2 s the page sends its time (performance.now()) and the station answers with its own steady
// clock; offset = station - (sent + received) / 2, from the answer with the shortest round trip
// of the last 8 (the one least delayed either way), so its error is at most half that round
// trip: well under a millisecond on one machine, a few ms over Wi-Fi. Pure arithmetic in
// ClockEstimate (tested in node); ClockSync does the messaging.
const SAMPLES = 8;
const PERIOD_MS = 2000;

export class ClockEstimate {
  constructor() { this.samples = []; }
  // One answer: the page's send time, the station's clock (µs), the page's receive time.
  add(sentMs, gcsUs, receivedMs) {
    const rtt = receivedMs - sentMs;
    if (!(rtt >= 0) || !Number.isFinite(gcsUs)) return;
    this.samples.push({ rtt, offset: gcsUs / 1000 - (sentMs + receivedMs) / 2 });
    if (this.samples.length > SAMPLES) this.samples.shift();
  }
  get valid() { return this.samples.length > 0; }
  best() { return this.samples.reduce((a, b) => (b.rtt < a.rtt ? b : a)); }
  get offsetMs() { return this.valid ? this.best().offset : NaN; }
  get rttMs() { return this.valid ? this.best().rtt : NaN; }
  // A page time (performance.now() scale) on the station's clock, ms.
  gcsMs(pageMs) { return pageMs + this.offsetMs; }
}

export class ClockSync extends ClockEstimate {
  constructor(connection) {
    super();
    connection.on('clock', (m) => this.add(m.page_ms, m.gcs_us, performance.now()));
    const ask = () => connection.send({ t: 'clock', page_ms: performance.now() });
    setInterval(ask, PERIOD_MS);
    setTimeout(ask, 200);  // soon after the socket opens
  }
}
