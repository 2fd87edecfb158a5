// HeadTracker's 9D mode (updateMagnetometer; VrduinoHeadingCorrector, VrduinoMagneticDisturbanceDetector):
// synthetic motion with known truth from host/sim (SyntheticMotion + the MPU-9250 sensor model), and
// a magnetic field written here: the Earth's field (50 µT, dip 60°, north = world −z), sensor
// noise, and scripted disturbances (a dipole magnet carried towards the board, a new place, a
// magnet fixed on the board); for the turn a new field needs, a level board yawed by a set angle.
// 1 kHz gyro/accelerometer, the field every 10th sample (100 Hz).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "BroadMetric.h"
#include "Recording.h"
#include "VrduinoHeadTracker.h"

namespace {

using vrmetric::Quatd;

const double kPi = 3.14159265358979323846;
const double kRateHz = 1000.0;
const int kMagEvery = 10;

struct Vec {
  double x = 0, y = 0, z = 0;
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec operator*(double k, Vec a) { return {k * a.x, k * a.y, k * a.z}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// q·v·q⁻¹ (sensor → world for a truth or estimate) and its inverse, with the metric's quaternion product.
Vec rotate(const Quatd& q, Vec v) {
  const Quatd p = vrmetric::multiply(vrmetric::multiply(q, Quatd{0, v.x, v.y, v.z}), vrmetric::conjugate(q));
  return {p.x, p.y, p.z};
}
Vec rotateInverse(const Quatd& q, Vec v) { return rotate(vrmetric::conjugate(q), v); }

// The Earth's field in the y-up world: horizontal part towards north (−z), dip below the horizontal.
Vec earthField(double normUt, double dipDeg, double headingOffsetDeg = 0.0) {
  const double d = dipDeg * kPi / 180.0, h = headingOffsetDeg * kPi / 180.0;
  const double horizontal = normUt * std::cos(d);
  // North (−z) turned by h about +y: (−sin h, 0, −cos h).
  return {-horizontal * std::sin(h), -normUt * std::sin(d), -horizontal * std::cos(h)};
}

Quatd toQuatd(const Quaternion& q) { return Quatd{q.q[0], q.q[1], q.q[2], q.q[3]}; }
Quatd truthOf(const RecordedSample& s) { return Quatd{s.truth[0], s.truth[1], s.truth[2], s.truth[3]}; }

// Heading error about the world vertical (deg, wrapped to ±180): e = q ⊗ truth⁻¹.
double headingErrorDeg(const Quatd& est, const Quatd& truth) {
  const Quatd e = vrmetric::multiply(est, vrmetric::conjugate(truth));
  double h = 2.0 * std::atan2(e.y, e.w) * 180.0 / kPi;
  while (h > 180.0) h -= 360.0;
  while (h < -180.0) h += 360.0;
  return h;
}
// Angle between the two estimates' "up" in sensor axes (deg): their difference in inclination.
double upAngleDeg(const Quatd& a, const Quatd& b) { return hostmath::tiltDeg(vrmetric::multiply(a, vrmetric::conjugate(b))); }

struct Scenario {
  SyntheticMotionSettings motion;
  SensorModelSettings sensor;
  double durationS = 120.0;
  // The field at time t in world axes (before the board's own offset), µT.
  std::function<Vec(double t)> worldField = [](double) { return earthField(50.0, 60.0); };
  // A field fixed to the board (a magnet on it), sensor axes, µT.
  std::function<Vec(double t)> boardField = [](double) { return Vec{}; };
  bool calibrated = false;  // start with the true gyro bias, as after the board's start-up calibration
  double calibrationErrorDps[3] = {0, 0, 0};  // ... minus this
  double magNoiseUt = 0.3;  // per axis, RMS (AK8963 at 16 bit: 0.15 µT/LSB, noise of a few LSB)
  unsigned seed = 5;
};

// The MPU-9250 model without its accelerometer bias: that bias tilts the world the tracker sees
// (0.25 m/s² is 1.5°), and a tilt error turns the vertical field into the horizontal, a heading
// error of up to tan(dip) times the tilt error (1.7 at 60°) that no heading filter can tell from the
// truth. It belongs to the tilt (docs/head-tracker.md, stress set); here it would hide what is tested.
Scenario noAccelBias() {
  Scenario s;
  for (double& b : s.sensor.accelBiasMps2) b = 0.0;
  s.sensor.accelBiasRandomWalkMps2PerSqrtS = 0.0;
  return s;
}

Scenario wobbling(double wobbleDeg = 30.0) {
  Scenario s = noAccelBias();
  s.motion.wobbleDeg = wobbleDeg;  // never at rest after the start: the bias is not relearnt
  s.motion.translationScale = 0.3;
  return s;
}

// Wobbling after too short a start (0.5 s, the rest detector needs 1.5 s) with the start-up
// calibration in use and a bias that does not walk: an error set in calibrationErrorDps stays for
// the whole run, and only the 9D heading can notice it.
Scenario calibratedNeverAtRest(double durationS) {
  Scenario s = wobbling();
  s.motion.initialRestS = 0.5;
  s.calibrated = true;
  s.sensor.gyrBiasRandomWalkDpsPerSqrtS = 0.0;
  s.durationS = durationS;
  return s;
}

struct Trace {
  std::vector<double> t;
  std::vector<Quatd> estimate, truth;
  std::vector<unsigned> accepted;  // new fields accepted so far, per sample
  std::vector<bool> disturbed;
};

Trace run(const Scenario& sc, const HeadTrackerSettings& settings) {
  const std::vector<RecordedSample> samples = generateRecording(sc.motion, sc.sensor, kRateHz, sc.durationS);
  HeadTracker tracker(settings);
  if (sc.calibrated) {
    Scalar b[3];
    for (int k = 0; k < 3; ++k) b[k] = static_cast<Scalar>(sc.sensor.gyrBiasDps[k] - sc.calibrationErrorDps[k]);
    tracker.setGyrBias(b);
  }
  std::mt19937 rng(sc.seed);
  std::normal_distribution<double> noise(0.0, sc.magNoiseUt);
  Trace r;
  Scalar prevT = 0.0f;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const RecordedSample& s = samples[i];
    const Scalar gyr[3] = {static_cast<Scalar>(s.gyrDps[0]), static_cast<Scalar>(s.gyrDps[1]),
                           static_cast<Scalar>(s.gyrDps[2])};
    const Scalar acc[3] = {static_cast<Scalar>(s.accMps2[0]), static_cast<Scalar>(s.accMps2[1]),
                           static_cast<Scalar>(s.accMps2[2])};
    const Scalar t = static_cast<Scalar>(s.timeS);
    tracker.update(gyr, acc, i == 0 ? 0.0f : t - prevT);
    prevT = t;
    if (i % kMagEvery == 0) {
      const Vec m = rotateInverse(truthOf(s), sc.worldField(s.timeS)) + sc.boardField(s.timeS);
      const Scalar mag[3] = {static_cast<Scalar>(m.x + noise(rng)), static_cast<Scalar>(m.y + noise(rng)),
                             static_cast<Scalar>(m.z + noise(rng))};
      tracker.updateMagnetometer(mag);
    }
    r.t.push_back(s.timeS);
    r.estimate.push_back(toQuatd(tracker.orientation()));
    r.truth.push_back(truthOf(s));
    r.accepted.push_back(tracker.magneticHeading().detector().acceptedNewFields());
    r.disturbed.push_back(tracker.magneticHeading().detector().disturbed());
  }
  return r;
}

HeadTrackerSettings nineD() {
  HeadTrackerSettings s;
  s.magnetic.enabled = 1.0f;
  s.magnetic.samplePeriodS = static_cast<Scalar>(kMagEvery / kRateHz);
  return s;
}

// 9D with the gyro bias learnt from the heading corrections (off by default: it failed the rule on
// BROAD, whose drift is not a bias): the critically damped loop at tauHeadingS 10 s, tauGyrBiasS 40 s.
HeadTrackerSettings withBiasLearning() {
  HeadTrackerSettings s = nineD();
  s.magnetic.tauHeadingS = 10.0f;
  s.magnetic.tauGyrBiasS = 40.0f;
  return s;
}

// 9D without the disturbance rejection: every sample used, at any rate.
HeadTrackerSettings trusting() {
  HeadTrackerSettings s = nineD();
  s.magnetic.normToleranceFraction = 100.0f;
  s.magnetic.dipToleranceDeg = 90.0f;
  s.magnetic.maxCorrectionRateDps = 0.0f;
  return s;
}

// The heading error at time t: at the sample closest to t (deg, signed).
double headingErrorAtDeg(const Trace& r, double t) {
  const std::size_t i = static_cast<std::size_t>(t * kRateHz);
  return headingErrorDeg(r.estimate[i], r.truth[i]);
}

// Largest |heading error| over [fromS, toS].
double maxHeadingErrorDeg(const Trace& r, double fromS, double toS) {
  double worst = 0.0;
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (r.t[i] >= fromS && r.t[i] <= toS) worst = std::fmax(worst, std::fabs(headingErrorDeg(r.estimate[i], r.truth[i])));
  return worst;
}
// Largest change of the heading error from one sample to the next over [fromS, toS] (deg): a jump
// of the view shows here (the truth moves smoothly, so a filter that follows it changes by little).
double maxHeadingStepDeg(const Trace& r, double fromS, double toS) {
  double worst = 0.0;
  for (std::size_t i = 1; i < r.t.size(); ++i)
    if (r.t[i] >= fromS && r.t[i] <= toS)
      worst = std::fmax(worst, std::fabs(headingErrorDeg(r.estimate[i], r.truth[i]) -
                                         headingErrorDeg(r.estimate[i - 1], r.truth[i - 1])));
  return worst;
}

// A bias that grows like a board warming up (0.005 °/s per second on every axis: 0.6 °/s after
// 2 minutes), with no rest after the start to relearn it: the 6D heading drifts.
Scenario warmingUp() {
  Scenario s = wobbling();
  for (double& r : s.sensor.gyrBiasRampDpsPerS) r = 0.005;
  return s;
}

}  // namespace

TEST(HeadTrackerMagnetometer, SetsTheHeadingToNorthAtTheStart) {
  Scenario sc = wobbling();
  sc.motion.restYawDeg = 70.0;  // the board starts turned 70° away from north
  sc.durationS = 6.0;
  sc.calibrated = true;  // else the gyro bias turns the heading until the rest detector has learnt it
  const Trace six = run(sc, HeadTrackerSettings());
  const Trace nine = run(sc, nineD());
  // 6D starts with heading 0: 70° off. 9D: the first field steady for startSteadyS (1 s) sets it.
  EXPECT_GT(std::fabs(headingErrorDeg(six.estimate[1500], six.truth[1500])), 60.0);
  EXPECT_GT(std::fabs(headingErrorDeg(nine.estimate[800], nine.truth[800])), 60.0);  // not before 1 s
  EXPECT_LT(maxHeadingErrorDeg(nine, 1.3, 6.0), 1.0);
}

TEST(HeadTrackerMagnetometer, RemovesTheHeadingDriftOfAWarmingGyr) {
  // With the bias learning (the heading correction alone lags by drift rate · tauHeadingS).
  const Scenario sc = warmingUp();
  const Trace six = run(sc, HeadTrackerSettings());
  const HeadTrackerSettings settings = withBiasLearning();
  const Trace nine = run(sc, settings);
  const double six0 = headingErrorDeg(six.estimate[3000], six.truth[3000]);
  const double sixEnd = headingErrorDeg(six.estimate.back(), six.truth.back());
  // The construction works: 6D drifts by tens of degrees in two minutes.
  EXPECT_GT(std::fabs(sixEnd - six0), 15.0);
  // 9D holds north. A bias that grows at the rate r leaves the PI loop (heading correction tau,
  // bias learning tauB) behind by r·tau·tauB: 0.0087 °/s² (0.005 on each axis) · 10 s · 40 s = 3.5°.
  const MagneticHeadingSettings& m = settings.magnetic;
  const double lag = std::sqrt(3.0) * 0.005 * static_cast<double>(m.tauHeadingS) * static_cast<double>(m.tauGyrBiasS);
  // On top of it the tilt lags the ramp too, and a tilt error shows in the heading (tan(dip) = 1.7).
  EXPECT_LT(maxHeadingErrorDeg(nine, 5.0, sc.durationS), lag + 2.0);
  EXPECT_LT(maxHeadingErrorDeg(nine, 5.0, sc.durationS), 0.2 * std::fabs(sixEnd - six0));
}

TEST(HeadTrackerMagnetometer, LearnsTheGyrBiasThatTurnsTheHeading) {
  // The board is never at rest after the start, and its start-up calibration is 0.5 °/s off on the
  // axis that stays near vertical (the bias changed after it; errors on the other axes tilt the
  // board, which the magnetometer cannot see apart from heading): 6D drifts; 9D with the bias
  // learning holds north within 1° once the loop has settled (3·tauGyrBiasS); without it (the
  // default) the correction, cut at maxCorrectionRateDps (0.3 °/s), cannot keep up with the
  // 0.5 °/s error: the heading runs away at the difference, 0.2 °/s (6D: 0.5 °/s). That is the
  // price of the rate limit, and what the bias learning is for (docs/head-tracker.md, "9D").
  Scenario sc = calibratedNeverAtRest(180.0);
  sc.calibrationErrorDps[1] = 0.5;
  const Trace six = run(sc, HeadTrackerSettings());
  const Trace nine = run(sc, withBiasLearning());
  HeadTrackerSettings proportional = withBiasLearning();
  proportional.magnetic.tauGyrBiasS = 0.0f;
  const Trace p = run(sc, proportional);
  EXPECT_GT(maxHeadingErrorDeg(six, 100.0, 180.0), 30.0);
  EXPECT_GT(maxHeadingErrorDeg(p, 100.0, 180.0), 3.0);
  const double runaway = std::fabs(headingErrorAtDeg(p, 180.0) - headingErrorAtDeg(p, 100.0)) / 80.0;
  EXPECT_NEAR(runaway, 0.5 - static_cast<double>(proportional.magnetic.maxCorrectionRateDps), 0.05) << "deg/s";
  EXPECT_LT(maxHeadingErrorDeg(nine, 130.0, 180.0), 1.0);
}

TEST(HeadTrackerMagnetometer, NeverChangesTheInclination) {
  const Scenario sc = warmingUp();
  const Trace six = run(sc, HeadTrackerSettings());
  const Trace nine = run(sc, nineD());
  double worst = 0.0;
  for (std::size_t i = 0; i < six.t.size(); ++i) worst = std::fmax(worst, upAngleDeg(six.estimate[i], nine.estimate[i]));
  // The heading correction turns about the world vertical only: the tilt of the two runs is the
  // same up to float rounding and the second-order effect of the turned gravity average.
  EXPECT_LT(worst, 0.05) << "largest inclination difference 6D vs 9D, degrees";
}

TEST(HeadTrackerMagnetometer, OffIsExactlyThe6DTracker) {
  Scenario sc = warmingUp();
  sc.durationS = 20.0;
  HeadTrackerSettings off;  // magnetic.enabled = 0
  const std::vector<RecordedSample> samples = generateRecording(sc.motion, sc.sensor, kRateHz, sc.durationS);
  HeadTracker a(off), b(off);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Scalar gyr[3] = {static_cast<Scalar>(samples[i].gyrDps[0]), static_cast<Scalar>(samples[i].gyrDps[1]),
                           static_cast<Scalar>(samples[i].gyrDps[2])};
    const Scalar acc[3] = {static_cast<Scalar>(samples[i].accMps2[0]), static_cast<Scalar>(samples[i].accMps2[1]),
                           static_cast<Scalar>(samples[i].accMps2[2])};
    a.update(gyr, acc, 0.001f);
    b.update(gyr, acc, 0.001f);
    const Scalar mag[3] = {20.0f, -40.0f, 10.0f};
    b.updateMagnetometer(mag);
  }
  for (int k = 0; k < 4; ++k) EXPECT_EQ(a.orientation().q[k], b.orientation().q[k]);
}

