// HeadTracker on synthetic motion with known truth: level start (also after reset), convergence with
// the time constant, turns (also fast tumbling and long steps), gyro bias at rest and in motion, the
// rest threshold, rejection of linear acceleration, taps and accelerometer samples outside the
// magnitude tolerance, the recovery after a gyro saturation, sample-rate independence, and degenerate
// input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <new>
#include <vector>

#include "VrduinoHeadTracker.h"
#include "HostQuaternion.h"
#include "support/SeededRandom.h"

namespace {

using hostmath::kDegPerRad;
const double kGravity = 9.81;
double D(Scalar v) { return static_cast<double>(v); }

// Minimal double-precision quaternion for the truth (w, x, y, z), Hamilton product.
using hostmath::conjugate;
using hostmath::multiply;
using hostmath::Quatd;
using hostmath::rotate;
// The rotation by angleDeg about the axis (x, y, z), which need not be unit.
Quatd fromAngleAxisDeg(double angleDeg, double x, double y, double z) {
  const double n = std::sqrt(x * x + y * y + z * z);
  return hostmath::fromAngleAxis(angleDeg * hostmath::kRadPerDeg, x / n, y / n, z / n);
}
Quatd fromTracker(const Quaternion& q) { return {q.q[0], q.q[1], q.q[2], q.q[3]}; }

using hostmath::angleDeg;

// Angle between the estimated and the true up direction seen from the sensor: the tilt error.
double tiltErrorDeg(const Quaternion& estimate, const Quatd& truth) {
  return hostmath::tiltDeg(multiply(hostmath::normalized(fromTracker(estimate)), conjugate(truth)));
}

// A board moved along a known path: integrates the true orientation from the commanded body
// rate and makes the gyro (rate + bias + noise) and accelerometer (specific force in sensor
// axes, + noise) samples the tracker sees.
class Board {
 public:
  Board(double rateHz, std::uint32_t seed = 1) : dt(1.0 / rateHz), rng(seed) {}
  double dt;
  double t = 0;
  Quatd truth;
  double biasDps[3] = {0, 0, 0};
  double gyrNoiseDps = 0.0, accNoiseMps2 = 0.0;

  // One step with body rate rateDps (sensor frame, deg/s) and linear acceleration (world, m/s²).
  void step(HeadTracker& tracker, const double rateDps[3], const double linAccWorld[3] = nullptr) {
    Scalar gyr[3], acc[3];
    sample(rateDps, linAccWorld, gyr, acc);
    tracker.update(gyr, acc, static_cast<Scalar>(dt));
  }
  // The same step's samples, without a tracker.
  void sample(const double rateDps[3], const double linAccWorld[3], Scalar gyr[3], Scalar acc[3]) {
    // Exact truth step for a rate constant over the step.
    const double r = std::sqrt(rateDps[0] * rateDps[0] + rateDps[1] * rateDps[1] + rateDps[2] * rateDps[2]);
    if (r > 0) truth = multiply(truth, fromAngleAxisDeg(r * dt, rateDps[0], rateDps[1], rateDps[2]));
    t += dt;
    const double f[3] = {linAccWorld ? linAccWorld[0] : 0.0, kGravity + (linAccWorld ? linAccWorld[1] : 0.0),
                         linAccWorld ? linAccWorld[2] : 0.0};
    double fs[3];
    rotate(conjugate(truth), f, fs);
    for (int i = 0; i < 3; ++i) {
      gyr[i] = static_cast<Scalar>(rateDps[i] + biasDps[i] + gyrNoiseDps * noise());
      acc[i] = static_cast<Scalar>(fs[i] + accNoiseMps2 * noise());
    }
  }
  void rest(HeadTracker& tracker, double seconds) {
    const double zero[3] = {0, 0, 0};
    const int n = static_cast<int>(std::lround(seconds / dt));
    for (int i = 0; i < n; ++i) step(tracker, zero);
  }
  // Still until the tracker's rest verdict, at most maxSteps samples; true if it came.
  bool restUntilVerdict(HeadTracker& tracker, int maxSteps = 5000) {
    const double zero[3] = {0, 0, 0};
    for (int i = 0; i < maxSteps && !tracker.gyrAtRest(); ++i) step(tracker, zero);
    return tracker.gyrAtRest();
  }

