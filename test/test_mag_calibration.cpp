// Magnetometer calibration: the ellipsoid fit (hard and soft iron), its checks, the coverage, the
// guided session's progress and verdicts, and the EEPROM record beside the gyro record.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "VrduinoCalibrationStore.h"
#include "VrduinoCrc16.h"
#include "VrduinoDirectionBins.h"
#include "VrduinoEllipsoidFit.h"
#include "VrduinoMagCalibrationCheck.h"
#include "VrduinoMagCalibrationStore.h"
#include "VrduinoMagCalibrator.h"
#include "VrduinoMagCoverage.h"
#include "VrduinoSymmetricMatrix.h"
#include "support/MagneticScene.h"
#include "support/RamStorage.h"

namespace {

// W · D should be c · I with c = det(D)^(1/3) (W is D⁻¹ scaled to determinant 1); the largest
// deviation of W · D / c from the identity.
double softIronError(const MagCalibration& cal, const MagneticScene& scene) {
  const float* w = cal.softIron;
  const double wm[3][3] = {{w[0], w[1], w[2]}, {w[1], w[3], w[4]}, {w[2], w[4], w[5]}};
  const double c = std::cbrt(scene.determinant());
  double worst = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double p = 0.0;
      for (int k = 0; k < 3; ++k) p += wm[i][k] * scene.distortion[k][j];
      worst = std::fmax(worst, std::fabs(p / c - (i == j ? 1.0 : 0.0)));
    }
  return worst;
}

double offsetError(const MagCalibration& cal, const MagneticScene& scene) {
  double e2 = 0.0;
  for (int i = 0; i < 3; ++i) e2 += std::pow(static_cast<double>(cal.offsetMicroTesla[i]) - scene.offset[i], 2);
  return std::sqrt(e2);
}

// n readings along the spiral over the whole sphere.
void feedSpiral(EllipsoidFit& fit, MagneticScene& scene, int n, double turns = 8.0) {
  for (int k = 0; k < n; ++k) {
    double dir[3];
    MagneticScene::spiralDirection((k + 0.5) / n, dir, turns);
    float raw[3];
    scene.reading(dir, raw);
    fit.add(raw);
    if (k % 50 == 49) fit.recentre();
  }
}

// A session at 1 kHz with a magnetometer reading every 10th sample; direction(t01, dir) gives the
// field direction in sensor axes, extra(tSeconds, µT[3]) a disturbance (may be null).
struct Session {
  MagCalibrator cal;
  MagneticScene scene;
  int progress = 0;
  std::vector<float> secondsLeft, coverage;
  uint32_t t0 = 0xFFFFF000u;  // across the 2³² µs wrap

  template <typename Direction, typename Extra>
  MagCalibrator::State run(Direction direction, Extra extra, bool withMagnetometer = true, double seconds = 25.0) {
    cal.start(t0);
    const int samples = static_cast<int>(seconds * 1000.0);
    for (int k = 1; k <= samples; ++k) {
      const double t = k * 1e-3;
      ImuSample s{};
      s.acc[1] = 9.81f;
      if (withMagnetometer && k % 10 == 0) {
        double dir[3], e[3] = {0, 0, 0};
        direction(t / 20.0, dir);
        extra(t, e);
        scene.reading(dir, s.mag, e);
        s.magFresh = true;
      }
      const MagCalibrator::Event ev = cal.add(s, t0 + static_cast<uint32_t>(k * 1000));
      if (ev == MagCalibrator::Progress) {
        ++progress;
        secondsLeft.push_back(cal.secondsLeft());
        coverage.push_back(cal.coverage());
      }
      if (ev == MagCalibrator::Finished) return cal.state();
    }
    return cal.state();
  }
};

auto spiral = [](double t, double dir[3]) { MagneticScene::spiralDirection(std::fmin(t, 1.0), dir); };
auto noDisturbance = [](double, double e[3]) { e[0] = e[1] = e[2] = 0.0; };

