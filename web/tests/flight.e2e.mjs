// Flying the simulated drone from the page in a real browser (Debian's chromium driven by
// playwright-core), against `swiftlet sim` + `swiftlet gcs`:
//  1. a parameter set from the panel reaches the drone and reads back; a refused one says why;
//  2. hold the deadman, arm from the page, raise the throttle with the keyboard: the drone
//     climbs; lower it: it lands; disarm: it reports DISARMED;
//  3. recording: the CSV download has a header and one row per snapshot;
//  4. climb again and bank, then close the page mid-flight: the drone's failsafe levels it,
//     lands it and disarms it, seen from outside the page (/api/telemetry).
// usage: node flight.e2e.mjs URL ARTIFACT_DIR
import { mkdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fail, launch, poll, telemetry, until } from './browser.mjs';

const [url, artifacts] = process.argv.slice(2);
if (!url || !artifacts) {
  console.error('usage: node flight.e2e.mjs URL ARTIFACT_DIR');
  process.exit(2);
}
mkdirSync(artifacts, { recursive: true });
const log = (s) => console.log(new Date().toISOString().slice(11, 23) + ' ' + s);
const height = async () => (await telemetry(url)).height_m;

async function openPage(context) {
  const page = await context.newPage();
  await page.goto(url);
  await page.waitForFunction(() => document.getElementById('connection').textContent === 'connected' &&
                             document.getElementById('state').textContent === 'DISARMED', null,
                             { timeout: 10000 }).catch(() => fail('page never connected with the drone DISARMED'));
  return page;
}

// Deadman held, arm confirmed on the page; waits for ARMED.
async function arm(page) {
  await page.keyboard.down('Space');
  await page.waitForTimeout(200);
  await page.click('#arm');
  await page.click('#arm');
  if (!(await poll(async () => (await telemetry(url)).state === 'ARMED', 3000))) {
    fail('not armed from the page: ' + (await page.textContent('#refusal')) + ' ' + (await page.textContent('#page-error')));
  }
}

// The page's own throttle (the keyboard's), in percent, as the page shows it.
async function pageThrottle(page) {
  const m = /throttle (\d+) %/.exec(await page.textContent('#input'));
  return m ? Number(m[1]) : NaN;
}

// Holds W or S until the page's throttle reaches `percent`: steered by what the page shows, not
// by how long a key is held, so a loaded machine does not change the flight.
async function setThrottle(page, percent) {
  const up = (await pageThrottle(page)) < percent;
  const key = up ? 'KeyW' : 'KeyS';
  await page.keyboard.down(key);
  // Watched inside the page (every 10 ms), so the key is released within a step or two.
  await page.waitForFunction(([target, rising]) => {
    const m = /throttle (\d+) %/.exec(document.getElementById('input').textContent);
    return m && (rising ? Number(m[1]) >= target : Number(m[1]) <= target);
  }, [percent, up], { polling: 10, timeout: 5000 }).catch(() => {});
  await page.keyboard.up(key);
  log('throttle now ' + (await pageThrottle(page)) + ' %');
}

// Raises the throttle to 88 % and waits until the drone is above `metres`.
async function climb(page, metres) {
  await setThrottle(page, 88);
  let t = null;
  await poll(async () => (t = await telemetry(url)).height_m > metres, 10000);
  if (!(t.height_m > metres)) {
    fail(`drone not above ${metres} m: ${t.state}, height ${t.height_m}, throttle ${t.throttle}, motors ${t.motors}`);
  }
  log('height ' + t.height_m.toFixed(2) + ' m');
}

