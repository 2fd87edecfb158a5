// The lens pre-distortion's geometry (public/js/lens-distortion.js, lensGeometry): where each eye's
// lens centre lies in its viewport and how big the viewport is in the radial model's units. The warp
// is centred on the lens, which is where the eye's optical axis meets the screen, so the centre must
// be the principal point of that eye's off-axis frustum (shared/view-transform.js): otherwise the
// pre-distortion is centred off the axis the scene is projected about, and straight lines through the
// middle of the view bend. The page imports three.js by name; here Node resolves it from node_modules.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { lensGeometry } from '../public/js/lens-distortion.js';
import { computeEyeFrustum } from '../shared/view-transform.js';
import { displayParameters } from '../shared/display-parameters.js';

const near = (a, b, what) => assert.ok(Math.abs(a - b) < 1e-12, `${what}: ${a} vs ${b}`);

const PARAMS = [
  ['the course display', displayParameters],
  ['a narrower IPD on a wider screen', { ...displayParameters, ipdMm: 58, screenWidthMm: 150, screenHeightMm: 80 }],
];

for (const [name, p] of PARAMS) {
  test(`lens centre of each eye is its frustum's principal point (${name})`, () => {
    for (const eye of ['left', 'right']) {
      const g = lensGeometry(eye, p);
      const f = computeEyeFrustum(eye, p);
      // Texture u of the optical axis: how far x = 0 lies from the frustum's left edge, 0..1.
      near(g.centre[0], -f.left / (f.right - f.left), `${eye} u`);
      near(g.centre[1], -f.bottom / (f.top - f.bottom), `${eye} v`);
      // The radial model's unit is a length on the screen, the same across and up: the viewport's
      // size in units has the frustum's aspect ratio.
      near(g.sizeInUnits[1] / g.sizeInUnits[0], (f.top - f.bottom) / (f.right - f.left), `${eye} aspect`);
      // r is normalised by the half width of one eye's half of the screen: that half is 2 units wide.
      near(g.sizeInUnits[0], 2, `${eye} width in units`);
    }
    // The two lenses sit mirrored about the screen's centre line, each nearer the inner edge.
    const l = lensGeometry('left', p).centre[0];
    const r = lensGeometry('right', p).centre[0];
    near(l, 1 - r, 'mirrored');
    assert.ok(l > 0.5 && r < 0.5, `lenses toward the middle when IPD < half the screen: ${l}, ${r}`);
  });
}
