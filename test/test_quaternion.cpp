// Quaternion against two independent reference libraries, on thousands of seeded random inputs,
// plus the course's reference values and its first theory question.
//
// References: Eigen (double precision: practically exact next to float) and GLM (float, like
// ours: its own rounding is part of the difference, so GLM tolerances are twice Eigen's).
// Every input is generated in double, rounded to float once, and that SAME float value is given
// to our code and to both references; the tolerances below therefore only have to cover the
// rounding inside the operation, and each is derived from the float epsilon
// eps = 2⁻²³ ≈ 1.19e-7 (the spacing of floats just above 1; one rounding errs by at most eps/2
// relative).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/quaternion.hpp>

#include "VrduinoQuaternion.h"
#include "VrduinoQuaternionMath.h"
#include "support/SeededRandom.h"

namespace {

const double kEps = std::numeric_limits<float>::epsilon();
const int kCases = 5000;
const std::uint32_t kSeed = 20261213u;
const double kPiD = 3.14159265358979323846;

struct Sample {
  Quaternion ours;
  Eigen::Quaterniond eigen;  // the same float values, widened
  glm::quat glmq;
};

Sample fromFloats(float w, float x, float y, float z) {
  return Sample{Quaternion(w, x, y, z), Eigen::Quaterniond(w, x, y, z), glm::quat(w, x, y, z)};
}

// A random unit rotation quaternion (rounded to float, so only unit to within eps).
Sample randomUnit(SeededRandom& rng) {
  double q[4];
  rng.unitQuaternion4(q);
  return fromFloats(static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(q[2]),
                    static_cast<float>(q[3]));
}

// A random quaternion of length between about 0.01 and 100 (direction uniform, log-uniform length).
Sample randomGeneral(SeededRandom& rng) {
  double q[4];
  rng.unitQuaternion4(q);
  const double len = std::pow(10.0, rng.uniform(-2.0, 2.0));
  return fromFloats(static_cast<float>(q[0] * len), static_cast<float>(q[1] * len),
                    static_cast<float>(q[2] * len), static_cast<float>(q[3] * len));
}

double lengthOf(const Eigen::Quaterniond& q) { return q.norm(); }

// Largest component difference between ours and a reference given as (w, x, y, z).
double maxDiff(const Quaternion& a, double w, double x, double y, double z) {
  return std::fmax(std::fmax(std::fabs(double(a.q[0]) - w), std::fabs(double(a.q[1]) - x)),
                   std::fmax(std::fabs(double(a.q[2]) - y), std::fabs(double(a.q[3]) - z)));
}
double maxDiff(const Quaternion& a, const Eigen::Quaterniond& e) { return maxDiff(a, e.w(), e.x(), e.y(), e.z()); }
double maxDiff(const Quaternion& a, const glm::quat& g) { return maxDiff(a, g.w, g.x, g.y, g.z); }

}  // namespace

// GLM 0.9.9 changed its quaternion constructor to (w, x, y, z) while storing (x, y, z, w) unless
// GLM_FORCE_QUAT_DATA_WXYZ is defined; Eigen's constructor is (w, x, y, z) and its storage
// x, y, z, w. The tests read both only through the named members, never by index; this pins the
// constructor order of the installed versions, and that both compose like the Hamilton product
// (a 90° turn about z takes x to y).
TEST(QuaternionReferenceConventions, ConstructorOrderAndProductMatchOurs) {
  const glm::quat g(1.0f, 2.0f, 3.0f, 4.0f);
  EXPECT_EQ(g.w, 1.0f);
  EXPECT_EQ(g.x, 2.0f);
  EXPECT_EQ(g.z, 4.0f);
  const Eigen::Quaterniond e(1.0, 2.0, 3.0, 4.0);
  EXPECT_EQ(e.w(), 1.0);
  EXPECT_EQ(e.x(), 2.0);
  EXPECT_EQ(e.z(), 4.0);

  const glm::vec3 gy = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1)) * glm::vec3(1, 0, 0);
  EXPECT_NEAR(gy.y, 1.0f, 1e-6f);
  const Eigen::Vector3d ey = Eigen::AngleAxisd(kPiD / 2, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(ey.y(), 1.0, 1e-12);
  const Quaternion oy = Quaternion(0, 1, 0, 0).rotate(Quaternion().setFromAngleAxis(90.0f, 0, 0, 1));
  EXPECT_NEAR(oy.q[2], 1.0f, 1e-6f);
}

