#include "VrduinoHeadingCorrector.h"

#include <math.h>

#include "VrduinoLowPass.h"
#include "VrduinoVec3.h"

namespace headtracker {

namespace {
const Scalar kMinNormSquaredUt2 = 1.0f;        // (1 µT)²: below this there is no field to go by
const Scalar kMinHorizontalFraction2 = 1e-4f;  // horizontal part below 1 % of the norm: no heading (at a pole)
}  // namespace

HeadingCorrector::HeadingCorrector(const MagneticHeadingSettings& s) : detector_(s), enabled_(s.enabled > 0.5f) {
  period_ = s.samplePeriodS > 0.0f ? s.samplePeriodS : 0.01f;
  gain_ = lowPassGain(period_, inverseTimeConstant(s.tauHeadingS));
  // Per sample the bias moves by (T/tauGyrBiasS) times the correction rate gain·e/T: gain·e/tau.
  biasGain_ = s.tauGyrBiasS > 0.0f ? 1.0f / s.tauGyrBiasS : 0.0f;
  biasClipRadPerS_ = s.gyrBiasClipDps * vrmath::kRadPerDeg;
  // The largest turn per sample (rad) the rate limit allows; 0: none (no correction reaches 4 rad).
  maxTurnRad_ = s.maxCorrectionRateDps > 0.0f ? s.maxCorrectionRateDps * vrmath::kRadPerDeg * period_ : 4.0f;
  state_.lastErrorRad = 0.0f;
  set3(state_.biasRadPerS, 0.0f, 0.0f, 0.0f);
}

void HeadingCorrector::reset() {
  detector_.reset();
  state_.lastErrorRad = 0.0f;
}

void HeadingCorrector::gyrBias(Scalar outDps[3]) const {
  for (int i = 0; i < 3; ++i) outDps[i] = state_.biasRadPerS[i] * vrmath::kDegPerRad;
}

bool HeadingCorrector::update(const Quaternion& q, const Scalar m[3], bool atRest, Scalar rot[2]) {
  if (atRest) set3(state_.biasRadPerS, 0.0f, 0.0f, 0.0f);
  if (!allFinite3(m)) return false;
  const Scalar n2 = dot3(m, m);
  if (!(n2 >= kMinNormSquaredUt2) || !isFinite(n2)) return false;
  Scalar w[3];
  rotate3(q, m, w);
  const Scalar h2 = w[0] * w[0] + w[2] * w[2];
  if (!(h2 >= kMinHorizontalFraction2 * n2)) return false;
  const Scalar n = sqrtf(n2), hn = sqrtf(h2);
  const Scalar invN = 1.0f / n, invH = 1.0f / hn;
  const Scalar ux = w[0] * invH, uz = w[2] * invH;
  const Scalar sensorUnit[3] = {m[0] * invN, m[1] * invN, m[2] * invN};
  const MagneticFieldSample f{n, hn * invN, -w[1] * invN, ux, uz, sensorUnit};
  const MagneticDisturbanceDetector::Verdict v = detector_.update(f);
  // The world vertical in sensor axes (row y of the rotation matrix): the learnt bias turns the
  // heading at the rate up·b, which every sample takes off, used or not.
  const Scalar qw = q.q[0], qx = q.q[1], qy = q.q[2], qz = q.q[3];
  const Scalar up[3] = {2.0f * (qx * qy + qw * qz), 1.0f - 2.0f * (qx * qx + qz * qz), 2.0f * (qy * qz - qw * qx)};
  const Scalar biasTurn = -period_ * dot3(up, state_.biasRadPerS);  // rad about +y
  if (v == MagneticDisturbanceDetector::kIgnore) {
    if (biasGain_ == 0.0f) return false;
    rot[0] = 1.0f;
    rot[1] = 0.5f * biasTurn;
    return true;
  }
  if (v == MagneticDisturbanceDetector::kSnap) {
    // The whole angle at once, from the mean direction of the steady start to north (−z):
    // (cos a/2, sin a/2) ∝ (1 + cos a, sin a).
    const Scalar sx = detector_.startDirectionX(), sz = detector_.startDirectionZ();
    const Scalar sn2 = sx * sx + sz * sz;
    if (!(sn2 > 1e-6f)) return false;
    const Scalar inv = 1.0f / sqrtf(sn2);
    const Scalar ca = -sz * inv, sa = sx * inv;  // u·(0, −1) and (u × (0, −1))_y
    const Scalar c = 1.0f + ca;
    if (c > 1e-6f) {
      const Scalar invLen = 1.0f / sqrtf(c * c + sa * sa);
      rot[0] = c * invLen;
      rot[1] = sa * invLen;
    } else {
      rot[0] = 0.0f;  // half a turn
      rot[1] = 1.0f;
    }
    state_.lastErrorRad = 0.0f;
      return true;
  }
  // The rotation about +y taking u to the reference direction r: cos a = u·r, sin a = (u × r)_y.
  const Scalar rx = detector_.referenceDirectionX(), rz = detector_.referenceDirectionZ();
  const Scalar ca = ux * rx + uz * rz, sa = uz * rx - ux * rz;
  // A monotonic stand-in for the angle a in (−π, π]: sin a up to 90°, then 2 − |sin a| (with its sign).
  const Scalar e = ca >= 0.0f ? sa : (sa >= 0.0f ? 2.0f - sa : -2.0f - sa);
  state_.lastErrorRad = e;
  Scalar weighted = gain_ * e;
  weighted = weighted > maxTurnRad_ ? maxTurnRad_ : (weighted < -maxTurnRad_ ? -maxTurnRad_ : weighted);
  // The bias is learnt from the limited correction too: a gyro bias larger than the limit can then
  // still be learnt (the loop's integral part), at the limit's pace divided by tauGyrBiasS.
  if (biasGain_ != 0.0f && !atRest) {
    // The bias that would have made this correction necessary, seen along the vertical.
    const Scalar k = -weighted * biasGain_;
    for (int i = 0; i < 3; ++i) {
      Scalar b = state_.biasRadPerS[i] + k * up[i];
      b = b > biasClipRadPerS_ ? biasClipRadPerS_ : (b < -biasClipRadPerS_ ? -biasClipRadPerS_ : b);
      state_.biasRadPerS[i] = b;
    }
  }
  rot[0] = 1.0f;
  rot[1] = 0.5f * (weighted + biasTurn);  // first order: the tracker's per-block renormalisation restores the length
  return true;
}

}  // namespace headtracker
