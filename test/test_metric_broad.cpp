// The BROAD metric (host/metric) on hand-made cases whose scores are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "BroadMetric.h"

namespace {

using vrmetric::Quatd;

// The rotation by deg degrees about the axis (x, y, z), which need not be unit.
Quatd axisAngle(double deg, double x, double y, double z) {
  const double n = std::sqrt(x * x + y * y + z * z);
  return hostmath::fromAngleAxis(deg * hostmath::kRadPerDeg, x / n, y / n, z / n);
}

// The inverse of the world change: a y-up estimate whose z-up form is qZUp.
Quatd zUpToYUp(const Quatd& qZUp) { return vrmetric::multiply(axisAngle(-90.0, 1, 0, 0), qZUp); }

// A trial of n samples at 100 Hz whose truth tumbles through tilted orientations.
struct Trial {
  std::vector<double> t;
  std::vector<Quatd> truth;
  std::vector<bool> scored;
};

Trial tumblingTrial(std::size_t n) {
  Trial tr;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 0.01 * static_cast<double>(i);
    tr.t.push_back(t);
    const Quatd q = vrmetric::multiply(axisAngle(40.0 * t, 0, 0, 1),
                                       vrmetric::multiply(axisAngle(25.0 * std::sin(t), 1, 0.3, 0),
                                                          axisAngle(60.0 * std::cos(0.7 * t), 0, 1, 0.5)));
    tr.truth.push_back(q);
    tr.scored.push_back(true);
  }
  return tr;
}

// Estimates (y-up) = zUpToYUp(left(t) ⊗ truth): an error applied in the world frame.
template <class Left>
std::vector<Quatd> estimates(const Trial& tr, Left left) {
  std::vector<Quatd> q;
  for (std::size_t i = 0; i < tr.t.size(); ++i) q.push_back(zUpToYUp(vrmetric::multiply(left(tr.t[i]), tr.truth[i])));
  return q;
}

TEST(BroadMetric, WorldChangeTakesYUpToZUp) {
  // The y-up identity puts the sensor's y axis up: in the z-up world that is +z.
  const Quatd q = vrmetric::yUpToZUp(Quatd{});
  const double up[3] = {0, 1, 0};
  double v[3];
  hostmath::rotate(q, up, v);
  EXPECT_NEAR(v[0], 0.0, 1e-12);
  EXPECT_NEAR(v[1], 0.0, 1e-12);
  EXPECT_NEAR(v[2], 1.0, 1e-12);
}

TEST(BroadMetric, PerfectEstimateScoresZero) {
  const Trial tr = tumblingTrial(500);
  const vrmetric::TrialResult r = vrmetric::scoreTrial(tr.t, estimates(tr, [](double) { return Quatd{}; }), tr.truth, tr.scored);
  EXPECT_EQ(r.score.samples, 500u);
  EXPECT_NEAR(r.score.totalDeg, 0.0, 1e-5);
  EXPECT_NEAR(r.score.inclinationDeg, 0.0, 1e-5);
  EXPECT_NEAR(r.score.headingDriftDegPerMin, 0.0, 1e-5);
}

TEST(BroadMetric, ConstantHeadingOffsetScoresZero) {
  const Trial tr = tumblingTrial(500);
  for (double offset : {37.0, -150.0, 179.0}) {
    const vrmetric::TrialResult r =
        vrmetric::scoreTrial(tr.t, estimates(tr, [&](double) { return axisAngle(offset, 0, 0, 1); }), tr.truth, tr.scored);
    EXPECT_NEAR(r.score.totalDeg, 0.0, 1e-5) << offset;
    EXPECT_NEAR(r.score.headingDeg, 0.0, 1e-5) << offset;
    EXPECT_NEAR(r.score.inclinationDeg, 0.0, 1e-5) << offset;
    EXPECT_NEAR(r.score.headingDriftDegPerMin, 0.0, 1e-5) << offset;
    EXPECT_NEAR(r.score.headingOffsetDeg, offset, 1e-6) << offset;
  }
}

