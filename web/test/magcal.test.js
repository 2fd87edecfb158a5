// The magnetometer calibration on the host side: the board's `# magcal:` lines (the shared examples
// of test/data/magcal-lines.txt, which the C++ formatter test prints byte for byte) parse to
// progress and verdicts, the bridge forwards the `m` command, and the visualizer in headless
// Chromium shows the seconds left, the coverage and the verdict. The board is the fake board of
// helpers/ on a socat pty, replaying the lines when it receives `m`.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseLine, parseMagCalibration, isCommandByte } from '../shared/protocol.js';
import { startFakeBoardRig } from './helpers/fake-board-rig.js';
import { waitInPage } from './helpers/browser.js';

const REPO = fileURLToPath(new URL('../../', import.meta.url));
const examples = Object.fromEntries(readFileSync(path.join(REPO, 'test', 'data', 'magcal-lines.txt'), 'utf8')
  .split('\n').filter((l) => l.includes('|') && !l.startsWith('#'))
  .map((l) => [l.slice(0, l.indexOf('|')), l.slice(l.indexOf('|') + 1)]));

test('magcal lines parse to their phases and figures', () => {
  assert.equal(Object.keys(examples).length, 9);
  const start = parseLine(examples.START);
  assert.equal(start.kind, 'MESSAGE');
  assert.deepEqual(start.magcal, { phase: 'start', seconds: 20 });
  for (const [kind, line] of Object.entries(examples)) {
    if (!kind.startsWith('PROGRESS')) continue;
    const [, left, bins, noCentre] = kind.split(' ');
    const m = parseLine(line).magcal;
    assert.equal(m.phase, 'progress', line);
    assert.equal(m.hint, noCentre ? 'no centre yet: turn it further, upside down too' : null, line);
    assert.equal(m.secondsLeft, Number(left));
    assert.equal(m.bins, Number(bins));
    assert.equal(m.totalBins, 24);
    assert.equal(m.coverage, Number(bins) / 24);
  }
  const accepted = parseLine(examples.ACCEPTED).magcal;
  assert.equal(accepted.phase, 'accepted');
  assert.equal(accepted.stored, true);
  assert.match(accepted.detail, /^field 48\.2 uT, rms error 1\.2 %/);
  assert.equal(parseMagCalibration('WARNING: magcal: accepted, field 48.2 uT; in use but could not be stored in EEPROM').stored, false);
  for (const k of ['REFUSED_NO_SAMPLES', 'REFUSED_PLANAR']) {
    const m = parseLine(examples[k]).magcal;
    assert.equal(m.phase, 'refused');
    assert.match(m.detail, /send m to try again$/);
  }
  const misfit = parseLine(examples.MISFIT).magcal;
  assert.equal(misfit.phase, 'misfit');
  assert.match(misfit.detail, /^\(the field reads 60\.0 uT one way, 40\.0 uT another: 40\.0 %, limit 20 %\); .*send m to calibrate the board as it is now$/);
  // Other messages and malformed progress are not calibration messages.
  for (const text of ['mode: 2 THREED', 'calibrating: hold the board still (1000 samples)',
    'magcal: 3.0 s left, coverage 50 % (30 of 24 directions)', 'magcal: 3.0 s left', 'magcal:',
    // A start message must be the whole message and carry its duration: one with text before it
    // (another message quoting it) or without a number of seconds would start a countdown from nothing.
    `WARNING: ${examples.START.slice(2)}`, examples.START.slice(2).replace('for 20 s', 'for  s'),
    // Progress without its figures is not progress (an empty number would read as 0), and the
    // verdict must open the message, not be quoted inside another one.
    'magcal:  s left, coverage 50 % (12 of 24 directions)', 'magcal: 3.0 s left, coverage 50 % ( of 24 directions)',
    'note: magcal: accepted, field 48.2 uT',
    // No directions at all would be a coverage of 0/0 (NaN).
    'magcal: 3.0 s left, coverage 0 % (0 of 0 directions)']) {
    assert.equal(parseMagCalibration(text), null, text);
  }
  assert.equal(parseMagCalibration(undefined), null, 'not a string');
  assert.equal(parseLine('# mode: 2 THREED').magcal, undefined);
  assert.ok(isCommandByte('m'), 'm is a command the bridge forwards');
});

let rig; let board; let server; let browser;

before(async () => {
  rig = await startFakeBoardRig({ prefix: 'vrduino-magcal-', board: { rateHz: 100, mode: 2 }, viewport: { width: 960, height: 540 } });
  ({ board, server, browser } = rig);
});

after(async () => { await rig?.stop(); });

const until = (page, fn, arg, what, ms = 20000) => waitInPage(page, fn, arg, what, {
  ms,
  polling: 50,
  describe: async () => `panel ${JSON.stringify(await page.evaluate(() => window.vrduinoVisualizer?.magcal()).catch(() => null))}`,
});

