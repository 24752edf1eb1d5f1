// Unit tests of the page's pure functions, in node (no browser): node web/tests/units.test.mjs
import assert from 'node:assert/strict';
import { headingLabel } from '../js/horizon.js';
import { armingStatus } from '../js/arming.js';
import { batteryStatus } from '../js/battery.js';
import { formatNumber, groupOf, isChanged, isGain, sliderStep } from '../js/param_format.js';
import { parseMultipart } from '../js/multipart.js';
import { ClockEstimate } from '../js/clock.js';

assert.equal(headingLabel(0), '000°');
assert.equal(headingLabel(359.7), '000°');  // rounds to 360, shown as 000
assert.equal(headingLabel(-0.2), '000°');
assert.equal(headingLabel(-90), '270°');
assert.equal(headingLabel(5.4), '005°');
assert.equal(headingLabel(725), '005°');
assert.equal(armingStatus({ state: 'DISARMED', arm_refusal: 'none' }), 'ready to arm');
assert.equal(armingStatus({ state: 'ARMED', arm_refusal: 'none' }), '');
assert.match(armingStatus({ state: 'DISARMED', arm_refusal: 'throttle not low' }), /not ready: throttle not low — lower the throttle to zero/);
for (const r of ['no command link', 'release arm first', 'throttle not low', 'IMU unhealthy',
                 'attitude estimate not ready', 'tilted too far', 'control loop below rate']) {
  assert.match(armingStatus({ state: 'DISARMED', arm_refusal: r }), / — /, 'no advice for ' + r);
}
assert.equal(formatNumber(0.30000001192092896), '0.3');  // a float 0.3 through JSON
assert.equal(formatNumber(0.0024999999441206455), '0.0025');
assert.equal(formatNumber(400), '400');
assert.equal(formatNumber(NaN), '');
assert.equal(groupOf('rate.roll.kp'), 'rate');
assert.equal(groupOf('standalone'), 'standalone');
assert.ok(isGain('rate.roll.kp') && isGain('brake.pitch.kb') && !isGain('rate.roll.ilim'));
assert.equal(sliderStep(0, 0.05), '0.0002');
assert.equal(sliderStep(0, 50), '0.2');
assert.equal(sliderStep(0, 1), '0.005');
assert.ok(!isChanged(0.0024999999441206455, 0.0025) && isChanged(0.003, 0.0025));

// The MJPEG reader: parts whole, however the bytes are cut; headers read; bad lengths refused.
{
  const enc = new TextEncoder();
  const part = (id, capture, body) => enc.encode(`--swiftletframe\r\nContent-Type: image/jpeg\r\nContent-Length: ${body.length}\r\n` +
    `X-Frame-Id: ${id}\r\n` + (capture ? `X-Capture-Us: ${capture}\r\n` : '') + '\r\n' + body + '\r\n');
  const stream = new Uint8Array([...part(7, 123456789012, 'abcdef'), ...part(8, 0, 'x'.repeat(100000))]);
  for (const cut of [1, 3, 17, 4096, stream.length]) {
    const parts = [];
    const p = parseMultipart((x) => parts.push(x));
    for (let i = 0; i < stream.length; i += cut) assert.ok(p.push(stream.subarray(i, i + cut)));
    assert.equal(parts.length, 2, 'cut ' + cut);
    assert.equal(new TextDecoder().decode(parts[0].body), 'abcdef');
    assert.equal(parts[0].frameId, 7);
    assert.equal(parts[0].captureUs, 123456789012);
    assert.equal(parts[1].body.length, 100000);
    assert.equal(parts[1].captureUs, 0);  // not known: no header
  }
  const bad = (text) => parseMultipart(() => assert.fail('no part expected')).push(enc.encode(text));
  assert.equal(bad('--b\r\nContent-Type: image/jpeg\r\n\r\nxx'), false);  // no length
  assert.equal(bad('--b\r\nContent-Length: 99999999\r\n\r\n'), false);  // above 4 MB
  assert.equal(bad('--b\r\nContent-Length: -1\r\n\r\n'), false);
  assert.equal(bad('x'.repeat(9000)), false);  // no end of headers within 8 KB
}
// The clock estimate: the answer with the shortest round trip sets the offset.
{
  const c = new ClockEstimate();
  assert.ok(!c.valid);
  // Station clock = page + 1000 ms. Round trips 10 ms (asymmetric: 9 out, 1 back), 2 ms, 30 ms.
  c.add(100, (100 + 9 + 1000) * 1000, 110);
  c.add(200, (200 + 1 + 1000) * 1000, 202);
  c.add(300, (300 + 20 + 1000) * 1000, 330);
  assert.equal(c.rttMs, 2);
  assert.equal(c.offsetMs, 1000);
  assert.equal(c.gcsMs(5000), 6000);
  for (let i = 0; i < 8; i++) c.add(400 + i, (400 + i + 5 + 1000) * 1000, 400 + i + 10);  // the 2 ms one ages out
  assert.equal(c.rttMs, 10);
  assert.equal(c.offsetMs, 1000);
  c.add(500, NaN, 501);  // a malformed answer changes nothing
  assert.equal(c.rttMs, 10);
}
// The battery as the drone grades it: the header warns only when low or critical, in the pack's
// own cells' terms.
assert.deepEqual(batteryStatus({ battery_v: 7.62, battery_cells: 2, battery_level: 'ok' }),
                 { text: '7.62 V (2S, 3.81 V/cell)', level: 'ok', warning: '' });
assert.deepEqual(batteryStatus({ battery_v: 3.45, battery_cells: 1, battery_level: 'low' }),
                 { text: '3.45 V (1S, 3.45 V/cell)', level: 'low', warning: 'battery low 3.45 V/cell — land soon' });
assert.equal(batteryStatus({ battery_v: 9.7, battery_cells: 3, battery_level: 'critical' }).warning,
             'battery critical 3.23 V/cell — land now');
assert.deepEqual(batteryStatus({ battery_v: 0.1, battery_cells: 0, battery_level: 'none' }),
                 { text: 'not measured', level: 'none', warning: '' });
console.log('web units: ok');
