// The trackers of OrientationMath over many samples: gyro-only integration against the closed
// form, the complementary filters' convergence rate, invariance under yaw, and sequences with
// degenerate samples. Everything is checked on results (angles, rotations), not on how the
// functions compute them.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <vector>

#include "VrduinoOrientationMath.h"
#include "support/SeededRandom.h"

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const double kEps = std::numeric_limits<float>::epsilon();
const float kG = 9.81f;
const double kRadPerDeg = 3.14159265358979323846 / 180.0;

Eigen::Quaterniond axisAngle(double deg, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kRadPerDeg, axis.normalized()));
}
Eigen::Quaterniond toEigen(const Quaternion& q) { return Eigen::Quaterniond(q.q[0], q.q[1], q.q[2], q.q[3]); }
Quaternion fromEigen(const Eigen::Quaterniond& e) {
  return Quaternion(static_cast<float>(e.w()), static_cast<float>(e.x()), static_cast<float>(e.y()),
                    static_cast<float>(e.z()));
}
void toFloat3(const Eigen::Vector3d& v, float out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(v(i));
}

// Angle in degrees between two rotations (0 when equal; q and −q are the same rotation).
double rotationDistanceDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b) / kRadPerDeg;
}

// Tilt error of an estimate: the angle (degrees) between the accelerometer reading rotated into
// the world by q and the world's up axis. Computed in double from the float estimate.
double tiltErrorDeg(const Quaternion& q, const float acc[3]) {
  const Eigen::Vector3d a = toEigen(q).normalized() * Eigen::Vector3d(acc[0], acc[1], acc[2]);
  return std::atan2(std::hypot(a.x(), a.z()), a.y()) / kRadPerDeg;
}

// The gravity reading of a board at rest in orientation r (sensor → world).
void gravityReading(const Eigen::Quaterniond& r, float acc[3]) {
  toFloat3(r.conjugate() * Eigen::Vector3d(0.0, double(kG), 0.0), acc);
}

}  // namespace

// ---- gyro-only integration: closed form ---------------------------------------------------------

// A constant z rate ω for N steps of dt integrates to prev + ω·N·dt. Each step rounds the sum
// once (≤ eps/2 of the running angle, up to 360°): N = 1000 steps stay within N·eps·360°.
TEST(FlatlandGyrIntegration, ConstantRateMatchesClosedForm) {
  const float gyr[3] = {3.0f, -7.0f, 36.0f};
  const float dt = 0.01f;
  float roll = -5.0f;
  for (int n = 1; n <= 1000; ++n) {
    roll = computeFlatlandRollGyr(roll, gyr, dt);
    ASSERT_NEAR(roll, -5.0 + 36.0 * n * double(dt), n * kEps * 360.0) << "step " << n;
  }
}

// A constant body rate ω for N steps integrates to q0·exp(N·dt·ω) — the rotation by |ω|·N·dt
// about ω/|ω| applied in the body frame. Each step's product and normalisation round at a few eps
// per component; over N steps the error grows at most linearly: tolerance N·8 eps (as an angle
// in radians between the rotations), on random starts, axes and rates.
TEST(QuaternionGyrIntegration, ConstantRateMatchesClosedForm) {
  SeededRandom rng(7);
  const int kSteps = 1000;
  for (int c = 0; c < 50; ++c) {
    double q0[4], w[3];
    rng.unitQuaternion4(q0);
    rng.unitVector3(w);
    const double rate = rng.uniform(1.0, 500.0);
    const float dt = static_cast<float>(rng.uniform(0.001, 0.02));
    const float gyr[3] = {static_cast<float>(w[0] * rate), static_cast<float>(w[1] * rate), static_cast<float>(w[2] * rate)};
    Quaternion q(static_cast<float>(q0[0]), static_cast<float>(q0[1]), static_cast<float>(q0[2]), static_cast<float>(q0[3]));
    const Eigen::Quaterniond start = toEigen(q).normalized();
    const Eigen::Vector3d omega(gyr[0], gyr[1], gyr[2]);
    for (int n = 1; n <= kSteps; ++n) {
      updateQuaternionGyr(q, gyr, dt);
      if (n % 100 != 0) continue;
      const Eigen::Quaterniond expected = start * axisAngle(omega.norm() * n * double(dt), omega);
      ASSERT_LE(rotationDistanceDeg(toEigen(q), expected) * kRadPerDeg, n * 8.0 * kEps) << "case " << c << " step " << n;
    }
  }
}

