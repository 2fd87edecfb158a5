// Live plot of the three flatland angles (gyro, accelerometer, complementary) over the last
// seconds, on a 2D canvas. Values in degrees; the vertical range grows to fit, at least ±90°.

const SERIES = [
  { name: 'gyr', color: '#e53935' },
  { name: 'acc', color: '#43a047' },
  { name: 'comp', color: '#1e88e5' },
];

export class FlatPlot {
  constructor(canvas, { windowS = 10 } = {}) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.windowS = windowS;
    this.samples = []; // { tMs, values: [g, a, c] }
  }

  add(tMs, values) {
    if (!values.every(Number.isFinite)) return;
    this.samples.push({ tMs, values });
    const oldest = tMs - this.windowS * 1000;
    while (this.samples.length > 0 && this.samples[0].tMs < oldest) this.samples.shift();
  }

  draw(nowMs) {
    const { canvas, ctx } = this;
    const w = canvas.clientWidth;
    const h = canvas.clientHeight;
    if (canvas.width !== w * devicePixelRatio || canvas.height !== h * devicePixelRatio) {
      canvas.width = w * devicePixelRatio;
      canvas.height = h * devicePixelRatio;
    }
    ctx.setTransform(devicePixelRatio, 0, 0, devicePixelRatio, 0, 0);
    ctx.fillStyle = '#101418';
    ctx.fillRect(0, 0, w, h);
    let range = 90;
    for (const s of this.samples) for (const v of s.values) range = Math.max(range, Math.abs(v));
    const x = (tMs) => w - ((nowMs - tMs) / (this.windowS * 1000)) * w;
    const y = (v) => h / 2 - (v / range) * (h / 2 - 8);
    ctx.strokeStyle = '#3a444e';
    ctx.lineWidth = 1;
    ctx.font = '11px sans-serif';
    ctx.fillStyle = '#8a96a3';
    for (const v of [-range, -range / 2, 0, range / 2, range]) {
      ctx.beginPath(); ctx.moveTo(0, y(v)); ctx.lineTo(w, y(v)); ctx.stroke();
      ctx.fillText(`${Math.round(v)}°`, 4, y(v) - 2);
    }
    SERIES.forEach((series, i) => {
      ctx.strokeStyle = series.color;
      ctx.lineWidth = 2;
      ctx.beginPath();
      this.samples.forEach((s, j) => {
        const px = x(s.tMs);
        const py = y(s.values[i]);
        if (j === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
      });
      ctx.stroke();
      ctx.fillStyle = series.color;
      ctx.fillText(series.name, w - 150 + i * 48, 14);
    });
    ctx.fillStyle = '#8a96a3';
    ctx.fillText(`last ${this.windowS} s`, w - 60, h - 6);
  }
}
