// Maps the board's microsecond counter to the local clock (milliseconds), to know each sample's age.
// Method ("minimum offset"): for every line, offset = arrival time − board time. Transport only ever
// adds delay, so the smallest offset seen belongs to the fastest line; using it as the offset makes
// that line's delay 0 and every other delay the time it spent above the fastest path. Absolute delays
// are therefore underestimated by the minimum transport delay (≈ 0.2–2 ms here), which is the price of
// not sharing a clock with the board. The board's uint32 µs counter is unwrapped (it wraps every
// 71.6 min). Clock drift is not modelled: a real board's crystal may drift tens of ppm, which is why
// `windowMs` lets the minimum be taken over recent lines only. When the board restarts (its counter
// jumps back, not by a wrap) or every line stays later than `restartAfterMs` for `restartLines` lines
// (another board, or a board whose clock fell behind), the mapping starts over.

export class MinOffsetClock {
  /** @param windowMs forget offsets older than this (0 = keep the global minimum forever) */
  constructor({ windowMs = 0, restartAfterMs = 1000, restartLines = 100 } = {}) {
    this.windowMs = windowMs;
    this.restartAfterMs = restartAfterMs;
    this.restartLines = restartLines;
    this.reset();
  }

  reset() {
    this.lastBoardUs = null;
    this.wraps = 0;
    this.minOffsetMs = Infinity;
    this.minOffsetAtMs = -Infinity;
    this.count = 0;
    this.lateRun = 0;
    this.restarts = this.restarts ?? 0;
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
    if (this.lastBoardUs !== null && boardUs < this.lastBoardUs && this.lastBoardUs - boardUs <= 2 ** 31) {
      this.restart(); // the counter went back without wrapping: the board restarted
    }
    const boardMs = this.unwrapMs(boardUs);
    const offset = arrivalMs - boardMs;
    const expired = this.windowMs > 0 && arrivalMs - this.minOffsetAtMs > this.windowMs;
    if (offset < this.minOffsetMs || expired) {
      this.minOffsetMs = offset;
      this.minOffsetAtMs = arrivalMs;
    }
    this.count += 1;
    const delay = offset - this.minOffsetMs;
    this.lateRun = delay > this.restartAfterMs ? this.lateRun + 1 : 0;
    if (this.lateRun >= this.restartLines) {
      this.restart();
      return this.observe(boardUs, arrivalMs);
    }
    return delay;
  }

  restart() {
    const restarts = this.restarts + 1;
    this.reset();
    this.restarts = restarts;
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