MagCalibration goodCalibration() {
  MagCalibration c;
  const float b[3] = {25.5f, -40.25f, 12.0f}, w[6] = {1.02f, 0.01f, -0.02f, 0.97f, 0.015f, 1.0f};
  for (int i = 0; i < 3; ++i) c.offsetMicroTesla[i] = b[i];
  for (int i = 0; i < 6; ++i) c.softIron[i] = w[i];
  const double det = static_cast<double>(w[0] * (w[3] * w[5] - w[4] * w[4]) - w[1] * (w[1] * w[5] - w[4] * w[2]) +
                                         w[2] * (w[1] * w[4] - w[3] * w[2]));
  for (int i = 0; i < 6; ++i) c.softIron[i] = static_cast<float>(static_cast<double>(w[i]) / std::cbrt(det));  // determinant 1
  c.fieldMicroTesla = 48.5f;
  c.rmsRelative = 0.011f;
  c.coverage = 1.0f;
  return c;
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// Linear algebra

TEST(SymmetricMatrix, CholeskySolvesAndRefusesSingular) {
  // A = [[4, 2, 0], [2, 5, 1], [0, 1, 3]], x = (1, −2, 3) → b = (0, −5, 7).
  float a[6] = {4, 2, 5, 0, 1, 3}, b[3] = {0, -5, 7};
  ASSERT_TRUE(symmetric::choleskySolve(a, 3, b, 1e-6f));
  EXPECT_NEAR(b[0], 1.0f, 1e-5f);
  EXPECT_NEAR(b[1], -2.0f, 1e-5f);
  EXPECT_NEAR(b[2], 3.0f, 1e-5f);
  float s[3] = {1, 1, 1}, r[2] = {1, 2};  // [[1, 1], [1, 1]]
  EXPECT_FALSE(symmetric::choleskySolve(s, 2, r, 1e-6f));
  EXPECT_EQ(r[0], 1.0f) << "b changed by a refused solve";
  float neg[3] = {1, 0, -1}, rn[2] = {1, 1};
  EXPECT_FALSE(symmetric::choleskySolve(neg, 2, rn, 1e-6f));
}

TEST(SymmetricMatrix, Eigen3GivesAscendingValuesAndOrthonormalVectors) {
  const float a[3][3] = {{2.0f, 1.0f, 0.5f}, {1.0f, 3.0f, -0.25f}, {0.5f, -0.25f, 1.5f}};
  float l[3], v[3][3];
  symmetric::eigen3(a, l, v);
  EXPECT_LE(l[0], l[1]);
  EXPECT_LE(l[1], l[2]);
  EXPECT_NEAR(l[0] + l[1] + l[2], 6.5f, 1e-5f);  // trace
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) {  // A v = λ v
      const float av = a[i][0] * v[0][k] + a[i][1] * v[1][k] + a[i][2] * v[2][k];
      EXPECT_NEAR(av, l[k] * v[i][k], 1e-5f);
    }
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) {
      const float d = v[0][p] * v[0][q] + v[1][p] * v[1][q] + v[2][p] * v[2][q];
      EXPECT_NEAR(d, p == q ? 1.0f : 0.0f, 1e-5f);
    }
}

// ------------------------------------------------------------------------------------------------
// The fit

TEST(EllipsoidFit, RecoversHardAndSoftIronFromNoisyReadings) {
  MagneticScene scene;
  EllipsoidFit fit;
  feedSpiral(fit, scene, 2000);
  const EllipsoidFit::Result r = fit.solve();
  ASSERT_EQ(r.status, EllipsoidFit::Solved);
  EXPECT_LT(offsetError(r.calibration, scene), 0.3) << "hard iron";
  EXPECT_LT(softIronError(r.calibration, scene), 0.01) << "soft iron";
  EXPECT_NEAR(r.calibration.fieldMicroTesla, std::cbrt(scene.determinant()) * scene.fieldMicroTesla, 0.2);
  // Semi-axes: 48 µT × the distortion's 0.92, 1.0, 1.10.
  EXPECT_NEAR(r.axesMicroTesla[0], 48.0 * 0.92, 0.3);
  EXPECT_NEAR(r.axesMicroTesla[1], 48.0 * 1.00, 0.3);
  EXPECT_NEAR(r.axesMicroTesla[2], 48.0 * 1.10, 0.3);
}

// The residual over all samples: about the relative noise on one sphere; large when the field
// changed half-way (a magnet near for half the session: two radii, 50 and 60 µT).
TEST(EllipsoidFit, ResidualOverAllSamplesShowsAFieldThatChanged) {
  auto fitOf = [](double secondRadius, double noise) {
    SeededRandom rng(21);
    EllipsoidFit fit;
    const double offset[3] = {20.0, -30.0, 10.0};
    for (int i = 0; i < 4000; ++i) {
      double d[3];
      rng.unitVector3(d);
      const double r = (i < 2000 ? 50.0 : secondRadius) * (1.0 + noise * rng.uniform(-1.7320508, 1.7320508));
      const Scalar x[3] = {static_cast<Scalar>(offset[0] + r * d[0]), static_cast<Scalar>(offset[1] + r * d[1]),
                           static_cast<Scalar>(offset[2] + r * d[2])};
      fit.add(x);
      if (i % 500 == 499) fit.recentre();
    }
    return fit.solve();
  };
  const EllipsoidFit::Result clean = fitOf(50.0, 0.01);
  ASSERT_EQ(clean.status, EllipsoidFit::Solved);
  EXPECT_NEAR(clean.rmsRelativeAll, 0.01, 0.002);
  const EllipsoidFit::Result changed = fitOf(60.0, 0.01);
  ASSERT_EQ(changed.status, EllipsoidFit::Solved);
  EXPECT_GT(changed.rmsRelativeAll, 0.07);  // ±5 µT around 55 µT: about 9 %
}

TEST(EllipsoidFit, LargeOffsetsStayAccurateInFloat) {
  // 600 µT of hard iron is 12 field strengths: sums of fourth powers in float would lose the
  // ellipsoid without the re-centred moments.
  for (const double scale : {0.0, 5.0, 12.0}) {
    MagneticScene scene(7);
    scene.offset[0] = 40.0 * scale;
    scene.offset[1] = -30.0 * scale;
    scene.offset[2] = 20.0 * scale;
    scene.setDistortion(1.15, 0.88, 1.0, -0.7, 1.1);
    EllipsoidFit fit;
    feedSpiral(fit, scene, 2000);
    const EllipsoidFit::Result r = fit.solve();
    ASSERT_EQ(r.status, EllipsoidFit::Solved) << scale;
    EXPECT_LT(offsetError(r.calibration, scene), 0.3) << scale;
    EXPECT_LT(softIronError(r.calibration, scene), 0.01) << scale;
  }
}

