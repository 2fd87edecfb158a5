// OrientationMath, function by function: analytic cases and what each does with bad input.
// (Filter behaviour over many samples is in test_orientation_math_filters.cpp, the course's
// theory question in test_orientation_math_theory.cpp.)
//
// Conventions checked here: the board's orientation R maps sensor to world, world y is up, and at
// rest the accelerometer reads R^T·(0, g, 0) (gravity's reaction points up).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "VrduinoOrientationMath.h"
#include "support/SeededRandom.h"

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();
const float kEps = std::numeric_limits<float>::epsilon();
const float kG = 9.81f;
const double kRadPerDeg = 3.14159265358979323846 / 180.0;

// The accelerometer reading of a board at rest with orientation R (sensor → world).
void gravityReading(const Eigen::Matrix3d& R, float acc[3]) {
  const Eigen::Vector3d a = R.transpose() * Eigen::Vector3d(0.0, double(kG), 0.0);
  for (int i = 0; i < 3; ++i) acc[i] = static_cast<float>(a(i));
}

Eigen::Matrix3d rx(double deg) { return Eigen::AngleAxisd(deg * kRadPerDeg, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rz(double deg) { return Eigen::AngleAxisd(deg * kRadPerDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

void expectSame(const Quaternion& a, const Quaternion& b) {
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a.q[i], b.q[i]) << "component " << i;
}

}  // namespace

// ---- computeFlatlandRollGyr: prev + gyr_z·dt --------------------------------------------------

TEST(FlatlandRollGyr, ForwardEulerOnTheZRateOnly) {
  const float gyr[3] = {500.0f, -300.0f, 40.0f};  // x and y rates must not matter
  EXPECT_NEAR(computeFlatlandRollGyr(10.0f, gyr, 0.25f), 20.0f, 4.0f * kEps * 20.0f);
  const float back[3] = {0.0f, 0.0f, -40.0f};
  EXPECT_NEAR(computeFlatlandRollGyr(10.0f, back, 0.25f), 0.0f, 4.0f * kEps * 10.0f);
}

// The angle is not wrapped: integrating past 180° keeps counting (continuous, like the course).
TEST(FlatlandRollGyr, IsNotWrapped) {
  const float gyr[3] = {0.0f, 0.0f, 100.0f};
  EXPECT_NEAR(computeFlatlandRollGyr(170.0f, gyr, 0.5f), 220.0f, 1e-4f);
}

// A non-finite z rate, a non-finite dt or a negative dt: the sample is ignored, prev returned.
// dt = 0 integrates nothing. A non-finite x or y rate does not matter (only z is used).
TEST(FlatlandRollGyr, BadInputReturnsPrev) {
  const float ok[3] = {0.0f, 0.0f, 10.0f};
  const float nanZ[3] = {0.0f, 0.0f, kNaN};
  const float infZ[3] = {0.0f, 0.0f, -kInf};
  const float nanX[3] = {kNaN, kInf, 10.0f};
  EXPECT_EQ(computeFlatlandRollGyr(5.0f, nanZ, 0.01f), 5.0f);
  EXPECT_EQ(computeFlatlandRollGyr(5.0f, infZ, 0.01f), 5.0f);
  EXPECT_EQ(computeFlatlandRollGyr(5.0f, ok, kNaN), 5.0f);
  EXPECT_EQ(computeFlatlandRollGyr(5.0f, ok, kInf), 5.0f);
  EXPECT_EQ(computeFlatlandRollGyr(5.0f, ok, -0.01f), 5.0f);
  EXPECT_EQ(computeFlatlandRollGyr(5.0f, ok, 0.0f), 5.0f);
  EXPECT_NEAR(computeFlatlandRollGyr(5.0f, nanX, 0.5f), 10.0f, 1e-5f);
}

// ---- computeFlatlandRollAcc: atan2(ax, ay) -----------------------------------------------------

// A board rolled by θ about z reads g·(sin θ, cos θ, ·): the function returns θ, over the whole
// circle, whatever az is and whatever the magnitude. atan2f is accurate to about 2 ulp, so the
// tolerance is 1e-4° (≈ 4 ulp of 180).
TEST(FlatlandRollAcc, RecoversTheRollAngleOverTheWholeCircle) {
  for (double theta = -179.0; theta <= 180.0; theta += 7.0) {
    for (float scale : {0.01f, 1.0f, 3.0f}) {
      const float acc[3] = {static_cast<float>(double(scale * kG) * std::sin(theta * kRadPerDeg)),
                            static_cast<float>(double(scale * kG) * std::cos(theta * kRadPerDeg)), -4.0f};
      EXPECT_NEAR(computeFlatlandRollAcc(acc), theta, 1e-4) << "theta " << theta << " scale " << scale;
    }
  }
}

TEST(FlatlandRollAcc, AxisAlignedCases) {
  const float up[3] = {0.0f, kG, 0.0f}, left[3] = {kG, 0.0f, 0.0f}, right[3] = {-kG, 0.0f, 0.0f},
              down[3] = {0.0f, -kG, 0.0f};
  EXPECT_EQ(computeFlatlandRollAcc(up), 0.0f);
  EXPECT_NEAR(computeFlatlandRollAcc(left), 90.0f, 1e-5f);
  EXPECT_NEAR(computeFlatlandRollAcc(right), -90.0f, 1e-5f);
  EXPECT_NEAR(std::fabs(computeFlatlandRollAcc(down)), 180.0f, 1e-5f);  // upside down
}

// No x/y component (gravity along z: board lying on its face) has no roll: 0. A non-finite x or
// y gives 0; a non-finite z does not matter.
TEST(FlatlandRollAcc, BadInputGivesZero) {
  const float onFace[3] = {0.0f, 0.0f, kG};
  const float nanX[3] = {kNaN, kG, 0.0f};
  const float infY[3] = {1.0f, kInf, 0.0f};
  const float nanZ[3] = {kG, 0.0f, kNaN};
  EXPECT_EQ(computeFlatlandRollAcc(onFace), 0.0f);
  EXPECT_EQ(computeFlatlandRollAcc(nanX), 0.0f);
  EXPECT_EQ(computeFlatlandRollAcc(infY), 0.0f);
  EXPECT_NEAR(computeFlatlandRollAcc(nanZ), 90.0f, 1e-5f);
}

// ---- computeFlatlandRollComp -------------------------------------------------------------------

// alpha·(prevComp + gz·dt) + (1 − alpha)·rollAcc, from the previous complementary estimate.
TEST(FlatlandRollComp, AnalyticStep) {
  const float gyr[3] = {0.0f, 0.0f, 100.0f};
  // 0.9·(10 + 1) + 0.1·0 = 9.9
  EXPECT_NEAR(computeFlatlandRollComp(10.0f, gyr, 0.0f, 0.01f, 0.9f), 9.9f, 1e-5f);
  // 0.5·(−20 + 1) + 0.5·30 = 5.5
  EXPECT_NEAR(computeFlatlandRollComp(-20.0f, gyr, 30.0f, 0.01f, 0.5f), 5.5f, 1e-5f);
  // alpha 1: gyro only; alpha 0: accelerometer only.
  EXPECT_NEAR(computeFlatlandRollComp(10.0f, gyr, 50.0f, 0.01f, 1.0f), 11.0f, 1e-5f);
  EXPECT_NEAR(computeFlatlandRollComp(10.0f, gyr, 50.0f, 0.01f, 0.0f), 50.0f, 1e-5f);
}

// Across the ±180° seam the step towards the accelerometer goes the short way round: prev 179°,
// acc −179° (2° apart) moves the estimate by 0.2° towards 181° ≡ −179°, not by −35.8°.
TEST(FlatlandRollComp, MixesAcrossTheSeamTheShortWay) {
  const float still[3] = {0.0f, 0.0f, 0.0f};
  EXPECT_NEAR(computeFlatlandRollComp(179.0f, still, -179.0f, 0.01f, 0.9f), 179.2f, 1e-4f);
  EXPECT_NEAR(computeFlatlandRollComp(-179.0f, still, 179.0f, 0.01f, 0.9f), -179.2f, 1e-4f);
  // After turns of the gyro estimate (720° + 10°), an accelerometer reading of 10° is no error.
  EXPECT_NEAR(computeFlatlandRollComp(730.0f, still, 10.0f, 0.01f, 0.9f), 730.0f, 1e-3f);
  // Exactly opposite (180° apart) is a full-size step one way; it stays finite.
  EXPECT_NEAR(std::fabs(computeFlatlandRollComp(0.0f, still, 180.0f, 0.01f, 0.5f)), 90.0f, 1e-4f);
}

// A non-finite z rate or dt, or a negative dt: the sample is ignored, prev returned (the
// accelerometer is not mixed in either). dt = 0: no integration, the accelerometer still mixed.
// A non-finite rollAcc or alpha: gyro only. alpha outside [0, 1] is clamped.
TEST(FlatlandRollComp, BadInput) {
  const float gyr[3] = {0.0f, 0.0f, 100.0f};
  const float nanZ[3] = {0.0f, 0.0f, kNaN};
  EXPECT_EQ(computeFlatlandRollComp(10.0f, nanZ, 50.0f, 0.01f, 0.9f), 10.0f);
  EXPECT_EQ(computeFlatlandRollComp(10.0f, gyr, 50.0f, kNaN, 0.9f), 10.0f);
  EXPECT_EQ(computeFlatlandRollComp(10.0f, gyr, 50.0f, -0.01f, 0.9f), 10.0f);
  EXPECT_NEAR(computeFlatlandRollComp(10.0f, gyr, 50.0f, 0.0f, 0.9f), 14.0f, 1e-5f);
  EXPECT_NEAR(computeFlatlandRollComp(10.0f, gyr, kNaN, 0.01f, 0.9f), 11.0f, 1e-5f);
  EXPECT_NEAR(computeFlatlandRollComp(10.0f, gyr, kInf, 0.01f, 0.9f), 11.0f, 1e-5f);
  EXPECT_NEAR(computeFlatlandRollComp(10.0f, gyr, 50.0f, 0.01f, kNaN), 11.0f, 1e-5f);
  EXPECT_NEAR(computeFlatlandRollComp(10.0f, gyr, 50.0f, 0.01f, 1.5f), 11.0f, 1e-5f);   // as alpha 1
  EXPECT_NEAR(computeFlatlandRollComp(10.0f, gyr, 50.0f, 0.01f, -0.5f), 50.0f, 1e-5f);  // as alpha 0
  EXPECT_TRUE(std::isfinite(computeFlatlandRollComp(1e30f, gyr, 50.0f, 0.01f, 0.9f)));
}

// ---- computeAccPitch / computeAccRoll ----------------------------------------------------------

// The defining property: for a board at rest in orientation Rx(pitch)·Rz(roll) (three.js 'YXZ'
// with yaw 0), the two functions recover pitch in (−90°, 90°) and roll over the whole circle,
// including |roll| > 90° where ay < 0 (upside-down-ish boards).
TEST(AccTilt, RecoversPitchAndRollOfRxRz) {
  SeededRandom rng(42);
  for (int i = 0; i < 5000; ++i) {
    const double pitch = rng.uniform(-89.0, 89.0), roll = rng.uniform(-179.9, 179.9);
    float acc[3];
    gravityReading(rx(pitch) * rz(roll), acc);
    // atan2f: about 2 ulp; the inputs are rounded to float (relative eps/2), which moves the angle
    // by up to about eps/cos(pitch) rad. 1e-3° covers |pitch| ≤ 89°.
    ASSERT_NEAR(computeAccPitch(acc), pitch, 1e-3) << "case " << i << " roll " << roll;
    ASSERT_NEAR(computeAccRoll(acc), roll, 1e-3) << "case " << i << " pitch " << pitch;
  }
}

// Any gravity direction is described: rebuilding Rx(pitch)·Rz(roll) from the two angles gives a
// board whose gravity reading points the same way as the measured one (the accelerometer cannot
// see yaw, so this is all it can say).
TEST(AccTilt, AnyGravityDirectionIsReproduced) {
  SeededRandom rng(43);
  for (int i = 0; i < 5000; ++i) {
    double d[3];
    rng.unitVector3(d);
    const float acc[3] = {static_cast<float>(double(kG) * d[0]), static_cast<float>(double(kG) * d[1]),
                          static_cast<float>(double(kG) * d[2])};
    const double pitch = computeAccPitch(acc), roll = computeAccRoll(acc);
    ASSERT_GE(pitch, -90.0);
    ASSERT_LE(pitch, 90.0);
    const Eigen::Vector3d up = (rx(pitch) * rz(roll)).transpose() * Eigen::Vector3d::UnitY();
    ASSERT_NEAR(up.dot(Eigen::Vector3d(d[0], d[1], d[2])), 1.0, 1e-6) << "case " << i;
  }
}

TEST(AccTilt, AxisAlignedCases) {
  const float level[3] = {0.0f, kG, 0.0f};
  const float noseUp[3] = {0.0f, 0.0f, -kG};   // Rx(90°): sensor z points along world −y... reading −z
  const float upsideDown[3] = {0.0f, -kG, 0.0f};
  EXPECT_EQ(computeAccPitch(level), 0.0f);
  EXPECT_EQ(computeAccRoll(level), 0.0f);
  EXPECT_NEAR(computeAccPitch(noseUp), 90.0f, 1e-5f);
  EXPECT_NEAR(computeAccPitch(upsideDown), 0.0f, 1e-5f);  // not ±180: upside down is roll 180
  EXPECT_NEAR(std::fabs(computeAccRoll(upsideDown)), 180.0f, 1e-5f);
}

// Free fall (zero acceleration) has no tilt information: both give 0. A non-finite component:
// pitch gives 0 (it uses all three), roll gives 0 when x or y is non-finite.
TEST(AccTilt, BadInputGivesZero) {
  const float zero[3] = {0.0f, 0.0f, 0.0f};
  const float nanZ[3] = {0.0f, kG, kNaN};
  const float infX[3] = {kInf, kG, 0.0f};
  EXPECT_EQ(computeAccPitch(zero), 0.0f);
  EXPECT_EQ(computeAccRoll(zero), 0.0f);
  EXPECT_EQ(computeAccPitch(nanZ), 0.0f);
  EXPECT_EQ(computeAccRoll(nanZ), 0.0f);
  EXPECT_EQ(computeAccPitch(infX), 0.0f);
  EXPECT_EQ(computeAccRoll(infX), 0.0f);
}

// ---- updateQuaternionGyr -----------------------------------------------------------------------

// One step: q ← normalize(q·qΔ), qΔ the rotation by |ω|·dt about ω/|ω| in the body frame
// (post-multiplied). Checked against Eigen from random starts and rates; each step rounds a few
// times at eps on unit-size values: 16 eps.
TEST(QuaternionGyr, OneStepIsTheBodyFrameRotation) {
  SeededRandom rng(44);
  for (int i = 0; i < 5000; ++i) {
    double q0[4], w[3];
    rng.unitQuaternion4(q0);
    rng.unitVector3(w);
    const double rate = rng.uniform(0.0, 2000.0), dt = rng.uniform(0.0, 0.02);
    Quaternion q(static_cast<float>(q0[0]), static_cast<float>(q0[1]), static_cast<float>(q0[2]), static_cast<float>(q0[3]));
    const float gyr[3] = {static_cast<float>(w[0] * rate), static_cast<float>(w[1] * rate), static_cast<float>(w[2] * rate)};
    const float dtf = static_cast<float>(dt);
    const Eigen::Quaterniond start(q.q[0], q.q[1], q.q[2], q.q[3]);
    const Eigen::Vector3d omega(gyr[0], gyr[1], gyr[2]);
    const double angle = omega.norm() * double(dtf) * kRadPerDeg;
    const Eigen::Quaterniond expected = (start * Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega.normalized()))).normalized();
    updateQuaternionGyr(q, gyr, dtf);
    ASSERT_NEAR(q.length(), 1.0f, 4.0f * kEps);
    // q and −q are the same rotation; the update keeps the sign continuous, so compare directly.
    for (int k = 0; k < 4; ++k)
      ASSERT_NEAR(double(q.q[k]), expected.coeffs()[(k + 3) % 4], 16.0 * double(kEps)) << "case " << i;
  }
}