// q = (cos(θ/2), sin(θ/2)·v). Our angle goes through float degrees→radians (one product with a
// rounded constant, one halving: relative error ≤ 2 eps, so ≤ 2 eps·|θ/2| absolute), then
// sinf/cosf (≤ 1 ulp each) and a product with an axis component ≤ 1 (eps/2). Bound:
// (2·|θ/2| + 2) eps; the tolerance below is 4 eps·(1 + |θ/2|) for Eigen and twice that for GLM,
// whose float path (glm::radians, then sin/cos) rounds as much as ours.
TEST(QuaternionAgainstReferences, SetFromAngleAxis) {
  SeededRandom rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    double v[3];
    rng.unitVector3(v);
    const float vx = static_cast<float>(v[0]), vy = static_cast<float>(v[1]), vz = static_cast<float>(v[2]);
    const float angleDeg = static_cast<float>(rng.uniform(-360.0, 360.0));
    Quaternion q;
    q.setFromAngleAxis(angleDeg, vx, vy, vz);

    const double half = 0.5 * static_cast<double>(angleDeg) * kPiD / 180.0;
    const double tol = 4.0 * kEps * (1.0 + std::fabs(half));
    // The float axis is unit only to within eps, and setFromAngleAxis normalises only axes off by
    // more than 1e-4, so Eigen is given the same, not re-normalised, axis (AngleAxis does not
    // normalise either).
    const Eigen::Quaterniond e(Eigen::AngleAxisd(2.0 * half, Eigen::Vector3d(vx, vy, vz)));
    ASSERT_LE(maxDiff(q, e), tol) << "case " << i << " angle " << angleDeg;
    const glm::quat g = glm::angleAxis(glm::radians(angleDeg), glm::vec3(vx, vy, vz));
    ASSERT_LE(maxDiff(q, g), 2.0 * tol) << "case " << i << " angle " << angleDeg;
  }
}

// A sum of four non-negative squares: each square and each addition rounds once (relative
// ≤ eps/2 each, 7 roundings → ≤ 3.5 eps), the square root halves that and adds eps/2 → ≤ 2.25
// eps relative. Tolerance 3 eps·|q| (Eigen), 6 eps·|q| (GLM).
TEST(QuaternionAgainstReferences, Length) {
  SeededRandom rng(kSeed + 1);
  for (int i = 0; i < kCases; ++i) {
    const Sample s = randomGeneral(rng);
    const double ref = lengthOf(s.eigen);
    ASSERT_NEAR(s.ours.length(), ref, 3.0 * kEps * ref) << "case " << i;
    ASSERT_NEAR(s.ours.length(), glm::length(s.glmq), 6.0 * kEps * ref) << "case " << i;
  }
}

// Each component of the unit result: the length as above (≤ 2.25 eps), a reciprocal and a
// product (eps/2 each) → ≤ 3.25 eps on components ≤ 1. Tolerance 4 eps (Eigen), 8 eps (GLM).
// normalize() changes *this and returns it.
TEST(QuaternionAgainstReferences, Normalize) {
  SeededRandom rng(kSeed + 2);
  for (int i = 0; i < kCases; ++i) {
    Sample s = randomGeneral(rng);
    Quaternion& r = s.ours.normalize();
    ASSERT_EQ(&r, &s.ours);
    ASSERT_LE(maxDiff(s.ours, s.eigen.normalized()), 4.0 * kEps) << "case " << i;
    ASSERT_LE(maxDiff(s.ours, glm::normalize(s.glmq)), 8.0 * kEps) << "case " << i;
  }
}

