#include "VrduinoHeadTracker.h"

#include <math.h>

#include "VrduinoLowPass.h"
#include "VrduinoTimeStep.h"
#include "VrduinoVec3.h"

using headtracker::allFinite3;
using headtracker::anyAtOrBeyond;
using headtracker::dot3;
using headtracker::inverseTimeConstant;
using headtracker::isFinite;
using headtracker::lowPassGain;
using headtracker::set3;

namespace {
const Scalar kMinAccSquared = 1e-6f;   // (1 mm/s²)²: below this the accelerometer gives no direction
const Scalar kStartupMinS = 0.005f;    // shortest tilt time constant of the start-up ramp, s
const Scalar kMaxBlockTurnRad = 0.5f;  // largest mean turn per block the accelerometer mean is corrected for
const Scalar kLongStepS = 0.005f;      // time steps this long or longer: q is normalised after the gyro step
// Half-angle steps this large on some axis are normalised at once: 0.02 rad is 2,292 °/s at 1 kHz
// (beyond the MPU-9250's ±2000 °/s), 573 °/s at 250 Hz; ten of them grow the squared length by at
// most 1.2 %, inside the range of the per-block Newton step.
const Scalar kLargeHalfAngleRad = 0.02f;
// Long steps with a half angle this large on some axis (a turn of more than 57° per step) are absurd
// input; the third-order series, meant for small angles, would overflow for them.
const Scalar kSeriesLimitHalfAngleRad = 0.5f;
}  // namespace

HeadTracker::HeadTracker(const HeadTrackerSettings& settings)
    : settings_(settings),
      rest_(settings),
      bias_(settings),
      sensitivity_(settings),
      heading_(settings.magnetic),
      initialised_(false),
      maxTimeStepS_(vrmath::kMaxTimeStepS) {
  invTauAcc_ = inverseTimeConstant(settings_.tauAccS);
  invTauAccRest_ = inverseTimeConstant(settings_.tauAccRestS);
  invTauAccRecovery_ = inverseTimeConstant(settings_.tauAccRecoveryS);
  const Scalar g = settings_.gravityMps2, tol = settings_.accMagnitudeToleranceMps2;
  const Scalar lo = g - tol > 0.0f ? g - tol : 0.0f;
  accMin2_ = lo * lo;
  accMax2_ = (g + tol) * (g + tol);
  reset();
}

void HeadTracker::reset() {
  q_ = Quaternion();
  initialised_ = false;
  tilt_.reset(settings_.gravityMps2);
  rest_.reset();
  sensitivity_.clearRegressor();
  heading_.reset();
  blockS_ = 0.0f;
  set3(correctionSumRad_, 0.0f, 0.0f, 0.0f);
  recoveryLeftS_ = 0.0f;
  sinceStartS_ = 0.0f;
  set3(accSensorSum_, 0.0f, 0.0f, 0.0f);
  accCount_ = 0;
  blockSamples_ = 0;
}

HeadTrackerState HeadTracker::state() const {
  HeadTrackerState s;
  s.q = q_;
  s.initialised = initialised_;
  s.blockS = blockS_;
  headtracker::copy3(s.correctionSumRad, correctionSumRad_);
  headtracker::copy3(s.accSensorSum, accSensorSum_);
  s.accCount = accCount_;
  s.blockSamples = blockSamples_;
  s.recoveryLeftS = recoveryLeftS_;
  s.sinceStartS = sinceStartS_;
  s.tilt = tilt_.state();
  s.rest = rest_.state();
  s.bias = bias_.state();
  s.sensitivity = sensitivity_.state();
  s.heading = heading_.state();
  return s;
}

void HeadTracker::setState(const HeadTrackerState& s) {
  q_ = s.q;
  initialised_ = s.initialised;
  blockS_ = s.blockS;
  headtracker::copy3(correctionSumRad_, s.correctionSumRad);
  headtracker::copy3(accSensorSum_, s.accSensorSum);
  accCount_ = s.accCount;
  blockSamples_ = s.blockSamples;
  recoveryLeftS_ = s.recoveryLeftS;
  sinceStartS_ = s.sinceStartS;
  tilt_.setState(s.tilt);
  rest_.setState(s.rest);
  bias_.setState(s.bias);
  sensitivity_.setState(s.sensitivity);
  heading_.setState(s.heading);
}

void HeadTracker::setGyrBias(const Scalar biasDps[3]) { bias_.set(biasDps, false); }