 private:
  double noise() { return rng.uniform(-1.7320508, 1.7320508); }  // unit variance
  SeededRandom rng;
};

HeadTrackerSettings testSettings() {
  HeadTrackerSettings s;
  s.tauAccRestS = s.tauAccS;  // one time constant, so the convergence test knows what to expect
  return s;
}

TEST(HeadTracker, StartsLevelFromTheFirstAccelerometerSample) {
  HeadTracker tracker;
  Board board(285.714);
  board.truth = fromAngleAxisDeg(35.0, 1.0, 0.0, 0.4);  // tilted by 35°
  EXPECT_FALSE(tracker.initialised());
  const double zero[3] = {0, 0, 0};
  board.step(tracker, zero);
  EXPECT_TRUE(tracker.initialised());
  EXPECT_LT(tiltErrorDeg(tracker.orientation(), board.truth), 0.01);
}

TEST(HeadTracker, ResetStartsAgainLevelFromTheNextAccelerometerSample) {
  // After reset() the tracker forgets its orientation and, as at power-on, takes the tilt of the
  // next accelerometer sample at once (not through the 2 s tilt filter from level).
  HeadTracker tracker;
  Board board(1000.0);
  board.rest(tracker, 1.0);
  EXPECT_TRUE(tracker.initialised());
  tracker.reset();
  EXPECT_FALSE(tracker.initialised());
  board.truth = fromAngleAxisDeg(40.0, 0.3, 0.0, 1.0);  // tilted by 40° while the tracker was reset
  const double zero[3] = {0, 0, 0};
  board.step(tracker, zero);
  EXPECT_TRUE(tracker.initialised());
  EXPECT_LT(tiltErrorDeg(tracker.orientation(), board.truth), 0.01);
}

TEST(HeadTracker, ConvergesFromAWrongTiltWithItsTimeConstant) {
  // The board is tilted by 20° without the gyro seeing it (as after a wrong start). The tilt
  // error of the two-stage world-frame low-pass decays as e0 (1 + t/τ) exp(−t/τ).
  const HeadTrackerSettings s = testSettings();
  const double tau = D(s.tauAccS);
  HeadTracker tracker(s);
  Board board(500.0);
  board.rest(tracker, 1.0 + tau);  // past the start-up ramp (tauAccS)
  board.truth = fromAngleAxisDeg(20.0, 0.0, 0.0, 1.0);
  auto expected = [&](double t) { return 20.0 * (1.0 + t / tau) * std::exp(-t / tau); };
  board.rest(tracker, 0.2 * tau);
  const double early = tiltErrorDeg(tracker.orientation(), board.truth);
  EXPECT_GT(early, 0.9 * 20.0) << "a sudden change of the accelerometer must not pass straight through";
  EXPECT_NEAR(early, expected(0.2 * tau), 0.5);
  board.rest(tracker, 2.8 * tau);
  EXPECT_NEAR(tiltErrorDeg(tracker.orientation(), board.truth), expected(3.0 * tau), 0.6);
  board.rest(tracker, 5.0 * tau);
  EXPECT_LT(tiltErrorDeg(tracker.orientation(), board.truth), 0.1);
}

TEST(HeadTracker, ConvergesFromUpsideDown) {
  HeadTracker tracker(testSettings());
  Board board(200.0);
  board.rest(tracker, 0.5);
  board.truth = fromAngleAxisDeg(179.0, 1.0, 0.0, 0.0);
  board.rest(tracker, 15.0 * D(tracker.settings().tauAccS));
  EXPECT_LT(tiltErrorDeg(tracker.orientation(), board.truth), 0.2);
}

// Orientation error with the heading offset at the reference time removed: the tracker's heading
// starts at 0, the truth may not.
double errorDeg(const HeadTracker& tracker, const Quatd& truth) {
  return angleDeg(multiply(fromTracker(tracker.orientation()), conjugate(truth)));
}

TEST(HeadTracker, TracksTurnsAboutEveryAxis) {
  HeadTracker tracker;
  Board board(1000.0, 7);
  board.gyrNoiseDps = 0.1;
  board.accNoiseMps2 = 0.08;
  board.rest(tracker, 2.0);
  const double turns[][3] = {{0, 90, 0}, {90, 0, 0}, {0, 0, -120}, {60, 60, 60}, {0, -300, 0}};
  double worst = 0;
  for (const auto& rate : turns) {
    for (int i = 0; i < 1000; ++i) {
      board.step(tracker, rate);
      worst = std::max(worst, errorDeg(tracker, board.truth));
    }
    board.rest(tracker, 0.5);
  }
  EXPECT_LT(worst, 0.5);
  EXPECT_GT(angleDeg(board.truth), 30.0);  // the board really went somewhere
}

TEST(HeadTracker, LearnsAnInjectedGyrBiasAtRestQuickly) {
  HeadTrackerSettings s;
  HeadTracker tracker(s);
  Board board(1000.0, 3);
  board.gyrNoiseDps = 0.1;
  board.accNoiseMps2 = 0.08;
  const double bias[3] = {0.6, -0.4, 1.1};
  for (int i = 0; i < 3; ++i) board.biasDps[i] = bias[i];
  board.rest(tracker, 0.5 * D(s.restMinS));
  Scalar b[3];
  tracker.gyrBias(b);
  EXPECT_FALSE(tracker.atRest());
  EXPECT_LT(std::fabs(D(b[2])), 0.01) << "no rest yet: (almost) nothing learnt";
  board.rest(tracker, 0.5 * D(s.restMinS) + 3.0);
  EXPECT_TRUE(tracker.atRest());
  tracker.gyrBias(b);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(b[i], bias[i], 0.01) << "axis " << i;
  // With the bias learnt, the heading stays put: the world-frame change has no rotation about y.
  const Quaternion before = tracker.orientation();
  board.rest(tracker, 30.0);
  const Quatd change = multiply(fromTracker(tracker.orientation()), conjugate(fromTracker(before)));
  EXPECT_LT(2.0 * std::fabs(std::atan2(change.y, change.w)) * kDegPerRad, 0.05);
}

TEST(HeadTracker, AtRestTheGyrBiasIsTheLowPassAtOnceThenTheMeanOverTauBiasRestS) {
  // When the rest is detected the bias is the rest detector's low-pass of the gyro at once (restTauS,
  // 0.5 s of samples: 0.5 °/s rms of noise leaves about 0.02 °/s, where one 10 ms block would leave
  // 0.16 °/s). Then it is the running mean of the rest, its memory growing to tauBiasRestS (10 s): a
  // step of 0.06 °/s in the rate (the gyro warming; within restBiasToleranceDps, so the rest goes
  // on) has moved it by 1 − exp(−1 s/10 s) = 10 % one second later and by 95 % after
  // 3·tauBiasRestS.
  HeadTrackerSettings s;
  HeadTracker tracker(s);
  Board board(1000.0, 19);
  board.gyrNoiseDps = 0.5;
  const double bias[3] = {0.6, -0.8, 0.4};
  for (int i = 0; i < 3; ++i) board.biasDps[i] = bias[i];
  ASSERT_TRUE(board.restUntilVerdict(tracker));
  Scalar b[3];
  tracker.gyrBias(b);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(b[i], bias[i], 0.06) << "axis " << i << " at the rest verdict";
  board.rest(tracker, 30.0);
  tracker.gyrBias(b);
  const double before = D(b[1]);
  const double step = 0.06;
  ASSERT_LT(step, D(s.restBiasToleranceDps));
  board.biasDps[1] += step;
  board.rest(tracker, 1.0);
  tracker.gyrBias(b);
  const double moved = (D(b[1]) - before) / step;
  EXPECT_GT(moved, 0.05);
  EXPECT_LT(moved, 0.15) << "the memory is tauBiasRestS, not shorter";
  board.rest(tracker, 3.0 * D(s.tauBiasRestS) - 1.0);
  EXPECT_TRUE(tracker.gyrAtRest());
  tracker.gyrBias(b);
  EXPECT_GT((D(b[1]) - before) / step, 0.9);
}

TEST(HeadTracker, ARestAfterLongMotionStartsFromTheLowPassGyrAgain) {
  // The bias changed while the board moved (it warmed up). After a minute of motion (6·tauBiasRestS)
  // the rest before it counts for tauBiasRestS·exp(−6) = 0.025 s, and the rest detector's low-pass
  // of the still gyro for restTauS (0.5 s): at the rest verdict the bias is the new one within 5 %
  // of the change. The low-pass has seen restMinS (3·restTauS) of stillness since the gyro's
  // deviation fell below restGyrThresholdDps (2 °/s), so what is left of the last turn in it is at
  // most 2 °/s · exp(−3) = 0.1 °/s, and the noise (0.5 °/s rms) leaves about 0.02 °/s. One block
  // (10 ms) weighed against the old 0.025 s would leave 70 % of the change, used for the orientation
  // until the next blocks' running mean has caught up.
  HeadTrackerSettings s;
  HeadTracker tracker(s);
  Board board(1000.0, 31);
  board.gyrNoiseDps = 0.5;
  // The change (up to 0.6 °/s) is within what restBiasToleranceDps and restBiasDriftDpsPerS allow
  // after a minute without rest (0.1 + 0.02·61.5 = 1.3 °/s); a larger one: the test below.
  const double before[3] = {0.6, -0.8, 0.4}, after[3] = {1.2, -1.4, 0.9};
  for (int i = 0; i < 3; ++i) board.biasDps[i] = before[i];
  board.rest(tracker, 2.0 * D(s.tauBiasRestS));
  ASSERT_TRUE(tracker.gyrAtRest());
  // A minute of turns back and forth, 1 s each at 40 °/s: the board ends where it began.
  const double motionS = 6.0 * D(s.tauBiasRestS);
  for (int k = 0; k < static_cast<int>(motionS / 2.0); ++k) {
    if (k == static_cast<int>(motionS / 4.0))
      for (int i = 0; i < 3; ++i) board.biasDps[i] = after[i];
    for (double sign : {1.0, -1.0}) {
      const double turn[3] = {40.0 * sign, 12.0 * sign, -20.0 * sign};
      for (int i = 0; i < 1000; ++i) {
        board.step(tracker, turn);
        ASSERT_FALSE(tracker.gyrAtRest());
      }
    }
  }
  ASSERT_TRUE(board.restUntilVerdict(tracker));
  Scalar b[3];
  tracker.gyrBias(b);
  for (int i = 0; i < 3; ++i) {
    const double change = after[i] - before[i];
    EXPECT_NEAR(b[i], after[i], 0.05 * std::fabs(change) + 0.1 + 0.03) << "axis " << i << " at the rest verdict";
  }
}

// Heading about the world vertical (y) of the estimate minus that of the truth, deg.
double headingDifferenceDeg(const HeadTracker& tracker, const Quatd& truth) {
  const Quatd e = multiply(fromTracker(tracker.orientation()), conjugate(truth));
  return 2.0 * std::atan2(e.y, e.w) * kDegPerRad;
}

// A tracker with the given restBiasToleranceDps, on a board (gyro noise 0.1 °/s, accelerometer
// noise 0.05 m/s², the given gyro bias) that has lain still for its first 5 s.
HeadTrackerSettings withRestBiasTolerance(Scalar restBiasToleranceDps) {
  HeadTrackerSettings s;
  s.restBiasToleranceDps = restBiasToleranceDps;
  return s;
}
struct StillAfterStart {
  StillAfterStart(Scalar restBiasToleranceDps, std::uint32_t seed, const double biasDps[3])
      : tracker(withRestBiasTolerance(restBiasToleranceDps)), board(1000.0, seed) {
    board.gyrNoiseDps = 0.1;
    board.accNoiseMps2 = 0.05;
    for (int i = 0; i < 3; ++i) board.biasDps[i] = biasDps[i];
    board.rest(tracker, 5.0);
  }
  HeadTracker tracker;
  Board board;
};

// A slow, steady turn about the vertical (a swivel chair, a turntable) changes nothing the
// stillness tests see: the gyro is steady and the accelerometer does not move. Below biasClipDps
// it would be learnt as bias, and the turn lost. Once a bias has been learnt at rest, a rest also
// needs the gyro near it (restBiasToleranceDps, growing by restBiasDriftDpsPerS per second since).
// 5 s at rest, 30 s turning about the vertical at rateDps, 10 s at rest: returns the largest part
// of the turn (fraction of the whole) that the heading missed from the turn's start on.
double partOfASlowTurnLost(double rateDps, Scalar restBiasToleranceDps, bool* restDuringTurn) {
  const double bias[3] = {0.3, -0.4, 0.2};
  StillAfterStart run(restBiasToleranceDps, 41, bias);
  HeadTracker& tracker = run.tracker;
  Board& board = run.board;
  const double before = headingDifferenceDeg(tracker, board.truth);
  double worst = 0.0;
  *restDuringTurn = false;
  const double turn[3] = {0.0, rateDps, 0.0};
  for (int i = 0; i < 40000; ++i) {
    if (i < 30000) {
      board.step(tracker, turn);
      // The rest verdicts end within a few blocks of the turn's start (the bias's and the tilt's).
      if (i > 500) *restDuringTurn = *restDuringTurn || tracker.gyrAtRest() || tracker.atRest();
    } else {
      board.rest(tracker, 0.001);
    }
    worst = std::max(worst, std::fabs(headingDifferenceDeg(tracker, board.truth) - before));
  }
  return worst / std::fabs(30.0 * rateDps);
}

TEST(HeadTracker, ASlowSteadyTurnIsNotLearntAsBias) {
  // What is lost: below restGyrThresholdDps (2 °/s) the turn's start is still a still block, and
  // the bias follows the turn until the rest detector's 0.5 s low-pass has moved by
  // restBiasToleranceDps (at 1 °/s: 2 % of the turn, 0.6°); above it the rest ends at once (3 °/s:
  // 0.1 %).
  bool rest = true;
  for (double rate : {1.0, 3.0, -4.5}) {
    EXPECT_LT(partOfASlowTurnLost(rate, HeadTrackerSettings().restBiasToleranceDps, &rest), rate < 2.0 ? 0.03 : 0.005)
        << rate << " deg/s";
    EXPECT_FALSE(rest) << rate << " deg/s";
  }
  // A slow roll about the sensor's z axis (horizontal here: the accelerometer turns by 1° a second,
  // too slowly for its test) is no rest either.
  {
    const double bias[3] = {0.3, -0.4, 0.2};
    StillAfterStart run(HeadTrackerSettings().restBiasToleranceDps, 41, bias);
    const double roll[3] = {0.0, 0.0, 1.0};
    int restBlocks = 0;
    for (int i = 0; i < 20000; ++i) {
      run.board.step(run.tracker, roll);
      if (i > 500 && (run.tracker.gyrAtRest() || run.tracker.atRest())) ++restBlocks;
    }
    EXPECT_EQ(restBlocks, 0);
  }
  // With the check off (0) the turn at 3 °/s, 90° in all, is learnt as bias after restMinS: most
  // of it is lost, and turns back once the board stops.
  EXPECT_GT(partOfASlowTurnLost(3.0, 0.0f, &rest), 0.5);
  EXPECT_TRUE(rest);
}

// A seated head sways slowly about the vertical after a rest: A·sin(2π·f·t), 120 s. Every stillness
// test passes and the gyro's low-pass swings out of restBiasToleranceDps and back. Returns the
// largest heading error (deg) from the sway's start on, and the bias error at its end (deg/s).
double headingErrorOfASway(double amplitudeDps, double frequencyHz, Scalar restBiasToleranceDps, double* biasErrorDps) {
  const double bias[3] = {0.0, 0.4, 0.0};
  StillAfterStart run(restBiasToleranceDps, 47, bias);
  HeadTracker& tracker = run.tracker;
  Board& board = run.board;
  const double before = headingDifferenceDeg(tracker, board.truth);
  double worst = 0.0;
  const double start = board.t;
  for (int i = 0; i < 120000; ++i) {
    const double rate[3] = {0.0, amplitudeDps * std::sin(2.0 * 3.14159265358979 * frequencyHz * (board.t - start)), 0.0};
    board.step(tracker, rate);
    worst = std::max(worst, std::fabs(headingDifferenceDeg(tracker, board.truth) - before));
  }
  Scalar b[3];
  tracker.gyrBias(b);
  *biasErrorDps = D(b[1]) - 0.4;
  return worst;
}

TEST(HeadTracker, ASlowSwayLeavesTheBiasAlone) {
  // Taking part of the sway again and again (each time the low-pass comes back within the
  // tolerance of the estimate) would pull the estimate towards the part taken and leave it
  // anywhere within the tolerance of the truth (0.1 °/s is 6 °/min of heading). A rest once taken
  // keeps the largest allowance of its still period, and while the rest is not taken the weight
  // of the rest behind the estimate does not fade: the estimate stays within 0.03 °/s, and the
  // heading within the sway's own swing (from phase 0 it reaches 2A/(2π·f): 3.2° at 0.5 °/s and
  // 0.05 Hz; the largest error seen is 2°).
  const Scalar on = HeadTrackerSettings().restBiasToleranceDps;
  for (double amplitude : {0.5, 1.0, 2.0}) {
    for (double frequency : {0.05, 0.1}) {
      double biasError = 0.0;
      EXPECT_LT(headingErrorOfASway(amplitude, frequency, on, &biasError), 2.5) << amplitude << " deg/s, " << frequency << " Hz";
      EXPECT_LT(std::fabs(biasError), 0.03) << amplitude << " deg/s, " << frequency << " Hz";
    }
  }
  // With the check off (0) every still block is taken: the 10 s running mean follows the sway
  // (0.58 °/s off at its end, 2 °/s and 0.05 Hz) and the heading with it.
  double biasError = 0.0;
  EXPECT_GT(headingErrorOfASway(2.0, 0.05, 0.0f, &biasError), 5.0);
  EXPECT_GT(std::fabs(biasError), 0.3);
}

// A rest, 20 s of turns, then the gyro's bias changed by 1.5 °/s on y (more than a warming gyro
// does between two rests) and the board still.
struct BiasChangedAfterTurns {
  explicit BiasChangedAfterTurns(const HeadTrackerSettings& s = HeadTrackerSettings()) : tracker(s), board(1000.0, 43) {
    board.gyrNoiseDps = 0.1;
    board.accNoiseMps2 = 0.05;
    EXPECT_TRUE(board.restUntilVerdict(tracker));
    board.rest(tracker, 5.0);
    for (int k = 0; k < 10; ++k) {
      for (double sign : {1.0, -1.0}) {
        const double turn[3] = {30.0 * sign, -10.0 * sign, 20.0 * sign};
        for (int i = 0; i < 1000; ++i) board.step(tracker, turn);
      }
    }
    board.biasDps[1] = 1.5;
  }
  HeadTracker tracker;
  Board board;
};

TEST(HeadTracker, ABiasChangeBeyondTheRestToleranceIsLearntOnceItHasGrown) {
  // At the next rest the gyro is 1.5 °/s from the bias learnt before, beyond the 0.1 + 0.02·20 °/s
  // allowed: the rest is not taken at once (nothing is learnt meanwhile), but the allowance goes on
  // growing while the board is still, and (1.5 − 0.1)/0.02 = 70 s after the last rest the rest is
  // taken; the weight of the earlier rests has not faded while the board was still, so the new
  // bias is learnt over tauBiasRestS (10 s), not at the verdict.
  HeadTrackerSettings s;
  BiasChangedAfterTurns run(s);
  HeadTracker& tracker = run.tracker;
  Board& board = run.board;
  const double allowedAfterS = (1.5 - D(s.restBiasToleranceDps)) / D(s.restBiasDriftDpsPerS);  // since the last rest
  board.rest(tracker, allowedAfterS - 20.0 - 2.0);
  EXPECT_FALSE(tracker.gyrAtRest()) << "2 s before the allowance reaches the change";
  Scalar b[3];
  tracker.gyrBias(b);
  EXPECT_NEAR(b[1], 0.0, 0.05) << "nothing learnt while the rest is not taken";
  ASSERT_TRUE(board.restUntilVerdict(tracker, 5000));
  tracker.gyrBias(b);
  EXPECT_LT(b[1], 1.0) << "at the verdict: learnt over tauBiasRestS, not at once";
  board.rest(tracker, 3.0 * D(s.tauBiasRestS));
  EXPECT_TRUE(tracker.gyrAtRest());
  tracker.gyrBias(b);
  EXPECT_NEAR(b[1], 1.5, 0.05);
  // With restBiasDriftDpsPerS = 0 the allowance does not grow: that rest is never taken.
  s.restBiasDriftDpsPerS = 0.0f;
  BiasChangedAfterTurns fixed(s);
  EXPECT_FALSE(fixed.board.restUntilVerdict(fixed.tracker, 200000));
}

TEST(HeadTracker, ACalibrationGivenWhileTheRestWaitsIsUsedAtOnce) {
  // The board is still but its rest is not taken (the bias changed beyond the allowance); a
  // calibration then (the sketch's 'c', or one from the EEPROM: setGyrBias) has no rest behind
  // it, so nothing is checked against it, even if it is stale: the rest is taken at the next
  // block, and the bias learnt.
  HeadTrackerSettings s;
  BiasChangedAfterTurns run(s);
  HeadTracker& tracker = run.tracker;
  Board& board = run.board;
  board.rest(tracker, 10.0);
  ASSERT_FALSE(tracker.gyrAtRest());
  const Scalar stale[3] = {0.0f, 0.0f, 0.0f};
  tracker.setGyrBias(stale);
  board.rest(tracker, 0.02);
  EXPECT_TRUE(tracker.gyrAtRest());
  board.rest(tracker, 3.0 * D(s.tauBiasRestS));
  Scalar b[3];
  tracker.gyrBias(b);
  EXPECT_NEAR(b[1], 1.5, 0.05);
}

TEST(HeadTracker, ABiasStepAtRestIsLearntOnceTheAllowanceHasGrownFromThatRest) {
  // A step of 0.5 °/s in the gyro while the board lies still (beyond restBiasToleranceDps): the
  // rest ends, and the allowance grows from the last rest block, so the rest is taken again
  // (0.5 − 0.1)/0.02 = 20 s later.
  HeadTrackerSettings s;
  HeadTracker tracker(s);
  Board board(1000.0, 53);
  board.gyrNoiseDps = 0.1;
  board.rest(tracker, 10.0);
  ASSERT_TRUE(tracker.gyrAtRest());
  board.biasDps[0] = 0.5;
  board.rest(tracker, 2.0);
  EXPECT_FALSE(tracker.gyrAtRest());
  const double allowedAfterS = (0.5 - D(s.restBiasToleranceDps)) / D(s.restBiasDriftDpsPerS);
  board.rest(tracker, allowedAfterS - 4.0);
  EXPECT_FALSE(tracker.gyrAtRest());
  EXPECT_TRUE(board.restUntilVerdict(tracker, 6000));
}

TEST(HeadTracker, TheRestAllowanceStartsAfreshAfterMotion) {
  // After a rest that was taken with a grown allowance (1.5 °/s), a few turns, and a rest
  // learnt at the tolerance again: a steady turn at 1 °/s is no rest, although it would have
  // fitted in the earlier still period's allowance.
  HeadTrackerSettings s;
  BiasChangedAfterTurns run(s);
  HeadTracker& tracker = run.tracker;
  Board& board = run.board;
  ASSERT_TRUE(board.restUntilVerdict(tracker, 200000));
  board.rest(tracker, 30.0);
  for (double sign : {1.0, -1.0}) {
    const double turn[3] = {30.0 * sign, 10.0 * sign, -20.0 * sign};
    for (int i = 0; i < 1000; ++i) board.step(tracker, turn);
  }
  ASSERT_TRUE(board.restUntilVerdict(tracker));
  board.rest(tracker, 5.0);
  const double slow[3] = {0.0, 1.0, 0.0};
  int restBlocks = 0;
  for (int i = 0; i < 20000; ++i) {
    board.step(tracker, slow);
    if (i > 1000 && tracker.gyrAtRest()) ++restBlocks;
  }
  EXPECT_EQ(restBlocks, 0);
}

TEST(HeadTracker, ASetGyrBiasIsReplacedByTheNextRest) {
  // setGyrBias() (e.g. a bias from the last session) has no rest behind it: if it is wrong, the rest
  // the board is in replaces it at the next block by the low-pass of the gyro (0.5 °/s rms of noise
  // leaves about 0.02 °/s in it, 0.16 °/s in the mean of one block), however long the rest had been.
  HeadTracker tracker;
  Board board(1000.0, 23);
  board.gyrNoiseDps = 0.5;
  const double bias[3] = {0.6, -0.8, 0.4};
  for (int i = 0; i < 3; ++i) board.biasDps[i] = bias[i];
  board.rest(tracker, 20.0);
  ASSERT_TRUE(tracker.gyrAtRest());
  const Scalar wrong[3] = {-1.0f, 1.0f, 2.0f};
  tracker.setGyrBias(wrong);
  board.rest(tracker, 0.01);  // one block
  Scalar b[3];
  tracker.gyrBias(b);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(b[i], bias[i], 0.06) << "axis " << i;
}

// A board lying on a vibrating desk (2 m/s² at 40 Hz, no rotation) with an uncalibrated gyro: the
// gyro bias is learnt all the same, because the rest test for the bias smooths the accelerometer
// first; compared raw (restAccSmoothingS = 0, VQF's rule) the vibration hides the rest for good.
double biasErrorOnAVibratingDesk(Scalar restAccSmoothingS, bool* atRest, bool* gyrAtRest) {
  HeadTrackerSettings s;
  s.restAccSmoothingS = restAccSmoothingS;
  HeadTracker tracker(s);
  Board board(1000.0, 5);
  board.gyrNoiseDps = 0.1;
  board.accNoiseMps2 = 0.08;
  const double bias[3] = {0.9, -1.6, 0.45};
  for (int i = 0; i < 3; ++i) board.biasDps[i] = bias[i];
  const double zero[3] = {0, 0, 0};
  for (int i = 0; i < 10000; ++i) {
    const double a = 2.0 * std::sin(2.0 * 3.14159265358979 * 40.0 * board.t);
    const double vib[3] = {0.6 * a, a, 0.3 * a};
    board.step(tracker, zero, vib);
  }
  *atRest = tracker.atRest();
  *gyrAtRest = tracker.gyrAtRest();
  Scalar b[3];
  tracker.gyrBias(b);
  double worst = 0;
  for (int i = 0; i < 3; ++i) worst = std::fmax(worst, std::fabs(D(b[i]) - bias[i]));
  return worst;
}

TEST(HeadTracker, LearnsTheGyrBiasOnAVibratingDesk) {
  bool atRest = true, gyrAtRest = false;
  EXPECT_LT(biasErrorOnAVibratingDesk(HeadTrackerSettings().restAccSmoothingS, &atRest, &gyrAtRest), 0.02);
  EXPECT_FALSE(atRest) << "the vibration is linear acceleration: the gravity filter must not trust it more";
  EXPECT_TRUE(gyrAtRest);
  EXPECT_GT(biasErrorOnAVibratingDesk(0.0f, &atRest, &gyrAtRest), 0.4) << "raw comparison: never at rest";
  EXPECT_FALSE(gyrAtRest);
}

TEST(HeadTracker, TheBiasRestIsNeverLaterThanTheRestAfterATurn) {
  // gyrAtRest() is atRest() or more (it smooths the accelerometer first, so that vibration does not
  // hide a rest): after turns of 10° to 90° and at rest in between, whenever the board is at rest the
  // bias is being learnt. The smoothing starts afresh from the first still block after each turn, so
  // it does not carry the accelerometer of the old orientation into the new rest.
  HeadTracker tracker;
  Board board(1000.0, 29);
  board.gyrNoiseDps = 0.1;
  board.accNoiseMps2 = 0.05;
  board.rest(tracker, 5.0);
  const double zero[3] = {0, 0, 0};
  int restSamples = 0, violations = 0;
  for (double deg : {10.0, 45.0, 90.0, -60.0}) {
    const double turn[3] = {deg, 0.3 * deg, 0.0};
    for (int i = 0; i < 1000; ++i) board.step(tracker, turn);
    for (int i = 0; i < 5000; ++i) {
      board.step(tracker, zero);
      if (tracker.atRest()) {
        ++restSamples;
        if (!tracker.gyrAtRest()) ++violations;
      }
    }
  }
  EXPECT_GT(restSamples, 4 * 2000);  // at rest for most of each 5 s rest
  EXPECT_EQ(violations, 0);
}

TEST(HeadTracker, LearnsAnInjectedGyrBiasInMotionSlowly) {
  HeadTrackerSettings s;
  s.tauBiasMotionS = 20.0;    // on (off by default since the cross-validation)
  s.tauAccS = 1.5f;           // the tilt loop the 8·τ expectation was written for (default 2 s)
  HeadTracker tracker(s);
  Board board(285.714, 5);
  board.gyrNoiseDps = 0.1;
  board.accNoiseMps2 = 0.08;
  const double bias[3] = {0.5, -0.3, 0.4};
  for (int i = 0; i < 3; ++i) board.biasDps[i] = bias[i];
  // Never at rest: the rate sweeps its direction, so every sensor axis is horizontal at times.
  auto move = [&](double seconds) {
    const int n = static_cast<int>(seconds / board.dt);
    for (int i = 0; i < n; ++i) {
      const double t = board.t;
      const double rate[3] = {40.0 * std::sin(0.7 * t), 35.0 * std::sin(0.45 * t + 1.0), 30.0 * std::cos(0.3 * t)};
      board.step(tracker, rate);
    }
  };
  auto biasError = [&]() {
    Scalar b[3];
    tracker.gyrBias(b);
    return std::sqrt(std::pow(D(b[0]) - bias[0], 2) + std::pow(D(b[1]) - bias[1], 2) + std::pow(D(b[2]) - bias[2], 2));
  };
  const double initial = std::sqrt(0.5 * 0.5 + 0.3 * 0.3 + 0.4 * 0.4);
  move(0.1 * D(s.tauBiasMotionS));
  EXPECT_FALSE(tracker.atRest());
  EXPECT_GT(biasError(), 0.6 * initial) << "in motion the bias is learnt slowly";
  move(8.0 * D(s.tauBiasMotionS));
  EXPECT_LT(biasError(), 0.1 * initial);
}

TEST(HeadTracker, TheBiasLearntInMotionStaysWithinTheClip) {
  // A gyro bias of 8 °/s on x, beyond biasClipDps (5 °/s), learnt in motion: the estimate goes to
  // the clip and no further (the rest detector refuses such a rest too:
  // WithoutACalibrationARateBeyondTheClipIsNotTakenForABias). The clip counts from the
  // calibration: calibrated at −2 °/s, a bias of −9 °/s is learnt down to −7.
  for (const double calibration : {0.0, -2.0}) {
    HeadTrackerSettings s;
    s.tauBiasMotionS = 20.0;
    HeadTracker tracker(s);
    Board board(285.714, 5);
    board.biasDps[0] = calibration == 0.0 ? 8.0 : -9.0;
    const Scalar given[3] = {static_cast<Scalar>(calibration), 0.0f, 0.0f};
    if (calibration != 0.0) tracker.setGyrBias(given);
    const int n = static_cast<int>(8.0 * D(s.tauBiasMotionS) / board.dt);
    double furthest = 0;
    for (int i = 0; i < n; ++i) {
      const double t = board.t;
      const double rate[3] = {40.0 * std::sin(0.7 * t), 35.0 * std::sin(0.45 * t + 1.0), 30.0 * std::cos(0.3 * t)};
      board.step(tracker, rate);
      Scalar b[3];
      tracker.gyrBias(b);
      furthest = std::max(furthest, std::fabs(D(b[0]) - calibration));
    }
    EXPECT_EQ(furthest, D(s.biasClipDps)) << "calibration " << calibration;
  }
}

TEST(HeadTracker, RejectsALinearAccelerationBurst) {
  // A 0.4 s push of 6 m/s² sideways, then the braking; the raw accelerometer leans by 31°.
  HeadTracker tracker;
  Board board(1000.0, 9);
  board.accNoiseMps2 = 0.08;
  board.rest(tracker, 3.0);
  const double zero[3] = {0, 0, 0};
  double worst = 0;
  for (int phase = 0; phase < 2; ++phase) {
    const double a[3] = {phase == 0 ? 6.0 : -6.0, 0.0, 0.0};
    for (int i = 0; i < 400; ++i) {
      board.step(tracker, zero, a);
      worst = std::max(worst, tiltErrorDeg(tracker.orientation(), board.truth));
    }
  }
  for (int i = 0; i < 5000; ++i) {
    board.step(tracker, zero);
    worst = std::max(worst, tiltErrorDeg(tracker.orientation(), board.truth));
  }
  EXPECT_LT(worst, 2.0);  // the raw accelerometer: 31°
}

TEST(HeadTracker, RejectsTaps) {
  // Taps on a board that stays put: a 3 ms spike of 60 m/s² and its 3 ms rebound every half
  // second. The raw accelerometer leans by up to 80°.
  HeadTracker tracker;
  Board board(1000.0, 11);
  board.rest(tracker, 3.0);
  const double zero[3] = {0, 0, 0};
  double worst = 0;
  for (int i = 0; i < 5000; ++i) {
    const double spike[3] = {60.0, -30.0, 45.0}, rebound[3] = {-60.0, 30.0, -45.0};
    const int phase = i % 500;
    board.step(tracker, zero, phase < 3 ? spike : (phase < 6 ? rebound : nullptr));
    worst = std::max(worst, tiltErrorDeg(tracker.orientation(), board.truth));
  }
  EXPECT_LT(worst, 0.3);
}

TEST(HeadTracker, IgnoresSaturatedAccelerometerSamples) {
  HeadTrackerSettings s;
  HeadTracker tracker(s);
  const Scalar gyr[3] = {0.0f, 0.0f, 0.0f}, level[3] = {0.0f, 9.81f, 0.0f};
  for (int i = 0; i < 1000; ++i) tracker.update(gyr, level, 0.001f);
  const Scalar saturated[3] = {s.accSaturationMps2, 9.81f, 0.0f};
  for (int i = 0; i < 2000; ++i) tracker.update(gyr, saturated, 0.001f);
  EXPECT_LT(tiltErrorDeg(tracker.orientation(), Quatd()), 1e-3);
  // The same force just below saturation does tilt it (it is a plausible, if strong, force).
  const Scalar strong[3] = {0.5f * s.accSaturationMps2, 9.81f, 0.0f};
  for (int i = 0; i < 2000; ++i) tracker.update(gyr, strong, 0.001f);
  EXPECT_GT(tiltErrorDeg(tracker.orientation(), Quatd()), 1.0);
}

TEST(HeadTracker, IgnoresAccelerometerSamplesOutsideTheMagnitudeTolerance) {
  // With a tolerance of 1 m/s² around g (8.81 to 10.81 m/s²), a steady sideways force of 7 m/s² on
  // top of gravity (|a| = 12.05 m/s²) is not gravity and leaves the tilt alone; 6 m/s² sideways with
  // a vertical 5 m/s² (|a| = 7.81 m/s²) neither. Inside the tolerance (3 m/s² sideways, |a| =
  // 10.26 m/s²) the force tilts the estimate towards atan(3/9.81) = 17°, by over 1° in 4 s.
  HeadTrackerSettings s;
  s.accMagnitudeToleranceMps2 = 1.0f;
  HeadTracker tracker(s);
  const Scalar gyr[3] = {0.0f, 0.0f, 0.0f}, level[3] = {0.0f, 9.81f, 0.0f};
  for (int i = 0; i < 1000; ++i) tracker.update(gyr, level, 0.001f);
  const Scalar heavy[3] = {7.0f, 9.81f, 0.0f}, light[3] = {6.0f, 5.0f, 0.0f};
  for (int i = 0; i < 4000; ++i) tracker.update(gyr, heavy, 0.001f);
  EXPECT_LT(tiltErrorDeg(tracker.orientation(), Quatd()), 1e-3) << "|a| above g + tol";
  for (int i = 0; i < 4000; ++i) tracker.update(gyr, light, 0.001f);
  EXPECT_LT(tiltErrorDeg(tracker.orientation(), Quatd()), 1e-3) << "|a| below g - tol";
  const Scalar inside[3] = {3.0f, 9.81f, 0.0f};
  for (int i = 0; i < 4000; ++i) tracker.update(gyr, inside, 0.001f);
  EXPECT_GT(tiltErrorDeg(tracker.orientation(), Quatd()), 1.0) << "|a| within the tolerance is used";
}

TEST(HeadTracker, RelearnsTheTiltQuicklyAfterAGyrSaturation) {
  // 20 ms at 2100 °/s on x and −2100 °/s on z, beyond the gyro's range (both clipped to ±1990 °/s):
  // about the horizontal axis (1, 0, −1) the tracker turns 56.3° where the board turned 59.4°, a tilt
  // error of 3.1°. For recoveryS (1 s) the tilt filter then
  // has the time constant tauAccRecoveryS (0.3 s); its two stages leave (1 + t/τ)·exp(−t/τ) of the
  // error, 15 % after 1 s (with the normal tauAccS of 2 s it would be 91 %).
  HeadTrackerSettings s;
  HeadTracker tracker(s);
  Board board(1000.0);
  board.rest(tracker, 2.0 * D(s.tauAccS));  // past the start-up ramp
  const double spin[3] = {2100.0, 0.0, -2100.0};
  for (int i = 0; i < 20; ++i) board.step(tracker, spin);
  const double before = tiltErrorDeg(tracker.orientation(), board.truth);
  EXPECT_NEAR(before, 3.1, 0.3);
  board.rest(tracker, D(s.recoveryS));
  EXPECT_LT(tiltErrorDeg(tracker.orientation(), board.truth), 0.3 * before);
  // Then the recovery is over and the filter slow again: a 0.4 s push of 3 m/s² sideways (the raw
  // accelerometer leans by 17°) moves the estimate by 17°·(1 − (1 + t/τ)·exp(−t/τ)) = 0.5° with τ =
  // 2 s; with the recovery's 0.3 s it would be 6.5°.
  board.rest(tracker, 1.0);
  const double zero[3] = {0, 0, 0}, push[3] = {3.0, 0.0, 0.0};
  const double settled = tiltErrorDeg(tracker.orientation(), board.truth);
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    board.step(tracker, zero, push);
    worst = std::max(worst, tiltErrorDeg(tracker.orientation(), board.truth));
  }
  EXPECT_LT(worst - settled, 1.0);
}