// A dipole magnet (moment along a fixed world direction) carried from 1 m to 5 cm of the board
// over 10 s, held there 10 s, and taken away over 10 s; at 5 cm it gives several hundred µT.
Vec magnetField(double t, double startS) {
  const double approachS = 10.0, holdS = 10.0;
  double r;  // distance, m
  const double u = t - startS;
  if (u < 0.0 || u > 2.0 * approachS + holdS) return Vec{};
  if (u < approachS) r = 1.0 - 0.95 * u / approachS;
  else if (u < approachS + holdS) r = 0.05;
  else r = 0.05 + 0.95 * (u - approachS - holdS) / approachS;
  const Vec dir = (1.0 / std::sqrt(1.0 + 0.09 + 0.64)) * Vec{1.0, 0.3, 0.8};  // from the board to the magnet
  const Vec moment = Vec{0.6, -0.2, 0.77};                                    // unit-ish, world axes
  // B = µ0/(4π)·(3(m·r̂)r̂ − m)/r³; µ0/(4π)·|m| chosen so that 5 cm gives about 400 µT on axis.
  const double k = 400.0 * 0.05 * 0.05 * 0.05 / 2.0;  // µT·m³
  return (k / (r * r * r)) * (3.0 * dot(moment, dir) * dir + (-1.0) * moment);
}

