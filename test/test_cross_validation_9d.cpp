// vrduino-eval's cross-validation of the 9D filter (recommended-9d, its declared grid) on synthetic
// trials with a magnetometer: host/sim motion and MPU-9250 model, the field written here (50 µT,
// dip 60°, north = world −z) in the recordings' mag_*_uT columns. No shared data needed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "BroadMetric.h"
#include "CrossValidation.h"
#include "FilterRegistry.h"
#include "Recording.h"

namespace {

const double kPi = 3.14159265358979323846;

// A board that warms up (gyro bias ramp) and never rests after the start, so a 6D filter drifts in
// heading; the field as the board's calibrated magnetometer would measure it, with 0.3 µT noise.
vrrec::Recording trial(unsigned seed, double rampDpsPerS) {
  SyntheticMotionSettings motion;
  motion.wobbleDeg = 30.0;
  motion.translationScale = 0.3;
  SensorModelSettings sensor;
  sensor.seed = seed;
  for (double& r : sensor.gyrBiasRampDpsPerS) r = rampDpsPerS;
  const double rate = 200.0;
  const std::vector<RecordedSample> samples = generateRecording(motion, sensor, rate, 90.0);
  vrrec::Recording rec = toRecording(samples, rate, "warming board with magnetometer");
  rec.path = "warming_" + std::to_string(seed) + ".csv";
  rec.hasMag = true;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.3);
  const double dip = 60.0 * kPi / 180.0;
  const vrmetric::Quatd field{0.0, 0.0, -50.0 * std::sin(dip), -50.0 * std::cos(dip)};  // y-up world
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const vrmetric::Quatd q{samples[i].truth[0], samples[i].truth[1], samples[i].truth[2], samples[i].truth[3]};
    // Sensor axes: q⁻¹ · B · q.
    const vrmetric::Quatd m = vrmetric::multiply(vrmetric::multiply(vrmetric::conjugate(q), field), q);
    rec.samples[i].mag[0] = m.x + noise(rng);
    rec.samples[i].mag[1] = m.y + noise(rng);
    rec.samples[i].mag[2] = m.z + noise(rng);
  }
  return rec;
}

const vrfilters::FilterInfo& filter(const char* name) {
  const vrfilters::FilterInfo* f = vrfilters::findFilter(name);
  EXPECT_NE(f, nullptr) << name;
  return *f;
}

}  // namespace

TEST(CrossValidation9d, DeclaredGridRunsAndTheHeldOutTrialsHoldNorth) {
  const std::vector<vrrec::Recording> trials = {trial(1, 0.004), trial(2, 0.005), trial(3, 0.006)};
  const vreval::Grid grid = vreval::declaredGrid("recommended-9d");
  ASSERT_FALSE(grid.axes.empty());
  bool hasTau = false;
  for (const vreval::GridAxis& a : grid.axes) hasTau = hasTau || a.option == "tau_mag_s";
  EXPECT_TRUE(hasTau);
  const auto load = [&](std::size_t i) { return trials[i]; };
  const vreval::CvTable nine =
      vreval::runGrid(trials.size(), load, filter("recommended-9d"), {}, grid, 2, nullptr);
  EXPECT_EQ(nine.driftWeightMin, grid.driftWeightMin);  // the 9D objective, with its drift term
  const vreval::CvTable six = vreval::runGrid(trials.size(), load, filter("recommended"), {}, vreval::Grid(), 2, nullptr);
  const vreval::RuleOutcome rule = vreval::applyComponentRule(nine, grid);
  const std::vector<vreval::CvFold> folds = vreval::leaveOneTrialOut(nine, rule.allowedPoint);
  ASSERT_EQ(folds.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    SCOPED_TRACE(nine.trials[k]);
    // Held out, each trial is scored with what the other two chose: far less heading drift and
    // total error than 6D, and the same inclination (the magnetometer never tilts the board).
    const vrmetric::TrialScore& s9 = folds[k].score;
    const vrmetric::TrialScore& s6 = six.fixed[k];
    EXPECT_LT(std::fabs(s9.headingDriftDegPerMin), 0.5 * std::fabs(s6.headingDriftDegPerMin));
    EXPECT_LT(s9.totalDeg, 0.5 * s6.totalDeg);
    EXPECT_NEAR(s9.inclinationDeg, s6.inclinationDeg, 0.05);
  }
}

TEST(CrossValidation9d, ShortHeadingTimeConstantIsChosenWhenTheGyrDriftsFast) {
  // tau_mag_s 2 s or 200 s on boards that warm up fast: the short one holds north, the long one lets
  // the drift through; held out, every trial gets the short one from the others.
  const std::vector<vrrec::Recording> trials = {trial(4, 0.01), trial(5, 0.012), trial(6, 0.008)};
  vreval::Grid grid;
  grid.axes.push_back(vreval::GridAxis{"tau_mag_s", {200.0, 2.0}, false, 0.0});
  const vreval::CvTable t = vreval::runGrid(
      trials.size(), [&](std::size_t i) { return trials[i]; }, filter("recommended-9d"), {}, grid, 2, nullptr);
  for (const vreval::CvFold& f : vreval::leaveOneTrialOut(t)) {
    EXPECT_EQ(f.point, 1u) << t.trials[f.trial];
    EXPECT_LT(f.score.totalDeg, t.scores[f.trial][0].totalDeg) << t.trials[f.trial];
  }
}