void HeadTracker::setGyrBiasMeasuredAtRest(const Scalar biasDps[3]) { bias_.set(biasDps, true); }

void HeadTracker::gyrBias(Scalar outDps[3]) const { headtracker::copy3(outDps, bias_.bias()); }

void HeadTracker::levelFromAccelerometer(const Scalar a[3]) {
  q_ = vrmath::levelFromGravity(a);
  tilt_.reset(sqrtf(dot3(a, a)));
}

void HeadTracker::integrateGyr(const Scalar g[3], Scalar dt) {
  const Scalar* b = bias_.bias();
  const Scalar s = 0.5f * vrmath::kRadPerDeg * dt;  // half angle per deg/s
  const Scalar hx = (g[0] - b[0]) * s, hy = (g[1] - b[1]) * s, hz = (g[2] - b[2]) * s;
  // q ← q · (1, h), first order in the half angle h. For a unit q this has squared length
  // 1 + |h|²; the length is not corrected per sample (that would cost 11 float operations), but
  // once per block by the Newton step of renormalise(): a block of 10 samples at 1 kHz turning at
  // the gyro's full 2000 °/s grows it by 3·10⁻³, and the step leaves 10⁻⁵ (then 10⁻¹⁰). A rotation does not
  // depend on the length of q. Long steps (kLongStepS and more, i.e. below 200 Hz, or absurd
  // time steps) are normalised at once.
  const Scalar w = q_.q[0], x = q_.q[1], y = q_.q[2], z = q_.q[3];
  const Scalar h[3] = {hx, hy, hz};
  const bool shortStep = floatbits::bits(dt) < floatbits::bits(kLongStepS);  // dt ≥ 0 here
  // A short step this large (beyond the gyro's range at 1 kHz, or absurd input) would take the
  // length out of the per-block Newton step's range, or overflow within a block; a long one beyond
  // the third-order series' range is absurd input: both take the first-order step, normalised at once.
  const bool large = headtracker::anyAtOrBeyond(h, shortStep ? kLargeHalfAngleRad : kSeriesLimitHalfAngleRad);
  if (shortStep || large) {
    vrmath::postMultiplyIncrement(q_, h);
    if (large) q_.normalize();
    return;
  }
  // Long steps (below 200 Hz, where there is more time per sample): the exact step for a constant
  // rate, q ⊗ (cos|h|, h·sin|h|/|h|), to third order in |h| (the first-order step's angle error,
  // ⅔·|h|³ per step, would be 0.6 °/s at 600 °/s and 95 Hz), then normalised.
  const Scalar h2 = hx * hx + hy * hy + hz * hz;
  const Scalar c = 1.0f - 0.5f * h2, k = 1.0f - h2 * (1.0f / 6.0f);
  const Scalar ax = k * hx, ay = k * hy, az = k * hz;
  q_.q[0] = c * w - x * ax - y * ay - z * az;
  q_.q[1] = c * x + w * ax + y * az - z * ay;
  q_.q[2] = c * y + w * ay - x * az + z * ax;
  q_.q[3] = c * z + w * az + x * ay - y * ax;
  q_.normalize();
}

namespace {
// Brings a quaternion near unit length back to it: one Newton step for 1/sqrt(n2) about 1 (relative
// error below (1 − n2)², under 4e-4 in the range taken; from 0.9 it left the length 1.5e-3 short,
// found by fuzz_trackers after an absurd block), or the exact way when far from it (never in
// normal operation).
void makeUnit(Quaternion& q) {
  const Scalar n2 = q.dot(q);
  if (n2 > 0.98f && n2 < 1.02f) {
    vrmath::scaleTowardsUnit(q, n2);
  } else {
    q.normalize();
  }
}
}  // namespace

void HeadTracker::renormalise() { makeUnit(q_); }

Quaternion HeadTracker::orientation() const {
  Quaternion q = q_;
  makeUnit(q);
  return q;
}

Scalar HeadTracker::tiltInverseTau() const {
  Scalar invTau = rest_.atRest() ? invTauAccRest_ : invTauAcc_;
  if (recoveryLeftS_ > 0.0f) invTau = invTauAccRecovery_;
  // Start-up ramp: until tauAccS has passed, the time constant is the time since the start, so the
  // first seconds average all samples so far evenly (the first sample alone is noisy).
  if (sinceStartS_ < settings_.tauAccS) {
    const Scalar rampInvTau = 1.0f / (sinceStartS_ + kStartupMinS);
    if (rampInvTau > invTau) invTau = rampInvTau;
  }
  return invTau;
}