TEST(HeadTrackerMagnetometer, IgnoresAMagnetCarriedTowardsTheBoard) {
  Scenario sc = wobbling();
  sc.durationS = 90.0;
  sc.worldField = [](double t) { return earthField(50.0, 60.0) + magnetField(t, 40.0); };
  const Trace nine = run(sc, nineD());
  // The magnet is seen (disturbed while it is close) ...
  EXPECT_TRUE(nine.disturbed[55000]);
  EXPECT_FALSE(nine.disturbed[35000]);
  // ... and ignored: the heading error stays below 2° before, through and after it, at every
  // heading time constant of the cross-validation's grid (the rate limit was chosen so).
  for (float tau : {5.0f, 10.0f, 20.0f}) {
    HeadTrackerSettings s = nineD();
    s.magnetic.tauHeadingS = tau;
    EXPECT_LT(maxHeadingErrorDeg(run(sc, s), 5.0, sc.durationS), 2.0) << "tauHeadingS " << tau;
  }
  // Without the rejection the same run follows the magnet.
  const Trace naive = run(sc, trusting());
  EXPECT_GT(maxHeadingErrorDeg(naive, 5.0, sc.durationS), 10.0);
}


TEST(HeadTrackerMagnetometer, AFieldThatPassesTheTestsTurnsTheHeadingNoFasterThanTheLimit) {
  // From 20 s to 100 s the field's horizontal part is turned by 15° with the same norm and dip
  // (steel bending the field, or a magnet whose field is across the Earth's): nothing the
  // disturbance tests can see. Then the field is back.
  Scenario sc = wobbling();
  sc.durationS = 180.0;
  sc.worldField = [](double t) { return t >= 20.0 && t < 100.0 ? earthField(50.0, 60.0, 15.0) : earthField(50.0, 60.0); };
  const HeadTrackerSettings settings = nineD();
  const double rate = static_cast<double>(settings.magnetic.maxCorrectionRateDps);
  ASSERT_GT(rate, 0.0);
  const Trace limited = run(sc, settings);
  HeadTrackerSettings unlimited = settings;
  unlimited.magnetic.maxCorrectionRateDps = 0.0f;
  const Trace free = run(sc, unlimited);
  // Without the limit the heading follows within a few time constants (5 s): 10° after 10 s.
  EXPECT_GT(std::fabs(headingErrorAtDeg(free, 30.0)), 10.0);
  // With it, at most rate · t after t = 2.5, 5 and 10 s (plus the error it had, below 1°, and
  // 0.3° for what the head's moves do to the heading error meanwhile: the error itself moves by up
  // to 0.9° within a second of this motion, so a finer check of the rate would test the motion).
  const double before = std::fabs(headingErrorAtDeg(limited, 20.0));
  EXPECT_LT(before, 1.0);
  for (double t : {2.5, 5.0, 10.0})
    EXPECT_LT(maxHeadingErrorDeg(limited, 20.0, 20.0 + t), before + rate * t + 0.3) << t << " s";
  // The same with the gyro bias learnt from the corrections (it learns from the cut correction,
  // slowly: tauGyrBiasS 40 s), over the first 5 s.
  const Trace learnt = run(sc, withBiasLearning());
  EXPECT_LT(maxHeadingErrorDeg(learnt, 20.0, 25.0), std::fabs(headingErrorAtDeg(learnt, 20.0)) + rate * 5.0 + 0.3);
  // A field that stays is followed in the end (the limit slows the magnetometer, it does not stop it) ...
  EXPECT_GT(std::fabs(headingErrorAtDeg(limited, 99.0)), 14.0);
  // ... and the honest error when the true field is back is removed, no faster than the limit and
  // completely: 15° at 0.3 °/s is 50 s (and a few time constants more for the last degrees).
  EXPECT_GT(std::fabs(headingErrorAtDeg(limited, 110.0)), 15.0 - rate * 10.0 - 1.0);
  EXPECT_LT(maxHeadingErrorDeg(limited, 100.0 + 15.0 / rate + 10.0, sc.durationS), 1.0);
}