TEST(HeadTracker, KeepsTheTiltWhileTumblingFast) {
  // 300 °/s for 8 s about the horizontal sensor axis (1, 0, 1)/√2: the accelerometer samples of a
  // 10 ms block were measured up to 2.7° of turn before its end, so their mean lags the end of the
  // block by 1.35°, which the tilt filter would follow (with the block mean taken as it is, the tilt
  // error reaches 3.4° here). The tracker turns the mean to the block's end; what is left is second
  // order, Θ²/12 of g (0.002°).
  HeadTracker tracker;
  Board board(1000.0);
  board.rest(tracker, 2.0);
  const double spin[3] = {212.13, 0.0, 212.13};
  double worst = 0;
  for (int i = 0; i < 8000; ++i) {
    board.step(tracker, spin);
    worst = std::max(worst, tiltErrorDeg(tracker.orientation(), board.truth));
  }
  EXPECT_LT(worst, 0.3);
}

// The rest test on the gyro compares the rms deviation of the rate, all three axes together, with
// restGyrThresholdDps (2 °/s): white noise of 0.8 °/s rms per axis (1.4 °/s together) is rest, 1.6 °/s
// per axis (2.8 °/s together) is not.
bool gyrAtRestWithNoise(double gyrNoiseDps) {
  HeadTracker tracker;
  Board board(1000.0, 17);
  board.gyrNoiseDps = gyrNoiseDps;
  board.rest(tracker, 5.0);
  return tracker.gyrAtRest() && tracker.atRest();
}

