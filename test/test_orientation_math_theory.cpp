// The handout's theory question 1.2 (3-D gyro integration) as a test.
//
// A gyro sampled at 1 Hz reads, in sensor coordinates (rad/s):
//   ω1 = (π/2, 0, 0), ω2 = (0, 0, −π/2), ω3 = (0, −π/2, 0), ω4 = (0, 0, π/2).
// With the rate constant over each 1 s step, the board turns by 90° about its own x axis, then
// −90° about its z, then −90° about its y, then +90° about its z (each about the body axes of the
// moment, so the rotations compose by post-multiplication: R = Rx(90)·Rz(−90)·Ry(−90)·Rz(90)).
//
// What is TRUE: that product is exactly the identity (worked out below with Eigen in double and
// asserted, not assumed) — the sequence brings the gyro back to its starting orientation.
// Quaternion integration (updateQuaternionGyr, which takes deg/s) reproduces the composition at
// every step. Integrating the three angles separately, θ ← θ + ω·Δt, gives θ = (90°, −90°, 0) at
// the end, and the course's R = Rz(−θz)·Rx(−θx)·Ry(−θy) built from it is NOT the identity:
// angles about different axes do not add, because rotations do not commute.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "VrduinoOrientationMath.h"

namespace {

const double kPi = 3.14159265358979323846;
const double kRadPerDeg = kPi / 180.0;

Eigen::Matrix3d rot(double rad, const Eigen::Vector3d& axis) { return Eigen::AngleAxisd(rad, axis).toRotationMatrix(); }
Eigen::Matrix3d toMatrix(const Quaternion& q) {
  return Eigen::Quaterniond(q.q[0], q.q[1], q.q[2], q.q[3]).normalized().toRotationMatrix();
}
double maxAbsDiff(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return (a - b).cwiseAbs().maxCoeff(); }

// The four samples in rad/s, as in the handout.
const double kOmega[4][3] = {{kPi / 2, 0, 0}, {0, 0, -kPi / 2}, {0, -kPi / 2, 0}, {0, 0, kPi / 2}};
const double kDt = 1.0;  // 1 Hz

}  // namespace

// Part (i) and (ii): per step a 90° turn about one body axis; composed with Eigen (double), the
// four turns give exactly the identity. Asserted here so that the test states the fact it uses.
TEST(GyrIntegrationTheory, TheFourBodyRotationsComposeToTheIdentity) {
  Eigen::Matrix3d composed = Eigen::Matrix3d::Identity();
  for (const auto& w : kOmega) {
    const Eigen::Vector3d omega(w[0], w[1], w[2]);
    EXPECT_NEAR(omega.norm() * kDt, kPi / 2, 1e-15);  // each step turns by 90°
    composed = composed * rot(omega.norm() * kDt, omega.normalized());
  }
  EXPECT_LE(maxAbsDiff(composed, Eigen::Matrix3d::Identity()), 1e-15);
}

// Quaternion integration of the samples (converted to deg/s for updateQuaternionGyr) matches
// the Eigen composition after every step, and ends at the identity. Each step rounds at a few
// float eps; 1e-6 covers four steps.
TEST(GyrIntegrationTheory, QuaternionIntegrationMatchesTheComposition) {
  Quaternion q;
  Eigen::Matrix3d composed = Eigen::Matrix3d::Identity();
  for (const auto& w : kOmega) {
    const float gyrDps[3] = {static_cast<float>(w[0] / kRadPerDeg), static_cast<float>(w[1] / kRadPerDeg),
                             static_cast<float>(w[2] / kRadPerDeg)};
    updateQuaternionGyr(q, gyrDps, static_cast<float>(kDt));
    const Eigen::Vector3d omega(w[0], w[1], w[2]);
    composed = composed * rot(omega.norm() * kDt, omega.normalized());
    ASSERT_LE(maxAbsDiff(toMatrix(q), composed), 1e-6);
  }
  EXPECT_LE(maxAbsDiff(toMatrix(q), Eigen::Matrix3d::Identity()), 1e-6);
  EXPECT_NEAR(std::fabs(q.q[0]), 1.0f, 1e-6f);  // q = ±identity
}

