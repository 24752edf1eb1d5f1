// The drone's video in the page. It reads /video.mjpeg itself (fetch and a stream reader, not an
// <img>), so that it knows each frame's id and capture time (the part headers X-Frame-Id and
// X-Capture-Us, the camera's time on the station's clock) and when the page drew it:
//   FPS shown     frames drawn on the canvas in the last 2 s, as the eye gets them;
//   camera→screen the station-clock time of drawing (ClockSync) minus the capture time, median
//                 of the last 64 frames. Short by the drone link's minimum one-way delay (the
//                 station's estimate of the drone clock, ground/drone_clock.h) and by the
//                 display's refresh after drawing (up to 17 ms at 60 Hz).
// Decoding overlaps drawing; at each stage the newest frame wins (the others are counted as
// skipped), so the page never falls behind the stream. Bounded: a part header longer than 8 KB or a frame above
// 4 MB ends the stream, which is opened again a second later.
import { parseMultipart } from './multipart.js';

const WINDOW_MS = 2000;
const LATENCIES = 64;

export class VideoView {
  constructor(canvas, clock) {
    this.canvas = canvas;
    this.context = canvas.getContext('2d');
    this.clock = clock;
    this.drawnAt = [];      // performance.now() of frames drawn in the last WINDOW_MS
    this.latencies = [];    // ms
    this.drawn = 0;
    this.skipped = 0;
    this.errors = 0;
    this.lastDrawnMs = -Infinity;
    this.lastFrameId = 0;
    this.decoding = false;
    this.waiting = null;  // a part waiting to be decoded
    this.ready = null;    // a decoded frame waiting for the next animation frame
    this.open();
  }

  async open() {
    for (;;) {
      try {
        const response = await fetch('/video.mjpeg', { cache: 'no-store' });
        if (response.ok && response.body) await this.read(response.body.getReader());
      } catch {
        this.errors++;
      }
      await new Promise((r) => setTimeout(r, 1000));
    }
  }

  async read(reader) {
    const parser = parseMultipart((part) => this.offer(part));
    for (;;) {
      const { value, done } = await reader.read();
      if (done) return;
      if (!parser.push(value)) {  // malformed or oversized: start again
        this.errors++;
        reader.cancel().catch(() => {});
        return;
      }
    }
  }

  // Decoding and drawing overlap: a decoded frame waits for the next animation frame while the
  // following one decodes. At each stage the newest wins (a frame replaced while waiting to
  // decode, or decoded but not yet drawn, counts as skipped).
  offer(part) {
    if (this.decoding) {
      if (this.waiting) this.skipped++;
      this.waiting = part;
      return;
    }
    this.decoding = true;
    createImageBitmap(new Blob([part.body], { type: 'image/jpeg' }))
      .then((bitmap) => {
        if (this.ready) {
          this.ready.bitmap.close();
          this.skipped++;
        } else {
          requestAnimationFrame((now) => this.draw(now));
        }
        this.ready = { bitmap, part };
      })
      .catch(() => { this.errors++; })
      .finally(() => this.next());
  }

  draw(now) {
    const { bitmap, part } = this.ready;
    this.ready = null;
    if (this.canvas.width !== bitmap.width || this.canvas.height !== bitmap.height) {
      this.canvas.width = bitmap.width;
      this.canvas.height = bitmap.height;
    }
    this.context.drawImage(bitmap, 0, 0);
    bitmap.close();
    this.drawn++;
    this.lastDrawnMs = now;
    this.lastFrameId = part.frameId;
    this.drawnAt.push(now);
    while (this.drawnAt.length && this.drawnAt[0] < now - WINDOW_MS) this.drawnAt.shift();
    if (part.captureUs > 0 && this.clock.valid) {
      this.latencies.push(this.clock.gcsMs(now) - part.captureUs / 1000);
      if (this.latencies.length > LATENCIES) this.latencies.shift();
    }
  }

  next() {
    this.decoding = false;
    const w = this.waiting;
    this.waiting = null;
    if (w) this.offer(w);
  }

  // Frames drawn per second over the last WINDOW_MS (fewer when the stream stops).
  fps(now = performance.now()) {
    const recent = this.drawnAt.filter((t) => t >= now - WINDOW_MS);
    return (recent.length * 1000) / WINDOW_MS;
  }
  latencyMs() {
    if (this.latencies.length === 0) return NaN;
    const v = [...this.latencies].sort((a, b) => a - b);
    return v[Math.floor((v.length - 1) / 2)];
  }
  summary() {
    return { drawn: this.drawn, skipped: this.skipped, errors: this.errors, fps: this.fps(),
      latency_ms: this.latencyMs(), clock_rtt_ms: this.clock.rttMs, last_frame_id: this.lastFrameId,
      last_drawn_ms: this.lastDrawnMs };
  }
}
