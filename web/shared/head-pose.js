// The render page's head orientation: which streamed quaternion it follows, the board mounting,
// re-centring, and prediction to frame time. Pure logic, fed with parsed protocol lines and local
// times in ms.
//
// What it follows is what arrives (docs: web/README.md, "Render page"):
// - HEAD lines (mode 7) carry both filters, the board time and the angular rate: the chosen filter
//   (`source`, QH by default) is followed, predicted to frame time.
// - QH / QC lines (mode 2 THREED, mode 5 QC) carry no time and no rate: the line of the chosen
//   filter is followed without prediction; when the chosen filter's lines do not arrive (mode 5 only
//   streams QC) the other filter's lines are followed instead.
// Re-centring removes the heading only (a rotation about the world vertical), so the horizon stays
// level.

import { multiply, normalize, normalizeOrNull, fromAxisAngle, headingRad, IDENTITY } from './quaternion.js';
import { predictOrientation } from './prediction.js';
import { MinOffsetClock } from './clock-sync.js';
import { DEFAULT_MOUNTING, headFromBoard } from './board-mounting.js';

const FILTERS = ['QH', 'QC'];
const WORLD_UP = [0, 1, 0];
const HOLD_NOTICE_MS = 1000; // the HUD says the view is held when no line came for this long

/** q turned about the world vertical so that its heading is 0 (pitch and roll unchanged). */
export function withoutHeading(q) {
  return normalize(multiply(fromAxisAngle(WORLD_UP, -headingRad(q)), q));
}

export class HeadPose {
  /**
   * @param source          preferred filter: 'QH' (recommended tracker) or 'QC' (course filter)
   * @param mounting        a MOUNTINGS entry of board-mounting.js (default: the course's front mount)
   * @param staleMs         a filter whose lines have not arrived for this long counts as not streamed
   */
  constructor({
    source = 'QH', predict = true, extraHorizonMs = 0, maxHorizonMs = 100, mounting = DEFAULT_MOUNTING,
    staleMs = 500,
  } = {}) {
    if (!FILTERS.includes(source)) throw new Error(`source must be QH or QC, not ${source}`);
    this.source = source;           // 'QH' or 'QC'
    this.predict = predict;
    this.extraHorizonMs = extraHorizonMs; // added to the sample's age (display latency, if known)
    this.maxHorizonMs = maxHorizonMs;     // never extrapolate further than this
    this.mounting = mounting;
    this.staleMs = staleMs;
    this.clock = new MinOffsetClock();
    this.sample = null;             // { q (board), rate, boardUs, arrivalMs, line, filter }
    this.lastSeenMs = { QH: -Infinity, QC: -Infinity };
    this.headingRefRad = 0;         // heading removed by re-centring (about the world vertical)
    this.lastDelayMs = null;
  }

  /** Feeds one parsed line; returns true when it changed the followed orientation. */
  update(parsed, arrivalMs) {
    if (!parsed) return false;
    // The firmware prints nan/inf for a broken value (docs/protocol.md), and a zero quaternion is
    // no rotation: such a line is ignored and the last good orientation stays.
    if (parsed.kind === 'HEAD') {
      const v = parsed.values;
      if (!normalizeOrNull(this.source === 'QC' ? v.slice(5, 9) : v.slice(1, 5))) return false;
      this.lastSeenMs.QH = arrivalMs;
      this.lastSeenMs.QC = arrivalMs;
      this.lastDelayMs = this.clock.observe(v[0], arrivalMs);
      const rate = v.slice(9, 12);
      this.sample = {
        q: null, rate: rate.every(Number.isFinite) ? rate : null, boardUs: v[0], arrivalMs, line: 'HEAD', filter: null, values: v,
      };
      this.pickFromHead();
      return true;
    }
    if (FILTERS.includes(parsed.kind)) {
      const q = normalizeOrNull(parsed.values);
      if (!q) return false;
      this.lastSeenMs[parsed.kind] = arrivalMs;
      const chosenStreamed = arrivalMs - this.lastSeenMs[this.source] <= this.staleMs;
      if (parsed.kind !== this.source && chosenStreamed) return false;
      this.sample = { q, rate: null, boardUs: null, arrivalMs, line: parsed.kind, filter: parsed.kind };
      return true;
    }
    return false;
  }