// conj(q)/|q|²: the squared length (≤ 3.5 eps), a reciprocal and a product (eps/2 each) →
// ≤ 4.5 eps relative to |q⁻¹| = 1/|q|. Tolerance 5 eps/|q| (Eigen), 10 eps/|q| (GLM).
// Eigen's inverse() is also conj/|q|² (not just the conjugate), so non-unit inputs compare.
TEST(QuaternionAgainstReferences, Inverse) {
  SeededRandom rng(kSeed + 3);
  for (int i = 0; i < kCases; ++i) {
    Sample s = randomGeneral(rng);
    const double scale = 1.0 / lengthOf(s.eigen);
    Quaternion& r = s.ours.inverse();
    ASSERT_EQ(&r, &s.ours);
    ASSERT_LE(maxDiff(s.ours, s.eigen.inverse()), 5.0 * kEps * scale) << "case " << i;
    ASSERT_LE(maxDiff(s.ours, glm::inverse(s.glmq)), 10.0 * kEps * scale) << "case " << i;
  }
}

// Each component of a·b is a signed sum of four products a_i·b_j. Each product and each of the
// three additions rounds once; the error is ≤ 2 eps·Σ|a_i b_j| ≤ 2 eps·|a||b| (Cauchy–Schwarz on
// the four terms). Tolerance 2 eps·|a||b| (Eigen), 4 eps·|a||b| (GLM). Also checks that the
// static product is callable on an instance, as the course's code does.
TEST(QuaternionAgainstReferences, Multiply) {
  SeededRandom rng(kSeed + 4);
  for (int i = 0; i < kCases; ++i) {
    const Sample a = randomGeneral(rng);
    const Sample b = randomGeneral(rng);
    const Quaternion p = Quaternion().multiply(a.ours, b.ours);
    const double scale = lengthOf(a.eigen) * lengthOf(b.eigen);
    ASSERT_LE(maxDiff(p, a.eigen * b.eigen), 2.0 * kEps * scale) << "case " << i;
    ASSERT_LE(maxDiff(p, a.glmq * b.glmq), 4.0 * kEps * scale) << "case " << i;
  }
}

// The small steps of VrduinoQuaternionMath.h are Hamilton products with a quaternion of a special
// form, written out: each against Eigen's product of the same floats. A component is a sum of four
// products (three for the special forms), each rounded (eps/2 of |q|·|factor| at most) and the sum
// rounded three times: within 4 eps·|q|·|factor| (|factor| = the special quaternion's length).
TEST(QuaternionMathAgainstReferences, IncrementsAreTheHamiltonProducts) {
  SeededRandom rng(kSeed + 20);
  for (int i = 0; i < kCases; ++i) {
    const Sample a = randomUnit(rng);
    const float v[3] = {static_cast<float>(rng.uniform(-0.1, 0.1)), static_cast<float>(rng.uniform(-0.1, 0.1)),
                        static_cast<float>(rng.uniform(-0.1, 0.1))};
    const Eigen::Quaterniond body(1.0, v[0], v[1], v[2]);
    Quaternion post = a.ours;
    vrmath::postMultiplyIncrement(post, v);
    ASSERT_LE(maxDiff(post, a.eigen * body), 4.0 * kEps * body.norm()) << "case " << i;

    const Eigen::Quaterniond horizontal(1.0, v[0], 0.0, v[2]);
    Quaternion pre = a.ours;
    vrmath::preMultiplyHorizontal(pre, v[0], v[2]);
    ASSERT_LE(maxDiff(pre, horizontal * a.eigen), 4.0 * kEps * horizontal.norm()) << "case " << i;

    const double half = rng.uniform(-kPiD / 2.0, kPiD / 2.0);
    const float c = static_cast<float>(std::cos(half)), sn = static_cast<float>(std::sin(half));
    const Eigen::Quaterniond vertical(c, 0.0, sn, 0.0);
    Quaternion turned = a.ours;
    vrmath::preMultiplyVertical(turned, c, sn);
    ASSERT_LE(maxDiff(turned, vertical * a.eigen), 4.0 * kEps * vertical.norm()) << "case " << i;
  }
}