TEST(HeadTracker, RestMeansGyrNoiseBelowTheThreshold) {
  EXPECT_TRUE(gyrAtRestWithNoise(0.8));
  EXPECT_FALSE(gyrAtRestWithNoise(1.6));
}

// The spread inside a block counts toward the threshold however small it is: an 8 Hz wobble of
// 1.93 °/s amplitude (the rest detector's low-pass hardly follows it: 0.08 °/s of it is left in it,
// within restBiasToleranceDps of the bias) is just below the threshold on its own, and a jitter of 0.95 °/s rms from sample to sample (spread 0.9 (°/s)², below 1) takes it
// over: that is motion, and its bias must not be learnt as at rest.
// Returns how many of gyrAtRest() and atRest() hold at the end (8 s).
int restFlagsWithWobbleAndJitter(double jitterDps) {
  HeadTracker tracker;
  Board board(1000.0);
  for (int k = 0; k < 8000; ++k) {
    const double rate[3] = {1.93 * std::sin(2.0 * 3.14159265358979 * 8.0 * board.t), k % 2 ? jitterDps : -jitterDps, 0.0};
    board.step(tracker, rate);
  }
  return (tracker.gyrAtRest() ? 1 : 0) + (tracker.atRest() ? 1 : 0);
}

TEST(HeadTracker, RestCountsTheSpreadInsideABlockEvenBelowOneDegPerSecond) {
  EXPECT_EQ(restFlagsWithWobbleAndJitter(0.0), 2);
  EXPECT_EQ(restFlagsWithWobbleAndJitter(0.5), 2);  // the wobble + 0.25 (°/s)²: still below 4
  EXPECT_EQ(restFlagsWithWobbleAndJitter(0.95), 0);
}