// ---- flatland complementary filter ------------------------------------------------------------

// At rest with a wrong start, the error to the accelerometer angle shrinks by exactly alpha per
// sample: e(n+1) = alpha·e(n), within 1e-5 relative plus 2e-5° (each step rounds the angle,
// up to 120°, at eps/2 ≈ 7e-6°), for several alphas, down to an error of 0.01°.
TEST(FlatlandCompFilter, ConvergesAtTheRateAlphaImplies) {
  const float still[3] = {0.0f, 0.0f, 0.0f};
  for (float alpha : {0.5f, 0.9f, 0.98f}) {
    for (float target : {30.0f, -120.0f, 2.0f}) {
      float comp = 0.0f;
      double error = target;
      int measured = 0;
      for (int n = 0; n < 2000 && std::fabs(error) > 1e-2; ++n) {
        comp = computeFlatlandRollComp(comp, still, target, 0.01f, alpha);
        const double next = double(target) - double(comp);
        ASSERT_NEAR(next, double(alpha) * error, 1e-5 * std::fabs(error) + 2e-5) << "alpha " << alpha << " target " << target << " n " << n;
        error = next;
        ++measured;
      }
      EXPECT_GT(measured, 5);
      EXPECT_LT(std::fabs(error), 1e-2);
    }
  }
}

// A board turning at a constant rate with gyro and accelerometer in agreement: the filter,
// started right, stays on the true angle through several turns (across the ±180° seam of the
// accelerometer angle: the estimate itself keeps counting).
TEST(FlatlandCompFilter, TracksAConsistentRotationThroughTheSeam) {
  const float rate = 120.0f, dt = 0.01f;
  const float gyr[3] = {0.0f, 0.0f, rate};
  float comp = 0.0f;
  for (int n = 1; n <= 1000; ++n) {  // 10 s = 1200° = 3⅓ turns
    const double truth = double(rate) * double(dt) * n;
    const float acc[3] = {static_cast<float>(double(kG) * std::sin(truth * kRadPerDeg)),
                          static_cast<float>(double(kG) * std::cos(truth * kRadPerDeg)), 0.0f};
    comp = computeFlatlandRollComp(comp, gyr, computeFlatlandRollAcc(acc), dt, 0.9f);
    ASSERT_NEAR(comp, truth, 0.01) << "step " << n;
  }
}

