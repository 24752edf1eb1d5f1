// The drone goes away while the page stays connected to the ground station: within a second the
// page says "no telemetry for N s" and "no video frame for N s", greys the values, and still
// shows the ground station as connected (a different thing).
// usage: node stale.e2e.mjs URL SIM_PID
import { fail, launch, until } from './browser.mjs';

const [url, simPid] = process.argv.slice(2);
if (!url || !simPid) {
  console.error('usage: node stale.e2e.mjs URL SIM_PID');
  process.exit(2);
}
const context = await launch();
try {
  const page = await context.newPage();
  await page.goto(url);
  const text = (id) => page.textContent('#' + id);
  await until('fresh telemetry and video on the page', async () =>
    /^telemetry \d+ ms old$/.test(await text('telemetry-age')) && (await text('video-age')) === '', 10000);
  process.kill(Number(simPid), 'SIGKILL');  // pull the plug
  const killedAt = Date.now();
  await until('"no telemetry for" on the page', async () => /^no telemetry for \d/.test(await text('telemetry-age')), 3000);
  const seenAfter = Date.now() - killedAt;
  await until('"no video frame for" on the page', async () => /^no video frame for \d/.test(await text('video-age')), 3000);
  await page.waitForTimeout(1200);
  const age = await text('telemetry-age');
  if (!/^no telemetry for [1-9]/.test(age)) fail('the age does not grow: ' + age);
  if (!(await page.evaluate(() => document.body.classList.contains('telemetry-stale')))) fail('values not greyed');
  if ((await text('connection')) !== 'connected') fail('the page should still be connected to the ground station');
  if (seenAfter > 1000) fail(`stale telemetry shown only ${seenAfter} ms after the drone went away`);
  console.log(`ok: stale telemetry shown ${seenAfter} ms after the drone went away ("${age}")`);
} finally {
  await context.close();
}