// Part (iii): integrating each angle on its own. θ after the four steps is (90°, −90°, 0°), and
// the course's rotation R = Rz(−θz)·Rx(−θx)·Ry(−θy) from it is far from the identity. (The
// course's matrix uses negated angles: it maps world to sensor, the transpose of our
// sensor → world matrices; the comparison is made with that in mind, and it is not the identity
// either way.) The flatland integrator does the per-angle update (forward Euler), applied to
// each axis in turn by putting that axis's rate in the z slot.
TEST(GyrIntegrationTheory, IntegratingTheAnglesSeparatelyDoesNot) {
  float theta[3] = {0.0f, 0.0f, 0.0f};  // θx, θy, θz in degrees
  Quaternion q;
  for (int t = 0; t < 4; ++t) {
    for (int axis = 0; axis < 3; ++axis) {
      const float rateOnZ[3] = {0.0f, 0.0f, static_cast<float>(kOmega[t][axis] / kRadPerDeg)};
      theta[axis] = computeFlatlandRollGyr(theta[axis], rateOnZ, static_cast<float>(kDt));
    }
    const float gyrDps[3] = {static_cast<float>(kOmega[t][0] / kRadPerDeg), static_cast<float>(kOmega[t][1] / kRadPerDeg),
                             static_cast<float>(kOmega[t][2] / kRadPerDeg)};
    updateQuaternionGyr(q, gyrDps, static_cast<float>(kDt));

    const Eigen::Matrix3d naive = rot(-double(theta[2]) * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
                                  rot(-double(theta[0]) * kRadPerDeg, Eigen::Vector3d::UnitX()) *
                                  rot(-double(theta[1]) * kRadPerDeg, Eigen::Vector3d::UnitY());
    const double mismatch = maxAbsDiff(naive, toMatrix(q).transpose());
    if (t < 2) {
      // After one or two steps the angles happen to compose in the order the formula assumes
      // (x first, then z), so the two still agree.
      EXPECT_LE(mismatch, 1e-6) << "step " << t + 1;
    } else {
      // From the third step on they disagree by whole 90° turns.
      EXPECT_GE(mismatch, 0.9) << "step " << t + 1;
    }
  }
  EXPECT_NEAR(theta[0], 90.0f, 1e-4f);
  EXPECT_NEAR(theta[1], -90.0f, 1e-4f);
  EXPECT_NEAR(theta[2], 0.0f, 1e-4f);

  const Eigen::Matrix3d naive = rot(-double(theta[2]) * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
                                rot(-double(theta[0]) * kRadPerDeg, Eigen::Vector3d::UnitX()) *
                                rot(-double(theta[1]) * kRadPerDeg, Eigen::Vector3d::UnitY());
  // Not the identity (the true answer): it still turns the board by a large angle.
  const double angle = Eigen::AngleAxisd(naive).angle() / kRadPerDeg;
  EXPECT_GT(angle, 90.0);
  EXPECT_GE(maxAbsDiff(naive, Eigen::Matrix3d::Identity()), 0.9);
}

// The worked numbers of docs/theory.md, step by step: (i) the rotation of each step (axis and
// angle), (ii) the true orientation after each step, (iii) the integrated angle vectors θ(t) and
// the course's matrices R(t) = Rz(−θz)·Rx(−θx)·Ry(−θy) built from them, entry by entry. Every
// number is a multiple of 90°, so the matrices hold only 0 and ±1.
TEST(GyrIntegrationTheory, WorkedNumbersOfDocsTheory) {
  // (i) axis (unit, sensor frame) and angle per step, degrees.
  const double axis[4][3] = {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}, {0, 0, 1}};
  // (iii) θ(t) = θ(t−1) + Δt·ω(t), degrees (θx pitch, θy yaw, θz roll).
  const double theta[4][3] = {{90, 0, 0}, {90, 0, -90}, {90, -90, -90}, {90, -90, 0}};
  // (iii) R(t) from θ(t), row-major.
  const double naive[4][9] = {{1, 0, 0, 0, 0, 1, 0, -1, 0},
                              {0, 0, -1, 1, 0, 0, 0, -1, 0},
                              {1, 0, 0, 0, 0, 1, 0, -1, 0},
                              {0, 0, 1, -1, 0, 0, 0, -1, 0}};
  // (ii) the true orientation after each step, sensor → world, R1·…·Rt (its transpose is what
  // the course's world → sensor R(t) should have been).
  const double truth[4][9] = {{1, 0, 0, 0, 0, -1, 0, 1, 0},
                              {0, 1, 0, 0, 0, -1, -1, 0, 0},
                              {0, 1, 0, -1, 0, 0, 0, 0, 1},
                              {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  double th[3] = {0, 0, 0};
  Eigen::Matrix3d composed = Eigen::Matrix3d::Identity();
  for (int t = 0; t < 4; ++t) {
    const Eigen::Vector3d omega(kOmega[t][0], kOmega[t][1], kOmega[t][2]);
    EXPECT_NEAR(omega.norm() * kDt / kRadPerDeg, 90.0, 1e-12) << "step " << t + 1;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(omega.normalized()[i], axis[t][i], 1e-15) << "step " << t + 1;
    composed = composed * rot(omega.norm() * kDt, omega.normalized());
    for (int i = 0; i < 3; ++i) {
      th[i] += kDt * kOmega[t][i] / kRadPerDeg;
      EXPECT_NEAR(th[i], theta[t][i], 1e-12) << "θ(" << t + 1 << ")[" << i << "]";
    }
    const Eigen::Matrix3d r = rot(-th[2] * kRadPerDeg, Eigen::Vector3d::UnitZ()) * rot(-th[0] * kRadPerDeg, Eigen::Vector3d::UnitX()) *
                              rot(-th[1] * kRadPerDeg, Eigen::Vector3d::UnitY());
    for (int k = 0; k < 9; ++k) {
      EXPECT_NEAR(r(k / 3, k % 3), naive[t][k], 1e-12) << "R(" << t + 1 << ") entry " << k;
      EXPECT_NEAR(composed(k / 3, k % 3), truth[t][k], 1e-12) << "truth " << t + 1 << " entry " << k;
    }
  }
  // R(4) is a turn of 120° about (−1, 1, −1)/√3, not the identity of (ii).
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> m4 = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(naive[3]);
  const Eigen::AngleAxisd r4{Eigen::Matrix3d(m4)};
  EXPECT_NEAR(r4.angle() / kRadPerDeg, 120.0, 1e-9);
  EXPECT_NEAR(r4.axis().x(), -1.0 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(r4.axis().y(), 1.0 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(r4.axis().z(), -1.0 / std::sqrt(3.0), 1e-9);
}