// levelFromGravity(acc) is the shortest rotation taking acc's direction to the world's +y: it
// takes acc to +y (within 16 eps: the half-angle quaternion's few roundings, doubled by the
// rotation, and Eigen's own), and its axis is horizontal (y component exactly 0, w ≥ 0: less than a
// half turn). Readings from every direction, straight down and close to it included.
TEST(QuaternionMathAgainstReferences, LevelFromGravityTakesTheReadingToUp) {
  SeededRandom rng(kSeed + 21);
  for (int i = 0; i < kCases + 2; ++i) {
    double d[3];
    rng.unitVector3(d);
    if (i == kCases) d[0] = 1e-4, d[1] = -1.0, d[2] = 0.0;  // nearly straight down
    if (i == kCases + 1) d[0] = 0.0, d[1] = 0.0, d[2] = -1.0;
    const double g = rng.uniform(0.5, 20.0);
    const float acc[3] = {static_cast<float>(g * d[0]), static_cast<float>(g * d[1]), static_cast<float>(g * d[2])};
    const Quaternion q = vrmath::levelFromGravity(acc);
    EXPECT_EQ(q.q[2], 0.0f) << "case " << i;
    EXPECT_GE(q.q[0], 0.0f) << "case " << i;
    const Eigen::Vector3d a(acc[0], acc[1], acc[2]);
    const Eigen::Vector3d up = Eigen::Quaterniond(q.q[0], q.q[1], q.q[2], q.q[3]).normalized() * a.normalized();
    ASSERT_LE((up - Eigen::Vector3d(0.0, 1.0, 0.0)).norm(), 16.0 * kEps) << "case " << i;
  }
  // Straight down has no shortest rotation: half a turn about x.
  const float down[3] = {0.0f, -9.81f, 0.0f};
  const Quaternion flip = vrmath::levelFromGravity(down);
  EXPECT_EQ(maxDiff(flip, 0.0, 1.0, 0.0, 0.0), 0.0);
}

// r·(0, v)·r⁻¹ for a unit r is two products and an inverse: about 3 × 2 eps·|v| plus the inverse
// (≤ 4.5 eps, times |v|) → ≤ 11 eps·|v|; tolerance 12 eps·|v| against Eigen's r·v and 24 eps·|v|
// against glm::rotate(r, v). The result's w stays ≈ 0 (same bound) and *this is unchanged.
TEST(QuaternionAgainstReferences, RotateVectorByUnitQuaternion) {
  SeededRandom rng(kSeed + 5);
  for (int i = 0; i < kCases; ++i) {
    const Sample r = randomUnit(rng);
    double d[3];
    rng.unitVector3(d);
    const double len = rng.uniform(0.0, 20.0);
    const float vx = static_cast<float>(d[0] * len), vy = static_cast<float>(d[1] * len),
                vz = static_cast<float>(d[2] * len);
    const Quaternion v(0.0f, vx, vy, vz);
    const Quaternion out = v.rotate(r.ours);
    ASSERT_EQ(v.q[1], vx);
    ASSERT_EQ(v.q[2], vy);
    ASSERT_EQ(v.q[3], vz);

    const double tol = 12.0 * kEps * std::fmax(len, 1e-3);
    // Eigen's q·v uses the rotation of q/|q|, like our true inverse does.
    const Eigen::Vector3d e = r.eigen.normalized() * Eigen::Vector3d(vx, vy, vz);
    ASSERT_LE(maxDiff(out, 0.0, e.x(), e.y(), e.z()), tol) << "case " << i;
    const glm::vec3 g = glm::rotate(r.glmq, glm::vec3(vx, vy, vz));
    ASSERT_LE(maxDiff(out, 0.0, g.x, g.y, g.z), 2.0 * tol) << "case " << i;
  }
}

// rotate() uses the true inverse, so a rotation quaternion of any length rotates like its unit
// version: r·v·r⁻¹ = (r/|r|)·v·(r/|r|)⁻¹. Same bound as above plus the extra scale rounding.
TEST(QuaternionAgainstReferences, RotateByNonUnitQuaternionIsTheSameRotation) {
  SeededRandom rng(kSeed + 6);
  for (int i = 0; i < kCases; ++i) {
    const Sample r = randomGeneral(rng);
    double d[3];
    rng.unitVector3(d);
    const Quaternion v(0.0f, static_cast<float>(d[0]), static_cast<float>(d[1]), static_cast<float>(d[2]));
    const Quaternion out = v.rotate(r.ours);
    const Eigen::Vector3d e = r.eigen.normalized() * Eigen::Vector3d(v.q[1], v.q[2], v.q[3]);
    ASSERT_LE(maxDiff(out, 0.0, e.x(), e.y(), e.z()), 16.0 * kEps) << "case " << i;
  }
}