TEST(BroadMetric, HeadingAboutTheSensorAxisIsNotAHeadingOffset) {
  // e = q ⊗ truth⁻¹ is a world-frame error: turning the estimate about its own (tilted) z axis is
  // not a pure heading error, so it must not score zero. This fixes the order of the product.
  const Trial tr = tumblingTrial(500);
  std::vector<Quatd> q;
  for (const Quatd& truth : tr.truth) q.push_back(zUpToYUp(vrmetric::multiply(truth, axisAngle(30.0, 0, 0, 1))));
  const vrmetric::TrialResult r = vrmetric::scoreTrial(tr.t, q, tr.truth, tr.scored);
  EXPECT_GT(r.score.inclinationDeg, 1.0);
}

TEST(BroadMetric, KnownTiltScoresThatTilt) {
  const Trial tr = tumblingTrial(400);
  for (double tilt : {0.5, 5.0, 30.0}) {
    // A world-frame tilt of `tilt` degrees about a horizontal axis, plus a heading offset.
    const vrmetric::TrialResult r = vrmetric::scoreTrial(
        tr.t,
        estimates(tr, [&](double) { return vrmetric::multiply(axisAngle(20.0, 0, 0, 1), axisAngle(tilt, 0.6, 0.8, 0)); }),
        tr.truth, tr.scored);
    EXPECT_NEAR(r.score.inclinationDeg, tilt, 1e-6) << tilt;
    EXPECT_NEAR(r.score.totalDeg, tilt, 1e-6) << tilt;
    EXPECT_NEAR(r.score.headingDeg, 0.0, 1e-6) << tilt;
  }
}

TEST(HostMath, TiltIsTheAngleBetweenTheTurnedUpAndUp) {
  // y-up: turns about y are no tilt, about a horizontal axis all tilt, whatever comes before or after.
  EXPECT_NEAR(hostmath::tiltDeg(axisAngle(50.0, 0, 1, 0)), 0.0, 1e-9);
  EXPECT_NEAR(hostmath::tiltDeg(axisAngle(30.0, 1, 0, 0)), 30.0, 1e-9);
  EXPECT_NEAR(hostmath::tiltDeg(axisAngle(150.0, 0.6, 0, -0.8)), 150.0, 1e-9);
  const Quatd q = vrmetric::multiply(axisAngle(70.0, 0, 1, 0), vrmetric::multiply(axisAngle(12.0, 0, 0, 1), axisAngle(-40.0, 0, 1, 0)));
  EXPECT_NEAR(hostmath::tiltDeg(q), 12.0, 1e-9);
  EXPECT_NEAR(hostmath::tiltDeg(axisAngle(180.0 - 1e-6, 1, 0, 1)), 180.0 - 1e-6, 1e-9);  // exact near 180°
  EXPECT_NEAR(hostmath::tiltDeg(axisAngle(180.0, 0, 0, 1)), 180.0, 1e-9);
  // Rotations spread over all of them (and their negatives, non-unit ones): the angle between
  // R(q)·y and y; and for an error estimate ⊗ truth⁻¹, the angle between the true and the
  // estimated up seen from the sensor, which is what the tests use it for.
  uint32_t state = 12345;
  const auto uniform = [&state]() {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / 16777216.0 * 2.0 - 1.0;
  };
  const auto angle = [](const double a[3], const double b[3]) {
    const double c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    const double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
    return std::atan2(std::sqrt(x * x + y * y + z * z), c) * hostmath::kDegPerRad;
  };
  const double up[3] = {0, 1, 0};
  for (int i = 0; i < 2000; ++i) {
    const Quatd p = hostmath::normalized(Quatd{uniform(), uniform(), uniform(), uniform()});
    const Quatd truth = hostmath::normalized(Quatd{uniform(), uniform(), uniform(), uniform()});
    double r[3];
    hostmath::rotate(p, up, r);
    ASSERT_NEAR(hostmath::tiltDeg(p), angle(r, up), 1e-9) << i;
    ASSERT_NEAR(hostmath::tiltDeg(Quatd{-2 * p.w, -2 * p.x, -2 * p.y, -2 * p.z}), angle(r, up), 1e-9) << i;
    double a[3], b[3];
    hostmath::rotateInverse(p, up, a);
    hostmath::rotateInverse(truth, up, b);
    ASSERT_NEAR(hostmath::tiltDeg(vrmetric::multiply(p, hostmath::conjugate(truth))), angle(a, b), 1e-9) << i;
  }
}