// Zero rate, a rate below the 1e-8 deg/s threshold, dt = 0, a negative or non-finite dt, or a
// non-finite rate component: no update at all (q bit-for-bit unchanged, not even normalised).
TEST(QuaternionGyr, NoUpdateForNothingToIntegrateOrBadInput) {
  const Quaternion start(0.9f, 0.1f, -0.3f, 0.2f);  // deliberately not unit: shows "not touched"
  const float zero[3] = {0.0f, 0.0f, 0.0f};
  const float tiny[3] = {5e-9f, 0.0f, -5e-9f};
  const float ok[3] = {10.0f, 0.0f, 0.0f};
  const float nanY[3] = {10.0f, kNaN, 0.0f};
  const float infZ[3] = {0.0f, 0.0f, kInf};
  struct Case {
    const float* gyr;
    float dt;
  } cases[] = {{zero, 0.01f}, {tiny, 0.01f}, {ok, 0.0f}, {ok, -0.01f}, {ok, kNaN}, {ok, kInf}, {nanY, 0.01f}, {infZ, 0.01f}};
  for (const Case& c : cases) {
    Quaternion q = start;
    updateQuaternionGyr(q, c.gyr, c.dt);
    expectSame(q, start);
  }
}

// A rate just above the threshold is integrated (no division blow-up): the result is finite,
// unit, and practically the start.
TEST(QuaternionGyr, RateJustAboveThresholdIsHarmless) {
  Quaternion q = Quaternion().setFromAngleAxis(30.0f, 0.0f, 1.0f, 0.0f);
  const Quaternion start = q;
  const float small[3] = {2e-8f, 0.0f, 0.0f};
  updateQuaternionGyr(q, small, 0.01f);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(q.q[k], start.q[k], 4.0f * kEps);
}

