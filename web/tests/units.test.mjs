// Unit tests of the page's pure functions, in node (no browser): node web/tests/units.test.mjs
import assert from 'node:assert/strict';
import { headingLabel } from '../js/horizon.js';

assert.equal(headingLabel(0), '000°');
assert.equal(headingLabel(359.7), '000°');  // rounds to 360, shown as 000
assert.equal(headingLabel(-0.2), '000°');
assert.equal(headingLabel(-90), '270°');
assert.equal(headingLabel(5.4), '005°');
assert.equal(headingLabel(725), '005°');
console.log('web units: ok');
