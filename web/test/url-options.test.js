// The pages' URL options: a value a page cannot use is said (UrlOptions.errors, shown on the render
// page's HUD and the visualizer's status line) and replaced by the default or clamped, never dropped
// without a word (?horizon=-50 used to read as "prediction on −29 ms", ?neck=true as off).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { UrlOptions } from '../shared/url-options.js';

test('good values are used, absent ones take the default, with no error', () => {
  const o = new UrlOptions('?neck=1&predict=0&horizon=20&source=QC');
  assert.equal(o.flag('neck', false), true);
  assert.equal(o.flag('predict', true), false);
  assert.equal(o.flag('lens', false), false);
  assert.equal(o.number('horizon', 0, { min: 0, max: 100, unit: 'ms' }), 20);
  assert.equal(o.number('k1', 0.34), 0.34);
  assert.equal(o.choice('source', ['QH', 'QC'], 'QH'), 'QC');
  assert.deepEqual(o.errors, []);
});

test('bad values: the default or the clamped value, and a sentence for each', () => {
  const o = new UrlOptions('?neck=true&horizon=-50&k1=abc&k2=&source=qc&predict=no');
  assert.equal(o.flag('neck', false), false);
  assert.equal(o.number('horizon', 0, { min: 0, max: 100, unit: 'ms' }), 0);
  assert.equal(o.number('k1', 0.34), 0.34);
  assert.equal(o.number('k2', 0.25), 0.25, 'an empty value is not 0');
  assert.equal(o.choice('source', ['QH', 'QC'], 'QH'), 'QH');
  assert.equal(o.flag('predict', true), true);
  assert.deepEqual(o.errors, [
    '?neck=true: use 1 or 0; using 0',
    '?horizon=-50 is outside 0 to 100 ms; using 0 ms',
    '?k1=abc is not a number; using 0.34',
    '?k2= is not a number; using 0.25',
    'unknown ?source=qc (use QH or QC); using QH',
    '?predict=no: use 1 or 0; using 1',
  ]);
  const high = new UrlOptions('?horizon=500');
  assert.equal(high.number('horizon', 0, { min: 0, max: 100, unit: 'ms' }), 100);
  assert.deepEqual(high.errors, ['?horizon=500 is outside 0 to 100 ms; using 100 ms']);
});

test('?mode: a digit is sent on connect, absent lets the page ask, none and bad values send nothing', () => {
  const cases = [['', { explicit: null, automatic: true }], ['?mode=5', { explicit: '5', automatic: false }],
    ['?mode=none', { explicit: null, automatic: false }], ['?mode=9', { explicit: null, automatic: false }]];
  for (const [search, expected] of cases) {
    const o = new UrlOptions(search);
    assert.deepEqual(o.streamMode(), expected, search);
    assert.deepEqual(o.errors, search === '?mode=9' ? ['unknown ?mode=9 (use 0-7 or none); no mode sent'] : [], search);
  }
});