// A non-unit q is normalised by an update; a zero q has no orientation and becomes the identity.
TEST(QuaternionGyr, NonUnitOrZeroStateIsRepaired) {
  const float gyr[3] = {0.0f, 0.0f, 90.0f};
  Quaternion q(2.0f, 0.0f, 0.0f, 0.0f);
  updateQuaternionGyr(q, gyr, 1.0f);
  EXPECT_NEAR(q.length(), 1.0f, 4.0f * kEps);
  EXPECT_NEAR(q.q[3], std::sin(45.0f * 3.14159265f / 180.0f), 4.0f * kEps);
  Quaternion z(0.0f, 0.0f, 0.0f, 0.0f);
  updateQuaternionGyr(z, gyr, 1.0f);
  EXPECT_EQ(z.q[0], 1.0f);
  EXPECT_EQ(z.q[3], 0.0f);
}

// A huge angle per step (a stall, a wrong dt) is still just a rotation: finite and unit.
TEST(QuaternionGyr, HugeStepStaysUnit) {
  Quaternion q;
  const float fast[3] = {1e6f, -2e6f, 3e6f};
  updateQuaternionGyr(q, fast, 10.0f);
  EXPECT_NEAR(q.length(), 1.0f, 4.0f * kEps);
}

// ---- updateQuaternionComp: single-step behaviour -----------------------------------------------
// (Convergence, yaw invariance and the degenerate accelerometer cases over many samples are in
// test_orientation_math_filters.cpp.)