TEST(EllipsoidFit, RandomOrientationsAndFieldsAreRecovered) {
  SeededRandom rng(99);
  for (int trial = 0; trial < 20; ++trial) {
    MagneticScene scene(1000 + trial);
    scene.fieldMicroTesla = rng.uniform(22.0, 67.0);
    for (double& o : scene.offset) o = rng.uniform(-150.0, 150.0);
    scene.setDistortion(rng.uniform(0.85, 1.15), rng.uniform(0.85, 1.15), rng.uniform(0.85, 1.15), rng.uniform(-3, 3),
                        rng.uniform(-3, 3));
    EllipsoidFit fit;
    for (int k = 0; k < 1500; ++k) {
      double dir[3];
      rng.unitVector3(dir);
      float raw[3];
      scene.reading(dir, raw);
      fit.add(raw);
      if (k % 50 == 0) fit.recentre();
    }
    const EllipsoidFit::Result r = fit.solve();
    ASSERT_EQ(r.status, EllipsoidFit::Solved) << trial;
    EXPECT_LT(offsetError(r.calibration, scene), 0.4) << trial;
    EXPECT_LT(softIronError(r.calibration, scene), 0.02) << trial;
  }
}

TEST(EllipsoidFit, ResultDoesNotDependOnWhenItWasRecentred) {
  MagneticScene a(5), b(5);
  EllipsoidFit never, often;
  for (int k = 0; k < 1000; ++k) {
    double dir[3];
    MagneticScene::spiralDirection((k + 0.5) / 1000, dir);
    float ra[3], rb[3];
    a.reading(dir, ra);
    b.reading(dir, rb);
    never.add(ra);
    often.add(rb);
    if (k % 7 == 0) often.recentre();
  }
  const EllipsoidFit::Result x = never.solve(), y = often.solve();
  ASSERT_EQ(x.status, EllipsoidFit::Solved);
  ASSERT_EQ(y.status, EllipsoidFit::Solved);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(x.calibration.offsetMicroTesla[i], y.calibration.offsetMicroTesla[i], 0.05);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(x.calibration.softIron[i], y.calibration.softIron[i], 1e-3);
  float m[3];
  often.mean(m);
  float ma[3];
  never.mean(ma);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(m[i], ma[i], 0.01f);
}

TEST(EllipsoidFit, ConstantOrCollinearReadingsAreDegenerate) {
  EllipsoidFit fit;
  EXPECT_EQ(fit.solve().status, EllipsoidFit::TooFewSamples);
  const float stuck[3] = {12.5f, -30.0f, 44.0f};
  for (int k = 0; k < 500; ++k) fit.add(stuck);
  EXPECT_EQ(fit.solve().status, EllipsoidFit::Degenerate);
  fit.clear();
  for (int k = 0; k < 500; ++k) {  // on a line
    const float s = static_cast<float>(k % 50) - 25.0f;
    const float raw[3] = {10.0f + s, 20.0f - 2.0f * s, 5.0f + 0.5f * s};
    fit.add(raw);
  }
  EXPECT_EQ(fit.solve().status, EllipsoidFit::Degenerate);
  const float bad[3] = {NAN, 1.0f, 2.0f};
  fit.clear();
  fit.add(bad);
  EXPECT_EQ(fit.count(), 0u) << "a non-finite reading was counted";
}

// ------------------------------------------------------------------------------------------------
// Checks

TEST(MagCalibrationCheck, GoodValuesPassAndEachLimitIsReported) {
  Scalar ratio = 0.0f;
  const MagCalibrationCheck ok = checkMagCalibration(goodCalibration(), MagCalibrationLimits(), &ratio);
  EXPECT_TRUE(ok.plausible()) << magCalibrationFaultText(ok.fault) << " " << ok.value;
  EXPECT_GT(ratio, 1.0f);
  EXPECT_LT(ratio, 1.1f);
  struct Case {
    void (*change)(MagCalibration&);
    MagCalibrationCheck::Fault fault;
  };
  const Case cases[] = {
      {[](MagCalibration& c) { c.fieldMicroTesla = 95.0f; }, MagCalibrationCheck::FieldNorm},
      {[](MagCalibration& c) { c.fieldMicroTesla = 12.0f; }, MagCalibrationCheck::FieldNorm},
      {[](MagCalibration& c) { c.offsetMicroTesla[1] = -1200.0f; }, MagCalibrationCheck::Offset},
      {[](MagCalibration& c) { c.offsetMicroTesla[0] = c.offsetMicroTesla[1] = c.offsetMicroTesla[2] = 700.0f; },
       MagCalibrationCheck::Offset},
      {[](MagCalibration& c) { c.softIron[0] = 1.6f; c.softIron[3] = 1.0f; c.softIron[5] = 1.0f / 1.6f; },
       MagCalibrationCheck::Anisotropy},
      {[](MagCalibration& c) { c.softIron[0] = -1.0f; c.softIron[3] = -1.0f; }, MagCalibrationCheck::NotEllipsoid},
      {[](MagCalibration& c) { c.softIron[0] = c.softIron[3] = c.softIron[5] = 1.2f; }, MagCalibrationCheck::NotEllipsoid},
      {[](MagCalibration& c) { c.coverage = 0.5f; }, MagCalibrationCheck::PoorCoverage},
      {[](MagCalibration& c) { c.rmsRelative = 0.08f; }, MagCalibrationCheck::Residual},
      {[](MagCalibration& c) { c.softIron[4] = NAN; }, MagCalibrationCheck::NonFinite},
      {[](MagCalibration& c) { c.offsetMicroTesla[2] = INFINITY; }, MagCalibrationCheck::NonFinite},
      {[](MagCalibration& c) { c.softIron[2] = 3e38f; }, MagCalibrationCheck::Anisotropy},
  };
  for (const Case& k : cases) {
    MagCalibration c = goodCalibration();
    k.change(c);
    const MagCalibrationCheck check = checkMagCalibration(c);
    EXPECT_EQ(check.fault, k.fault) << magCalibrationFaultText(check.fault);
    EXPECT_STRNE(magCalibrationFaultText(check.fault), "?");
    EXPECT_GT(std::strlen(magCalibrationAdvice(check.fault)), 10u);
  }
}

