// Unit tests of the page's pure functions, in node (no browser): node web/tests/units.test.mjs
import assert from 'node:assert/strict';
import { headingLabel } from '../js/horizon.js';
import { armingStatus } from '../js/arming.js';
import { formatNumber, groupOf, isChanged, isGain, sliderStep } from '../js/param_format.js';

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
console.log('web units: ok');
