// The render page's head orientation: which streamed quaternion it follows (the recommended
// tracker's QH by default, or the course filter's QC), re-centring, and prediction to frame time.
// Pure logic, fed with parsed protocol lines and local times in ms.

import { conjugate, multiply, normalize, normalizeOrNull, IDENTITY } from './quaternion.js';
import { predictOrientation } from './prediction.js';
import { MinOffsetClock } from './clock-sync.js';

export class HeadPose {
  constructor({ source = 'QH', predict = true, extraHorizonMs = 0, maxHorizonMs = 100 } = {}) {
    this.source = source;           // 'QH' or 'QC'
    this.predict = predict;
    this.extraHorizonMs = extraHorizonMs; // added to the sample's age (display latency, if known)
    this.maxHorizonMs = maxHorizonMs;     // never extrapolate further than this
    this.clock = new MinOffsetClock();
    this.sample = null;             // { q, rate, boardUs, arrivalMs }
    this.reference = IDENTITY.slice();
    this.lastDelayMs = null;
  }

  /** Feeds one parsed line; returns true when it changed the followed orientation. */
  update(parsed, arrivalMs) {
    if (!parsed) return false;
    if (parsed.kind === 'HEAD') {
      const v = parsed.values;
      const q = normalizeOrNull(this.source === 'QC' ? v.slice(5, 9) : v.slice(1, 5));
      if (!q) return false; // nan or zero: keep the last good orientation
      this.lastDelayMs = this.clock.observe(v[0], arrivalMs);
      const rate = v.slice(9, 12);
      this.sample = { q, rate: rate.every(Number.isFinite) ? rate : null, boardUs: v[0], arrivalMs };
      return true;
    }
    if (parsed.kind === this.source) {
      // THREED/QC modes carry no time and no rate: follow without prediction.
      const q = normalizeOrNull(parsed.values);
      if (!q) return false; // nan or zero: keep the last good orientation
      this.sample = { q, rate: null, boardUs: null, arrivalMs };
      return true;
    }
    return false;
  }

  setSource(source) {
    if (source !== 'QH' && source !== 'QC') throw new Error(`source must be QH or QC, not ${source}`);
    this.source = source;
    this.sample = null;
  }

  /** Makes the current orientation the straight-ahead one. */
  recenter() {
    this.reference = this.sample ? this.sample.q.slice() : IDENTITY.slice();
  }

  /** Seconds to extrapolate the latest sample to reach local time nowMs (0 without prediction). */
  horizonS(nowMs) {
    const s = this.sample;
    if (!this.predict || !s || !s.rate) return 0;
    const sampleLocalMs = s.boardUs !== null ? this.clock.toLocalMs(s.boardUs) : s.arrivalMs;
    const ageMs = Math.max(0, nowMs - sampleLocalMs) + this.extraHorizonMs;
    return Math.min(ageMs, this.maxHorizonMs) / 1000;
  }

  /** Head orientation (re-centred, predicted) for a frame shown at local time nowMs. */
  orientationAt(nowMs) {
    const s = this.sample;
    if (!s) return conjugate(this.reference);
    const horizon = this.horizonS(nowMs);
    const q = horizon > 0 ? predictOrientation(s.q, s.rate, horizon) : s.q;
    return normalize(multiply(conjugate(this.reference), q));
  }
}
