// When a page may ask the board for a stream mode without overriding a mode the user chose: the
// render page asks for HEAD lines (mode 7, the recommended way to drive it), the visualizer for
// THREED (mode 2). The rule (web/README.md, "Render page"):
//
//   The page sends `7` once, and only when the board has been connected for `waitMs` while the page
//   watched and in that time showed no sign of a chosen mode: no line carrying an orientation
//   (HEAD, QH, QC), no data line of another mode than INFO (the sketch's start-up mode), and no mode
//   acknowledgement (`# mode: N NAME`, printed when someone switches modes).
//
// So a board left in its start-up mode gets HEAD; a board streaming QC (the handout's `5`), THREED,
// FLAT, ... is left alone and the HUD tells the user which key gives HEAD. When the board disconnects
// (a replugged board restarts in its start-up mode) the evidence is gathered afresh.
// Pure logic: fed with parsed protocol lines and local times in ms.

import { modeOfKind, STREAM_MODES } from './protocol.js';

export const HEAD_MODE_COMMAND = '7';
// The two pages' waits. With both open they see the board connect at the same moment; the render
// page (HEAD: prediction) asks first, and the visualizer, which waits 1.5 s longer, then sees the
// board's `# mode: 7 HEAD` acknowledgement and leaves it alone. With equal waits both asked within
// the same poll and the board ended in whichever mode came last.
export const RENDER_WAIT_MS = 2000;
export const VISUALIZER_WAIT_MS = 3500;
const ORIENTATION_KINDS = new Set(['HEAD', 'QH', 'QC']);
const ORIENTATION_MODES = new Set([2, 5, 7]); // THREED, QC, HEAD
const START_UP_MODE = 0; // vrduino/vrduino.ino: streamMode = INFO

export class HeadModeRequest {
  /**
   * @param waitMs   how long the board must show its start-up mode before the page asks
   * @param command  the mode byte the page asks for (HEAD by default; the visualizer asks for '2', THREED)
   */
  constructor({ waitMs = RENDER_WAIT_MS, enabled = true, command = HEAD_MODE_COMMAND } = {}) {
    if (!/^[0-7]$/.test(command)) throw new RangeError(`HeadModeRequest: command must be a mode digit 0-7, got ${command}`);
    this.waitMs = waitMs;
    this.enabled = enabled;
    this.command = command;
    this.commandName = STREAM_MODES[Number(command)] ?? command;
    this.requests = 0;            // how many times the page asked (at most once per board connection)
    this.reset();
  }

  /** Forgets what was seen (the board disconnected). */
  reset() {
    this.connectedSinceMs = null;
    this.requested = false;
    this.orientationSeen = false;
    this.streamingOrientation = false; // the latest data line carries an orientation
    this.chosenMode = null;       // mode acknowledged or streamed (other than the start-up mode)
  }

  /** Feeds every parsed line, messages included. */
  observe(parsed) {
    if (!parsed) return;
    if (parsed.kind === 'MESSAGE') {
      if (parsed.mode) this.chosenMode = parsed.mode.number;
      return;
    }
    const mode = modeOfKind(parsed.kind);
    if (ORIENTATION_KINDS.has(parsed.kind)) {
      this.orientationSeen = true;
      this.streamingOrientation = true;
      return;
    }
    if (ORIENTATION_MODES.has(mode)) return; // QG, EA: THREED lines, its QC and QH follow
    this.streamingOrientation = false;
    if (mode !== null && mode !== START_UP_MODE) this.chosenMode = mode;
  }

  /** The command byte to send now (HEAD_MODE_COMMAND) or null; call it regularly. */
  poll(nowMs, boardConnected) {
    if (!boardConnected) {
      if (this.connectedSinceMs !== null) this.reset();
      return null;
    }
    if (this.connectedSinceMs === null) this.connectedSinceMs = nowMs;
    if (!this.enabled || this.requested || this.orientationSeen || this.chosenMode !== null) return null;
    if (nowMs - this.connectedSinceMs < this.waitMs) return null;
    this.requested = true;
    this.requests += 1;
    return this.command;
  }

  /** A line for the HUD about the stream mode, or '' while an orientation arrives. */
  hint(nowMs) {
    if (this.streamingOrientation) return '';
    if (this.chosenMode !== null && ORIENTATION_MODES.has(this.chosenMode)) return '';
    if (this.chosenMode !== null) {
      const keys = this.command === HEAD_MODE_COMMAND ? 'press 7 for HEAD (recommended) or 5 for QC'
        : `press ${this.command} for ${this.commandName}`;
      return `the board streams mode ${this.chosenMode} ${STREAM_MODES[this.chosenMode] ?? '?'}, which has no orientation:`
        + ` ${keys} — the page does not switch a mode you chose`;
    }
    const ask = `${this.commandName} (${this.command})`;
    if (this.requested) return `asked the board for ${ask}: it was in its start-up mode`;
    if (!this.enabled) return `no orientation yet; ?mode=none: the page sends no mode (press ${this.command} for ${this.commandName})`;
    if (this.connectedSinceMs === null) return 'waiting for the board';
    const leftS = Math.max(0, (this.waitMs - (nowMs - this.connectedSinceMs)) / 1000);
    return `no orientation yet: asking for ${ask} in ${leftS.toFixed(1)} s unless a mode is chosen`;
  }
}