// The value and the limit of a verdict are what the refusal line shows the user ("offset 1039.2 uT,
// limit 1000 uT", VrduinoMagCalibrationLines.cpp), so each must be the one that was crossed; and a
// value exactly at a limit is still accepted (the limits are the largest and smallest accepted).
TEST(MagCalibrationCheck, EachVerdictCarriesTheValueAndTheLimitItCrossed) {
  const MagCalibrationLimits limits;
  // Every component within the limit, the length not: 600·√3 = 1039.2 µT.
  MagCalibration c = goodCalibration();
  c.offsetMicroTesla[0] = -600.0f;
  c.offsetMicroTesla[1] = c.offsetMicroTesla[2] = 600.0f;
  MagCalibrationCheck check = checkMagCalibration(c);
  EXPECT_EQ(check.fault, MagCalibrationCheck::Offset) << magCalibrationFaultText(check.fault);
  EXPECT_NEAR(check.value, 600.0f * std::sqrt(3.0f), 0.01f);
  EXPECT_EQ(check.limit, limits.maxOffsetMicroTesla);
  // A soft-iron entry beyond the bound on entries (10, before any eigenvalue is computed).
  c = goodCalibration();
  c.softIron[2] = 11.0f;
  check = checkMagCalibration(c);
  EXPECT_EQ(check.fault, MagCalibrationCheck::Anisotropy) << magCalibrationFaultText(check.fault);
  EXPECT_EQ(check.value, 11.0f);
  EXPECT_EQ(check.limit, 10.0f);
  // W = diag(1.2, 1.2, 1/1.44) keeps the volume (determinant 1) but its axes differ by 1.2³.
  c = goodCalibration();
  const Scalar w[6] = {1.2f, 0.0f, 0.0f, 1.2f, 0.0f, 1.0f / 1.44f};
  for (int i = 0; i < 6; ++i) c.softIron[i] = w[i];
  check = checkMagCalibration(c);
  EXPECT_EQ(check.fault, MagCalibrationCheck::Anisotropy) << magCalibrationFaultText(check.fault);
  EXPECT_NEAR(check.value, 1.728f, 1e-4f);
  EXPECT_EQ(check.limit, limits.maxAxisRatio);
  // W scaled by 1.5 % in volume: the fit always gives determinant 1, so this is no fit's W (1 % tolerance).
  c = goodCalibration();
  for (int i = 0; i < 6; ++i) c.softIron[i] *= std::cbrt(1.015f);
  check = checkMagCalibration(c);
  EXPECT_EQ(check.fault, MagCalibrationCheck::NotEllipsoid) << magCalibrationFaultText(check.fault);
  EXPECT_NEAR(check.value, 1.015f, 1e-4f);
  // A non-finite offset on the first axis, or field, is named as such, not as a large offset or a
  // field out of range.
  c = goodCalibration();
  c.offsetMicroTesla[0] = NAN;
  EXPECT_EQ(checkMagCalibration(c).fault, MagCalibrationCheck::NonFinite);
  c = goodCalibration();
  c.fieldMicroTesla = NAN;
  EXPECT_EQ(checkMagCalibration(c).fault, MagCalibrationCheck::NonFinite);
  // At the limits themselves: accepted.
  c = goodCalibration();
  c.rmsRelative = limits.maxRmsRelative;
  c.coverage = limits.minCoverage;
  check = checkMagCalibration(c);
  EXPECT_TRUE(check.plausible()) << magCalibrationFaultText(check.fault) << " " << check.value;
}

// ------------------------------------------------------------------------------------------------
// Coverage

TEST(DirectionBins, TwentyFourCongruentBinsEachReached) {
  uint32_t mask = 0;
  SeededRandom rng(3);
  int counts[kDirectionBins] = {};
  for (int k = 0; k < 24000; ++k) {
    double d[3];
    rng.unitVector3(d);
    const float v[3] = {static_cast<float>(d[0]), static_cast<float>(d[1]), static_cast<float>(d[2])};
    const int b = directionBin(v);
    ASSERT_GE(b, 0);
    ASSERT_LT(b, kDirectionBins);
    mask |= 1u << b;
    ++counts[b];
  }
  EXPECT_EQ(binsSet(mask), 24);
  for (int b = 0; b < kDirectionBins; ++b) EXPECT_NEAR(counts[b], 1000, 150) << "bin " << b << " is not 1/24 of the sphere";
}

