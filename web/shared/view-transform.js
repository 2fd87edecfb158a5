// View and projection matrices of the stereo render page, from the head orientation.
// Conventions: world y-up, the viewer looks along −z at rest; the head orientation q maps head
// (sensor) coordinates to the world; eye offsets are in head coordinates (left eye −IPD/2 on x).
// Matrices are column-major 16-arrays (see mat4.js).

import * as mat4 from './mat4.js';
import { magnification, virtualImageDistanceMm } from './display-parameters.js';

/** Offset of an eye from the centre between the eyes, in head coordinates (mm). */
export function eyeOffset(eye, p) {
  const half = p.ipdMm / 2;
  if (eye === 'left') return [-half, 0, 0];
  if (eye === 'right') return [half, 0, 0];
  throw new Error(`eye must be 'left' or 'right', not ${eye}`);
}

/**
 * View matrix of one eye when the head only rotates about the point between the eyes:
 * V = T(−eyeOffset) · Rᵀ(q) · T(−viewerPosition).
 */
export function computeViewTransformFromQuaternion(q, eyeOffsetMm, viewerPositionMm) {
  const toViewer = mat4.translation(-viewerPositionMm[0], -viewerPositionMm[1], -viewerPositionMm[2]);
  const rotation = mat4.transpose(mat4.rotationFromQuaternion(q));
  const ipd = mat4.translation(-eyeOffsetMm[0], -eyeOffsetMm[1], -eyeOffsetMm[2]);
  return mat4.multiply(ipd, mat4.multiply(rotation, toViewer));
}

/**
 * View matrix of one eye with the head-and-neck model: the head rotates about a neck pivot that
 * lies neckLength below and headLength behind the centre between the eyes (at rest the eyes are at
 * viewerPosition). The eye centre is pivot + R(q)·(0, neckLength, −headLength), so turning the head
 * also translates the eyes (motion parallax):
 * V = T(−eyeOffset) · T(−neckToEyes) · Rᵀ(q) · T(neckToEyes) · T(−viewerPosition).
 */
export function computeViewTransformFromQuaternionWithHeadNeckModel(
  q, eyeOffsetMm, viewerPositionMm, neckLengthMm, headLengthMm,
) {
  const neckToEyes = [0, neckLengthMm, -headLengthMm];
  const toPivot = mat4.translation(
    -(viewerPositionMm[0] - neckToEyes[0]),
    -(viewerPositionMm[1] - neckToEyes[1]),
    -(viewerPositionMm[2] - neckToEyes[2]),
  );
  const rotation = mat4.transpose(mat4.rotationFromQuaternion(q));
  const pivotToEyes = mat4.translation(-neckToEyes[0], -neckToEyes[1], -neckToEyes[2]);
  const ipd = mat4.translation(-eyeOffsetMm[0], -eyeOffsetMm[1], -eyeOffsetMm[2]);
  return mat4.multiply(ipd, mat4.multiply(pivotToEyes, mat4.multiply(rotation, toPivot)));
}

/** World position of the camera whose view matrix is `view` (the eye position). */
export function eyePositionFromView(view) {
  const world = mat4.invertRigid(view);
  return [world[12], world[13], world[14]];
}

/**
 * Off-axis frustum of one eye at the near plane (mm), from the display parameters: the eye looks
 * through its lens at the magnified virtual image of its half of the screen, centred on the lens.
 */
export function computeEyeFrustum(eye, p) {
  const m = magnification(p);
  const d = virtualImageDistanceMm(p);
  const near = p.nearMm;
  const top = (near * m * p.screenHeightMm) / 2 / d;
  const outer = (near * m * (p.screenWidthMm - p.ipdMm)) / 2 / d;
  const inner = (near * m * p.ipdMm) / 2 / d;
  if (eye === 'left') return { left: -outer, right: inner, top, bottom: -top, near, far: p.farMm };
  if (eye === 'right') return { left: -inner, right: outer, top, bottom: -top, near, far: p.farMm };
  throw new Error(`eye must be 'left' or 'right', not ${eye}`);
}

/** OpenGL-style perspective matrix of a frustum (same as three's Matrix4.makePerspective). */
export function perspectiveFromFrustum(f) {
  const { left: l, right: r, top: t, bottom: b, near: n, far: fa } = f;
  const m = new Array(16).fill(0);
  m[0] = (2 * n) / (r - l);
  m[5] = (2 * n) / (t - b);
  m[8] = (r + l) / (r - l);
  m[9] = (t + b) / (t - b);
  m[10] = -(fa + n) / (fa - n);
  m[11] = -1;
  m[14] = (-2 * fa * n) / (fa - n);
  return m;
}