test('visualizer: the m button starts it, the panel shows time, coverage and the verdict, and a misfit', async () => {
  const page = await browser.newPage();
  await page.goto(`${server.base}/visualizer.html`);
  await until(page, () => window.vrduinoVisualizer?.twins().QC.updates > 5, null, 'the page is live');
  assert.equal((await page.evaluate(() => window.vrduinoVisualizer.magcal())).hidden, true, 'hidden before m');

  const before = board.received.length;
  await page.click('button[data-cmd="m"]');
  const t0 = Date.now();
  while (!board.received.slice(before).includes('m')) {
    assert.ok(Date.now() - t0 < 10000, `the board never got m: ${board.received.slice(before)}`);
    await new Promise((r) => setTimeout(r, 20));
  }
  board.writeRaw(`${examples.START}\n${examples['PROGRESS 10.0 11']}\n`);
  const mid = await until(page, () => {
    const m = window.vrduinoVisualizer.magcal();
    return m.state?.phase === 'progress' && m;
  }, null, 'progress shown');
  assert.equal(mid.hidden, false);
  assert.match(mid.text, /10\.0 s left, coverage 46 % \(11 of 24 directions\)/);
  assert.ok(Math.abs(parseFloat(mid.time) - 50) < 0.1, `time bar ${mid.time} (10 of 20 s)`);
  assert.ok(Math.abs(parseFloat(mid.coverage) - 45.8) < 0.1, `coverage bar ${mid.coverage} (11 of 24)`);

  board.writeRaw(`${examples['PROGRESS 0.5 24']}\n${examples.ACCEPTED}\n`);
  const done = await until(page, () => {
    const m = window.vrduinoVisualizer.magcal();
    return m.state?.phase === 'accepted' && m;
  }, null, 'verdict shown');
  assert.match(done.text, /^Magnetometer calibration accepted: field 48\.2 uT/);
  assert.equal(parseFloat(done.coverage), 100);
  assert.ok(await page.evaluate(() => document.getElementById('magcal').classList.contains('ok')));

  board.writeRaw(`${examples.START}\n${examples.REFUSED_PLANAR}\n`);
  const refused = await until(page, () => {
    const m = window.vrduinoVisualizer.magcal();
    return m.state?.phase === 'refused' && m;
  }, null, 'refusal shown');
  assert.match(refused.text, /refused: too few orientations seen \(coverage 0 %, limit 75 %\)/);
  assert.ok(await page.evaluate(() => document.getElementById('magcal').classList.contains('bad')));

  // Later, without m: the board finds that the calibration in use no longer fits.
  board.writeRaw(`${examples.MISFIT}\n`);
  const misfit = await until(page, () => {
    const m = window.vrduinoVisualizer.magcal();
    return m.state?.phase === 'misfit' && m;
  }, null, 'misfit shown');
  assert.equal(misfit.hidden, false);
  assert.match(misfit.text, /^Magnetometer calibration does not fit this board any more \(the field reads 60\.0 uT one way/);
  assert.ok(await page.evaluate(() => document.getElementById('magcal').classList.contains('bad')));
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('visualizer: the start message, a verdict not stored is not green, verdicts hide after 30 s but not during a new calibration', { timeout: 120000 }, async () => {
  const page = await browser.newPage();
  await page.clock.install(); // the page's timers run in real time until fast-forwarded
  await page.goto(`${server.base}/visualizer.html?mode=none`);
  await until(page, () => window.vrduinoVisualizer?.twins().QC.updates > 5, null, 'the page is live');
  const phase = (p) => until(page, (want) => {
    const m = window.vrduinoVisualizer.magcal();
    return m.state?.phase === want && m;
  }, p, `${p} shown`);
  const panel = () => page.evaluate(() => ({
    ...window.vrduinoVisualizer.magcal(), classes: [...document.getElementById('magcal').classList].sort(),
  }));

  board.writeRaw(`${examples.START}\n`);
  const start = await phase('start');
  assert.equal(start.text, 'Magnetometer calibration: turn the board slowly through all orientations, upside down too (20 s)');
  assert.deepEqual([parseFloat(start.time), parseFloat(start.coverage), start.hidden], [0, 0, false]);

  board.writeRaw('# WARNING: magcal: accepted, field 48.2 uT; in use but could not be stored in EEPROM\n');
  await phase('accepted');
  assert.deepEqual((await panel()).classes, ['bad'], 'accepted but not stored: marked bad, not ok');
  // The page's clock also runs in real time: seconds of a busy machine fit in the margins.
  await page.clock.fastForward(25000);
  assert.equal((await panel()).hidden, false, '25 s after the verdict: shown');
  await page.clock.fastForward(10000);
  assert.equal((await panel()).hidden, true, '35 s after the verdict: hidden');

  board.writeRaw(`${examples.REFUSED_PLANAR}\n`);
  await phase('refused');
  await page.clock.fastForward(20000);
  assert.equal((await panel()).hidden, false, '20 s after the verdict: still shown');
  board.writeRaw(`${examples.START}\n${examples['PROGRESS 10.0 11']}\n`);
  await phase('progress');
  await page.clock.fastForward(20000); // 40 s after the verdict, 20 s into the new calibration
  const running = await panel();
  assert.equal(running.hidden, false, 'a calibration under way is not hidden by the last verdict\'s timer');
  assert.deepEqual(running.classes, [], 'no verdict colour while it runs');

  for (const kind of ['MISFIT', 'REFUSED_NO_SAMPLES']) {
    board.writeRaw(`${examples[kind]}\n`);
    await phase(kind === 'MISFIT' ? 'misfit' : 'refused');
    assert.equal((await panel()).hidden, false);
    await page.clock.fastForward(35000);
    assert.equal((await panel()).hidden, true, `${kind} hides after 30 s too`);
  }
  assert.deepEqual(page.errors, []);
  await page.close();
});