// Coverage with the centre from the fit's sphere every 50 readings, as the session does.
struct CoverageRig {
  EllipsoidFit fit;
  MagCoverage cov;
  int n = 0;
  void add(const float raw[3]) {
    fit.add(raw);
    cov.add(raw);
    if (++n % 50 == 0) {
      fit.recentre();
      float c[3], r;
      if (fit.sphere(c, r)) cov.setCentre(c, r);
    }
  }
};

TEST(DirectionBins, AnyCircleCrossesAtMostTwelve) {
  // Turning the board about one axis moves the field's direction on a circle (a great circle, or a
  // cone's small circle): never more than half of the bins, so it cannot reach the 75 % limit.
  SeededRandom rng(12);
  int worst = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    double a[3], r[3];
    rng.unitVector3(a);
    rng.unitVector3(r);
    // u, v: an orthonormal pair perpendicular to the axis a.
    double u[3] = {a[1] * r[2] - a[2] * r[1], a[2] * r[0] - a[0] * r[2], a[0] * r[1] - a[1] * r[0]};
    const double lu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double& x : u) x /= lu;
    const double v[3] = {a[1] * u[2] - a[2] * u[1], a[2] * u[0] - a[0] * u[2], a[0] * u[1] - a[1] * u[0]};
    const double h = rng.uniform(-0.5, 0.5);  // the cone: cos of the angle between field and axis
    uint32_t mask = 0;
    for (int k = 0; k < 720; ++k) {
      const double p = k * 6.283185307179586 / 720.0, c = std::sqrt(1.0 - h * h);
      float d[3];
      for (int i = 0; i < 3; ++i) d[i] = static_cast<float>(h * a[i] + c * (std::cos(p) * u[i] + std::sin(p) * v[i]));
      mask |= 1u << directionBin(d);
    }
    worst = std::max(worst, binsSet(mask));
  }
  EXPECT_LE(worst, 12);
  EXPECT_GE(worst, 8);
}

TEST(MagCoverage, StillBoardSeesNothingAndTheSphereEverything) {
  MagneticScene scene;
  CoverageRig rig;
  const double up[3] = {0, 0, 1};
  for (int k = 0; k < 500; ++k) {
    float raw[3];
    scene.reading(up, raw);
    rig.add(raw);
  }
  EXPECT_EQ(rig.cov.binsSeen(), 0) << "noise of a still board counted as directions";
  EXPECT_FALSE(rig.cov.hasCentre());
  for (int k = 0; k < 2000; ++k) {
    double dir[3];
    MagneticScene::spiralDirection((k + 0.5) / 2000, dir);
    float raw[3];
    scene.reading(dir, raw);
    rig.add(raw);
  }
  EXPECT_TRUE(rig.cov.hasCentre());
  EXPECT_EQ(rig.cov.binsSeen(), 24);
  float c[3], r;
  ASSERT_TRUE(rig.fit.sphere(c, r));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], scene.offset[i], 1.5) << "sphere centre " << i;
  EXPECT_NEAR(r, 48.0, 2.0);
}

TEST(MagCoverage, TurningInOnePlaneHasNoCentreAndNoCoverage) {
  MagneticScene scene;
  CoverageRig rig;
  for (int k = 0; k < 2000; ++k) {  // a turntable: the field direction circles at 60° dip
    const double a = 6.283185307179586 * 4.0 * k / 2000.0;
    const double dir[3] = {0.5 * std::cos(a), 0.5 * std::sin(a), -0.8660254};
    float raw[3];
    scene.reading(dir, raw);
    rig.add(raw);
  }
  EXPECT_FALSE(rig.cov.hasCentre());
  EXPECT_EQ(rig.cov.binsSeen(), 0);
  // With the true centre, the circle is 4 bins of the 24.
  const float centre[3] = {25.0f, -40.0f, 12.0f};
  rig.cov.setCentre(centre, 48.0f);
  EXPECT_GE(rig.cov.binsSeen(), 1);
  EXPECT_LE(rig.cov.binsSeen(), 4);
}

TEST(MagCoverage, ReadingsFiledAboutAPoorCentreAreNotLost) {
  // The first half of the sphere before any centre is known, the second after: the bins of the
  // first half still count at the end.
  MagneticScene scene;
  MagCoverage cov;
  for (int k = 0; k < 1000; ++k) {
    double dir[3];
    MagneticScene::spiralDirection((k + 0.5) / 2000, dir);
    float raw[3];
    scene.reading(dir, raw);
    cov.add(raw);
  }
  const float centre[3] = {25.0f, -40.0f, 12.0f};
  cov.setCentre(centre, 48.0f);
  const int northern = cov.binsSeen();
  EXPECT_GE(northern, 10);
  for (int k = 1000; k < 2000; ++k) {
    double dir[3];
    MagneticScene::spiralDirection((k + 0.5) / 2000, dir);
    float raw[3];
    scene.reading(dir, raw);
    cov.add(raw);
  }
  EXPECT_EQ(cov.binsSeen(), 24);
}

// ------------------------------------------------------------------------------------------------
// The guided session