// With a level board and a consistent gravity reading the correction is zero: the filter equals
// the gyro-only update (here a yaw rate, which the accelerometer cannot see).
TEST(QuaternionComp, LevelBoardIsPureGyrUpdate) {
  Quaternion comp, gyro;
  const float gyr[3] = {0.0f, 45.0f, 0.0f};
  const float acc[3] = {0.0f, kG, 0.0f};
  updateQuaternionComp(comp, gyr, acc, 0.01f, 0.9f);
  updateQuaternionGyr(gyro, gyr, 0.01f);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(comp.q[k], gyro.q[k], 4.0f * kEps);
}

// alpha = 0 trusts the accelerometer fully: one sample removes the whole tilt error, so the
// rotated gravity reading points exactly up.
TEST(QuaternionComp, AlphaZeroRemovesTheTiltInOneSample) {
  Quaternion q;
  float acc[3];
  gravityReading(rx(25.0) * rz(-40.0), acc);
  const float still[3] = {0.0f, 0.0f, 0.0f};
  updateQuaternionComp(q, still, acc, 0.01f, 0.0f);
  const Quaternion up = Quaternion(0.0f, acc[0], acc[1], acc[2]).rotate(q);
  EXPECT_NEAR(up.q[2] / kG, 1.0f, 1e-6f);
  EXPECT_NEAR(up.q[1] / kG, 0.0f, 1e-3f);
  EXPECT_NEAR(up.q[3] / kG, 0.0f, 1e-3f);
}