// Runs the same motion (turns, a bias, a push) at a given rate; returns the final orientation
// and the worst tilt error.
struct RunResult {
  Quatd finalError;  // estimate · truth⁻¹ at the end
  double worstTilt;
  Scalar bias[3];
};
RunResult runScenario(double rateHz) {
  HeadTracker tracker;
  Board board(rateHz, 13);
  board.biasDps[0] = 0.3;
  board.biasDps[2] = -0.5;
  board.rest(tracker, 4.0);
  double worst = 0;
  const int n = static_cast<int>(std::lround(20.0 * rateHz));
  for (int i = 0; i < n; ++i) {
    const double t = board.t;
    const double rate[3] = {50.0 * std::sin(1.3 * t), 80.0 * std::sin(0.5 * t), 30.0 * std::cos(0.9 * t)};
    const double push[3] = {1.5 * std::sin(2.0 * t), 0.0, 1.0 * std::cos(3.0 * t)};
    board.step(tracker, rate, push);
    worst = std::max(worst, tiltErrorDeg(tracker.orientation(), board.truth));
  }
  RunResult r;
  r.finalError = multiply(fromTracker(tracker.orientation()), conjugate(board.truth));
  r.worstTilt = worst;
  tracker.gyrBias(r.bias);
  return r;
}

