// The pages' URL options (?neck=1, ?horizon=20, ...), read so that a value the page cannot use is
// said, not dropped: each reader returns the value to use and, for a bad one, files a sentence in
// `errors` that the page shows (the render page's HUD, the visualizer's status line). Pure logic.

export class UrlOptions {
  /** @param search  location.search, e.g. '?neck=1&horizon=20' */
  constructor(search) {
    this.params = new URLSearchParams(search);
    this.errors = [];
  }

  /** A switch: absent → fallback; '1' → true, '0' → false; anything else is an error (fallback). */
  flag(name, fallback) {
    if (!this.params.has(name)) return fallback;
    const v = this.params.get(name);
    if (v === '1') return true;
    if (v === '0') return false;
    this.errors.push(`?${name}=${v}: use 1 or 0; using ${fallback ? 1 : 0}`);
    return fallback;
  }

  /**
   * A number in [min, max] (unit for the message, e.g. 'ms'): absent → fallback; not a number →
   * error, fallback; outside → error, clamped.
   */
  number(name, fallback, { min = -Infinity, max = Infinity, unit = '' } = {}) {
    if (!this.params.has(name)) return fallback;
    const text = this.params.get(name);
    const v = text.trim() === '' ? NaN : Number(text);
    const u = unit ? ` ${unit}` : '';
    if (!Number.isFinite(v)) {
      this.errors.push(`?${name}=${text} is not a number; using ${fallback}${u}`);
      return fallback;
    }
    if (v < min || v > max) {
      const used = Math.min(max, Math.max(min, v));
      this.errors.push(`?${name}=${text} is outside ${min} to ${max}${u}; using ${used}${u}`);
      return used;
    }
    return v;
  }

  /**
   * ?mode, the stream mode a page sends: `{ explicit, automatic }`. A digit 0-7 is sent on connect
   * (explicit); absent, the page may ask for its own mode while the board shows its start-up mode
   * (automatic); 'none' sends nothing; another value is an error and sends nothing.
   */
  streamMode() {
    const v = this.params.get('mode');
    if (v !== null && /^[0-7]$/.test(v)) return { explicit: v, automatic: false };
    if (v !== null && v !== 'none') this.errors.push(`unknown ?mode=${v} (use 0-7 or none); no mode sent`);
    return { explicit: null, automatic: v === null };
  }

  /** One of `choices` (exact): absent → fallback; another value is an error (fallback). */
  choice(name, choices, fallback) {
    if (!this.params.has(name)) return fallback;
    const v = this.params.get(name);
    if (choices.includes(v)) return v;
    this.errors.push(`unknown ?${name}=${v} (use ${choices.join(' or ')}); using ${fallback}`);
    return fallback;
  }
}
