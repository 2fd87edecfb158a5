// The magnetometer calibration's progress on the visualizer: a panel over the view that follows
// the board's `# magcal:` messages (parsed by shared/protocol.js parseMagCalibration): seconds left
// and direction coverage as bars while the user turns the board, then the verdict (accepted with
// its figures, or refused with the board's reason and advice), and the board's warning when the
// calibration in use stops fitting the board. Hidden until one of these arrives.

const RESULT_SHOWN_MS = 30000;

export class MagCalPanel {
  constructor(element) {
    this.element = element;
    this.text = element.querySelector('.magcal-text');
    this.timeBar = element.querySelector('.magcal-time');
    this.coverageBar = element.querySelector('.magcal-coverage');
    this.totalSeconds = 20;
    this.state = null; // the latest parsed message, for tests
    this.hideTimer = null;
  }

  update(magcal) {
    this.state = magcal;
    clearTimeout(this.hideTimer);
    this.element.hidden = false;
    this.element.classList.remove('ok', 'bad');
    switch (magcal.phase) {
      case 'start':
        this.totalSeconds = magcal.seconds;
        this.text.textContent = `Magnetometer calibration: turn the board slowly through all orientations, upside down too (${magcal.seconds} s)`;
        this.setBars(0, 0);
        break;
      case 'progress': {
        const done = this.totalSeconds > 0 ? 1 - magcal.secondsLeft / this.totalSeconds : 0;
        this.text.textContent = `Magnetometer calibration: ${magcal.secondsLeft.toFixed(1)} s left, `
          + `coverage ${Math.round(100 * magcal.coverage)} % (${magcal.bins} of ${magcal.totalBins} directions`
          + `${magcal.hint ? `; ${magcal.hint}` : ''})`;
        this.setBars(done, magcal.coverage);
        break;
      }
      case 'accepted':
        this.element.classList.add(magcal.stored ? 'ok' : 'bad');
        this.text.textContent = `Magnetometer calibration accepted: ${magcal.detail}`;
        this.setBars(1, null);
        this.hideLater();
        break;
      case 'refused':
        this.element.classList.add('bad');
        this.text.textContent = `Magnetometer calibration refused: ${magcal.detail}`;
        this.setBars(1, null);
        this.hideLater();
        break;
      case 'misfit':
        this.element.classList.add('bad');
        this.text.textContent = `Magnetometer calibration does not fit this board any more ${magcal.detail}`;
        this.setBars(0, 0);
        this.hideLater();
        break;
      default:
        break;
    }
  }

  setBars(timeFraction, coverage) {
    const clamp = (v) => Math.min(1, Math.max(0, v));
    this.timeBar.style.width = `${(100 * clamp(timeFraction)).toFixed(1)}%`;
    if (coverage !== null) this.coverageBar.style.width = `${(100 * clamp(coverage)).toFixed(1)}%`;
  }

  hideLater() {
    this.hideTimer = setTimeout(() => { this.element.hidden = true; }, RESULT_SHOWN_MS);
  }
}