// Negation is exact: conjugate() must equal both references bit for bit, and leave *this alone.
TEST(QuaternionAgainstReferences, ConjugateIsExact) {
  SeededRandom rng(kSeed + 7);
  for (int i = 0; i < kCases; ++i) {
    const Sample s = randomGeneral(rng);
    const Quaternion c = s.ours.conjugate();
    const Eigen::Quaterniond e = s.eigen.conjugate();
    const glm::quat g = glm::conjugate(s.glmq);
    ASSERT_EQ(maxDiff(c, e), 0.0) << "case " << i;
    ASSERT_EQ(maxDiff(c, g), 0.0) << "case " << i;
    ASSERT_EQ(maxDiff(s.ours, s.eigen), 0.0) << "case " << i;
  }
}

// Four products and three additions: error ≤ 2 eps·Σ|a_i b_i| ≤ 2 eps·|a||b|.
TEST(QuaternionAgainstReferences, Dot) {
  SeededRandom rng(kSeed + 8);
  for (int i = 0; i < kCases; ++i) {
    const Sample a = randomGeneral(rng);
    const Sample b = randomGeneral(rng);
    const double scale = lengthOf(a.eigen) * lengthOf(b.eigen);
    ASSERT_NEAR(a.ours.dot(b.ours), a.eigen.dot(b.eigen), 2.0 * kEps * scale) << "case " << i;
    ASSERT_NEAR(a.ours.dot(b.ours), glm::dot(a.glmq, b.glmq), 4.0 * kEps * scale) << "case " << i;
  }
}

// Entries are 1 − 2(y² + z²) or 2(xy ± wz): ≤ 3 roundings on terms ≤ 2 → ≤ 4 eps absolute, plus
// the input's own deviation from unit length (≤ 2 eps, which the matrix formula for unit
// quaternions turns into ≤ 4 eps on the diagonal). Tolerance 8 eps (Eigen), 16 eps (GLM).
// Also M·v = rotate(v): the matrix and the quaternion describe the same map sensor → world.
TEST(QuaternionAgainstReferences, ToRotationMatrixRowMajor) {
  SeededRandom rng(kSeed + 9);
  for (int i = 0; i < kCases; ++i) {
    const Sample s = randomUnit(rng);
    float m[9];
    s.ours.toRotationMatrix(m);
    const Eigen::Matrix3d e = s.eigen.toRotationMatrix();
    const glm::mat3 g = glm::mat3_cast(s.glmq);  // column-major: g[col][row]
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) {
        ASSERT_NEAR(m[3 * row + col], e(row, col), 8.0 * kEps) << "case " << i << " entry " << row << col;
        ASSERT_NEAR(m[3 * row + col], g[col][row], 16.0 * kEps) << "case " << i << " entry " << row << col;
      }
    }
    const Quaternion v = Quaternion(0.0f, 0.3f, -0.5f, 0.8f).rotate(s.ours);
    for (int row = 0; row < 3; ++row) {
      const float mv = m[3 * row] * 0.3f - m[3 * row + 1] * 0.5f + m[3 * row + 2] * 0.8f;
      ASSERT_NEAR(mv, v.q[row + 1], 16.0 * kEps) << "case " << i;
    }
  }
}