// alpha = 1 (and alpha > 1, clamped; and a non-finite alpha) ignores the accelerometer.
// alpha < 0 is clamped to 0.
TEST(QuaternionComp, AlphaOneOrOutOfRangeOrNaN) {
  float acc[3];
  gravityReading(rx(25.0), acc);
  const float gyr[3] = {5.0f, 0.0f, 0.0f};
  Quaternion gyrOnly;
  updateQuaternionGyr(gyrOnly, gyr, 0.01f);
  for (float alpha : {1.0f, 1.5f, 100.0f, kNaN, kInf}) {
    Quaternion q;
    updateQuaternionComp(q, gyr, acc, 0.01f, alpha);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(q.q[k], gyrOnly.q[k], 4.0f * kEps) << "alpha " << alpha;
  }
  Quaternion zeroAlpha, negativeAlpha;
  updateQuaternionComp(zeroAlpha, gyr, acc, 0.01f, 0.0f);
  updateQuaternionComp(negativeAlpha, gyr, acc, 0.01f, -3.0f);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(negativeAlpha.q[k], zeroAlpha.q[k]);
}

// A non-finite gyro component, or a non-finite or negative dt: the whole sample is ignored
// (q bit-for-bit unchanged), even though the accelerometer reading is fine.
TEST(QuaternionComp, BadGyrOrTimeStepIgnoresTheSample) {
  const Quaternion start = Quaternion().setFromAngleAxis(20.0f, 1.0f, 0.0f, 0.0f);
  const float acc[3] = {0.0f, kG, 0.0f};
  const float ok[3] = {1.0f, 2.0f, 3.0f};
  const float nanX[3] = {kNaN, 0.0f, 0.0f};
  const float infY[3] = {0.0f, -kInf, 0.0f};
  struct Case {
    const float* gyr;
    float dt;
  } cases[] = {{nanX, 0.01f}, {infY, 0.01f}, {ok, kNaN}, {ok, -kInf}, {ok, -0.001f}};
  for (const Case& c : cases) {
    Quaternion q = start;
    updateQuaternionComp(q, c.gyr, acc, c.dt, 0.9f);
    expectSame(q, start);
  }
}