TEST(HeadTracker, GivesNearlyTheSameResultAtEverySampleRate) {
  const RunResult slow = runScenario(285.714), fast = runScenario(1000.0);
  // The truth paths differ slightly (the rate is sampled at different instants); the errors
  // against them must not.
  EXPECT_LT(angleDeg(multiply(slow.finalError, conjugate(fast.finalError))), 0.1);
  EXPECT_NEAR(slow.worstTilt, fast.worstTilt, 0.1);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(slow.bias[i], fast.bias[i], 0.01);
  EXPECT_LT(fast.worstTilt, 2.0);
  EXPECT_GT(fast.worstTilt, 0.1);  // the pushes do show: the comparison is not between two zeros
}

bool finiteUnit(const Quaternion& q) {
  double n2 = 0;
  for (Scalar c : q.q) {
    if (!std::isfinite(c)) return false;
    n2 += D(c) * D(c);
  }
  // The gyro step does not correct the length per sample; renormalise() does once per block. At the
  // gyro's full range (1990 °/s, the clip) and 1 ms steps a 10-sample block grows |q|² by 3·10⁻³.
  return std::fabs(n2 - 1.0) < 4e-3;
}

TEST(HeadTracker, DegenerateInputNeverGivesNaN) {
  const Scalar nan = std::nanf(""), inf = INFINITY;
  HeadTracker tracker;
  const Scalar gyr[3] = {10.0f, -5.0f, 3.0f}, acc[3] = {0.5f, 9.7f, -1.0f}, zero[3] = {0.0f, 0.0f, 0.0f};
  // Before the first usable accelerometer sample: identity, not initialised.
  tracker.update(gyr, zero, 0.01f);
  EXPECT_FALSE(tracker.initialised());
  EXPECT_EQ(tracker.orientation().q[0], 1.0f);
  const Scalar bad[][3] = {{nan, 0.0f, 0.0f}, {inf, 1.0f, 1.0f}, {0.0f, -inf, 0.0f}, {0.0f, 0.0f, 0.0f},
                           {1e30f, 1e30f, 1e30f}, {1e-30f, 0.0f, 0.0f}};
  const Scalar steps[] = {0.0f, 0.001f, -0.01f, nan, inf, 1e6f, 1e-30f};
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& b : bad) {
      for (Scalar dt : steps) {
        tracker.update(b, acc, dt);
        tracker.update(gyr, b, dt);
        tracker.update(b, b, dt);
        tracker.update(gyr, acc, dt);
        ASSERT_TRUE(finiteUnit(tracker.orientation()));
        Scalar bias[3];
        tracker.gyrBias(bias);
        for (Scalar v : bias) ASSERT_TRUE(std::isfinite(v));
      }
    }
    tracker.reset();
  }
  // Still tracks normally afterwards.
  for (int i = 0; i < 20000; ++i) tracker.update(zero, acc, 0.002f);
  const double up[3] = {0.5, 9.7, -1.0};
  double upWorld[3];
  rotate(fromTracker(tracker.orientation()), up, upWorld);
  EXPECT_NEAR(std::atan2(std::hypot(upWorld[0], upWorld[2]), upWorld[1]) * kDegPerRad, 0.0, 0.05);
}

TEST(HeadTracker, SetGyrBiasIsUsedAndKeptByReset) {
  HeadTracker tracker;
  const Scalar bias[3] = {1.5f, -2.0f, 0.25f};
  tracker.setGyrBias(bias);
  Scalar out[3];
  tracker.gyrBias(out);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(out[i], bias[i]);
  // A gyro reading exactly the bias is no rotation.
  const Scalar acc[3] = {0.0f, 9.81f, 0.0f};
  for (int i = 0; i < 1000; ++i) tracker.update(bias, acc, 0.001f);
  EXPECT_LT(angleDeg(fromTracker(tracker.orientation())), 1e-3);
  tracker.reset();
  tracker.gyrBias(out);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(out[i], bias[i], 0.01f);
  // A calibration beyond biasClipDps is taken as given (the clip bounds what is learnt from it);
  // a non-finite one, or one beyond biasCalibrationLimitDps (50 °/s), is ignored.
  const Scalar large[3] = {12.0f, -30.0f, 0.0f};
  tracker.setGyrBias(large);
  tracker.gyrBias(out);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(out[i], large[i]);
  const Scalar limit = tracker.settings().biasCalibrationLimitDps;
  const Scalar bad[][3] = {{std::numeric_limits<Scalar>::quiet_NaN(), 1.0f, 1.0f},
                           {1.0f, std::numeric_limits<Scalar>::infinity(), 1.0f},
                           {1.0f, 1.0f, -1.01f * limit},
                           {1e6f, 0.0f, 0.0f}};
  for (const auto& b : bad) {
    tracker.setGyrBias(b);
    tracker.gyrBias(out);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(out[i], large[i]);
  }
  const Scalar atTheLimit[3] = {limit, -limit, 0.0f};
  tracker.setGyrBias(atTheLimit);
  tracker.gyrBias(out);
  EXPECT_EQ(out[0], limit);
}