const context = await launch();
try {
  const openedAt = Date.now();
  const page = await openPage(context);

  // 1. Parameters.
  await page.click('#param-read');
  await page.waitForFunction(() => document.querySelectorAll('#params tbody tr').length >= 60, null,
                             { timeout: 10000 }).catch(() => fail('parameter list never arrived'));
  // Grouped and closed: the whole table does not make the page kilometres long.
  const panelHeight = await page.evaluate(() => document.getElementById('params').getBoundingClientRect().height);
  if (panelHeight > 900) fail(`the parameter panel is ${panelHeight} px tall with its groups closed`);
  await page.fill('#param-filter', 'rate.roll');  // opens the group with the matches
  const row = page.locator('#params tr[data-name="rate.roll.kp"]');
  const value = row.locator('input.value');
  if (!(await row.isVisible())) fail('filtering for rate.roll did not show rate.roll.kp');
  const cells = await row.textContent();
  if (!/proportional gain/.test(cells) || !/default 0\.0025/.test(cells) || !/0 … 0\.05 torque/.test(cells)) {
    fail('rate.roll.kp row lacks its description, default or range: ' + cells);
  }
  if ((await row.locator('input.slider').count()) !== 1) fail('no slider for a gain');
  const before = Number(await value.inputValue());
  const wanted = +(before * 1.25).toPrecision(4);
  await value.fill(String(wanted));
  await value.press('Enter');
  await until('rate.roll.kp set', async () => (await row.locator('td.result').textContent()) === 'ok' &&
              Math.abs(Number(await value.inputValue()) - wanted) < 1e-6, 5000);
  if ((await row.locator('.marker').textContent()) !== 'changed') fail('no "changed" marker after a set');
  await value.fill('100000');
  await value.press('Enter');
  await until('out-of-range value refused by the drone', async () =>
    /range/.test(await row.locator('td.result').textContent()), 5000);
  if (Math.abs(Number(await value.inputValue()) - wanted) > 1e-6) fail('refused value was kept');
  // Read the whole table again: the drone still holds the accepted value.
  await page.click('#param-read');
  await page.waitForTimeout(1500);
  if (Math.abs(Number(await value.inputValue()) - wanted) > 1e-6) fail('value did not read back');
  // Reset to the drone's default.
  await row.locator('button.reset').click();
  await until('reset to default', async () => Math.abs(Number(await value.inputValue()) - 0.0025) < 1e-9 &&
              (await row.locator('.marker').textContent()) === '', 5000);
  // A boot-only parameter: tagged, and a change (disarmed) waits for the next start.
  await page.fill('#param-filter', 'ctl.rate_hz');
  const rateRow = page.locator('#params tr[data-name="ctl.rate_hz"]');
  if (!/boot-only/.test(await rateRow.textContent())) fail('ctl.rate_hz is not tagged boot-only');
  await rateRow.locator('input.value').fill('800');
  await rateRow.locator('input.value').press('Enter');
  await until('ctl.rate_hz stored for the next start', async () =>
    (await rateRow.locator('td.result').textContent()) === 'ok: applies at the next start (running 400)', 5000);
  await rateRow.locator('button.reset').click();
  await until('ctl.rate_hz back to 400', async () => (await rateRow.locator('td.result').textContent()) === 'ok', 5000);
  await page.fill('#param-filter', '');
  await page.locator('#param-filter').blur();  // keys typed into a field are not the pilot's
  log(`parameters: panel ${panelHeight.toFixed(0)} px closed; rate.roll.kp ${before} -> ${wanted}, read back; 1e5 refused; reset to 0.0025; ctl.rate_hz 800 shown as applying at the next start`);

  // Arming refused (throttle up): the page says why and what to do, and its switch goes back
  // off instead of staying latched; throttle to zero and it says "ready to arm".
  if (!/^not ready: no command link — hold the deadman/.test(await page.textContent('#refusal'))) {
    fail('without the deadman the page should say to hold it: ' + (await page.textContent('#refusal')));
  }
  await page.keyboard.down('Space');
  await setThrottle(page, 30);
  await page.click('#arm');
  await page.click('#arm');
  if (!(await poll(async () =>
    /^arming refused: throttle not low — lower the throttle to zero/.test(await page.textContent('#page-error')) &&
    (await page.textContent('#arm-switch')) === 'off', 4000))) {
    fail(`no refusal with advice: page says "${await page.textContent('#page-error')}", switch ` +
         `${await page.textContent('#arm-switch')}, status "${await page.textContent('#refusal')}", throttle ${await pageThrottle(page)} %`);
  }
  await page.keyboard.press('KeyX');
  await until('"ready to arm"', async () => (await page.textContent('#refusal')) === 'ready to arm', 3000);
  log('refused with throttle up (switch back off, advice shown); ready to arm at zero');

  // 2. Arm, climb, land, disarm; 3. record it.
  await page.click('#record');
  await arm(page);
  log('armed from the page');
  // This micro quad hovers near 72 % throttle (0.1 kg, 2 N of thrust at full command).
  await climb(page, 1.0);
  // The roll controller's terms reach their plot while flying (telemetry "pid", plots.js).
  const terms = await page.evaluate(() => {
    const d = window.swiftlet.plots.data['roll torque, S(e)'];
    const live = (column) => column.filter((v) => v !== null && v !== 0).length;
    return { torque: live(d[6]), selective: live(d[7]) };
  });
  if (!(terms.torque > 0 && terms.selective > 0)) fail('roll controller terms not plotted while flying: ' + JSON.stringify(terms));
  log(`roll controller terms plotted: ${terms.torque} non-zero torque points`);
  await setThrottle(page, 62);
  await until('drone landed', async () => (await height()) < 0.05, 20000);
  await page.keyboard.press('KeyX');  // throttle to zero
  await page.click('#disarm');
  await page.click('#disarm');
  await until('DISARMED after disarming from the page', async () => {
    const t = await telemetry(url);
    return t.state === 'DISARMED' && t.last_disarm === 'command';
  }, 3000);
  log('landed and disarmed');
  // The plots after more than 30 s of telemetry: still moving (the newest point is recent) and
  // bounded (the rolling window trims every column alike).
  // Until the 20 s window is full, then 3 s more, so the trimming is exercised.
  await until('the plot window full', async () =>
    page.evaluate(() => { const p = window.swiftlet.plots.summary(); return p.points >= p.max; }), 40000);
  await page.waitForTimeout(3000);
  const plotted = await page.evaluate(() => window.swiftlet.plots.summary());
  const pageSeconds = (Date.now() - openedAt) / 1000;
  if (!plotted.aligned) fail('plot columns differ in length: ' + JSON.stringify(plotted));
  if (plotted.points > plotted.max) fail(`plots keep ${plotted.points} points, more than ${plotted.max}`);
  if (!(plotted.newest_s > pageSeconds - 3)) fail(`plots frozen: newest point at ${plotted.newest_s} s, page open ${pageSeconds.toFixed(1)} s`);
  log(`plots after ${pageSeconds.toFixed(0)} s: ${plotted.points} points (max ${plotted.max}), newest at ${plotted.newest_s.toFixed(1)} s`);
  await page.click('#record');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#download')]);
  const csvPath = join(artifacts, 'flight.csv');
  await download.saveAs(csvPath);
  const lines = readFileSync(csvPath, 'utf8').trim().split('\n');
  const header = lines[0].split(',');
  if (header[0] !== 'time_s' || header[1] !== 'tick') fail('CSV header: ' + lines[0]);
  const column = (name) => lines.slice(1).map((l) => l.split(',')[header.indexOf(name)]);
  if (lines.slice(1).some((l) => l.split(',').length !== header.length)) fail('a CSV row with a wrong column count');
  const heights = column('height_m').map(Number);
  const times = column('time_s').map(Number);
  const ticks = column('tick').map(Number);
  if (lines.length < 100 || Math.max(...heights) < 1.0) fail(`CSV: ${lines.length} lines, max height ${Math.max(...heights)}`);
  if (times[0] !== 0) fail('CSV time does not start at 0: ' + times[0]);
  if (column('command_age_ms').includes('65535')) fail('placeholder 65535 in command_age_ms');
  const rowsPerS = (lines.length - 2) / (times[times.length - 1] - times[0]);
  // Every snapshot: the drone's tick advances by 8 per row at 400 Hz / 50 Hz when none is lost.
  const gaps = ticks.slice(1).filter((t, i) => t - ticks[i] > 12).length;
  // Every snapshot reaches the page (batched when it was busy). A gap is a snapshot the drone
  // itself did not send: with chromium on the same 2 cores its comms thread is sometimes late
  // by a period (without the browser, `link record` beside the page got 1000 of 1000 in 20 s;
  // with it, 48.3-49.6 rows/s). Before every snapshot was kept, the page had 37, then 48.0.
  if (rowsPerS < 47.5) fail(`CSV: ${rowsPerS.toFixed(1)} rows/s, not every snapshot of 50 Hz telemetry (${gaps} gaps)`);
  log(`CSV: ${lines.length - 1} rows, ${rowsPerS.toFixed(1)} rows/s, ${gaps} gaps, max height ${Math.max(...heights).toFixed(2)} m`);
  // Failsafe from the page itself: the deadman released in flight. The page cuts its throttle at
  // once, and when the drone has landed and disarmed, its arm switch is off too.
  await arm(page);
  await climb(page, 1.0);
  await setThrottle(page, 72);
  await page.keyboard.up('Space');
  await until('FAILSAFE after the deadman was released', async () => (await telemetry(url)).state === 'FAILSAFE', 2000);
  await until('the page throttle cut in failsafe', async () => (await pageThrottle(page)) === 0, 1000);
  await until('landed and disarmed by the failsafe', async () => (await telemetry(url)).state === 'DISARMED', 40000);
  await until('the arm switch off after the drone disarmed', async () =>
    (await page.textContent('#arm-switch')) === 'off' && /disarmed/.test(await page.textContent('#page-error')), 2000);
  log('deadman released in flight: failsafe, page throttle 0, landed, switch off');

  // 4. Failsafe when the page goes away mid-flight.
  await page.waitForTimeout(500);
  await arm(page);
  await climb(page, 2.0);
  // A little above hover for 2.5 s, so the drone has learnt its hover throttle before the
  // failsafe uses it.
  await setThrottle(page, 77);
  await page.waitForTimeout(2500);
  // Banked to the right when the page goes: the failsafe has to level the drone.
  await page.keyboard.down('ArrowRight');
  await page.waitForTimeout(600);
  await page.screenshot({ path: join(artifacts, 'ground-station-flying.png'), fullPage: true,
                         clip: { x: 0, y: 0, width: 1100, height: 1700 } });
  const banked = await telemetry(url);
  if (!(banked.roll_deg > 5)) fail(`roll stick gave ${banked.roll_deg}° of bank`);
  await page.close();  // the WebSocket goes with it; the ground station stops sending
  log(`page closed at ${banked.height_m.toFixed(2)} m, banked ${banked.roll_deg.toFixed(1)}°`);
  const closedAt = Date.now();
  await until('FAILSAFE after the page closed', async () => (await telemetry(url)).state === 'FAILSAFE', 2000);
  log(`FAILSAFE ${Date.now() - closedAt} ms after the page closed`);
  let maxTilt = 0;
  const t0 = Date.now();
  let samples = 0;
  const last = await until('failsafe landed and disarmed', async () => {
    const t = await telemetry(url);
    // Level from 1 s into the failsafe, while still in the air.
    if (Date.now() - t0 > 1000 && t.height_m > 0.2) {
      maxTilt = Math.max(maxTilt, Math.abs(t.roll_deg), Math.abs(t.pitch_deg));
    }
    if (Date.now() - t0 > 1000 && t.height_m > 0.2) ++samples;
    return t.state === 'DISARMED' ? t : null;
  }, 40000);
  if (last.last_disarm !== 'landed') fail('failsafe ended by ' + last.last_disarm + ', not by landing');
  if (samples < 5) fail(`only ${samples} samples in the air after the failsafe levelled`);
  if (maxTilt > 5) fail(`not level in failsafe: ${maxTilt.toFixed(1)}°`);
  if (last.height_m > 0.05) fail(`disarmed at ${last.height_m} m`);
  log(`failsafe: level within ${maxTilt.toFixed(1)}°, landed and disarmed in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  console.log('ok: parameters, arm/climb/land/disarm, CSV, failsafe on page close');
} finally {
  await context.close();
}