void HeadTracker::update(const Scalar gyrDps[3], const Scalar accMps2[3], Scalar deltaT) {
  // The comparisons of this per-sample path are on the floats' bits (see VrduinoFloatBits.h): integer
  // compares instead of soft-float calls on the Teensy 3.2. A negative deltaT has the sign bit set.
  const uint32_t dtBits = floatbits::bits(deltaT);
  if (!isFinite(deltaT) || dtBits >= 0x80000000u) return;
  if (dtBits > floatbits::bits(maxTimeStepS_)) deltaT = maxTimeStepS_;
  const bool gyrOk = allFinite3(gyrDps);
  const bool accOk = allFinite3(accMps2);
  const Scalar acc2 = accOk ? dot3(accMps2, accMps2) : 0.0f;
  const bool accFinite = accOk && isFinite(acc2);  // |acc|² did not overflow

  if (!initialised_) {
    // Start level from the first accelerometer sample that gives a direction.
    if (!accFinite || !(acc2 > kMinAccSquared)) return;
    levelFromAccelerometer(accMps2);
    initialised_ = true;
    sinceStartS_ = 0.0f;
    return;
  }

  if (gyrOk) {
    if (anyAtOrBeyond(gyrDps, settings_.gyrSaturationDps)) {
      // Saturated: the rate is at least the range; use that, and re-learn the tilt quickly.
      recoveryLeftS_ = settings_.recoveryS;
      const Scalar limit = settings_.gyrSaturationDps;
      Scalar clipped[3];
      for (int i = 0; i < 3; ++i) clipped[i] = gyrDps[i] > limit ? limit : (gyrDps[i] < -limit ? -limit : gyrDps[i]);
      integrateGyr(clipped, deltaT);
    } else {
      integrateGyr(gyrDps, deltaT);
    }
  }
  // Gravity: the sample in world coordinates, summed over the block; the low-pass filter and the
  // correction run once per block (slowStep), which at time constants of seconds is the same.
  const uint32_t acc2Bits = floatbits::bits(acc2);  // acc2 ≥ 0
  if (accFinite && acc2Bits >= floatbits::bits(accMin2_) && acc2Bits <= floatbits::bits(accMax2_) &&
      !anyAtOrBeyond(accMps2, settings_.accSaturationMps2)) {
    // Summed in sensor coordinates; slowStep() rotates the block mean into the world once.
    for (int i = 0; i < 3; ++i) accSensorSum_[i] += accMps2[i];
    ++accCount_;
  }
  if (gyrOk && accFinite) rest_.add(gyrDps, accMps2, acc2);
  blockS_ += deltaT;
  ++blockSamples_;
  if (floatbits::bits(blockS_) >= floatbits::bits(settings_.slowPeriodS)) slowStep();  // both ≥ 0
}

void HeadTracker::accelerometerBlockMeanWorld(const Scalar* rateRadPerS, Scalar out[3]) const {
  // Sample i of the block was measured in the orientation q_i = q ⊗ exp(−θ_i), θ_i the rotation
  // (sensor frame) from sample i to the end of the block, so its world value is
  // R(q)·(a_i − θ_i × a_i) to first order in θ_i. Summed: R(q)·(ā − θ̄ × ā) with θ̄ the mean
  // rotation still to come, ω̄·(T − dt)/2 for the block's mean rate ω̄ (the last sample has θ = 0).
  // What this leaves out is second order in the block's rotation angle Θ: below Θ²/12 of g, 0.05°
  // at 600 °/s in 10 ms blocks, and only while turning that fast. It saves the rotation of every
  // sample (about 40 float operations per sample on a core without FPU).
  const Scalar inv = 1.0f / static_cast<Scalar>(accCount_);
  Scalar a[3];
  for (int i = 0; i < 3; ++i) a[i] = accSensorSum_[i] * inv;
  if (rateRadPerS && blockSamples_ > 1) {
    const Scalar k = 0.5f * (blockS_ - blockS_ / static_cast<Scalar>(blockSamples_));
    const Scalar t[3] = {rateRadPerS[0] * k, rateRadPerS[1] * k, rateRadPerS[2] * k};
    const Scalar ax = a[0], ay = a[1], az = a[2];
    a[0] = ax - (t[1] * az - t[2] * ay);
    a[1] = ay - (t[2] * ax - t[0] * az);
    a[2] = az - (t[0] * ay - t[1] * ax);
  }
  headtracker::rotate3(q_, a, out);
}

