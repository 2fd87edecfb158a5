// HeadTracker's online estimation of the gyro's common scale error (GyrSensitivityEstimator) on
// synthetic motion with a known injected error: it converges to it (within its time constant, with
// little overshoot), removes the heading drift it causes, does not move at rest or wander with
// little motion, respects its clamp, applies a set matrix, and never produces NaN.
#include <gtest/gtest.h>

#include <cmath>

#include "VrduinoGyrSensitivityEstimator.h"
#include "VrduinoHeadTracker.h"
#include "HostQuaternion.h"
#include "support/SeededRandom.h"

namespace {

using hostmath::kDegPerRad;

using hostmath::conjugate;
using hostmath::multiply;
using hostmath::Quatd;
using hostmath::rotate;

// Angle of the rotation between estimate and truth (tilt and heading), degrees.
double totalErrorDeg(const Quaternion& estimate, const Quatd& truth) {
  const Quatd e = multiply(Quatd{estimate.q[0], estimate.q[1], estimate.q[2], estimate.q[3]}, conjugate(truth));
  return hostmath::angleDeg(e);
}

// A board whose gyro has a sensitivity error: it reads (I + E)⁻¹·(true rate) (+ noise), so the
// true rate is (I + E)·reading, the estimator's convention.
class Board {
 public:
  explicit Board(double rateHz, std::uint32_t seed = 3) : dt(1.0 / rateHz), rng(seed) {}
  double dt, t = 0;
  Quatd truth;
  double inverse[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // (I + E)⁻¹
  double gyrNoiseDps = 0.05, accNoiseMps2 = 0.02;

  void setError(const double e[9]) {
    const double m[9] = {1 + e[0], e[1], e[2], e[3], 1 + e[4], e[5], e[6], e[7], 1 + e[8]};
    const double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                       m[2] * (m[3] * m[7] - m[4] * m[6]);
    const double adj[9] = {m[4] * m[8] - m[5] * m[7], m[2] * m[7] - m[1] * m[8], m[1] * m[5] - m[2] * m[4],
                           m[5] * m[6] - m[3] * m[8], m[0] * m[8] - m[2] * m[6], m[2] * m[3] - m[0] * m[5],
                           m[3] * m[7] - m[4] * m[6], m[1] * m[6] - m[0] * m[7], m[0] * m[4] - m[1] * m[3]};
    for (int i = 0; i < 9; ++i) inverse[i] = adj[i] / det;
  }

  void step(HeadTracker& tracker, const double rateDps[3]) {
    const double r = std::sqrt(rateDps[0] * rateDps[0] + rateDps[1] * rateDps[1] + rateDps[2] * rateDps[2]);
    if (r > 0) {
      const double h = 0.5 * r * dt / kDegPerRad, s = std::sin(h) / r;
      truth = multiply(truth, Quatd{std::cos(h), rateDps[0] * s, rateDps[1] * s, rateDps[2] * s});
    }
    t += dt;
    const double g[3] = {0, 9.81, 0};
    double fs[3];
    rotate(conjugate(truth), g, fs);
    Scalar gyr[3], acc[3];
    for (int i = 0; i < 3; ++i) {
      const double reading = inverse[3 * i] * rateDps[0] + inverse[3 * i + 1] * rateDps[1] + inverse[3 * i + 2] * rateDps[2];
      gyr[i] = static_cast<Scalar>(reading + gyrNoiseDps * noise());
      acc[i] = static_cast<Scalar>(fs[i] + accNoiseMps2 * noise());
    }
    tracker.update(gyr, acc, static_cast<Scalar>(dt));
  }
  // Head-like motion that tumbles through all orientations: a rate of about 100–200 °/s whose
  // axis keeps changing (three incommensurate frequencies).
  void tumble(HeadTracker& tracker, double seconds, double scale = 1.0) {
    const int n = static_cast<int>(std::lround(seconds / dt));
    for (int i = 0; i < n; ++i) {
      const double rate[3] = {scale * 150.0 * std::sin(0.71 * t), scale * 120.0 * std::sin(0.53 * t + 1.0),
                              scale * 100.0 * std::cos(0.37 * t)};
      step(tracker, rate);
    }
  }
  void rest(HeadTracker& tracker, double seconds) {
    const double zero[3] = {0, 0, 0};
    const int n = static_cast<int>(std::lround(seconds / dt));
    for (int i = 0; i < n; ++i) step(tracker, zero);
  }

 private:
  double noise() { return rng.uniform(-1.7320508, 1.7320508); }
  SeededRandom rng;
};

// The gyro reads 1.5 % low on every axis (MPU-9250 datasheet: scale tolerance ±3 %).
const double kScale = 0.015;
const double kInjected[9] = {kScale, 0, 0, 0, kScale, 0, 0, 0, kScale};

double frobenius(const double a[9]) {
  double s = 0;
  for (int i = 0; i < 9; ++i) s += a[i] * a[i];
  return std::sqrt(s);
}
double distance(const Scalar* estimate, const double truth[9]) {
  double d[9];
  for (int i = 0; i < 9; ++i) d[i] = static_cast<double>(estimate[i]) - truth[i];
  return frobenius(d);
}

HeadTrackerSettings withTau(double tauS) {
  HeadTrackerSettings s;
  s.tauSensitivityS = static_cast<Scalar>(tauS);
  s.sensitivityHeading = 1.0f;  // the correction in full (the default applies only its tilt part)
  return s;
}

TEST(HeadTrackerSensitivity, ConvergesToAnInjectedScaleError) {
  const double tau = 10.0;
  HeadTracker tracker(withTau(tau));
  Board board(285.714);
  board.setError(kInjected);
  board.rest(tracker, 3.0);
  board.tumble(tracker, 0.2 * tau);
  const double early = static_cast<double>(tracker.gyrSensitivityError()[0]);
  board.tumble(tracker, 20.0 * tau);
  const Scalar* e = tracker.gyrSensitivityError();
  EXPECT_LT(early, 0.5 * kScale);  // learns with its time constant, not at once
  for (int i = 0; i < 9; ++i)       // then the scale on the diagonal, nothing off it
    EXPECT_NEAR(static_cast<double>(e[i]), kInjected[i], 0.1 * kScale) << "element " << i;
}

TEST(HeadTrackerSensitivity, ReachesTheScaleErrorWithinItsTimeConstantAndOvershootsLittle) {
  // Each block steps the estimate by T/τ of the error the tilt corrections show, normalised by the
  // regressor's power: in head-like tumbling it gets to the injected 1.5 % within one τ. The tilt
  // filter (τ = 2 s) delays the corrections it learns from, so it overshoots somewhat (about 15 %
  // here); twice the step, or a wrong regressor, overshoots by a third and more, or is far short.
  const double tau = 10.0;
  HeadTracker tracker(withTau(tau));
  Board board(285.714);
  board.setError(kInjected);
  board.rest(tracker, 3.0);
  board.tumble(tracker, tau);
  for (int k = 0; k < 5; ++k) {
    const double fraction = static_cast<double>(tracker.gyrSensitivityError()[4]) / kScale;
    EXPECT_GT(fraction, 0.8) << "after " << 1.0 + 0.5 * k << " τ";
    EXPECT_LT(fraction, 1.25) << "after " << 1.0 + 0.5 * k << " τ";
    board.tumble(tracker, 0.5 * tau);
  }
}

TEST(HeadTrackerSensitivity, ConvergesFromAboveAndBelow) {
  for (double scale : {-0.02, 0.008}) {
    const double injected[9] = {scale, 0, 0, 0, scale, 0, 0, 0, scale};
    HeadTracker tracker(withTau(10.0));
    Board board(1000.0, 5);
    board.setError(injected);
    board.rest(tracker, 3.0);
    board.tumble(tracker, 200.0);
    EXPECT_NEAR(static_cast<double>(tracker.gyrSensitivityError()[4]), scale, 0.1 * std::fabs(scale));
  }
}

TEST(HeadTrackerSensitivity, RemovesTheHeadingDriftOfAScaleError) {
  // A 2 % scale error turns the heading by 2 % of every turn about the vertical, which the tilt
  // correction never sees; learnt from the pitch and roll movements, the common scale fixes it.
  const double e[9] = {0.02, 0, 0, 0, 0.02, 0, 0, 0, 0.02};
  double growth[2];
  for (int on = 0; on < 2; ++on) {
    HeadTracker tracker(withTau(on ? 10.0 : 0.0));
    Board board(285.714);
    board.setError(e);
    board.rest(tracker, 3.0);
    board.tumble(tracker, 200.0);
    const double before = totalErrorDeg(tracker.orientation(), board.truth);
    double worst = 0;
    for (int second = 0; second < 120; ++second) {
      board.tumble(tracker, 1.0);
      worst = std::max(worst, std::fabs(totalErrorDeg(tracker.orientation(), board.truth) - before));
    }
    growth[on] = worst;
  }
  EXPECT_GT(growth[0], 5.0);              // without the estimation the error keeps growing
  EXPECT_LT(growth[1], 0.1 * growth[0]);  // with it, hardly at all
}

TEST(HeadTrackerSensitivity, DoesNotMoveAtRestNorWanderWithLittleMotion) {
  HeadTracker tracker(withTau(10.0));
  Board board(1000.0);
  board.setError(kInjected);
  board.rest(tracker, 3.0);
  board.tumble(tracker, 100.0);
  // Until the rest is detected (the rest detector's low-pass settles, then restMinS) the tail of
  // the motion's tilt corrections still teaches.
  board.rest(tracker, 5.0);
  ASSERT_TRUE(tracker.atRest());
  Scalar learnt[9];
  for (int i = 0; i < 9; ++i) learnt[i] = tracker.gyrSensitivityError()[i];
  // A long rest with sensor noise: nothing is learnt, the estimate stays exactly as it was.
  board.rest(tracker, 120.0);
  EXPECT_TRUE(tracker.atRest());
  for (int i = 0; i < 9; ++i) EXPECT_EQ(tracker.gyrSensitivityError()[i], learnt[i]) << "element " << i;

  // A fresh tracker and a perfect gyro, moved slowly (about 4 and 13 deg/s peak, below and around
  // the excitation gate, not detected as rest) with noisy sensors for 5 minutes = 30 τ: the
  // estimate stays near zero.
  for (double scale : {0.03, 0.1}) {
    HeadTracker slow(withTau(10.0));
    Board still(1000.0, 11);
    still.gyrNoiseDps = 0.2;
    still.accNoiseMps2 = 0.2;
    still.rest(slow, 3.0);
    int moving = 0;
    for (int second = 0; second < 300; ++second) {
      still.tumble(slow, 1.0, scale);
      if (!slow.atRest()) ++moving;
    }
    EXPECT_GT(moving, 240);  // in motion, as far as the rest detector can tell, most of the time
    const double zero[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    EXPECT_LT(distance(slow.gyrSensitivityError(), zero), 0.001) << "scale " << scale;
  }
}

TEST(HeadTrackerSensitivity, StaysWithinThePhysicalLimit) {
  const double huge[9] = {0.10, 0, 0, 0, 0.10, 0, 0, 0, 0.10};  // beyond any MPU-9250
  HeadTrackerSettings s = withTau(5.0);
  HeadTracker tracker(s);
  Board board(285.714);
  board.setError(huge);
  board.rest(tracker, 3.0);
  board.tumble(tracker, 200.0);
  const Scalar* e = tracker.gyrSensitivityError();
  for (int i = 0; i < 9; ++i) {
    const Scalar limit = (i % 4 == 0) ? s.sensitivityScaleClip : 0.0f;
    EXPECT_LE(std::fabs(e[i]), limit) << "element " << i;
  }
  EXPECT_GT(e[0], 0.9f * s.sensitivityScaleClip);  // moved the right way, up to the limit
  // A set matrix is clamped too: diagonal to the scale limit, the rest to the cross-axis limit.
  const Scalar big[9] = {0.5f, 0.5f, -0.5f, 0, 0, 0, 0, 0, -0.5f};
  tracker.setGyrSensitivityError(big);
  EXPECT_EQ(tracker.gyrSensitivityError()[0], s.sensitivityScaleClip);
  EXPECT_EQ(tracker.gyrSensitivityError()[1], s.sensitivityCrossClip);
  EXPECT_EQ(tracker.gyrSensitivityError()[2], -s.sensitivityCrossClip);
  EXPECT_EQ(tracker.gyrSensitivityError()[8], -s.sensitivityScaleClip);
}

TEST(HeadTrackerSensitivity, OffMeansZeroAndASetMatrixIsApplied) {
  // Per-axis scale and cross-axis errors, as a calibration would give them.
  const double e[9] = {0.010, 0.004, -0.003, -0.002, -0.008, 0.006, 0.005, -0.004, 0.015};
  Scalar set[9];
  for (int i = 0; i < 9; ++i) set[i] = static_cast<Scalar>(e[i]);
  double err[2];
  for (int useSet = 0; useSet < 2; ++useSet) {
    HeadTracker tracker(withTau(0.0));
    if (useSet) tracker.setGyrSensitivityError(set);
    Board board(285.714);
    board.setError(e);
    board.rest(tracker, 3.0);
    board.tumble(tracker, 120.0);
    err[useSet] = totalErrorDeg(tracker.orientation(), board.truth);
    for (int i = 0; i < 9; ++i)
      EXPECT_EQ(tracker.gyrSensitivityError()[i], useSet ? set[i] : 0.0f);  // never learnt when off
  }
  EXPECT_GT(err[0], 2.0);
  EXPECT_LT(err[1], 0.1 * err[0]);
}

TEST(HeadTrackerSensitivity, DegenerateInputNeverGivesNaN) {
  const Scalar nan = std::nanf(""), inf = INFINITY;
  HeadTracker tracker(withTau(1.0));
  Board board(285.714);
  board.setError(kInjected);
  board.rest(tracker, 2.0);
  board.tumble(tracker, 20.0);
  const Scalar good[3] = {100.0f, -50.0f, 30.0f}, acc[3] = {0.5f, 9.7f, -1.0f};
  const Scalar bad[][3] = {{nan, 0.0f, 0.0f}, {inf, 1.0f, 1.0f}, {0.0f, -inf, 0.0f}, {0.0f, 0.0f, 0.0f},
                           {1e30f, -1e30f, 1e30f}, {3000.0f, 0.0f, 0.0f}, {1e-30f, 0.0f, 0.0f}};
  const Scalar steps[] = {0.0035f, 0.0f, 1e-30f, 1e6f, nan};
  for (const auto& b : bad) {
    for (Scalar dt : steps) {
      for (int i = 0; i < 20; ++i) {
        tracker.update(b, acc, dt);
        tracker.update(good, b, dt);
        tracker.update(good, acc, dt);
      }
      const Quaternion& q = tracker.orientation();
      const double n2 = q.q[0] * q.q[0] + q.q[1] * q.q[1] + q.q[2] * q.q[2] + q.q[3] * q.q[3];
      ASSERT_TRUE(std::isfinite(n2));
      ASSERT_NEAR(n2, 1.0, 1e-2);  // renormalised exactly at the end of each block
      for (int i = 0; i < 9; ++i) ASSERT_TRUE(std::isfinite(tracker.gyrSensitivityError()[i]));
    }
  }
  // The estimator on its own: a non-finite set value becomes 0, zero power gives no step.
  HeadTrackerSettings s = withTau(1.0);
  headtracker::GyrSensitivityEstimator estimator(s);
  const Scalar nanMatrix[9] = {nan, inf, -inf, 0, 0, 0, 0, 0, 0};
  estimator.set(nanMatrix);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(estimator.matrix()[i], 0.0f);
  const Scalar correction[3] = {1.0f, 0.0f, 1.0f};
  estimator.update(correction, 0.01f);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(estimator.matrix()[i], 0.0f);
}

}  // namespace

namespace {
// Angle between the estimated and the true "up" in sensor axes: the tilt error alone, degrees.
double tiltOnlyErrorDeg(const Quaternion& estimate, const Quatd& truth) {
  const Quatd e{estimate.q[0], estimate.q[1], estimate.q[2], estimate.q[3]};
  return hostmath::tiltDeg(multiply(hostmath::normalized(e), conjugate(truth)));
}
}  // namespace

TEST(HeadTrackerSensitivity, TiltOnlyModeCorrectsTheTiltButLeavesTheHeadingToTheGyr) {
  // sensitivityHeading = 0 (the default): the learnt scale corrects only the horizontal part of
  // the rotation error, so the tilt is better than without the estimation, and the heading drifts
  // as it does without it.
  const double e[9] = {0.02, 0, 0, 0, 0.02, 0, 0, 0, 0.02};
  double tiltRms[3], growth[3], learnt[3];
  for (int mode = 0; mode < 3; ++mode) {  // 0 off, 1 tilt only, 2 in full
    HeadTrackerSettings s = withTau(mode == 0 ? 0.0 : 10.0);
    s.sensitivityHeading = mode == 2 ? 1.0f : 0.0f;
    HeadTracker tracker(s);
    Board board(285.714);
    board.setError(e);
    board.rest(tracker, 3.0);
    board.tumble(tracker, 200.0);
    const double before = totalErrorDeg(tracker.orientation(), board.truth);
    double sum2 = 0, worst = 0;
    for (int tenth = 0; tenth < 1200; ++tenth) {
      board.tumble(tracker, 0.1);
      const double tilt = tiltOnlyErrorDeg(tracker.orientation(), board.truth);
      sum2 += tilt * tilt;
      worst = std::max(worst, std::fabs(totalErrorDeg(tracker.orientation(), board.truth) - before));
    }
    tiltRms[mode] = std::sqrt(sum2 / 1200.0);
    growth[mode] = worst;
    learnt[mode] = static_cast<double>(tracker.gyrSensitivityError()[0]);
  }
  EXPECT_NEAR(learnt[1], 0.02, 0.002);  // learnt as well as in full
  EXPECT_NEAR(learnt[2], 0.02, 0.002);
  EXPECT_LT(tiltRms[1], 0.5 * tiltRms[0]);  // the tilt gains
  EXPECT_GT(growth[1], 5.0);                // the heading does not
  EXPECT_GT(growth[1], 0.7 * growth[0]);
  EXPECT_LT(growth[2], 0.1 * growth[0]);
}