// A board rolled by 25° about z, turning about world +y at 90 deg/s: its body rate
// Rz(−25°)·(0, ω, 0) has no z component and gravity stays put in the sensor frame, so the
// flatland estimates stay on the roll (gyro-only stays at its start, the filter at 25°).
TEST(FlatlandCompFilter, StaysPutUnderYaw) {
  const double roll = 25.0, rate = 90.0;
  float gyr[3], acc[3];
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(roll * kRadPerDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  toFloat3(rz.transpose() * Eigen::Vector3d(0.0, rate, 0.0), gyr);
  toFloat3(rz.transpose() * Eigen::Vector3d(0.0, double(kG), 0.0), acc);
  float rollGyr = 25.0f, rollComp = 25.0f;
  for (int n = 0; n < 400; ++n) {
    rollGyr = computeFlatlandRollGyr(rollGyr, gyr, 0.01f);
    rollComp = computeFlatlandRollComp(rollComp, gyr, computeFlatlandRollAcc(acc), 0.01f, 0.9f);
    ASSERT_NEAR(rollComp, roll, 1e-4) << "step " << n;
  }
  EXPECT_NEAR(rollGyr, roll, 1e-4);
}

// ---- quaternion complementary filter: convergence ---------------------------------------------

// At rest, from a wrong start, the tilt error (angle between the estimated world gravity
// direction and +y) shrinks by exactly alpha per sample: the correction turns a_w towards +y by
// (1 − alpha) of its angle, about the axis normal to both. Random true orientations (any yaw)
// and random wrong starts (tilt errors up to 150°): each step must give e(n+1) = alpha·e(n) within
// 1e-4 relative plus 3e-5° absolute (the float estimate q is rounded to ≈ 1e-7 per component,
// which moves the measured tilt by ≈ 1e-5°), down to an error of 0.01°.
// Finally the estimate's tilt equals the accelerometer's: toEulerYXZ pitch and roll of q equal
// computeAccPitch/Roll (gravity does not depend on yaw, so this holds whatever yaw q has).
TEST(QuaternionCompFilter, ConvergesToTheAccelerometerTiltAtTheRateAlphaImplies) {
  SeededRandom rng(11);
  const float still[3] = {0.0f, 0.0f, 0.0f};
  for (int c = 0; c < 200; ++c) {
    const float alpha = (c % 3 == 0) ? 0.5f : ((c % 3 == 1) ? 0.9f : 0.98f);
    double qt[4], axis[3];
    rng.unitQuaternion4(qt);
    const Eigen::Quaterniond truth(qt[0], qt[1], qt[2], qt[3]);
    rng.unitVector3(axis);
    const double startErr = (c < 50) ? rng.uniform(0.05, 5.0) : rng.uniform(5.0, 150.0);
    // A wrong start: the truth turned by startErr about a random axis.
    const Eigen::Quaterniond start = axisAngle(startErr, Eigen::Vector3d(axis[0], axis[1], axis[2])) * truth;
    float acc[3];
    gravityReading(truth, acc);
    Quaternion q = fromEigen(start);
    double error = tiltErrorDeg(q, acc);
    int steps = 0;
    while (error > 1e-2 && steps < 5000) {
      updateQuaternionComp(q, still, acc, 0.01f, alpha);
      const double next = tiltErrorDeg(q, acc);
      ASSERT_NEAR(next, double(alpha) * error, 1e-4 * error + 3e-5) << "case " << c << " step " << steps;
      error = next;
      ++steps;
    }
    ASSERT_LE(error, 1e-2) << "case " << c;
    for (int n = 0; n < 200; ++n) updateQuaternionComp(q, still, acc, 0.01f, alpha);
    EXPECT_LE(tiltErrorDeg(q, acc), 1e-3) << "case " << c;

    float pitch, yaw, roll;
    q.toEulerYXZ(pitch, yaw, roll);
    if (std::fabs(pitch) < 80.0f) {  // away from the poles, where roll folds into yaw
      EXPECT_NEAR(pitch, computeAccPitch(acc), 2e-3) << "case " << c;
      EXPECT_NEAR(std::remainder(double(roll) - double(computeAccRoll(acc)), 360.0), 0.0, 2e-2) << "case " << c;
    }
  }
}

// Large tilts with the reading's components equal in size (45° about x: |a_y| = |a_z|; 45° about z
// then 45° about x: all three equal): the estimate reaches no special case, and each step leaves
// alpha of the tilt, as for any other reading (tolerance as above).
TEST(QuaternionCompFilter, TiltsWithEqualComponentsConvergeLikeAnyOther) {
  const float still[3] = {0.0f, 0.0f, 0.0f};
  const float alpha = 0.9f;
  const float readings[][3] = {{0.0f, 7.0f, 7.0f}, {0.0f, 7.0f, -7.0f}, {5.0f, 5.0f, 5.0f}, {-5.0f, 5.0f, -5.0f}};
  for (const auto& acc : readings) {
    Quaternion q;
    double error = tiltErrorDeg(q, acc);
    ASSERT_GT(error, 40.0);
    for (int step = 0; step < 20; ++step) {
      updateQuaternionComp(q, still, acc, 0.01f, alpha);
      const double next = tiltErrorDeg(q, acc);
      ASSERT_NEAR(next, double(alpha) * error, 1e-4 * error + 3e-5) << acc[0] << " " << acc[1] << " " << acc[2];
      error = next;
    }
  }
}

// The correction only tilts: it never turns the estimate about the world vertical. From a start
// that differs from the truth by tilt alone, the filter ends on the truth itself (yaw included).
TEST(QuaternionCompFilter, CorrectionDoesNotChangeHeading) {
  SeededRandom rng(12);
  const float still[3] = {0.0f, 0.0f, 0.0f};
  for (int c = 0; c < 100; ++c) {
    double qt[4];
    rng.unitQuaternion4(qt);
    const Eigen::Quaterniond truth(qt[0], qt[1], qt[2], qt[3]);
    const double heading = rng.uniform(0.0, 360.0);
    const Eigen::Vector3d horizontal(std::cos(heading * kRadPerDeg), 0.0, std::sin(heading * kRadPerDeg));
    const Eigen::Quaterniond start = axisAngle(rng.uniform(1.0, 60.0), horizontal) * truth;
    float acc[3];
    gravityReading(truth, acc);
    Quaternion q = fromEigen(start);
    for (int n = 0; n < 300; ++n) updateQuaternionComp(q, still, acc, 0.01f, 0.9f);
    EXPECT_LE(rotationDistanceDeg(toEigen(q), truth), 1e-3) << "case " << c;
  }
}

// Pure rotation about world +y (yaw) of a tilted board, with gyro and accelerometer in agreement
// and a correct start: the tilt stays put (error ≈ 0 throughout), the filter equals the gyro-only
// estimate, and both follow the truth Ry(ω·t)·R_tilt.
TEST(QuaternionCompFilter, StaysPutUnderPureYaw) {
  const Eigen::Quaterniond tilt = axisAngle(20.0, Eigen::Vector3d::UnitX()) * axisAngle(-35.0, Eigen::Vector3d::UnitZ());
  const double rate = 90.0;  // deg/s about world +y
  const float dt = 0.01f;
  float gyr[3], acc[3];
  toFloat3(tilt.conjugate() * Eigen::Vector3d(0.0, rate, 0.0), gyr);  // body-frame rate, constant
  gravityReading(tilt, acc);                                           // constant too
  Quaternion comp = fromEigen(tilt), gyro = comp;
  for (int n = 1; n <= 400; ++n) {  // 4 s: a full turn
    updateQuaternionComp(comp, gyr, acc, dt, 0.9f);
    updateQuaternionGyr(gyro, gyr, dt);
    ASSERT_LE(tiltErrorDeg(comp, acc), 1e-3) << "step " << n;
    ASSERT_LE(rotationDistanceDeg(toEigen(comp), toEigen(gyro)), 1e-3) << "step " << n;
    const Eigen::Quaterniond truth = axisAngle(rate * n * double(dt), Eigen::Vector3d::UnitY()) * tilt;
    ASSERT_LE(rotationDistanceDeg(toEigen(comp), truth), 0.01) << "step " << n;
  }
}

// The same for a level board: a yaw rate with gravity exactly along +y. The correction is
// exactly zero, so the filter equals the gyro-only estimate bit for bit.
TEST(QuaternionCompFilter, LevelBoardUnderYawEqualsGyrOnly) {
  const float gyr[3] = {0.0f, -60.0f, 0.0f};
  const float acc[3] = {0.0f, kG, 0.0f};
  Quaternion comp, gyro;
  for (int n = 0; n < 500; ++n) {
    updateQuaternionComp(comp, gyr, acc, 0.01f, 0.9f);
    updateQuaternionGyr(gyro, gyr, 0.01f);
  }
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(comp.q[k], gyro.q[k], 8.0 * kEps);
  EXPECT_NEAR(toEigen(comp).angularDistance(axisAngle(-300.0, Eigen::Vector3d::UnitY())) / kRadPerDeg, 0.0, 1e-3);
}

// A constant body rate with alpha = 1 (no correction) integrates exactly like updateQuaternionGyr.
TEST(QuaternionCompFilter, AlphaOneIsTheGyrIntegrator) {
  const float gyr[3] = {30.0f, -20.0f, 50.0f};
  float acc[3];
  gravityReading(axisAngle(40.0, Eigen::Vector3d(1, 0, 1)), acc);  // inconsistent on purpose
  Quaternion comp, gyro;
  for (int n = 0; n < 500; ++n) {
    updateQuaternionComp(comp, gyr, acc, 0.01f, 1.0f);
    updateQuaternionGyr(gyro, gyr, 0.01f);
  }
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(comp.q[k], gyro.q[k], 8.0 * kEps);
}

// ---- degenerate samples within a sequence ------------------------------------------------------

// Non-finite gyro samples (and samples with a non-finite or negative dt) mixed into a sequence
// are ignored: the result is the same as the sequence without them, bit for bit, for all four
// trackers. (The flatland functions read only the z rate, so their bad samples have z
// non-finite; a NaN in x or y alone is no concern of theirs, while the quaternion trackers
// reject a sample with any non-finite component.)
TEST(FilterSequences, BadSamplesAreIgnored) {
  struct Step {
    float gyr[3], acc[3], dt;
  };
  std::vector<Step> clean;
  SeededRandom rng(13);
  for (int n = 0; n < 300; ++n) {
    Step s;
    for (int i = 0; i < 3; ++i) s.gyr[i] = static_cast<float>(rng.uniform(-100.0, 100.0));
    s.acc[0] = static_cast<float>(rng.uniform(-3.0, 3.0));
    s.acc[1] = static_cast<float>(rng.uniform(6.0, 10.0));
    s.acc[2] = static_cast<float>(rng.uniform(-3.0, 3.0));
    s.dt = 0.01f;
    clean.push_back(s);
  }
  std::vector<Step> dirty, dirtyXY;
  for (size_t n = 0; n < clean.size(); ++n) {
    dirty.push_back(clean[n]);
    dirtyXY.push_back(clean[n]);
    if (n % 7 == 0) {
      Step bad = clean[n];
      bad.gyr[2] = kNaN;
      dirty.push_back(bad);
      Step badXY = clean[n];  // z fine: ignored by the quaternion trackers, used by flatland
      badXY.gyr[n % 2] = kNaN;
      dirtyXY.push_back(badXY);
    }
    if (n % 11 == 0) {
      Step bad = clean[n];
      bad.dt = (n % 2 == 0) ? -0.01f : kNaN;
      dirty.push_back(bad);
    }
  }
  auto run = [](const std::vector<Step>& steps, float out[3], Quaternion& qg, Quaternion& qc) {
    out[0] = out[1] = out[2] = 0.0f;
    for (const Step& s : steps) {
      out[0] = computeFlatlandRollGyr(out[0], s.gyr, s.dt);
      const float rollAcc = computeFlatlandRollAcc(s.acc);
      out[1] = computeFlatlandRollComp(out[1], s.gyr, rollAcc, s.dt, 0.9f);
      updateQuaternionGyr(qg, s.gyr, s.dt);
      updateQuaternionComp(qc, s.gyr, s.acc, s.dt, 0.9f);
    }
  };
  float a[3], b[3];
  Quaternion ga, ca, gb, cb;
  run(clean, a, ga, ca);
  run(dirty, b, gb, cb);
  EXPECT_EQ(a[0], b[0]);
  EXPECT_EQ(a[1], b[1]);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(ga.q[k], gb.q[k]);
    EXPECT_EQ(ca.q[k], cb.q[k]);
  }
  float c[3];
  Quaternion gc, cc;
  run(dirtyXY, c, gc, cc);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(ga.q[k], gc.q[k]);
    EXPECT_EQ(ca.q[k], cc.q[k]);
  }
  EXPECT_NE(a[0], c[0]);  // flatland integrated the extra samples' z rate
}

