// The ground station page in a real browser (Debian's chromium driven by playwright-core):
// the page loads, the video canvas shows frames that change, telemetry numbers update, and the
// page's own video figures (frames it drew per second, camera-to-screen latency) are sane.
// usage: node page.e2e.mjs URL ARTIFACT_DIR     (exit 1 with a message on the first failure)
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { fail, launch, telemetry } from './browser.mjs';

const [url, artifacts] = process.argv.slice(2);
if (!url || !artifacts) {
  console.error('usage: node page.e2e.mjs URL ARTIFACT_DIR');
  process.exit(2);
}
mkdirSync(artifacts, { recursive: true });
const context = await launch();
try {
  const page = context.pages()[0] ?? (await context.newPage());
  await page.goto(url);
  if ((await page.title()) !== 'Swiftlet ground station') fail('title: ' + (await page.title()));

  // Telemetry arrives and updates.
  await page.waitForFunction(() => document.getElementById('state').textContent === 'DISARMED',
                             null, { timeout: 10000 }).catch(() => fail('state never DISARMED'));
  const loop = await page.textContent('#loop');
  if (!/Hz$/.test(loop)) fail('loop rate not shown: ' + loop);
  const yaw1 = await page.textContent('#jitter');
  await page.waitForFunction((before) => document.getElementById('jitter').textContent !== before ||
                                         document.getElementById('roll').textContent !== '–',
                             yaw1, { timeout: 5000 }).catch(() => fail('telemetry numbers never update'));

  // What wakes the control loop (swiftlet sim's default: a timer, the IMU on its own clock) and
  // how old the IMU sample is at the step.
  const wake = await page.textContent('#wake');
  if (wake !== 'timer') fail('wake source not shown: ' + wake);
  await page.waitForFunction(() => /^[0-9]+ \/ [0-9]+ µs$/.test(document.getElementById('sample-age').textContent),
                             null, { timeout: 5000 }).catch(() => fail('IMU sample age not shown'));

  // The page draws frames (the canvas is 640 x 480 once one is drawn), and they change.
  await page.waitForFunction(() => window.swiftlet.video.drawn > 0 && document.getElementById('video').width === 640,
                             null, { timeout: 10000 }).catch(() => fail('no video frame drawn'));
  const video = page.locator('#video');
  const first = await video.screenshot();
  let changed = false;
  for (let i = 0; i < 20 && !changed; ++i) {
    await page.waitForTimeout(250);
    changed = !first.equals(await video.screenshot());
  }
  if (!changed) fail('the video image never changed');
  // Honest numbers: frames drawn per second near what the drone sends, and camera-to-screen
  // latency from the capture time (its clock synchronised), not the receiver's internal time.
  await page.waitForTimeout(4000);
  const v = await page.evaluate(() => window.swiftlet.video.summary());
  const sent = (await telemetry(url)).video.sent_fps;
  // Only that it is reported: the simulated camera's rate is the machine's to set (a sanitizer
  // build on a loaded 2-core machine sent 9.8 of its 25 FPS); the ratio below is the page's.
  if (!(sent > 0)) fail(`the drone's send rate not reported: ${sent}`);
  // At least 60 % (here 94-100 %; a sanitizer build's station delivers in bursts, and a burst
  // shows only its newest frame).
  if (!(v.fps >= 0.6 * sent)) fail(`the page draws ${v.fps} FPS of the ${sent} sent: ` + JSON.stringify(v));
  if (!(v.clock_rtt_ms < 100)) fail('no clock round trip: ' + JSON.stringify(v));
  if (!(v.latency_ms > 0 && v.latency_ms < 1000)) fail('camera-to-screen latency not sane: ' + JSON.stringify(v));
  const stats = await page.textContent('#video-stats');
  if (!/[0-9.]+ FPS shown, camera→screen [0-9]+ ms, [0-9.]+ % concealed/.test(stats)) fail('video statistics missing: ' + stats);
  console.log(`video: ${v.fps.toFixed(1)} FPS drawn of ${sent.toFixed(1)} sent, camera→screen ${v.latency_ms.toFixed(1)} ms ` +
              `(clock round trip ${v.clock_rtt_ms.toFixed(2)} ms), ${v.skipped} skipped; "${stats}"`);

  await page.screenshot({ path: join(artifacts, 'ground-station.png') });
  console.log('ok: page loaded, telemetry updating, video changing; screenshot in ' + artifacts);
} finally {
  await context.close();
}
