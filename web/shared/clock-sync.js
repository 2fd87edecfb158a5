// Maps the board's microsecond counter to the local clock (milliseconds), to know each sample's age.
// Method ("minimum offset"): for every line, offset = arrival time − board time. Transport only ever
// adds delay, so the smallest offset seen belongs to the fastest line; using it as the offset makes
// that line's delay 0 and every other delay the time it spent above the fastest path. Absolute delays
// are therefore underestimated by the minimum transport delay (≈ 0.2–2 ms here), which is the price of
// not sharing a clock with the board. The board's uint32 µs counter is unwrapped (it wraps every
// 71.6 min). Clock drift is not modelled: a real board's crystal may drift tens of ppm, which is why
// `windowMs` lets the minimum be taken over recent lines only.

export class MinOffsetClock {
  /** @param windowMs forget offsets older than this (0 = keep the global minimum forever) */
  constructor({ windowMs = 0 } = {}) {
    this.windowMs = windowMs;
    this.reset();
  }

  reset() {
    this.lastBoardUs = null;
    this.wraps = 0;
    this.minOffsetMs = Infinity;
    this.minOffsetAtMs = -Infinity;
    this.count = 0;
  }

  /** Board µs (uint32) → unwrapped board time in ms. */
  unwrapMs(boardUs) {
    if (this.lastBoardUs !== null && boardUs < this.lastBoardUs && this.lastBoardUs - boardUs > 2 ** 31) {
      this.wraps += 1;
    }
    this.lastBoardUs = boardUs;
    return (this.wraps * 2 ** 32 + boardUs) / 1000;
  }

  /** Feeds one line's board time and its local arrival time; returns the line's delay in ms. */
  observe(boardUs, arrivalMs) {
    const boardMs = this.unwrapMs(boardUs);
    const offset = arrivalMs - boardMs;
    const expired = this.windowMs > 0 && arrivalMs - this.minOffsetAtMs > this.windowMs;
    if (offset < this.minOffsetMs || expired) {
      this.minOffsetMs = offset;
      this.minOffsetAtMs = arrivalMs;
    }
    this.count += 1;
    return offset - this.minOffsetMs;
  }

  /** Local time (ms) at which the board time `boardUs` happened, per the current offset. */
  toLocalMs(boardUs) {
    if (!Number.isFinite(this.minOffsetMs)) return null;
    let boardMs = (this.wraps * 2 ** 32 + boardUs) / 1000;
    if (this.lastBoardUs !== null && boardUs > this.lastBoardUs && boardUs - this.lastBoardUs > 2 ** 31) {
      boardMs -= 2 ** 32 / 1000; // a sample from just before the last wrap
    }
    return boardMs + this.minOffsetMs;
  }
}