TEST(HostMath, AngleIsTheRotationAngle) {
  for (double a : {0.0, 1e-7, 0.5, 30.0, 90.0, 179.0, 180.0 - 1e-6, 180.0}) {
    const Quatd q = axisAngle(a, 0.36, -0.48, 0.8);
    EXPECT_NEAR(hostmath::angleDeg(q), a, 1e-9) << a;
    EXPECT_NEAR(hostmath::angleDeg(Quatd{-3 * q.w, -3 * q.x, -3 * q.y, -3 * q.z}), a, 1e-9) << a;  // −q, not unit
  }
  // A turn by 200° is the turn by 160° the other way.
  EXPECT_NEAR(hostmath::angleDeg(axisAngle(200.0, 1, 0, 0)), 160.0, 1e-9);
  // For an error estimate ⊗ truth⁻¹: the angle between them, which for a pure tilt is the tilt.
  const Quatd truth = axisAngle(40.0, 0, 1, 0), estimate = vrmetric::multiply(axisAngle(3.0, 1, 0, 0), truth);
  EXPECT_NEAR(hostmath::angleDeg(vrmetric::multiply(estimate, hostmath::conjugate(truth))), 3.0, 1e-9);
  EXPECT_NEAR(hostmath::tiltDeg(vrmetric::multiply(estimate, hostmath::conjugate(truth))), 3.0, 1e-9);
}

TEST(BroadMetric, RmsOfAVaryingTilt) {
  // Tilt alternating 3° and 4° (about different horizontal axes): RMS = sqrt((9 + 16) / 2).
  const Trial tr = tumblingTrial(400);
  const vrmetric::TrialResult r = vrmetric::scoreTrial(
      tr.t,
      estimates(tr,
                [](double t) {
                  const long k = std::lround(t * 100.0);
                  return k % 2 ? axisAngle(3.0, 1, 0, 0) : axisAngle(4.0, 0, 1, 0);
                }),
      tr.truth, tr.scored);
  EXPECT_NEAR(r.score.inclinationDeg, std::sqrt(12.5), 1e-6);
}

TEST(BroadMetric, LinearHeadingDriftGivesItsSlope) {
  const Trial tr = tumblingTrial(3001);  // 30 s
  const double driftDegPerMin = 6.0;
  const vrmetric::TrialResult r = vrmetric::scoreTrial(
      tr.t, estimates(tr, [&](double t) { return axisAngle(driftDegPerMin * t / 60.0, 0, 0, 1); }), tr.truth, tr.scored);
  EXPECT_NEAR(r.score.headingDriftDegPerMin, driftDegPerMin, 1e-6);
  EXPECT_NEAR(r.score.inclinationDeg, 0.0, 1e-6);
  // Heading error uniform in ±1.5° after removing the mean: RMS 3°/sqrt(12) (samples, not exact).
  EXPECT_NEAR(r.score.headingDeg, 3.0 / std::sqrt(12.0), 2e-3);
  EXPECT_NEAR(r.series.headingUnwrappedDeg.front(), -1.5, 1e-6);
  EXPECT_NEAR(r.series.headingUnwrappedDeg.back(), 1.5, 1e-6);
}

TEST(BroadMetric, DriftThroughSeveralTurnsIsUnwrapped) {
  const Trial tr = tumblingTrial(6001);  // 60 s, 2.5 turns backwards
  const vrmetric::TrialResult r = vrmetric::scoreTrial(
      tr.t, estimates(tr, [](double t) { return axisAngle(-15.0 * t, 0, 0, 1); }), tr.truth, tr.scored);
  EXPECT_NEAR(r.score.headingDriftDegPerMin, -900.0, 1e-6);
}