void HeadTracker::applySensitivity(const Scalar rateRadPerS[3]) {
  // q ← q ⊗ (1, ½·Ê·ω̄·T): the block's rotation error, applied once as a small body rotation
  // (a few hundredths of a degree per block; renormalise() follows).
  Scalar e[3];
  sensitivity_.apply(rateRadPerS, e);
  const Scalar s = 0.5f * blockS_;
  if (!(settings_.sensitivityHeading > 0.5f)) {
    // Tilt part only: q ⊗ (1, h) = (1, R·h) ⊗ q, keeping the horizontal world components of R·h.
    Scalar rows[6];
    headtracker::horizontalRows(q_, rows);
    const Scalar gx = (rows[0] * e[0] + rows[1] * e[1] + rows[2] * e[2]) * s;
    const Scalar gz = (rows[3] * e[0] + rows[4] * e[1] + rows[5] * e[2]) * s;
    vrmath::preMultiplyHorizontal(q_, gx, gz);
    return;
  }
  const Scalar h[3] = {e[0] * s, e[1] * s, e[2] * s};
  vrmath::postMultiplyIncrement(q_, h);
}

void HeadTracker::slowStep() {
  rest_.endBlock(blockS_, bias_.bias(), bias_.restToleranceDps(), bias_.calibration());
  // The block's mean rate, bias removed (rad/s); not used beyond kMaxBlockTurnRad per block
  // (absurd rates, NaN), where first-order corrections are no use.
  Scalar rate[3];
  const Scalar* blockRate = nullptr;
  if (rest_.blockCount() > 0) {
    const Scalar* g = rest_.blockGyrMean();
    const Scalar* b = bias_.bias();
    for (int i = 0; i < 3; ++i) rate[i] = (g[i] - b[i]) * vrmath::kRadPerDeg;
    const Scalar turn[3] = {rate[0] * blockS_, rate[1] * blockS_, rate[2] * blockS_};
    if (!anyAtOrBeyond(turn, kMaxBlockTurnRad)) blockRate = rate;
  }
  const bool learnSensitivity = sensitivity_.enabled() && blockRate;
  if (blockRate && sensitivity_.active()) applySensitivity(blockRate);
  const Scalar gain = lowPassGain(blockS_, tiltInverseTau());
  Scalar blockGain = 0.0f;
  if (accCount_ > 0) {
    Scalar mean[3], correction[3];
    accelerometerBlockMeanWorld(blockRate, mean);
    // When samples were left out, the block carries only their share of the time.
    blockGain = accCount_ == blockSamples_
                    ? gain
                    : gain * static_cast<Scalar>(accCount_) * (1.0f / static_cast<Scalar>(blockSamples_));
    tilt_.update(q_, mean, blockGain, correction);
    for (int i = 0; i < 3; ++i) correctionSumRad_[i] += correction[i];
  }
  Scalar rows[6];
  headtracker::horizontalRows(q_, rows);
  bias_.trackOrientation(rows, gain);
  if (learnSensitivity) sensitivity_.trackRegressor(rows, blockRate, blockGain);
  if (rest_.blockCount() > 0) {
    if (rest_.gyrAtRest()) {
      bias_.updateAtRest(rest_.blockGyrMean(), rest_.gyrLowPass(), blockS_);
    } else if (rest_.gyrStill()) {
      // Still, but the gyro is too far from the bias learnt before to be its bias yet.
      bias_.waitAtRest(blockS_);
    } else {
      bias_.updateInMotion(correctionSumRad_, blockS_);
      // Learn only with the tilt filter in its normal regime: not during the start-up ramp or a
      // saturation recovery, and with every accelerometer sample of the block used.
      if (learnSensitivity && accCount_ == blockSamples_ && recoveryLeftS_ <= 0.0f &&
          !(sinceStartS_ < settings_.tauAccS))
        sensitivity_.update(correctionSumRad_, blockS_);
    }
  }
  renormalise();
  if (recoveryLeftS_ > 0.0f) recoveryLeftS_ -= blockS_;
  if (sinceStartS_ < settings_.tauAccS) sinceStartS_ += blockS_;
  blockS_ = 0.0f;
  set3(correctionSumRad_, 0.0f, 0.0f, 0.0f);
  set3(accSensorSum_, 0.0f, 0.0f, 0.0f);
  accCount_ = 0;
  blockSamples_ = 0;
}
