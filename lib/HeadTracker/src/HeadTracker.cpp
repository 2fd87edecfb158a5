#include "HeadTracker.h"

#include <math.h>

#include "LowPassGain.h"
#include "Vec3.h"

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
}  // namespace

HeadTracker::HeadTracker(const HeadTrackerSettings& settings)
    : settings_(settings), rest_(settings), bias_(settings), sensitivity_(settings), initialised_(false) {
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
  blockS_ = 0.0f;
  set3(correctionSumRad_, 0.0f, 0.0f, 0.0f);
  recoveryLeftS_ = 0.0f;
  sinceStartS_ = 0.0f;
  set3(accSensorSum_, 0.0f, 0.0f, 0.0f);
  accCount_ = 0;
  blockSamples_ = 0;
}

void HeadTracker::setGyroBias(const Scalar biasDps[3]) { bias_.set(biasDps); }

void HeadTracker::gyroBias(Scalar outDps[3]) const { headtracker::copy3(outDps, bias_.bias()); }

void HeadTracker::levelFromAccelerometer(const Scalar a[3]) {
  // The rotation taking a to +y about a × y = (−az, 0, ax): q ∝ (|a| + ay, −az, 0, ax).
  const Scalar len = sqrtf(dot3(a, a));
  if (a[1] + len > 1e-6f * len) {
    q_ = Quaternion(len + a[1], -a[2], 0.0f, a[0]);
    q_.normalize();
  } else {
    q_ = Quaternion(0.0f, 1.0f, 0.0f, 0.0f);  // upside down: half a turn about x
  }
  tilt_.reset(len);
}

void HeadTracker::integrateGyro(const Scalar g[3], Scalar dt) {
  const Scalar* b = bias_.bias();
  const Scalar s = 0.5f * vrmath::kRadPerDeg * dt;  // half angle per deg/s
  const Scalar hx = (g[0] - b[0]) * s, hy = (g[1] - b[1]) * s, hz = (g[2] - b[2]) * s;
  const Scalar h2 = hx * hx + hy * hy + hz * hz;
  // q ← q · (1, h), first order in the half angle h. For a unit q this has squared length
  // 1 + |h|², so scaling by 1 − |h|²/2 keeps it unit to second order (the Newton step of
  // renormalise() follows once per block). That leaves a length error of about ¾|h|⁴ per step;
  // steps beyond about 3.6° (|h|² ≥ 1e-3: above 3600 °/s at 1 kHz, 360 °/s at 100 Hz) are
  // renormalised at once, so that even a block of such steps stays unit within 1e-4.
  const bool small = h2 < 1e-3f;
  const Scalar k = small ? 1.0f - 0.5f * h2 : 1.0f;
  const Scalar w = q_.q[0], x = q_.q[1], y = q_.q[2], z = q_.q[3];
  q_.q[0] = k * (w - x * hx - y * hy - z * hz);
  q_.q[1] = k * (x + w * hx + y * hz - z * hy);
  q_.q[2] = k * (y + w * hy - x * hz + z * hx);
  q_.q[3] = k * (z + w * hz + x * hy - y * hx);
  if (!small) q_.normalize();
}

void HeadTracker::renormalise() {
  const Scalar n2 = q_.dot(q_);
  if (n2 > 0.98f && n2 < 1.02f) {
    // One Newton step for 1/sqrt(n2) about 1: relative error below (1 − n2)², under 4e-4 here.
    // (From 0.9 it left the length 1.5e-3 short: found by fuzz_trackers after an absurd block.)
    const Scalar k = 1.5f - 0.5f * n2;
    for (Scalar& c : q_.q) c *= k;
  } else {
    q_.normalize();  // far from unit length (never in normal operation): the exact way
  }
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
  if (!isFinite(deltaT) || deltaT < 0.0f) return;
  if (deltaT > settings_.maxDeltaTS) deltaT = settings_.maxDeltaTS;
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
    if (anyAtOrBeyond(gyrDps, settings_.gyroSaturationDps)) {
      // Saturated: the rate is at least the range; use that, and re-learn the tilt quickly.
      recoveryLeftS_ = settings_.recoveryS;
      const Scalar limit = settings_.gyroSaturationDps;
      Scalar clipped[3];
      for (int i = 0; i < 3; ++i) clipped[i] = gyrDps[i] > limit ? limit : (gyrDps[i] < -limit ? -limit : gyrDps[i]);
      integrateGyro(clipped, deltaT);
    } else {
      integrateGyro(gyrDps, deltaT);
    }
  }
  // Gravity: the sample in world coordinates, summed over the block; the low-pass filter and the
  // correction run once per block (slowStep), which at time constants of seconds is the same.
  if (accFinite && acc2 >= accMin2_ && acc2 <= accMax2_ && !anyAtOrBeyond(accMps2, settings_.accSaturationMps2)) {
    // Summed in sensor coordinates; slowStep() rotates the block mean into the world once.
    for (int i = 0; i < 3; ++i) accSensorSum_[i] += accMps2[i];
    ++accCount_;
  }
  if (gyrOk && accFinite) rest_.add(gyrDps, accMps2, acc2);
  blockS_ += deltaT;
  ++blockSamples_;
  if (blockS_ >= settings_.slowPeriodS) slowStep();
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
  const Scalar hx = e[0] * s, hy = e[1] * s, hz = e[2] * s;
  const Scalar w = q_.q[0], x = q_.q[1], y = q_.q[2], z = q_.q[3];
  q_.q[0] = w - x * hx - y * hy - z * hz;
  q_.q[1] = x + w * hx + y * hz - z * hy;
  q_.q[2] = y + w * hy - x * hz + z * hx;
  q_.q[3] = z + w * hz + x * hy - y * hx;
}

void HeadTracker::slowStep() {
  rest_.endBlock(blockS_);
  // The block's mean rate, bias removed (rad/s); not used beyond kMaxBlockTurnRad per block
  // (absurd rates, NaN), where first-order corrections are no use.
  Scalar rate[3];
  const Scalar* blockRate = nullptr;
  if (rest_.blockCount() > 0) {
    const Scalar* g = rest_.blockGyroMean();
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
    if (rest_.atRest()) {
      bias_.updateAtRest(rest_.blockGyroMean(), rest_.gyroLowPass(), blockS_);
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
