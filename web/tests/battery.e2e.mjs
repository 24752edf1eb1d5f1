// The pilot is told when the pack runs down: against `swiftlet sim` with a 10 mAh pack
// (battery_e2e.sh), arm and hover from the page until the drone grades the battery low, then
// critical. The header says what to do, the battery cell changes colour, the drone's own
// announcement reaches the message list, and /api/telemetry agrees.
// usage: node battery.e2e.mjs URL ARTIFACT_DIR
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { fail, launch, poll, telemetry, until } from './browser.mjs';

const [url, artifacts] = process.argv.slice(2);
if (!url || !artifacts) {
  console.error('usage: node battery.e2e.mjs URL ARTIFACT_DIR');
  process.exit(2);
}
mkdirSync(artifacts, { recursive: true });
const context = await launch();
try {
  const page = await context.newPage();
  await page.goto(url);
  const text = (id) => page.textContent('#' + id);
  await until('connected, DISARMED', async () => (await text('connection')) === 'connected' &&
              (await text('state')) === 'DISARMED', 10000);
  // A full pack: the cell reading, no warning.
  await until('the battery cell shows the pack', async () => /^4\.\d\d V \(1S, 4\.\d\d V\/cell\)$/.test(await text('battery')), 3000);
  if (await page.isVisible('#battery-warning')) fail('a warning with a full pack: ' + (await text('battery-warning')));

  await page.keyboard.down('Space');  // deadman
  await page.waitForTimeout(200);
  await page.click('#arm');
  await page.click('#arm');
  if (!(await poll(async () => (await telemetry(url)).state === 'ARMED', 3000))) fail('not armed: ' + (await text('refusal')));
  // Throttle up to about hover: the pack drains in seconds.
  await page.keyboard.down('KeyW');
  await page.waitForFunction(() => /throttle (\d+) %/.exec(document.getElementById('input').textContent)?.[1] >= 75,
                             null, { polling: 10, timeout: 5000 }).catch(() => {});
  await page.keyboard.up('KeyW');
  const armedAt = Date.now();

  for (const [level, advice] of [['low', 'land soon'], ['critical', 'land now']]) {
    await until(`the header warning "${level}"`, async () => await page.isVisible('#battery-warning') &&
      new RegExp(`^battery ${level} \\d\\.\\d\\d V/cell — ${advice}$`).test(await text('battery-warning')), 30000);
    const badge = await page.getAttribute('#battery-warning', 'class');
    if (!badge.split(' ').includes(level)) fail(`warning badge class "${badge}" for ${level}`);
    if ((await page.getAttribute('#battery', 'class')) !== 'battery-' + level) fail('battery cell not marked ' + level);
    await until(`the drone's "battery ${level}:" announcement in the messages`, async () =>
      (await text('messages')).includes(`battery ${level}: `), 3000);
    const t = await telemetry(url);
    if (t.battery_level !== level || t.battery_cells !== 1) fail(`/api/telemetry: ${t.battery_level}, ${t.battery_cells} cells`);
    console.log(`${level} after ${((Date.now() - armedAt) / 1000).toFixed(1)} s at ${t.battery_v.toFixed(2)} V: "${await text('battery-warning')}"`);
  }
  await page.screenshot({ path: join(artifacts, 'battery-critical.png'), clip: { x: 0, y: 0, width: 1100, height: 120 } });
  await page.keyboard.press('KeyX');
  console.log('ok: low and critical shown in the header, the cell and the messages');
} finally {
  await context.close();
}
