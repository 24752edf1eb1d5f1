// Shared by the browser tests: Debian's chromium through playwright-core with a fresh profile,
// a failure that says what went wrong, and the ground station's telemetry read from outside the page.
import { chromium } from 'playwright-core';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export const fail = (why) => {
  console.error('FAIL: ' + why);
  process.exit(1);
};

export async function launch() {
  // A fresh profile each run (playwright passes it as --user-data-dir).
  return chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), 'swiftlet-chromium-')), {
    executablePath: '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1100, height: 640 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
  });
}

export async function telemetry(url) {
  const r = await fetch(new URL('api/telemetry', url), { cache: 'no-store' });
  return r.json();
}

// Polls `probe` (async) every 50 ms until it returns something truthy, which is returned; null
// after `timeoutMs`.
export async function poll(probe, timeoutMs) {
  const end = Date.now() + timeoutMs;
  for (;;) {
    const v = await probe();
    if (v !== null && v !== undefined && v !== false) return v;
    if (Date.now() > end) return null;
    await new Promise((r) => setTimeout(r, 50));
  }
}

// As poll, but a time-out fails the test, saying what was awaited.
export async function until(what, probe, timeoutMs) {
  const v = await poll(probe, timeoutMs);
  if (v === null) fail(what + ' (waited ' + timeoutMs / 1000 + ' s)');
  return v;
}