// toEulerYXZ against GLM's extractEulerAngleYXZ (the same Ry·Rx·Rz order, in radians), and by
// rebuilding Ry(yaw)·Rx(pitch)·Rz(roll) with Eigen in double and comparing it with the rotation.
// An angle recovered by atan2 from two matrix entries of size ≈ cos(pitch) carries their
// absolute error (≤ 8 eps) divided by cos(pitch); the tolerance is 16 eps/cos(pitch) radians,
// and these random rotations keep |pitch| ≤ 85° (cos ≥ 0.087). The poles have their own test.
TEST(QuaternionAgainstReferences, ToEulerYXZ) {
  SeededRandom rng(kSeed + 10);
  int checked = 0;
  while (checked < kCases) {
    const Sample s = randomUnit(rng);
    const Eigen::Matrix3d e = s.eigen.toRotationMatrix();
    const double cosPitch = std::sqrt(e(0, 1) * e(0, 1) + e(1, 1) * e(1, 1));
    if (cosPitch < std::cos(85.0 * kPiD / 180.0)) continue;
    ++checked;
    float pitch, yaw, roll;
    s.ours.toEulerYXZ(pitch, yaw, roll);
    ASSERT_GE(pitch, -90.0f);
    ASSERT_LE(pitch, 90.0f);
    ASSERT_GE(yaw, -180.0f);
    ASSERT_LE(yaw, 180.0f);
    ASSERT_GE(roll, -180.0f);
    ASSERT_LE(roll, 180.0f);

    const double tolRad = 16.0 * kEps / cosPitch;
    float gy, gp, gr;
    glm::extractEulerAngleYXZ(glm::mat4(glm::mat3_cast(s.glmq)), gy, gp, gr);
    auto angleDiff = [](double aDeg, double bRad) {
      double d = std::remainder(aDeg * kPiD / 180.0 - bRad, 2.0 * kPiD);
      return std::fabs(d);
    };
    ASSERT_LE(angleDiff(pitch, gp), 2.0 * tolRad) << "case " << checked;
    ASSERT_LE(angleDiff(yaw, gy), 2.0 * tolRad) << "case " << checked;
    ASSERT_LE(angleDiff(roll, gr), 2.0 * tolRad) << "case " << checked;

    const double k = kPiD / 180.0;
    const Eigen::Matrix3d rebuilt = (Eigen::AngleAxisd(double(yaw) * k, Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(double(pitch) * k, Eigen::Vector3d::UnitX()) *
                                     Eigen::AngleAxisd(double(roll) * k, Eigen::Vector3d::UnitZ()))
                                        .toRotationMatrix();
    ASSERT_LE((rebuilt - e).cwiseAbs().maxCoeff(), 3.0 * tolRad) << "case " << checked;
  }
}

// At pitch = ±90° yaw and roll turn about the same world axis; toEulerYXZ reports roll 0 and
// folds the roll into yaw. The rotation it describes must still be the right one. Near the pole
// float rounding of the matrix entry −sin(pitch) decides the branch, and the branch's
// approximation (cos(pitch) treated as 0 for |sin(pitch)| ≥ 1 − 1.2e-7, i.e. cos ≤ 5e-4) bounds
// the rebuilt matrix's error by about 1e-3.
TEST(QuaternionAgainstReferences, ToEulerYXZAtThePoles) {
  SeededRandom rng(kSeed + 11);
  const double k = kPiD / 180.0;
  for (int i = 0; i < 500; ++i) {
    const double yawIn = rng.uniform(-180.0, 180.0), rollIn = rng.uniform(-180.0, 180.0);
    const double pitchIn = (i % 2 == 0) ? 90.0 : -90.0;
    const Eigen::Quaterniond e = Eigen::AngleAxisd(yawIn * k, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(pitchIn * k, Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(rollIn * k, Eigen::Vector3d::UnitZ());
    const Quaternion q(static_cast<float>(e.w()), static_cast<float>(e.x()), static_cast<float>(e.y()),
                       static_cast<float>(e.z()));
    float pitch, yaw, roll;
    q.toEulerYXZ(pitch, yaw, roll);
    ASSERT_NEAR(pitch, pitchIn, 0.1) << "case " << i;
    const Eigen::Matrix3d rebuilt = (Eigen::AngleAxisd(double(yaw) * k, Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(double(pitch) * k, Eigen::Vector3d::UnitX()) *
                                     Eigen::AngleAxisd(double(roll) * k, Eigen::Vector3d::UnitZ()))
                                        .toRotationMatrix();
    ASSERT_LE((rebuilt - e.toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-3) << "case " << i;
  }
}

// The examples of the course's TestOrientation.cpp (handout values, 6 significant digits: the
// tolerance is half a unit of the last printed digit).
TEST(QuaternionCourseValues, LengthOfTheHandoutExample) {
  EXPECT_NEAR(Quaternion(2.3f, 1.2f, 2.1f, 3.0f).length(), 4.487761f, 5e-7f);
}

TEST(QuaternionCourseValues, InverseOfTheHandoutExample) {
  Quaternion q(3.2f, 3.3f, 5.2f, 0.1f);
  q.inverse();
  EXPECT_NEAR(q.q[0], 0.066418f, 5e-7f);
  EXPECT_NEAR(q.q[1], -0.068493f, 5e-7f);
  EXPECT_NEAR(q.q[2], -0.107929f, 5e-7f);
  EXPECT_NEAR(q.q[3], -0.002076f, 5e-7f);
}

TEST(QuaternionCourseValues, SetFromAngleAxisOfTheHandoutExample) {
  const float inv = 1.0f / std::sqrt(14.0f);
  Quaternion q;
  Quaternion& r = q.setFromAngleAxis(2.0f, 1.0f * inv, 2.0f * inv, 3.0f * inv);
  EXPECT_EQ(&r, &q);
  EXPECT_NEAR(q.q[0], 0.999848f, 5e-7f);
  EXPECT_NEAR(q.q[1], 0.004664f, 5e-7f);
  EXPECT_NEAR(q.q[2], 0.009329f, 5e-7f);
  EXPECT_NEAR(q.q[3], 0.013993f, 5e-7f);
}

// Theory question 1.1: |q|² = cos²(θ/2) + sin²(θ/2)·|v|² = 1 for a unit axis, whatever θ. In float
// the components carry ≤ 1 ulp each, so |q| is 1 within 3 eps. Angles include many turns and
// the axis may also be given unnormalised (setFromAngleAxis then normalises it).
TEST(QuaternionTheory, AnyAxisAndAngleGiveAUnitQuaternion) {
  SeededRandom rng(kSeed + 12);
  for (int i = 0; i < kCases; ++i) {
    double v[3];
    rng.unitVector3(v);
    const double stretch = (i % 2 == 0) ? 1.0 : rng.uniform(0.01, 100.0);
    const float angle = static_cast<float>(rng.uniform(-3600.0, 3600.0));
    const Quaternion q = Quaternion().setFromAngleAxis(angle, static_cast<float>(v[0] * stretch),
                                                       static_cast<float>(v[1] * stretch),
                                                       static_cast<float>(v[2] * stretch));
    ASSERT_NEAR(q.length(), 1.0f, 3.0 * kEps) << "case " << i << " angle " << angle;
  }
}

// Composition: rotating by a·b is rotating by b, then by a (checked on random rotations).
TEST(QuaternionTheory, ProductRotatesByTheRightFactorFirst) {
  SeededRandom rng(kSeed + 13);
  for (int i = 0; i < 1000; ++i) {
    const Sample a = randomUnit(rng), b = randomUnit(rng);
    const Quaternion v(0.0f, 1.0f, -2.0f, 0.5f);
    const Quaternion once = v.rotate(Quaternion::multiply(a.ours, b.ours));
    const Quaternion twice = v.rotate(b.ours).rotate(a.ours);
    ASSERT_LE(maxDiff(once, twice.q[0], twice.q[1], twice.q[2], twice.q[3]), 64.0 * kEps) << "case " << i;
  }
}

// clone() (the course's API): an equal, independent copy, so a changing operation on the clone
// leaves the original alone — q.clone().inverse() is q⁻¹ while q stays q.
TEST(QuaternionApi, CloneIsAnIndependentCopy) {
  const Quaternion q = Quaternion().setFromAngleAxis(90.0f, 0.0f, 1.0f, 0.0f);
  Quaternion c = q.clone();
  for (int k = 0; k < 4; ++k) EXPECT_EQ(c.q[k], q.q[k]) << k;
  c.inverse();
  EXPECT_NEAR(c.q[0], q.q[0], 1e-7f);
  EXPECT_NEAR(c.q[2], -q.q[2], 1e-7f);
  EXPECT_NEAR(q.q[2], std::sqrt(0.5f), 1e-7f) << "the original is unchanged";
  const Quaternion big(2.0f, 0.0f, 0.0f, 0.0f);
  EXPECT_EQ(big.clone().normalize().q[0], 1.0f);
  EXPECT_EQ(big.q[0], 2.0f);
  // Copies NaN components as they are (no normalisation or checks).
  const Quaternion bad(std::numeric_limits<float>::quiet_NaN(), 1.0f, 0.0f, 0.0f);
  EXPECT_TRUE(std::isnan(bad.clone().q[0]));
}
