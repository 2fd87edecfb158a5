// bench/experimental/FixedPointCourseFilter: the course filter in Q30 fixed point must give the same
// result as the exact (double) trigonometric filter to within 1e-6 per component and step, and stay
// within 1e-5 over the benchmark's run, like the float version (test_fast_orientation_math.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../bench/common/BenchSamples.h"
#include "../bench/reference/CourseFilterTrig.h"
#include "FixedPointCourseFilter.h"
#include "OrientationMath.h"

namespace {

const BenchSample kSamples[] = {
#include "../bench/common/BenchSamples.inc"
};

double worstDiff(const Quaternion& q, const double r[4]) {
  double worst = 0.0;
  for (int i = 0; i < 4; ++i) worst = std::fmax(worst, std::fabs(static_cast<double>(q.q[i]) - r[i]));
  return worst;
}

void exactStep(const Quaternion& q0, const float g[3], const float a[3], float dt, float alpha, double out[4]) {
  double gd[3], ad[3];
  for (int i = 0; i < 4; ++i) out[i] = static_cast<double>(q0.q[i]);
  for (int i = 0; i < 3; ++i) {
    gd[i] = static_cast<double>(g[i]);
    ad[i] = static_cast<double>(a[i]);
  }
  reference::trigCompUpdate(out, gd, ad, static_cast<double>(dt), static_cast<double>(alpha));
}

TEST(FixedPointCourseFilter, MatchesTheExactFilterOnRandomInputs) {
  std::mt19937 gen(5);
  std::normal_distribution<float> n01(0.0f, 1.0f);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int k = 0; k < 20000; ++k) {
    Quaternion q(n01(gen), n01(gen), n01(gen), n01(gen));
    q.normalize();
    const float g[3] = {1000.0f * (unit(gen) - 0.5f), 1000.0f * (unit(gen) - 0.5f), 1000.0f * (unit(gen) - 0.5f)};
    const float dt = k % 3 == 0 ? 0.01f : 0.002f * unit(gen);
    const float alpha = k % 2 == 0 ? 0.9f : unit(gen);
    // Gravity seen from q, tilted by up to 15° (beyond 10° the float path takes over), any magnitude.
    const Quaternion upS = Quaternion(0.0f, 0.0f, 1.0f, 0.0f).rotate(q.conjugate());
    const float tilt = 15.0f * unit(gen) * vrmath::kRadPerDeg;
    const Quaternion turn = Quaternion().setFromAngleAxis(tilt * vrmath::kDegPerRad, n01(gen), n01(gen), n01(gen));
    const Quaternion aS = upS.rotate(turn);
    const float mag = k % 7 == 0 ? 1e-3f + 100.0f * unit(gen) : 9.81f;
    const float a[3] = {mag * aS.q[1], mag * aS.q[2], mag * aS.q[3]};
    Quaternion fixed = q;
    updateQuaternionCompFixedPoint(fixed, g, a, dt, alpha);
    double exact[4];
    exactStep(q, g, a, dt, alpha, exact);
    ASSERT_LE(worstDiff(fixed, exact), 1e-6) << "k=" << k;
  }
}

TEST(FixedPointCourseFilter, MatchesOnTheBenchmarkSamplesOverTheRun) {
  Quaternion fixed, flt;
  double exact[4] = {1, 0, 0, 0};
  for (int pass = 0; pass < 4; ++pass) {
    for (const BenchSample& s : kSamples) {
      const Quaternion fromExact(static_cast<float>(exact[0]), static_cast<float>(exact[1]),
                                 static_cast<float>(exact[2]), static_cast<float>(exact[3]));
      Quaternion step = fromExact;
      updateQuaternionCompFixedPoint(step, s.gyr, s.acc, s.dtS, 0.9f);
      double one[4];
      exactStep(fromExact, s.gyr, s.acc, s.dtS, 0.9f, one);
      ASSERT_LE(worstDiff(step, one), 1e-6);
      updateQuaternionCompFixedPoint(fixed, s.gyr, s.acc, s.dtS, 0.9f);
      updateQuaternionComp(flt, s.gyr, s.acc, s.dtS, 0.9f);
      exactStep(fromExact, s.gyr, s.acc, s.dtS, 0.9f, exact);
      ASSERT_LE(worstDiff(fixed, exact), 1e-5) << "pass " << pass;
      for (int i = 0; i < 4; ++i) ASSERT_NEAR(fixed.q[i], flt.q[i], 1e-5f);
    }
  }
}

TEST(FixedPointCourseFilter, BadInputBehavesLikeTheLibraryFilter) {
  const float nan = std::nanf("");
  const float g[3] = {10.0f, 0.0f, 0.0f}, a[3] = {0.0f, 9.81f, 0.0f}, bad[3] = {nan, 0.0f, 0.0f};
  const float zero[3] = {0.0f, 0.0f, 0.0f};
  const Quaternion start = Quaternion().setFromAngleAxis(20.0f, 0.0f, 0.0f, 1.0f);
  struct Case {
    const float* g;
    const float* a;
    float dt, alpha;
  } cases[] = {{bad, a, 0.001f, 0.9f}, {g, bad, 0.001f, 0.9f}, {g, zero, 0.001f, 0.9f}, {g, a, -1.0f, 0.9f},
               {g, a, 0.001f, nan},    {g, a, 0.0f, 0.5f},    {g, a, 0.001f, 1.5f}};
  for (const Case& c : cases) {
    Quaternion lib = start, fixed = start;
    updateQuaternionComp(lib, c.g, c.a, c.dt, c.alpha);
    updateQuaternionCompFixedPoint(fixed, c.g, c.a, c.dt, c.alpha);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(fixed.q[i], lib.q[i], 1e-6f);
  }
  Quaternion big(3.0f, 0.0f, 0.0f, 0.0f), lib(3.0f, 0.0f, 0.0f, 0.0f);  // not unit: the float path
  updateQuaternionCompFixedPoint(big, g, a, 0.001f, 0.9f);
  updateQuaternionComp(lib, g, a, 0.001f, 0.9f);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(big.q[i], lib.q[i]);
}

}  // namespace