// A non-finite accelerometer component, or free fall (|acc| below 1e-6 m/s²): no correction,
// the gyro update alone (the same result as updateQuaternionGyr).
TEST(QuaternionComp, BadOrMissingGravityGivesTheGyrUpdate) {
  const Quaternion start = Quaternion().setFromAngleAxis(20.0f, 1.0f, 0.0f, 0.0f);
  const float gyr[3] = {0.0f, 30.0f, 10.0f};
  Quaternion gyrOnly = start;
  updateQuaternionGyr(gyrOnly, gyr, 0.01f);
  const float zero[3] = {0.0f, 0.0f, 0.0f};
  const float almostZero[3] = {1e-7f, 0.0f, -1e-7f};
  const float nanY[3] = {0.0f, kNaN, 0.0f};
  const float infZ[3] = {0.0f, kG, kInf};
  for (const float* acc : {zero, almostZero, nanY, infZ}) {
    Quaternion q = start;
    updateQuaternionComp(q, gyr, acc, 0.01f, 0.9f);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(q.q[k], gyrOnly.q[k], 4.0f * kEps);
  }
}

// Acceleration exactly along −y in the world (the estimate is upside down relative to gravity):
// the correction axis a × y is undefined, so that sample is not corrected (gyro update only) —
// no NaN, no jump. A reading slightly off −y has a defined axis and is corrected normally
// (by (1 − alpha) of its ≈180° error).
TEST(QuaternionComp, GravityExactlyAlongMinusY) {
  const float still[3] = {0.0f, 0.0f, 0.0f};
  const float down[3] = {0.0f, -kG, 0.0f};
  Quaternion q;
  updateQuaternionComp(q, still, down, 0.01f, 0.9f);
  expectSame(q, Quaternion());

  const float nearlyDown[3] = {0.01f, -kG, 0.0f};
  Quaternion r;
  updateQuaternionComp(r, still, nearlyDown, 0.01f, 0.9f);
  EXPECT_NEAR(r.length(), 1.0f, 4.0f * kEps);
  float pitch, yaw, roll;
  r.toEulerYXZ(pitch, yaw, roll);
  EXPECT_NEAR(std::fabs(roll), 18.0f, 0.1f);  // 0.1 × ≈180°, about z (the error is about z)
}

// dt = 0 (the first sample after start): nothing is integrated, but the accelerometer
// correction applies — the tilt error shrinks by alpha.
TEST(QuaternionComp, ZeroTimeStepStillCorrects) {
  float acc[3];
  gravityReading(rz(10.0), acc);
  const float gyr[3] = {100.0f, 100.0f, 100.0f};  // ignored with dt = 0
  Quaternion q;
  updateQuaternionComp(q, gyr, acc, 0.0f, 0.9f);
  float pitch, yaw, roll;
  q.toEulerYXZ(pitch, yaw, roll);
  EXPECT_NEAR(roll, 1.0f, 1e-4f);
  EXPECT_NEAR(pitch, 0.0f, 1e-4f);
  EXPECT_NEAR(yaw, 0.0f, 1e-4f);
}