TEST(MagCalibrator, ProgressEveryHalfSecondThenAcceptsAGoodTumble) {
  Session s;
  EXPECT_EQ(s.run(spiral, noDisturbance), MagCalibrator::Accepted)
      << magCalibrationFaultText(s.cal.verdict().fault) << " " << s.cal.verdict().value;
  EXPECT_EQ(s.progress, 39) << "20 s at one report per 0.5 s, the last one is the result";
  ASSERT_FALSE(s.secondsLeft.empty());
  EXPECT_NEAR(s.secondsLeft.front(), 19.5f, 1e-3f);
  EXPECT_NEAR(s.secondsLeft.back(), 0.5f, 1e-3f);
  for (size_t i = 1; i < s.coverage.size(); ++i) EXPECT_LT(s.secondsLeft[i], s.secondsLeft[i - 1]);
  EXPECT_LT(s.coverage.front(), 0.5f);
  EXPECT_EQ(s.coverage.back(), 1.0f);
  const MagCalibration& c = s.cal.result();
  EXPECT_LT(offsetError(c, s.scene), 0.4);
  EXPECT_LT(softIronError(c, s.scene), 0.015);
  EXPECT_NEAR(c.rmsRelative, 0.6 / 48.0, 0.006) << "the quality figure is the noise";
  EXPECT_EQ(c.coverage, 1.0f);
  EXPECT_EQ(s.cal.magSamples(), 2000u);
  EXPECT_TRUE(s.cal.verdict().plausible());
}

// The session's time is the difference of the µs counter from its start, whenever it starts: 25
// minutes after power-up (1.5e9 µs, past 2³¹ when added to itself) it lasts its 20 s as at 0.
TEST(MagCalibrator, ASessionStartedLateLastsItsDuration) {
  Session s;
  s.t0 = 1500000000u;
  EXPECT_EQ(s.run(spiral, noDisturbance), MagCalibrator::Accepted)
      << magCalibrationFaultText(s.cal.verdict().fault) << " " << s.cal.verdict().value;
  EXPECT_EQ(s.progress, 39) << "20 s at one report per 0.5 s, the last one is the result";
  ASSERT_FALSE(s.secondsLeft.empty());
  EXPECT_NEAR(s.secondsLeft.front(), 19.5f, 1e-3f);
}

TEST(MagCalibrator, PlanarTurnIsRefusedForCoverage) {
  Session s;
  auto turntable = [](double t, double dir[3]) {
    const double a = 6.283185307179586 * 6.0 * t;
    dir[0] = 0.5 * std::cos(a);
    dir[1] = 0.5 * std::sin(a);
    dir[2] = -0.8660254;
  };
  EXPECT_EQ(s.run(turntable, noDisturbance), MagCalibrator::Rejected);
  EXPECT_EQ(s.cal.verdict().fault, MagCalibrationCheck::PoorCoverage);
  EXPECT_LE(s.cal.verdict().value, 0.5f);
  EXPECT_EQ(s.cal.verdict().limit, 0.75f);
}

// A second session on the same calibrator starts from nothing: a turn in one plane after a full
// tumble is refused for its own coverage (the first session's directions do not count), and a
// session refused before any fit reports no axis ratio (0: not computed), not the previous one's.
TEST(MagCalibrator, ARestartForgetsThePreviousSession) {
  Session s;
  ASSERT_EQ(s.run(spiral, noDisturbance), MagCalibrator::Accepted);
  EXPECT_GT(s.cal.axisRatio(), 1.0f);
  auto turntable = [](double t, double dir[3]) {
    const double a = 6.283185307179586 * 6.0 * t;
    dir[0] = 0.5 * std::cos(a);
    dir[1] = 0.5 * std::sin(a);
    dir[2] = -0.8660254;
  };
  s.coverage.clear();
  EXPECT_EQ(s.run(turntable, noDisturbance), MagCalibrator::Rejected);
  EXPECT_EQ(s.cal.verdict().fault, MagCalibrationCheck::PoorCoverage);
  EXPECT_LE(s.cal.verdict().value, 0.5f);
  ASSERT_FALSE(s.coverage.empty());
  EXPECT_LE(s.coverage.back(), 0.5f) << "the first session's directions counted";
  ASSERT_EQ(s.run(spiral, noDisturbance), MagCalibrator::Accepted);
  EXPECT_EQ(s.run(spiral, noDisturbance, false), MagCalibrator::Rejected);
  EXPECT_EQ(s.cal.verdict().fault, MagCalibrationCheck::NoSamples);
  EXPECT_EQ(s.cal.axisRatio(), 0.0f);
}

// Readings that fit a quadric but no ellipsoid, seen from a band of directions (the board swung
// about its vertical, tilted up to 27° (atan tanh 0.55), the field stronger the more it tilts: x² + y² − z² = 1):
// the user's remedy is to turn through more orientations, so the refusal names the coverage.
TEST(MagCalibrator, NoEllipsoidFromABandOfDirectionsIsRefusedForCoverage) {
  Session s;
  auto band = [](double t, double dir[3]) {
    const double a = 6.283185307179586 * 10.0 * t, h = 0.55 * std::sin(6.283185307179586 * 3.0 * t);
    dir[0] = std::cosh(h) * std::cos(a);
    dir[1] = std::cosh(h) * std::sin(a);
    dir[2] = std::sinh(h);
  };
  EXPECT_EQ(s.run(band, noDisturbance), MagCalibrator::Rejected);
  EXPECT_EQ(s.cal.verdict().fault, MagCalibrationCheck::PoorCoverage) << magCalibrationFaultText(s.cal.verdict().fault);
  EXPECT_LT(s.cal.verdict().value, 0.75f);
  EXPECT_EQ(s.cal.verdict().limit, 0.75f);
}