// A calibration that is wrong by more than biasClipDps (a stale one from the EEPROM when the
// start-up calibration saw motion, a steady turn during the calibration, a typo in gyrBiasSet)
// is replaced at the first rest, on a vertical or a horizontal axis: the box the estimate is
// learnt in reaches from 0 to the calibration, widened by biasClipDps. (Centred on the
// calibration alone, no rest was ever taken: the heading turned at 12 °/s, and 12 °/s on x tilted
// the estimate by 45°.)
TEST(HeadTracker, ACalibrationWrongByMoreThanTheClipIsReplacedAtTheFirstRest) {
  struct Case {
    int axis;
    double trueDps;
    Scalar calibrationDps;
  };
  for (const Case c : {Case{1, 0.0, 12.0f}, Case{1, 3.0, 12.0f}, Case{1, 0.0, -7.0f}, Case{0, 0.0, 12.0f},
                       Case{2, -2.0, 9.0f}}) {
    HeadTrackerSettings s;
    HeadTracker tracker(s);
    Board board(1000.0, 71);
    board.gyrNoiseDps = 0.1;
    board.biasDps[c.axis] = c.trueDps;
    Scalar given[3] = {0.0f, 0.0f, 0.0f};
    given[c.axis] = c.calibrationDps;
    tracker.setGyrBias(given);
    ASSERT_TRUE(board.restUntilVerdict(tracker)) << "axis " << c.axis << " calibration " << c.calibrationDps;
    board.rest(tracker, 3.0 * D(s.tauBiasRestS));
    Scalar b[3];
    tracker.gyrBias(b);
    EXPECT_NEAR(b[c.axis], c.trueDps, 0.03) << "axis " << c.axis << " calibration " << c.calibrationDps;
    // Then still for 20 s more: no turn, and the tilt is right.
    const double before = headingDifferenceDeg(tracker, board.truth);
    board.rest(tracker, 20.0);
    EXPECT_NEAR(headingDifferenceDeg(tracker, board.truth), before, 0.1) << "axis " << c.axis;
    EXPECT_LT(tiltErrorDeg(tracker.orientation(), board.truth), 1.0) << "axis " << c.axis;
  }
}

// The MPU-9250's zero-rate offset is within ±5 °/s (biasClipDps) at 25 °C, but may reach ±30 °/s
// over its temperature range. A board calibrated at rest with such an offset (the sketch's
// start-up calibration accepts up to ±50 °/s) rests and learns around its calibration like any
// other: the calibration used to be clipped to 5 °/s, and the low-pass gyro, further than 5 °/s
// from 0, was never taken for rest, so the heading turned at the difference for ever.
TEST(HeadTracker, ACalibratedBoardWithALargeZeroRateOffsetRestsAndLearnsAroundIt) {
  HeadTrackerSettings s;
  HeadTracker tracker(s);
  Board board(1000.0, 61);
  board.gyrNoiseDps = 0.1;
  const double bias[3] = {8.0, -12.0, 6.5};
  for (int i = 0; i < 3; ++i) board.biasDps[i] = bias[i];
  // Calibrated a little off (at another temperature): 0.3 °/s on two axes.
  const Scalar calibration[3] = {8.3f, -12.0f, 6.2f};
  tracker.setGyrBias(calibration);
  ASSERT_TRUE(board.restUntilVerdict(tracker));
  board.rest(tracker, 3.0 * D(s.tauBiasRestS));
  EXPECT_TRUE(tracker.gyrAtRest());
  Scalar b[3];
  tracker.gyrBias(b);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(b[i], bias[i], 0.03) << "axis " << i;
  // A 90° turn about the vertical, then still for 20 s: the heading holds.
  const double turn[3] = {0.0, 45.0, 0.0};
  for (int i = 0; i < 2000; ++i) board.step(tracker, turn);
  board.rest(tracker, 20.0);
  EXPECT_NEAR(headingDifferenceDeg(tracker, board.truth), 0.0, 0.5);
}

// A calibration just measured at rest counts as a rest: a steady turn right after it (4 °/s
// about the vertical, well inside the box of ±5 °/s about the calibration) is no rest, and the
// heading follows it. The same value given as a stored calibration (setGyrBias: it may be stale,
// so the next rest is not checked against it) lets the turn be taken for the first rest.
TEST(HeadTracker, ASteadyTurnRightAfterACalibrationAtRestIsNotLearntAsBias) {
  for (const bool measuredAtRest : {true, false}) {
    HeadTrackerSettings s;
    HeadTracker tracker(s);
    Board board(1000.0, 81);
    board.gyrNoiseDps = 0.1;
    board.biasDps[1] = 3.0;
    const Scalar calibration[3] = {0.0f, 3.0f, 0.0f};
    if (measuredAtRest) tracker.setGyrBiasMeasuredAtRest(calibration);
    else tracker.setGyrBias(calibration);
    const double turn[3] = {0.0, 4.0, 0.0};
    for (int i = 0; i < 30000; ++i) board.step(tracker, turn);  // 120°
    board.rest(tracker, 10.0);
    const double lostDeg = std::fabs(headingDifferenceDeg(tracker, board.truth));
    Scalar b[3];
    tracker.gyrBias(b);
    if (measuredAtRest) {
      EXPECT_LT(lostDeg, 1.0);
      EXPECT_NEAR(b[1], 3.0, 0.03);
    } else {
      EXPECT_GT(lostDeg, 20.0) << "the turn was taken for the first rest";
    }
  }
}

TEST(HeadTracker, WithoutACalibrationARateBeyondTheClipIsNotTakenForABias) {
  // The first rest cannot tell a steady turn about the vertical from a bias: without a
  // calibration, a steady 8 °/s is neither a rest nor learnt, whatever its cause.
  HeadTrackerSettings s;
  HeadTracker tracker(s);
  Board board(1000.0, 62);
  board.biasDps[1] = 8.0;
  int restBlocks = 0;
  for (int i = 0; i < 30000; ++i) {
    board.rest(tracker, 0.001);
    if (tracker.gyrAtRest() || tracker.atRest()) ++restBlocks;
  }
  EXPECT_EQ(restBlocks, 0);
  Scalar b[3];
  tracker.gyrBias(b);
  EXPECT_EQ(b[1], 0.0f);
  // Calibrated at 7 °/s, the same board is at rest (within 5 °/s of the calibration) and learns
  // the remaining 1 °/s.
  const Scalar calibration[3] = {0.0f, 7.0f, 0.0f};
  tracker.setGyrBias(calibration);
  ASSERT_TRUE(board.restUntilVerdict(tracker));
  board.rest(tracker, 3.0 * D(s.tauBiasRestS));
  tracker.gyrBias(b);
  EXPECT_NEAR(b[1], 8.0, 0.03);
}