TEST(HeadTrackerMagnetometer, AcceptsANewSteadyFieldOnlyAfterTheRuleWithoutAJump) {
  // At 40 s the board is carried to a place where the field is different (40 µT, dip 45°, its
  // horizontal part turned 25° from north: a steel desk nearby) and stays there.
  Scenario sc = wobbling();
  sc.durationS = 110.0;
  sc.worldField = [](double t) { return t < 40.0 ? earthField(50.0, 60.0) : earthField(40.0, 45.0, 25.0); };
  const Trace nine = run(sc, nineD());
  // Not before newFieldS (20 s) of steadiness, and then once.
  EXPECT_EQ(nine.accepted[static_cast<std::size_t>(59.0 * kRateHz)], 0u);
  EXPECT_EQ(nine.accepted[static_cast<std::size_t>(62.0 * kRateHz)], 1u);
  EXPECT_EQ(nine.accepted.back(), 1u);
  // The heading rides on the gyro while the new field is checked, and the new field is taken with
  // the direction the gyro gives it: the view never jumps and the heading error stays small.
  EXPECT_LT(maxHeadingErrorDeg(nine, 5.0, sc.durationS), 2.0);
  EXPECT_LT(maxHeadingStepDeg(nine, 5.0, sc.durationS), 0.02);
  // Without the rejection the heading would follow the desk by 25°.
  EXPECT_GT(maxHeadingErrorDeg(run(sc, trusting()), 5.0, sc.durationS), 20.0);
}

