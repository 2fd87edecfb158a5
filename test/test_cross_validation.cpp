// vrduino-eval's leave-one-trial-out cross-validation (tools/eval/CrossValidation.h) and the
// resampling (tools/eval/Resample.h), on synthetic trials from host/sim (no shared data needed).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "CrossValidation.h"
#include "FilterRegistry.h"
#include "Recording.h"
#include "Resample.h"

namespace {

// Trials of two kinds that want opposite tilt time constants: a gyro reading 3 % high on every
// axis with the board only turning (fast tilt correction is best), and a perfect gyro with strong
// translation (slow tilt correction averages the linear acceleration away). Otherwise a perfect
// sensor, so nothing else decides.
vrrec::Recording trial(bool badGyr, unsigned seed) {
  SyntheticMotionSettings motion;
  SensorModelSettings sensor = SensorModelSettings::ideal();
  sensor.seed = seed;
  if (badGyr) {
    motion.translationScale = 0.0;
    for (double& s : sensor.gyrScale) s = 1.02 + 0.005 * seed;
  } else {
    motion.translationScale = 6.0;
  }
  vrrec::Recording rec = toRecording(generateRecording(motion, sensor, 200.0, 60.0), 200.0,
                                     badGyr ? "scale error" : "translation");
  rec.path = std::string(badGyr ? "bad_gyro_" : "translation_") + std::to_string(seed) + ".csv";
  return rec;
}

const vrfilters::FilterInfo& recommended() {
  const vrfilters::FilterInfo* f = vrfilters::findFilter("recommended");
  EXPECT_NE(f, nullptr);
  return *f;
}

vreval::CvTable runTauGrid(const std::vector<vrrec::Recording>& trials) {
  vreval::Grid grid;
  grid.axes.push_back(vreval::GridAxis{"tau_acc_s", {0.1, 5.0}, false, 0.0});
  // The adaptive components off, so only the tilt time constant matters.
  const vrfilters::OptionValues base = {{"tau_sensitivity_s", 0.0}, {"tau_bias_motion_s", 0.0}};
  return vreval::runGrid(
      trials.size(), [&](std::size_t i) { return trials[i]; }, recommended(), base, grid, 2, nullptr);
}

std::size_t bestOn(const vreval::CvTable& t, std::size_t trialIndex) {
  std::vector<bool> use(t.trials.size(), false);
  use[trialIndex] = true;
  return vreval::selectPoint(t, use, {});
}

}  // namespace

TEST(CrossValidation, HeldOutTrialGetsTheSettingChosenOnTheOthersNotItsOwnBest) {
  const std::vector<vrrec::Recording> trials = {trial(true, 1), trial(true, 2), trial(false, 3)};
  vreval::CvTable table = runTauGrid(trials);
  ASSERT_EQ(table.points.size(), 2u);
  ASSERT_EQ(table.trials[2], "translation_3");
  // The construction works: the bad-gyro trials want the short time constant, the translation
  // trial the long one.
  EXPECT_EQ(bestOn(table, 0), 0u);
  EXPECT_EQ(bestOn(table, 1), 0u);
  EXPECT_EQ(bestOn(table, 2), 1u);
  const std::vector<vreval::CvFold> folds = vreval::leaveOneTrialOut(table);
  ASSERT_EQ(folds.size(), 3u);
  // Held out, the translation trial is scored with what the others chose (0.1 s), which is worse
  // for it than its own best.
  EXPECT_EQ(folds[2].point, 0u);
  EXPECT_EQ(folds[2].score.totalDeg, table.scores[2][0].totalDeg);
  EXPECT_GT(folds[2].score.inclinationDeg + folds[2].score.totalDeg,
            table.scores[2][1].inclinationDeg + table.scores[2][1].totalDeg);
  // Its own figures play no part in its selection: making point 0 absurdly bad on it alone changes
  // nothing for it; making point 1 perfect on the other trials does.
  table.scores[2][0].inclinationDeg = 1e6;
  table.scores[2][0].totalDeg = 1e6;
  EXPECT_EQ(vreval::leaveOneTrialOut(table)[2].point, 0u);
  EXPECT_EQ(vreval::leaveOneTrialOut(table)[2].score.totalDeg, 1e6);
  for (std::size_t i = 0; i < 2; ++i) {
    table.scores[i][1].inclinationDeg = 0.0;
    table.scores[i][1].totalDeg = 0.0;
  }
  EXPECT_EQ(vreval::leaveOneTrialOut(table)[2].point, 1u);
  // The fixed settings are scored too (defaults with the base overrides).
  EXPECT_GT(table.fixed[0].samples, 0u);
}