  /** The chosen filter's quaternion of the latest HEAD line (which carries both); a filter whose
   *  quaternion in that line is nan or zero leaves the orientation as it was. */
  pickFromHead() {
    const s = this.sample;
    const q = normalizeOrNull(this.source === 'QC' ? s.values.slice(5, 9) : s.values.slice(1, 5));
    if (!q) return;
    s.q = q;
    s.filter = this.source;
  }

  /** Chooses the filter to follow; a HEAD sample switches at once, QH/QC lines with the next line. */
  setSource(source) {
    if (!FILTERS.includes(source)) throw new Error(`source must be QH or QC, not ${source}`);
    this.source = source;
    if (this.sample && this.sample.line === 'HEAD') this.pickFromHead();
  }

  /** Head orientation of the latest sample (mounted, not re-centred, not predicted). */
  headOfSample() {
    return this.sample ? headFromBoard(this.sample.q, this.mounting) : IDENTITY.slice();
  }

  /** Makes the current heading straight ahead; pitch and roll stay as they are. */
  recenter() {
    this.headingRefRad = this.sample ? headingRad(this.headOfSample()) : 0;
  }

  /** True when the followed sample can be predicted (it has a time and a rate) and prediction is on. */
  predicting() {
    return this.predict && Boolean(this.sample && this.sample.rate);
  }

  /**
   * True when no line has come for HOLD_NOTICE_MS before local time nowMs: the view holds the last
   * sample as measured (an unknown time, Infinity, is not taken for one).
   */
  holding(nowMs) {
    return Boolean(this.sample) && Number.isFinite(nowMs) && nowMs - this.sample.arrivalMs > HOLD_NOTICE_MS;
  }

  /** predicting(), and the sample still current at local time nowMs (not held). */
  predictingAt(nowMs) {
    return this.predicting() && !this.holding(nowMs);
  }

  /**
   * Seconds to extrapolate the latest sample to reach local time nowMs (0 without prediction, and
   * while holding: a board that stopped is shown where it was measured, not pushed on by its rate).
   */
  horizonS(nowMs) {
    const s = this.sample;
    if (!this.predictingAt(nowMs)) return 0;
    const sampleLocalMs = s.boardUs !== null ? this.clock.toLocalMs(s.boardUs) : s.arrivalMs;
    const ageMs = Math.max(0, nowMs - sampleLocalMs) + this.extraHorizonMs;
    return Math.min(ageMs, this.maxHorizonMs) / 1000;
  }

  /** Head orientation (mounted, re-centred, predicted) for a frame shown at local time nowMs. */
  orientationAt(nowMs) {
    const s = this.sample;
    const recentre = fromAxisAngle(WORLD_UP, -this.headingRefRad);
    if (!s) return recentre;
    const horizon = this.horizonS(nowMs);
    const qBoard = horizon > 0 ? predictOrientation(s.q, s.rate, horizon) : s.q;
    return normalize(multiply(recentre, headFromBoard(qBoard, this.mounting)));
  }

  /** What is followed and whether it is predicted, for the HUD (nowMs: to tell a stale sample). */
  describe(nowMs = Infinity) {
    const s = this.sample;
    if (!s) return `following ${this.source} (no orientation received yet)`;
    const what = s.line === 'HEAD' ? `${s.filter} of HEAD lines` : `${s.line} lines`;
    const instead = s.filter !== this.source ? ` (${this.source} chosen but not streamed)` : '';
    if (this.holding(nowMs)) {
      return `holding the last of the ${what}${instead} as measured: none for ${((nowMs - s.arrivalMs) / 1000).toFixed(1)} s`;
    }
    let prediction;
    if (!s.rate) prediction = `prediction off: ${s.line} lines carry no time or rate (HEAD lines, mode 7, do)`;
    else if (!this.predict) prediction = 'prediction off (p)';
    else prediction = 'prediction on';
    return `following ${what}${instead} · ${prediction}`;
  }
}