TEST(HeadTrackerMagnetometer, DoesNotAcceptANewFieldWhileTheBoardDoesNotTurn) {
  // The same new field, but the board stays still (only noise): a field that does not change in
  // sensor axes could be a magnet on the board, so it is never accepted.
  Scenario sc = noAccelBias();
  sc.motion.script = MotionScript::kShort;
  sc.motion.loop = false;  // the short script, then rest to the end
  sc.durationS = 110.0;
  sc.worldField = [](double t) { return t < 40.0 ? earthField(50.0, 60.0) : earthField(40.0, 45.0, 25.0); };
  const Trace nine = run(sc, nineD());
  EXPECT_EQ(nine.accepted.back(), 0u);
  EXPECT_TRUE(nine.disturbed.back());
  EXPECT_LT(maxHeadingErrorDeg(nine, 5.0, sc.durationS), 2.0);
}

TEST(HeadTrackerMagnetometer, DoesNotAcceptAMagnetFixedOnTheTurningBoard) {
  // From 40 s a magnet is fixed on the board (a hard-iron offset of 14 µT in sensor axes that no
  // calibration removed): it turns with the board, so its world direction is not steady.
  Scenario sc = wobbling();
  sc.durationS = 110.0;
  sc.boardField = [](double t) { return t < 40.0 ? Vec{} : Vec{8.0, -6.0, 10.0}; };
  const Trace nine = run(sc, nineD());
  EXPECT_EQ(nine.accepted.back(), 0u);
  EXPECT_TRUE(nine.disturbed[45000]);
  // In the orientations where the magnet's field is perpendicular to the Earth's, norm and dip
  // hardly change and those samples pass, pulling the heading: at no more than the rate limit, here
  // by up to 6.4° (trusting every sample: 25°). Only a calibration with the magnet on removes that
  // (docs/head-tracker.md, "9D"; the app's fit check notices a gross misfit).
  EXPECT_LT(maxHeadingErrorDeg(nine, 40.0, sc.durationS), 8.0);
  EXPECT_GT(maxHeadingErrorDeg(run(sc, trusting()), 40.0, sc.durationS), 20.0);
}