TEST(CrossValidation, GridPointsAreEveryCombinationAndParseChecksValues) {
  vreval::Grid g;
  g.axes.push_back(vreval::GridAxis{"a", {1, 2, 3}, false, 0.0});
  g.axes.push_back(vreval::GridAxis{"b", {0, 10}, true, 0.0});
  const std::vector<vrfilters::OptionValues> p = g.points();
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[0].at("a"), 1.0);
  EXPECT_EQ(p[1].at("b"), 10.0);
  EXPECT_EQ(p[5].at("a"), 3.0);
  const vreval::GridAxis axis = vreval::parseGridAxis("tau_acc_s=1,1.5,3");
  EXPECT_EQ(axis.option, "tau_acc_s");
  EXPECT_EQ(axis.values, (std::vector<double>{1.0, 1.5, 3.0}));
  EXPECT_THROW(vreval::parseGridAxis("tau_acc_s"), std::invalid_argument);
  EXPECT_THROW(vreval::parseGridAxis("tau_acc_s=1,x"), std::invalid_argument);
  EXPECT_THROW(vreval::parseGridAxis("tau_acc_s="), std::invalid_argument);
}

namespace {
vrmetric::TrialScore sc(double incl, double total) {
  vrmetric::TrialScore s;
  s.samples = 100;
  s.inclinationDeg = incl;
  s.totalDeg = total;
  return s;
}
}  // namespace

TEST(CrossValidation, AdaptiveComponentRuleNeedsABetterMeanAndNoTrialWorseByMoreThanTenPercent) {
  vreval::CvTable t;
  t.trials = {"a", "b", "c", "d"};
  t.points = {{{"x", 0.0}}, {{"x", 1.0}}};
  const vreval::GridAxis axis{"x", {0.0, 1.0}, true, 0.0};
  // On (point 1) halves the total error on three trials and costs 20 % on the fourth.
  t.scores = {{sc(1, 4), sc(1, 2)}, {sc(1, 4), sc(1, 2)}, {sc(1, 4), sc(1, 2)}, {sc(1, 2), sc(1, 2.4)}};
  vreval::ComponentCheck c = vreval::checkComponent(t, axis);
  EXPECT_TRUE(c.improvesMean);
  EXPECT_NEAR(c.worstRatio, 1.2, 1e-12);
  EXPECT_EQ(c.worstTrial, "d");
  EXPECT_FALSE(c.passes);
  // 8 % worse on the fourth: passes.
  t.scores[3][1] = sc(1.08, 2.0);
  c = vreval::checkComponent(t, axis);
  EXPECT_TRUE(c.passes);
  // No better on the mean: fails even though no trial is worse by 10 %.
  for (auto& row : t.scores) row[1] = row[0];
  c = vreval::checkComponent(t, axis);
  EXPECT_FALSE(c.improvesMean);
  EXPECT_FALSE(c.passes);
}

// The 9D objective counts the heading drift (1 min x mean |drift|), the 6D one does not: the same
// table chooses differently, the drift weight comes from the declared grid, and a fold keeps it.
TEST(CrossValidation, NineDObjectiveCountsTheDriftSixDDoesNot) {
  EXPECT_EQ(vreval::recommendedGrid().driftWeightMin, 0.0);
  EXPECT_EQ(vreval::recommended9dGrid().driftWeightMin, 1.0);
  vreval::CvTable t;
  t.trials = {"a", "b", "c"};
  t.points = {{{"x", 0.0}}, {{"x", 1.0}}};
  // Point 0: 0.2° less total error; point 1: 0.5 °/min less drift (of either sign).
  auto s = [](double total, double drift) {
    vrmetric::TrialScore r = sc(1.0, total);
    r.headingDriftDegPerMin = drift;
    return r;
  };
  t.scores = {{s(1.0, 1.0), s(1.2, 0.5)}, {s(1.0, -1.0), s(1.2, -0.5)}, {s(1.0, 1.0), s(1.2, 0.5)}};
  const std::vector<bool> all(3, true);
  EXPECT_EQ(vreval::selectPoint(t, all, {}), 0u);
  t.driftWeightMin = 1.0;  // objective + |drift| · 1 min: 3.0 against 2.7
  EXPECT_EQ(vreval::selectPoint(t, all, {}), 1u);
  EXPECT_DOUBLE_EQ(vreval::objective(vrmetric::summarize({s(1.2, -0.5)}), 1.0), 2.7);
  const vreval::CvTable fold = vreval::withoutTrial(t, 0);
  EXPECT_EQ(fold.driftWeightMin, 1.0);
  EXPECT_EQ(vreval::leaveOneTrialOut(t)[0].point, 1u);
  // runGrid gives the table the grid's weight (one source: the grid).
  vreval::Grid weighted;
  weighted.driftWeightMin = 1.0;
  const std::vector<vrrec::Recording> trials = {trial(true, 1)};
  const auto load = [&](std::size_t i) { return trials[i]; };
  EXPECT_EQ(vreval::runGrid(1, load, recommended(), {}, weighted, 1, nullptr).driftWeightMin, 1.0);
  EXPECT_EQ(vreval::runGrid(1, load, recommended(), {}, vreval::Grid(), 1, nullptr).driftWeightMin, 0.0);
}