// Readings on a hyperboloid seen from every direction (x² + y² − 0.2·z² = 1, |z| up to 1.5 field
// units: past 45° of elevation, so every bin is reached): enough coverage, but no ellipsoid fits;
// refused for that, with its own fault (and so its own line), not as plausible nor for coverage.
TEST(MagCalibrator, NoEllipsoidSeenFromEveryDirectionIsRefusedAsSuch) {
  Session s;
  auto hyperboloid = [](double t, double dir[3]) {
    const double a = 6.283185307179586 * 10.0 * t, z = 1.5 * std::sin(6.283185307179586 * 3.0 * t);
    const double r = std::sqrt(1.0 + 0.2 * z * z);
    dir[0] = r * std::cos(a);
    dir[1] = r * std::sin(a);
    dir[2] = z;
  };
  EXPECT_EQ(s.run(hyperboloid, noDisturbance), MagCalibrator::Rejected);
  EXPECT_EQ(s.cal.verdict().fault, MagCalibrationCheck::NotEllipsoid) << magCalibrationFaultText(s.cal.verdict().fault);
  EXPECT_GE(s.cal.result().coverage, 0.75f);
}

TEST(MagCalibrator, WrongFieldStrengthIsRefused) {
  Session s;
  s.scene.fieldMicroTesla = 110.0;  // a magnet's field, not the Earth's
  EXPECT_EQ(s.run(spiral, noDisturbance), MagCalibrator::Rejected);
  EXPECT_EQ(s.cal.verdict().fault, MagCalibrationCheck::FieldNorm);
  EXPECT_NEAR(s.cal.verdict().value, 110.0 * std::cbrt(s.scene.determinant()), 1.0);
  EXPECT_EQ(s.cal.verdict().limit, 80.0f);
}

TEST(MagCalibrator, StuckMagnetometerIsDegenerate) {
  Session s;
  s.scene.noiseMicroTesla = 0.0;
  auto still = [](double, double dir[3]) { dir[0] = 0.0; dir[1] = 0.6; dir[2] = 0.8; };
  EXPECT_EQ(s.run(still, noDisturbance), MagCalibrator::Rejected);
  EXPECT_EQ(s.cal.verdict().fault, MagCalibrationCheck::Degenerate);
}

TEST(MagCalibrator, NoMagnetometerGivesUpAfterTwoSeconds) {
  Session s;
  EXPECT_EQ(s.run(spiral, noDisturbance, false), MagCalibrator::Rejected);
  EXPECT_EQ(s.cal.verdict().fault, MagCalibrationCheck::NoSamples);
  EXPECT_EQ(s.cal.verdict().value, 0.0f);
  EXPECT_EQ(s.progress, 3) << "reports at 0.5, 1.0, 1.5 s, the result at 2 s";
}

// A magnetometer that stops after its first 50 readings (0.5 s): the session runs its 20 s (it had
// readings), then refuses for too few, and says how many it had ("50 readings, need 200").
TEST(MagCalibrator, AMagnetometerThatStopsIsRefusedWithItsCount) {
  Session s;
  s.cal.start(s.t0);
  MagCalibrator::Event ev = MagCalibrator::NoEvent;
  for (int k = 1; k <= 25000 && ev != MagCalibrator::Finished; ++k) {
    ImuSample sample{};
    sample.acc[1] = 9.81f;
    if (k <= 500 && k % 10 == 0) {
      double dir[3];
      spiral(k * 1e-3 / 20.0, dir);
      s.scene.reading(dir, sample.mag);
      sample.magFresh = true;
    }
    ev = s.cal.add(sample, s.t0 + static_cast<uint32_t>(k * 1000));
  }
  ASSERT_EQ(ev, MagCalibrator::Finished);
  EXPECT_EQ(s.cal.state(), MagCalibrator::Rejected);
  EXPECT_EQ(s.cal.verdict().fault, MagCalibrationCheck::NoSamples);
  EXPECT_EQ(s.cal.verdict().value, 50.0f);
  EXPECT_EQ(s.cal.verdict().limit, static_cast<Scalar>(s.cal.settings().minSamples));
  EXPECT_EQ(s.cal.magSamples(), 50u);
}

TEST(MagCalibrator, FieldDisturbedDuringTheTurnsIsRefused) {
  // A magnet brought near for 8 s of the 20 (a phone, a speaker: 30 µT in the world frame, which
  // turns with respect to the board as the board turns).
  Session s;
  auto magnet = [](double t, double e[3]) {
    const double on = (t > 6.0 && t < 14.0) ? 30.0 : 0.0;
    const double a = 6.283185307179586 * 8.0 * t / 20.0;  // the board's turn, seen from the board
    e[0] = on * std::cos(-a);
    e[1] = on * std::sin(-a);
    e[2] = on * 0.3;
  };
  EXPECT_EQ(s.run(spiral, magnet), MagCalibrator::Rejected);
  const MagCalibrationCheck::Fault f = s.cal.verdict().fault;
  EXPECT_TRUE(f == MagCalibrationCheck::Residual || f == MagCalibrationCheck::Anisotropy ||
              f == MagCalibrationCheck::NotEllipsoid)
      << magCalibrationFaultText(f) << " " << s.cal.verdict().value;
}

TEST(MagCalibrator, WeakFieldWithNoiseIsStillAccepted) {
  Session s;
  s.scene.fieldMicroTesla = 23.0;  // South Atlantic anomaly
  EXPECT_EQ(s.run(spiral, noDisturbance), MagCalibrator::Accepted)
      << magCalibrationFaultText(s.cal.verdict().fault) << " " << s.cal.verdict().value;
}