// A level board at 1 kHz (perfect sensors) that turns about the vertical by yawDeg, at 10 °/s, from
// 12 s on, in a new field (40 µT, dip 45°) that replaces the Earth's at 10 s; the new fields accepted
// by 60 s.
unsigned newFieldsAfterAYaw(double yawDeg) {
  HeadTracker tracker(nineD());
  const Scalar acc[3] = {0.0f, 9.81f, 0.0f};
  double yawRad = 0.0;
  for (int i = 0; i < 60000; ++i) {
    const double t = i / kRateHz;
    const double rateDps = (t >= 12.0 && yawRad * 180.0 / kPi < yawDeg) ? 10.0 : 0.0;
    yawRad += rateDps * kPi / 180.0 / kRateHz;
    const Scalar gyr[3] = {0.0f, static_cast<Scalar>(rateDps), 0.0f};
    tracker.update(gyr, acc, i == 0 ? 0.0f : 0.001f);
    if (i % kMagEvery == 0) {
      const Quatd truth{std::cos(0.5 * yawRad), 0.0, std::sin(0.5 * yawRad), 0.0};
      const Vec m = rotateInverse(truth, t < 10.0 ? earthField(50.0, 60.0) : earthField(40.0, 45.0, 25.0));
      const Scalar mag[3] = {static_cast<Scalar>(m.x), static_cast<Scalar>(m.y), static_cast<Scalar>(m.z)};
      tracker.updateMagnetometer(mag);
    }
  }
  return tracker.magneticHeading().detector().acceptedNewFields();
}