// An axis given with --grid is adaptive when a declared grid says so (not by a list of its own).
TEST(CrossValidation, AdaptiveOptionsComeFromTheDeclaredGrids) {
  for (const vreval::Grid& g : {vreval::recommendedGrid(), vreval::recommended9dGrid()})
    for (const vreval::GridAxis& a : g.axes) EXPECT_EQ(vreval::isAdaptiveOption(a.option), a.adaptive) << a.option;
  EXPECT_TRUE(vreval::isAdaptiveOption("tau_sensitivity_s"));
  EXPECT_FALSE(vreval::isAdaptiveOption("tau_acc_s"));
  EXPECT_FALSE(vreval::isAdaptiveOption("no_such_option"));
}

TEST(CrossValidation, NestedRuleIsDecidedWithoutTheHeldOutTrial) {
  vreval::CvTable t;
  t.trials = {"a", "b", "c", "d", "e"};
  t.points = {{{"x", 0.0}}, {{"x", 1.0}}};
  vreval::Grid grid;
  grid.axes.push_back(vreval::GridAxis{"x", {0.0, 1.0}, true, 0.0});
  // On (point 1) halves trial a's total error and costs 8 % on every other trial: on all five
  // trials the component passes, but only because of a.
  t.scores = {{sc(1, 4), sc(1, 2)}, {sc(1, 2), sc(1, 2.16)}, {sc(1, 2), sc(1, 2.16)}, {sc(1, 2), sc(1, 2.16)},
              {sc(1, 2), sc(1, 2.16)}};
  t.fixed = {sc(1, 4), sc(1, 2), sc(1, 2), sc(1, 2), sc(1, 2)};
  EXPECT_TRUE(vreval::applyComponentRule(t, grid).fixedOff.empty());

  const vreval::NestedFolds nested = vreval::nestedLeaveOneTrialOut(t, grid);
  ASSERT_EQ(nested.folds.size(), 5u);
  // Held out a, the other four see only the cost: the component is off, a is scored without it.
  EXPECT_EQ(nested.fixedOff[0], std::vector<std::string>{"x"});
  EXPECT_EQ(nested.folds[0].point, 0u);
  EXPECT_DOUBLE_EQ(nested.folds[0].score.totalDeg, 4.0);
  // Held out any other trial, a is among the training trials and the component stays on.
  for (std::size_t k = 1; k < 5; ++k) {
    EXPECT_TRUE(nested.fixedOff[k].empty()) << k;
    EXPECT_EQ(nested.folds[k].point, 1u) << k;
    EXPECT_DOUBLE_EQ(nested.folds[k].score.totalDeg, 2.16) << k;
  }
  const vreval::CvTable rest = vreval::withoutTrial(t, 0);
  EXPECT_EQ(rest.trials, (std::vector<std::string>{"b", "c", "d", "e"}));
  EXPECT_DOUBLE_EQ(rest.scores[0][1].totalDeg, 2.16);
  EXPECT_THROW(vreval::nestedLeaveOneTrialOut(vreval::withoutTrial(vreval::withoutTrial(rest, 0), 0), grid),
               std::invalid_argument);
}

TEST(Resample, DecimationAveragesAndUpsamplingHoldsTheGyr) {
  const vrrec::Recording rec = trial(true, 4);  // 200 Hz
  const vrrec::Recording half = vreval::resampleRecording(rec, 100.0);
  ASSERT_EQ(half.samples.size(), rec.samples.size() / 2);
  EXPECT_NEAR(half.sampleRateHz(), 100.0, 1e-9);
  EXPECT_EQ(half.samples[5].t, rec.samples[11].t);
  EXPECT_NEAR(half.samples[5].gyr[1], 0.5 * (rec.samples[10].gyr[1] + rec.samples[11].gyr[1]), 1e-12);
  EXPECT_EQ(half.samples[5].truth[0], rec.samples[11].truth[0]);
  EXPECT_EQ(half.samples[5].acc[2], rec.samples[11].acc[2]);
  const vrrec::Recording up = vreval::resampleRecording(rec, 1000.0);
  EXPECT_NEAR(up.sampleRateHz(), 1000.0, 1e-9);
  EXPECT_NEAR(static_cast<double>(up.samples.size()), 5.0 * static_cast<double>(rec.samples.size()), 5.0);
  // 1000 Hz sample 7 (t = 7 ms) lies in (5 ms, 10 ms]: the gyro of input sample 2, the accelerometer 40 % of
  // the way from sample 1 to 2.
  EXPECT_NEAR(up.samples[7].t - up.samples[0].t, 0.007, 1e-12);
  EXPECT_EQ(up.samples[7].gyr[0], rec.samples[2].gyr[0]);
  EXPECT_NEAR(up.samples[7].acc[2], rec.samples[1].acc[2] + 0.4 * (rec.samples[2].acc[2] - rec.samples[1].acc[2]), 1e-9);
  double n = 0;
  for (double c : up.samples[7].truth) n += c * c;
  EXPECT_NEAR(n, 1.0, 1e-12);
  // The same rate returns the recording; a rate that is no whole fraction is refused.
  EXPECT_EQ(vreval::resampleRecording(rec, 200.5).samples.size(), rec.samples.size());
  EXPECT_THROW(vreval::resampleRecording(rec, 150.0), vrrec::RecordingError);
}