// Free fall (zero acceleration) for a while: the complementary filter coasts on the gyro (equal
// to the gyro-only estimate over that stretch), and converges again once gravity returns.
TEST(FilterSequences, FreeFallCoastsOnTheGyrThenRecovers) {
  const float gyr[3] = {40.0f, 0.0f, -25.0f};
  const float zero[3] = {0.0f, 0.0f, 0.0f};
  Quaternion comp, gyro;
  for (int n = 0; n < 100; ++n) {
    updateQuaternionComp(comp, gyr, zero, 0.01f, 0.9f);
    updateQuaternionGyr(gyro, gyr, 0.01f);
  }
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(comp.q[k], gyro.q[k], 8.0 * kEps);
  // Gravity back, board at rest level: the tilt error decays like alpha^n.
  const float still[3] = {0.0f, 0.0f, 0.0f};
  const float level[3] = {0.0f, kG, 0.0f};
  const double before = tiltErrorDeg(comp, level);
  EXPECT_GT(before, 10.0);
  for (int n = 0; n < 50; ++n) updateQuaternionComp(comp, still, level, 0.01f, 0.9f);
  EXPECT_NEAR(tiltErrorDeg(comp, level), before * std::pow(0.9, 50), 1e-3 * before);
}

// Zero or tiny gyro with a level gravity reading: the identity stays exactly the identity.
TEST(FilterSequences, ZeroAndTinyGyrAtRestKeepTheIdentity) {
  const float zero[3] = {0.0f, 0.0f, 0.0f};
  const float tiny[3] = {1e-9f, -1e-9f, 0.0f};
  const float level[3] = {0.0f, kG, 0.0f};
  Quaternion comp, gyro;
  for (int n = 0; n < 1000; ++n) {
    updateQuaternionComp(comp, (n % 2) ? zero : tiny, level, 0.01f, 0.9f);
    updateQuaternionGyr(gyro, (n % 2) ? zero : tiny, 0.01f);
  }
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(comp.q[k], Quaternion().q[k]);
    EXPECT_EQ(gyro.q[k], Quaternion().q[k]);
  }
}

// An estimate exactly upside down relative to gravity (a_w along −y) is not corrected by that
// sample (no axis), but the slightest motion makes the axis defined and the filter recovers:
// no NaN at any point.
TEST(FilterSequences, UpsideDownRecoversOnceTheAxisIsDefined) {
  const float still[3] = {0.0f, 0.0f, 0.0f};
  const float nudge[3] = {0.0f, 0.0f, 1.0f};  // 0.01° about z in one sample
  const float down[3] = {0.0f, -kG, 0.0f};    // the board is upside down, the estimate level
  Quaternion q;
  for (int n = 0; n < 10; ++n) updateQuaternionComp(q, still, down, 0.01f, 0.9f);
  EXPECT_NEAR(tiltErrorDeg(q, down), 180.0, 1e-6);
  updateQuaternionComp(q, nudge, down, 0.01f, 0.9f);
  for (int n = 0; n < 300; ++n) {
    updateQuaternionComp(q, still, down, 0.01f, 0.9f);
    for (float c : q.q) ASSERT_TRUE(std::isfinite(c));
  }
  EXPECT_LE(tiltErrorDeg(q, down), 1e-3);
}