TEST(BroadMetric, SignOfTheQuaternionsDoesNotMatter) {
  Trial tr = tumblingTrial(300);
  std::vector<Quatd> q = estimates(tr, [](double) { return axisAngle(2.0, 1, 0, 0); });
  for (std::size_t i = 0; i < q.size(); i += 3) q[i] = Quatd{-q[i].w, -q[i].x, -q[i].y, -q[i].z};
  for (std::size_t i = 0; i < q.size(); i += 5) tr.truth[i] = Quatd{-tr.truth[i].w, -tr.truth[i].x, -tr.truth[i].y, -tr.truth[i].z};
  const vrmetric::TrialResult r = vrmetric::scoreTrial(tr.t, q, tr.truth, tr.scored);
  EXPECT_NEAR(r.score.inclinationDeg, 2.0, 1e-6);
  EXPECT_NEAR(r.score.headingDriftDegPerMin, 0.0, 1e-6);
}

TEST(BroadMetric, NanTruthAndUnscoredSamplesAreSkipped) {
  Trial tr = tumblingTrial(600);
  std::vector<Quatd> q = estimates(tr, [](double) { return axisAngle(4.0, 1, 0, 0); });
  const double nan = std::nan("");
  for (std::size_t i = 0; i < 600; ++i) {
    if (i % 4 == 1) {  // unscored, with a huge error
      tr.scored[i] = false;
      q[i] = zUpToYUp(vrmetric::multiply(axisAngle(120.0, 0, 1, 0), tr.truth[i]));
    } else if (i % 4 == 2) {  // no truth
      tr.truth[i] = Quatd{nan, nan, nan, nan};
      q[i] = Quatd{0.1, 0.9, -0.3, 0.2};
    }
  }
  const vrmetric::TrialResult r = vrmetric::scoreTrial(tr.t, q, tr.truth, tr.scored);
  EXPECT_EQ(r.score.samples, 300u);
  EXPECT_EQ(r.series.t.size(), 300u);
  EXPECT_NEAR(r.score.inclinationDeg, 4.0, 1e-6);
  EXPECT_NEAR(r.score.totalDeg, 4.0, 1e-6);
}

TEST(BroadMetric, NothingScoredGivesNan) {
  Trial tr = tumblingTrial(10);
  tr.scored.assign(10, false);
  const vrmetric::TrialResult r = vrmetric::scoreTrial(tr.t, estimates(tr, [](double) { return Quatd{}; }), tr.truth, tr.scored);
  EXPECT_EQ(r.score.samples, 0u);
  EXPECT_TRUE(std::isnan(r.score.inclinationDeg));
}

TEST(BroadMetric, MismatchedLengthsThrow) {
  const Trial tr = tumblingTrial(10);
  std::vector<Quatd> q(9);
  EXPECT_THROW(vrmetric::scoreTrial(tr.t, q, tr.truth, tr.scored), std::invalid_argument);
}

TEST(BroadMetric, SummaryIsTheMeanWithAbsoluteDrift) {
  std::vector<vrmetric::TrialScore> trials(3);
  trials[0].samples = 10;
  trials[0].inclinationDeg = 1.0;
  trials[0].totalDeg = 2.0;
  trials[0].headingDriftDegPerMin = -3.0;
  trials[1].samples = 10;
  trials[1].inclinationDeg = 3.0;
  trials[1].totalDeg = 6.0;
  trials[1].headingDriftDegPerMin = 5.0;
  trials[2].samples = 0;  // nothing scored: left out of the mean
  trials[2].inclinationDeg = std::nan("");
  const vrmetric::Summary s = vrmetric::summarize(trials);
  EXPECT_EQ(s.trials, 2u);
  EXPECT_DOUBLE_EQ(s.inclinationDeg, 2.0);
  EXPECT_DOUBLE_EQ(s.totalDeg, 4.0);
  EXPECT_DOUBLE_EQ(s.headingDriftDegPerMin, 4.0);
}

}  // namespace
