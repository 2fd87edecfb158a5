// Messages about refused requests, throttled: at most one line per kind per interval, and the
// number held back is told with the next line of that kind (or by flush()), so a hostile or broken
// client cannot flood the terminal, yet nothing refused goes unmentioned.

export class ThrottledLog {
  /** @param log function(text); @param intervalMs shortest time between two lines of one kind */
  constructor(log, { intervalMs = 1000, now = () => Date.now() } = {}) {
    this.log = log;
    this.intervalMs = intervalMs;
    this.now = now;
    this.kinds = new Map(); // kind → { lastMs, held }
  }

  report(kind, text) {
    const t = this.now();
    const k = this.kinds.get(kind);
    if (k && t - k.lastMs < this.intervalMs) {
      k.held += 1;
      return false;
    }
    const held = k ? k.held : 0;
    this.log(held > 0 ? `${text} (and ${held} more like it not shown)` : text);
    this.kinds.set(kind, { lastMs: t, held: 0 });
    return true;
  }

  /** Tells the counts held back (call now and then, and with force at exit). */
  flush({ force = false } = {}) {
    for (const [kind, k] of this.kinds) {
      if (k.held > 0 && (force || this.now() - k.lastMs >= this.intervalMs)) {
        this.log(`${k.held} more ${kind} not shown`);
        k.held = 0;
        k.lastMs = this.now();
      }
    }
  }
}