TEST(HeadTrackerMagnetometer, ANewFieldNeedsATurnOfNewFieldMinTurnDeg) {
  // The turn is measured by the angle the field's direction sweeps in sensor axes: for a yaw ψ and a
  // dip δ it is acos(sin²δ + cos²δ·cos ψ). With δ = 45°, a yaw of 20° sweeps 14°, less than
  // newFieldMinTurnDeg (20°): the field could be a magnet on the board and is not accepted; a yaw of
  // 45° sweeps 31°: accepted (once), after newFieldS (20 s) of steadiness.
  ASSERT_EQ(nineD().magnetic.newFieldMinTurnDeg, 20.0f);
  EXPECT_EQ(newFieldsAfterAYaw(20.0), 0u);
  EXPECT_EQ(newFieldsAfterAYaw(45.0), 1u);
}

TEST(HeadTrackerMagnetometer, BadInputIsIgnored) {
  HeadTracker t(nineD());
  const Scalar gyr[3] = {0.5f, -0.2f, 0.1f}, acc[3] = {0.1f, 9.8f, 0.2f};
  const Scalar bad[][3] = {{NAN, 1.0f, 1.0f}, {INFINITY, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f},
                           {3e38f, 3e38f, 3e38f}, {0.0f, -50.0f, 0.0f} /* no horizontal part */};
  t.updateMagnetometer(bad[0]);  // before the first update(): nothing
  for (int i = 0; i < 5000; ++i) {
    t.update(gyr, acc, 0.001f);
    if (i % 10 == 0) t.updateMagnetometer(bad[(i / 10) % 5]);
    for (float c : t.orientation().q) ASSERT_TRUE(std::isfinite(c)) << i;
  }
  EXPECT_FALSE(t.magneticHeading().detector().hasReference());
}