// ------------------------------------------------------------------------------------------------
// EEPROM

TEST(MagCalibrationStore, RoundTripBesideTheGyrRecord) {
  RamStorage eeprom;
  CalibrationValues gyro;
  gyro.gyrBias[0] = 1.5f;
  gyro.accBias[1] = 9.8f;
  ASSERT_TRUE(saveCalibration(eeprom, gyro, 0));
  const std::vector<uint8_t> gyrOnly = eeprom.bytes;
  const MagCalibration mag = goodCalibration();
  ASSERT_TRUE(saveMagCalibration(eeprom, mag, kMagCalibrationRecordOffset));
  for (size_t i = 0; i < kMagCalibrationRecordOffset; ++i) ASSERT_EQ(eeprom.bytes[i], gyrOnly[i]) << i;
  EXPECT_EQ(eeprom.bytes[64], 'V');
  EXPECT_EQ(eeprom.bytes[65], 'M');
  EXPECT_EQ(eeprom.bytes[66], kMagCalibrationRecordVersion);
  EXPECT_EQ(eeprom.bytes[67], 48);
  EXPECT_EQ(eeprom.bytes[64 + kMagCalibrationRecordBytes], 0xFF) << "wrote past the record";
  MagCalibration out;
  ASSERT_EQ(loadMagCalibration(eeprom, out, 64), CalibrationLoad::Loaded);
  EXPECT_EQ(std::memcmp(&out, &mag, sizeof out), 0);
  CalibrationValues g;
  EXPECT_EQ(loadCalibration(eeprom, g, 0), CalibrationLoad::Loaded) << "the gyro record was damaged";
  const int writes = eeprom.writes;
  ASSERT_TRUE(saveMagCalibration(eeprom, mag, 64));
  EXPECT_EQ(eeprom.writes, writes) << "rewriting the same record wore the EEPROM";
}

TEST(MagCalibrationStore, OldEepromWithOnlyTheGyrRecordStillLoads) {
  RamStorage eeprom;
  CalibrationValues gyro;
  gyro.gyrBias[2] = -0.75f;
  gyro.accBias[1] = 9.8f;
  ASSERT_TRUE(saveCalibration(eeprom, gyro, 0));  // what the firmware before the magnetometer wrote
  CalibrationValues g;
  EXPECT_EQ(loadCalibration(eeprom, g, 0), CalibrationLoad::Loaded);
  EXPECT_EQ(g.gyrBias[2], -0.75f);
  MagCalibration m;
  EXPECT_EQ(loadMagCalibration(eeprom, m, kMagCalibrationRecordOffset), CalibrationLoad::Blank);
  EXPECT_EQ(m.fieldMicroTesla, 0.0f);
}

TEST(MagCalibrationStore, EveryCorruptedByteIsRefusedAndNothingChanges) {
  RamStorage eeprom;
  ASSERT_TRUE(saveMagCalibration(eeprom, goodCalibration(), 64));
  const std::vector<uint8_t> good = eeprom.bytes;
  for (size_t i = 0; i < kMagCalibrationRecordBytes; ++i)
    for (uint8_t flip : {0x01, 0x40, 0xFF}) {
      eeprom.bytes = good;
      eeprom.bytes[64 + i] ^= flip;
      MagCalibration out;
      out.fieldMicroTesla = 123.0f;
      EXPECT_NE(loadMagCalibration(eeprom, out, 64), CalibrationLoad::Loaded) << i;
      EXPECT_EQ(out.fieldMicroTesla, 123.0f);
    }
  eeprom.bytes = good;
  eeprom.bytes[64 + 20] ^= 0x10;
  MagCalibration out;
  const CalibrationLoad r = loadMagCalibration(eeprom, out, 64);
  EXPECT_EQ(r, CalibrationLoad::BadChecksum);
  EXPECT_STREQ(calibrationLoadText(r), "checksum mismatch");
  eeprom.bytes = good;
  eeprom.bytes[66] = 2;
  EXPECT_EQ(loadMagCalibration(eeprom, out, 64), CalibrationLoad::WrongVersion);
  eeprom.bytes[64] = 'V';
  eeprom.bytes[65] = 'C';
  EXPECT_EQ(loadMagCalibration(eeprom, out, 64), CalibrationLoad::NoRecord);
  RamStorage tiny(80);
  EXPECT_EQ(loadMagCalibration(tiny, out, 64), CalibrationLoad::TooSmall);
  EXPECT_FALSE(saveMagCalibration(tiny, goodCalibration(), 64));
}

TEST(MagCalibrationStore, ValidChecksumOverImplausibleValuesIsRefusedWithTheReason) {
  RamStorage eeprom;
  MagCalibration bad = goodCalibration();
  bad.fieldMicroTesla = 300.0f;
  ASSERT_TRUE(saveMagCalibration(eeprom, bad, 64));
  MagCalibration out;
  MagCalibrationCheck why;
  EXPECT_EQ(loadMagCalibration(eeprom, out, 64, &why), CalibrationLoad::BadValues);
  EXPECT_EQ(why.fault, MagCalibrationCheck::FieldNorm);
  EXPECT_EQ(why.value, 300.0f);
  EXPECT_EQ(out.fieldMicroTesla, 0.0f);
}