// HeadTrackerState: a snapshot taken in the middle of a recording (and in the middle of a block),
// restored into the same tracker after it ran on, or into a new one, continues bit for bit as the
// original did. The recording exercises every part that keeps state: the start-up ramp, motion
// with the sensitivity and the in-motion bias learning, a gyro saturation (the snapshot falls in
// its recovery), rests (rest detector, bias at rest).
struct StateSample {
  Scalar gyr[3], acc[3], dt;
  Scalar mag[3];  // the field in sensor axes, µT (50 µT, dip 60°, north −z), for the 9D variant
};
std::vector<StateSample> stateRecording() {
  Board board(1000.0, 11);
  board.gyrNoiseDps = 0.2;
  board.accNoiseMps2 = 0.1;
  board.biasDps[0] = 0.7;
  board.biasDps[1] = -0.5;
  board.biasDps[2] = 0.3;
  std::vector<StateSample> out;
  auto add = [&](const double rate[3], const double* lin) {
    StateSample s;
    board.sample(rate, lin, s.gyr, s.acc);
    s.dt = static_cast<Scalar>(board.dt);
    const double field[3] = {0.0, -43.30127, -25.0};
    double m[3];
    rotate(conjugate(board.truth), field, m);
    for (int i = 0; i < 3; ++i) s.mag[i] = static_cast<Scalar>(m[i]);
    out.push_back(s);
  };
  const double zero[3] = {0, 0, 0};
  for (int i = 0; i < 2500; ++i) add(zero, nullptr);  // rest: learns the bias
  for (int i = 0; i < 6000; ++i) {
    const double t = board.t;
    const double rate[3] = {90.0 * std::sin(1.3 * t), 120.0 * std::sin(0.9 * t + 1.0), 80.0 * std::cos(0.7 * t)};
    const double lin[3] = {1.5 * std::sin(5.0 * t), 0.0, 1.0 * std::cos(4.0 * t)};
    add(rate, lin);
  }
  const double spin[3] = {2100.0, 0.0, 0.0};  // beyond the gyro's range: a saturation recovery
  for (int i = 0; i < 20; ++i) add(spin, nullptr);
  for (int i = 0; i < 3000; ++i) {
    const double t = board.t;
    const double rate[3] = {60.0 * std::cos(1.1 * t), 50.0 * std::sin(0.8 * t), 70.0 * std::sin(1.7 * t)};
    add(rate, nullptr);
  }
  for (int i = 0; i < 2500; ++i) add(zero, nullptr);
  return out;
}

// Everything observable after each sample, as bits.
std::vector<std::uint32_t> runFrom(HeadTracker& tracker, const std::vector<StateSample>& rec, std::size_t from) {
  std::vector<std::uint32_t> bits;
  auto push = [&](Scalar v) {
    std::uint32_t b;
    std::memcpy(&b, &v, sizeof b);
    bits.push_back(b);
  };
  for (std::size_t i = from; i < rec.size(); ++i) {
    tracker.update(rec[i].gyr, rec[i].acc, rec[i].dt);
    if (i % 10 == 0) tracker.updateMagnetometer(rec[i].mag);  // 100 Hz; nothing in 6D
    const Quaternion q = tracker.orientation();
    for (Scalar c : q.q) push(c);
    Scalar b[3];
    tracker.gyrBias(b);
    for (Scalar c : b) push(c);
    push(tracker.gyrSensitivityError()[0]);
    bits.push_back(tracker.atRest() ? 1u : 0u);
  }
  return bits;
}

TEST(HeadTrackerState, SnapshotRestoreAndContinueIsBitIdentical) {
  HeadTrackerSettings settings;
  settings.tauBiasMotionS = 20.0f;  // in-motion bias learning on, so its state is exercised too
  const std::vector<StateSample> rec = stateRecording();
  const std::size_t snapshotAt = 8523;  // in motion, in the middle of a 10-sample block
  HeadTracker tracker(settings);
  for (std::size_t i = 0; i < snapshotAt; ++i) tracker.update(rec[i].gyr, rec[i].acc, rec[i].dt);
  const HeadTrackerState snapshot = tracker.state();
  EXPECT_TRUE(snapshot.initialised);
  EXPECT_GT(snapshot.blockSamples, 0) << "the snapshot is taken in the middle of a block";
  EXPECT_GT(snapshot.recoveryLeftS, 0.0f) << "the snapshot is taken in a saturation recovery";
  EXPECT_NE(tracker.gyrSensitivityError()[0], 0.0f) << "the sensitivity has learnt something";
  const std::vector<std::uint32_t> first = runFrom(tracker, rec, snapshotAt);
  ASSERT_FALSE(first.empty());

  // The same tracker, moved on to the end of the recording, put back.
  tracker.setState(snapshot);
  EXPECT_EQ(runFrom(tracker, rec, snapshotAt), first);

  // A new tracker with the same settings, given the state.
  HeadTracker fresh(settings);
  fresh.setState(snapshot);
  EXPECT_EQ(runFrom(fresh, rec, snapshotAt), first);

  // Without the state, a new tracker does not give the same output (the test can fail).
  HeadTracker other(settings);
  EXPECT_NE(runFrom(other, rec, snapshotAt), first);
}

// The same in 9D: the magnetic reference, the heading correction and its bias are in the state too.
TEST(HeadTrackerState, SnapshotRestoreAndContinueIsBitIdenticalIn9D) {
  HeadTrackerSettings settings;
  settings.magnetic.enabled = 1.0f;
  settings.magnetic.samplePeriodS = 0.01f;
  settings.magnetic.tauGyrBiasS = 40.0f;  // the heading's bias learning on, so its state is exercised
  const std::vector<StateSample> rec = stateRecording();
  const std::size_t snapshotAt = 8523;
  HeadTracker tracker(settings);
  for (std::size_t i = 0; i < snapshotAt; ++i) {
    tracker.update(rec[i].gyr, rec[i].acc, rec[i].dt);
    if (i % 10 == 0) tracker.updateMagnetometer(rec[i].mag);
  }
  const HeadTrackerState snapshot = tracker.state();
  EXPECT_TRUE(tracker.magneticHeading().detector().hasReference()) << "north is set";
  const std::vector<std::uint32_t> first = runFrom(tracker, rec, snapshotAt);
  tracker.setState(snapshot);
  EXPECT_EQ(runFrom(tracker, rec, snapshotAt), first);
  HeadTracker fresh(settings);
  fresh.setState(snapshot);
  EXPECT_EQ(runFrom(fresh, rec, snapshotAt), first);
  // Only the heading's state left out: a different output.
  HeadTrackerState without = snapshot;
  without.heading = HeadTracker(settings).state().heading;
  HeadTracker partial(settings);
  partial.setState(without);
  EXPECT_NE(runFrom(partial, rec, snapshotAt), first);
}

// The constructor sets every part of the state: a tracker built in memory filled with a pattern
// (0x7F bytes: the float 3.4e38) gives, over the whole recording (rest, motion, a gyro saturation),
// bit for bit what one built in zeroed memory gives.
TEST(HeadTrackerState, TheConstructorLeavesNothingUnset) {
  HeadTrackerSettings settings;
  settings.tauBiasMotionS = 20.0f;
  const std::vector<StateSample> rec = stateRecording();
  std::vector<std::uint32_t> runs[2];
  for (int pattern = 0; pattern < 2; ++pattern) {
    alignas(HeadTracker) unsigned char memory[sizeof(HeadTracker)];
    std::memset(memory, pattern ? 0x7F : 0x00, sizeof memory);
    HeadTracker* tracker = new (memory) HeadTracker(settings);
    for (int i = 0; i < 9; ++i) EXPECT_EQ(tracker->gyrSensitivityError()[i], 0.0f) << "element " << i;
    runs[pattern] = runFrom(*tracker, rec, 0);
    tracker->~HeadTracker();
  }
  ASSERT_FALSE(runs[0].empty());
  EXPECT_EQ(runs[1], runs[0]);
}

}  // namespace

TEST(HeadTracker, LongTimeStepsIntegrateAConstantRateToThirdOrder) {
  // 600 °/s about the vertical for 2 s at 95 Hz (10.5 ms steps, 6.3° per step): the first-order
  // step would lose ⅔·|h|³ per step, 0.6 °/s here, which no tilt correction sees. Steps of 5 ms and
  // more use the constant-rate step to third order.
  for (double rateHz : {95.0, 1000.0}) {
    HeadTracker tracker;
    Board board(rateHz);
    board.rest(tracker, 3.0);
    const double spin[3] = {0.0, 600.0, 0.0};
    const int n = static_cast<int>(std::lround(2.0 / board.dt));
    for (int i = 0; i < n; ++i) board.step(tracker, spin);
    EXPECT_LT(angleDeg(multiply(fromTracker(tracker.orientation()), conjugate(board.truth))), 0.05) << rateHz << " Hz";
  }
}

TEST(HeadTracker, LongTimeStepsIntegrateAnObliqueTurnFromATiltedStart) {
  // The same third-order step for a turn about an axis with parts on all three sensor axes, from a
  // start tilted by 30° about an axis with x and z parts: every term of the quaternion product
  // counts. 606 °/s for 2 s at 95 Hz.
  HeadTracker tracker;
  Board board(95.0);
  board.truth = fromAngleAxisDeg(30.0, 1.0, 0.0, 0.5);
  board.rest(tracker, 3.0);
  const double spin[3] = {350.0, 350.0, 350.0};
  const int n = static_cast<int>(std::lround(2.0 / board.dt));
  for (int i = 0; i < n; ++i) board.step(tracker, spin);
  EXPECT_LT(angleDeg(multiply(fromTracker(tracker.orientation()), conjugate(board.truth))), 0.05);
}