TEST(HeadTrackerMagnetometer, LearnsTheVerticalGyrBiasOfATiltedBoard) {
  // As LearnsTheGyrBiasThatTurnsTheHeading, on a board rolled by 60°: the world vertical then lies
  // mostly along sensor x (sin 60° = 0.87 of it), and the start-up calibration is 0.5 °/s off along
  // that vertical. The heading turns at up·b (up: the vertical in sensor axes), so the bias must be
  // learnt and taken off along up with its x component in full; a vertical read with a smaller x
  // component learns the 0.5 °/s more slowly and leaves more of it meanwhile to the proportional
  // correction, which the rate limit (0.3 °/s) cuts: the heading runs away further and settles
  // later. Held within 1° once settled (3·tauGyrBiasS), as on the level board.
  Scenario sc = calibratedNeverAtRest(180.0);
  sc.motion.restRollDeg = 60.0;
  const Vec up = rotateInverse(SyntheticMotion(sc.motion).at(0.0).q, Vec{0.0, 1.0, 0.0});
  ASSERT_GT(std::fabs(up.x), 0.8);
  sc.calibrationErrorDps[0] = 0.5 * up.x;
  sc.calibrationErrorDps[1] = 0.5 * up.y;
  sc.calibrationErrorDps[2] = 0.5 * up.z;
  const Trace six = run(sc, HeadTrackerSettings());
  const Trace nine = run(sc, withBiasLearning());
  EXPECT_GT(maxHeadingErrorDeg(six, 100.0, 180.0), 30.0);
  EXPECT_LT(maxHeadingErrorDeg(nine, 130.0, 180.0), 1.0);
}

TEST(HeadTrackerMagnetometer, FollowsAFieldWhoseDipChangesSlowly) {
  // The board is carried slowly to another place (a long walk, a ride): over 120 s the field's dip
  // goes from 60° to 30° (0.25 °/s) and its norm from 50 to 44 µT. The reference dip follows the
  // used field with tauReferenceS (20 s), so it lags by 0.25 °/s · 20 s = 5°, within the dip
  // tolerance (10°): every sample stays in use, nothing is taken for a disturbance or a new field.
  Scenario sc = wobbling();
  sc.durationS = 150.0;
  sc.worldField = [](double t) {
    const double u = std::fmin(std::fmax((t - 10.0) / 120.0, 0.0), 1.0);
    return earthField(50.0 - 6.0 * u, 60.0 - 30.0 * u);
  };
  const Trace nine = run(sc, nineD());
  std::size_t disturbedSamples = 0;
  for (std::size_t i = static_cast<std::size_t>(5.0 * kRateHz); i < nine.t.size(); ++i) disturbedSamples += nine.disturbed[i];
  EXPECT_EQ(disturbedSamples, 0u);
  EXPECT_EQ(nine.accepted.back(), 0u);
  EXPECT_LT(maxHeadingErrorDeg(nine, 5.0, sc.durationS), 2.0);
}

TEST(HeadTrackerMagnetometer, UsesTheNewFieldOnceAcceptedAndHoldsTheHeadingWithIt) {
  // At 40 s the board is at a new place for good: 40 µT, dip 30° (from 50 µT, 60°), its horizontal
  // part 25° from north. The start-up calibration is 0.2 °/s off on the near-vertical axis (below
  // the rate limit, so a used field holds it), and the board is never at rest to relearn it. While
  // the new field is checked (newFieldS, 20 s) the heading runs on the gyro and drifts by about
  // 4°; once it is accepted, its norm and dip are the reference: every later sample matches, the
  // field is used, and the heading holds where it was taken (within 1° over the next 90 s, where
  // the gyro alone drifts by 18°).
  Scenario sc = calibratedNeverAtRest(155.0);
  sc.calibrationErrorDps[1] = 0.2;
  sc.worldField = [](double t) { return t < 40.0 ? earthField(50.0, 60.0) : earthField(40.0, 30.0, 25.0); };
  const Trace nine = run(sc, nineD());
  EXPECT_EQ(nine.accepted[static_cast<std::size_t>(59.0 * kRateHz)], 0u);
  EXPECT_EQ(nine.accepted.back(), 1u);
  std::size_t disturbedSamples = 0;
  for (std::size_t i = static_cast<std::size_t>(65.0 * kRateHz); i < nine.t.size(); ++i) disturbedSamples += nine.disturbed[i];
  EXPECT_EQ(disturbedSamples, 0u);
  EXPECT_LT(std::fabs(headingErrorAtDeg(nine, 154.9) - headingErrorAtDeg(nine, 65.0)), 1.0);
}
