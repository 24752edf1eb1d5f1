// The ground station page in a real browser (Debian's chromium driven by playwright-core):
// the page loads, the video <img> shows frames that change, telemetry numbers update.
// usage: node page.e2e.mjs URL ARTIFACT_DIR     (exit 1 with a message on the first failure)
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { fail, launch } from './browser.mjs';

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

  // The video element decodes frames, and they change over time.
  await page.waitForFunction(() => document.getElementById('video').naturalWidth === 640,
                             null, { timeout: 10000 }).catch(() => fail('no video frame decoded'));
  const video = page.locator('#video');
  const first = await video.screenshot();
  let changed = false;
  for (let i = 0; i < 20 && !changed; ++i) {
    await page.waitForTimeout(250);
    changed = !first.equals(await video.screenshot());
  }
  if (!changed) fail('the video image never changed');
  const stats = await page.textContent('#video-stats');
  if (!/FPS, [0-9.]+ % concealed/.test(stats)) fail('video statistics missing: ' + stats);

  await page.screenshot({ path: join(artifacts, 'ground-station.png') });
  console.log('ok: page loaded, telemetry updating, video changing; screenshot in ' + artifacts);
} finally {
  await context.close();
}
