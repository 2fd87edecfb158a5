// What every Quaternion operation does with degenerate input: zero, non-finite, huge or tiny
// values, non-unit axes. Each test name and comment states the behaviour it pins down.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "VrduinoQuaternion.h"

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();
const float kEps = std::numeric_limits<float>::epsilon();

void expectIdentity(const Quaternion& q) {
  EXPECT_EQ(q.q[0], 1.0f);
  EXPECT_EQ(q.q[1], 0.0f);
  EXPECT_EQ(q.q[2], 0.0f);
  EXPECT_EQ(q.q[3], 0.0f);
}

void expectSame(const Quaternion& a, const Quaternion& b) {
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a.q[i], b.q[i]) << "component " << i;
}

bool allFinite(const Quaternion& q) {
  for (float c : q.q)
    if (!std::isfinite(c)) return false;
  return true;
}

}  // namespace

TEST(QuaternionConstruction, DefaultIsIdentityAndFourValueConstructorIsScalarFirst) {
  expectIdentity(Quaternion());
  const Quaternion q(1.5f, 2.5f, 3.5f, 4.5f);
  EXPECT_EQ(q.q[0], 1.5f);
  EXPECT_EQ(q.q[3], 4.5f);
}

// A zero axis has no direction: the result is the identity (no rotation), not NaN.
TEST(QuaternionBadInput, SetFromAngleAxisWithZeroAxisGivesIdentity) {
  Quaternion q(0.1f, 0.2f, 0.3f, 0.4f);
  expectIdentity(q.setFromAngleAxis(30.0f, 0.0f, 0.0f, 0.0f));
  // Also an axis so short that its squared length underflows to (almost) zero.
  expectIdentity(q.setFromAngleAxis(30.0f, 1e-20f, 0.0f, 0.0f));
}

// A non-finite angle or axis component gives the identity.
TEST(QuaternionBadInput, SetFromAngleAxisWithNonFiniteInputGivesIdentity) {
  Quaternion q;
  expectIdentity(q.setFromAngleAxis(kNaN, 0.0f, 1.0f, 0.0f));
  expectIdentity(q.setFromAngleAxis(kInf, 0.0f, 1.0f, 0.0f));
  expectIdentity(q.setFromAngleAxis(45.0f, kNaN, 1.0f, 0.0f));
  expectIdentity(q.setFromAngleAxis(45.0f, 0.0f, -kInf, 0.0f));
  // An axis whose squared length overflows float is treated like a non-finite one.
  expectIdentity(q.setFromAngleAxis(45.0f, 1e30f, 0.0f, 0.0f));
}

// An axis clearly off unit length is normalised: the same rotation as the unit axis.
TEST(QuaternionBadInput, SetFromAngleAxisNormalisesALongOrShortAxis) {
  const Quaternion unit = Quaternion().setFromAngleAxis(70.0f, 0.6f, 0.0f, 0.8f);
  for (float stretch : {0.001f, 0.5f, 3.0f, 1e6f}) {
    const Quaternion q = Quaternion().setFromAngleAxis(70.0f, 0.6f * stretch, 0.0f, 0.8f * stretch);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(q.q[i], unit.q[i], 4.0f * kEps) << "stretch " << stretch;
  }
}

// An axis within 1e-4 of unit squared length is used as given (to save a square root and a
// division on the board): the result is off unit length by at most half that, 5e-5.
TEST(QuaternionBadInput, SetFromAngleAxisUsesANearlyUnitAxisAsGiven) {
  const float s = std::sqrt(1.00009f);  // squared length 1.00009
  const Quaternion q = Quaternion().setFromAngleAxis(180.0f, 0.0f, s, 0.0f);
  EXPECT_NEAR(q.q[2], s, 4.0f * kEps);  // not rescaled to 1
  EXPECT_NEAR(q.length(), 1.0f, 5e-5f);
}

// Huge but finite angles are reduced by sinf/cosf: the result is finite and unit length.
TEST(QuaternionBadInput, SetFromAngleAxisWithHugeAngleStaysUnit) {
  const Quaternion q = Quaternion().setFromAngleAxis(1e30f, 0.0f, 0.0f, 1.0f);
  EXPECT_TRUE(allFinite(q));
  EXPECT_NEAR(q.length(), 1.0f, 4.0f * kEps);
}

TEST(QuaternionBadInput, LengthOfZeroIsZero) { EXPECT_EQ(Quaternion(0, 0, 0, 0).length(), 0.0f); }

// Components whose squares overflow (or underflow) float still give the right length.
TEST(QuaternionBadInput, LengthOfHugeAndTinyQuaternions) {
  EXPECT_NEAR(Quaternion(3e30f, 0.0f, 4e30f, 0.0f).length() / 5e30f, 1.0f, 4.0f * kEps);
  EXPECT_NEAR(Quaternion(0.0f, 3e-30f, 0.0f, 4e-30f).length() / 5e-30f, 1.0f, 4.0f * kEps);
  // A length beyond the float range is +inf.
  EXPECT_EQ(Quaternion(3e38f, 3e38f, 3e38f, 3e38f).length(), kInf);
}

// A non-finite component gives a non-finite length (inf for ±inf, NaN for NaN): length() is a
// measurement and does not hide bad data.
TEST(QuaternionBadInput, LengthOfNonFiniteQuaternion) {
  EXPECT_EQ(Quaternion(1.0f, -kInf, 0.0f, 0.0f).length(), kInf);
  EXPECT_TRUE(std::isnan(Quaternion(1.0f, kNaN, 0.0f, 0.0f).length()));
}

// normalize() of zero or of a non-finite quaternion has no direction to keep: identity.
TEST(QuaternionBadInput, NormalizeOfZeroOrNonFiniteGivesIdentity) {
  Quaternion z(0, 0, 0, 0);
  Quaternion& r = z.normalize();
  EXPECT_EQ(&r, &z);
  expectIdentity(z);
  Quaternion n(kNaN, 0, 0, 0);
  expectIdentity(n.normalize());
  Quaternion i(0, kInf, 0, 0);
  expectIdentity(i.normalize());
}

// Finite quaternions of any size normalise properly, even when |q|² overflows or underflows.
TEST(QuaternionBadInput, NormalizeOfHugeAndTinyQuaternions) {
  for (float scale : {1e-36f, 1e-25f, 1e25f, 3e38f}) {
    Quaternion q(0.0f, 0.6f * scale, 0.0f, -0.8f * scale);
    q.normalize();
    EXPECT_NEAR(q.q[1], 0.6f, 4.0f * kEps) << "scale " << scale;
    EXPECT_NEAR(q.q[3], -0.8f, 4.0f * kEps) << "scale " << scale;
    EXPECT_NEAR(q.length(), 1.0f, 4.0f * kEps) << "scale " << scale;
  }
  // Subnormal components carry few significant bits, so only the (rounded) direction given is
  // kept, but the result is still unit length.
  Quaternion sub(1e-40f, 0.0f, -1e-40f, 0.0f);
  sub.normalize();
  EXPECT_NEAR(sub.q[0], std::sqrt(0.5f), 4.0f * kEps);
  EXPECT_NEAR(sub.q[2], -std::sqrt(0.5f), 4.0f * kEps);
}

// inverse() of zero or non-finite: identity (there is no inverse; identity keeps later math
// finite). Huge and tiny quaternions are inverted properly as long as the inverse is a finite
// non-zero float; when it would overflow (|q| below about 3e-39) the result is the identity.
TEST(QuaternionBadInput, InverseOfDegenerateQuaternions) {
  Quaternion z(0, 0, 0, 0);
  Quaternion& r = z.inverse();
  EXPECT_EQ(&r, &z);
  expectIdentity(z);
  Quaternion n(1.0f, kNaN, 0, 0);
  expectIdentity(n.inverse());
  Quaternion i(kInf, 0, 0, 0);
  expectIdentity(i.inverse());

  Quaternion big(0.0f, 3e20f, 4e20f, 0.0f);  // |q| = 5e20, |q|² overflows
  big.inverse();
  EXPECT_NEAR(big.q[1] / -1.2e-21f, 1.0f, 8.0f * kEps);  // −3e20 / (5e20)²
  EXPECT_NEAR(big.q[2] / -1.6e-21f, 1.0f, 8.0f * kEps);
  Quaternion bigZ(0.0f, 0.0f, 0.0f, 5e20f);  // z on the same path (scripts/mutate: q[3] /= survived)
  bigZ.inverse();
  EXPECT_NEAR(bigZ.q[3] / -2e-21f, 1.0f, 8.0f * kEps);  // −5e20 / (5e20)²

  Quaternion small(2e-20f, 0.0f, 0.0f, 0.0f);  // |q|² underflows; inverse 5e19
  small.inverse();
  EXPECT_NEAR(small.q[0] / 5e19f, 1.0f, 8.0f * kEps);

  Quaternion subnormal(1e-40f, 0.0f, 0.0f, 0.0f);  // 1e40 is not a float
  expectIdentity(subnormal.inverse());
}

// multiply() is plain arithmetic: it does not hide bad input. A NaN factor gives a NaN product
// (the update functions in OrientationMath check their input before multiplying).
TEST(QuaternionBadInput, MultiplyPropagatesNaN) {
  const Quaternion p = Quaternion::multiply(Quaternion(kNaN, 0, 0, 0), Quaternion());
  EXPECT_TRUE(std::isnan(p.q[0]));
  // A zero factor gives zero.
  const Quaternion zero = Quaternion::multiply(Quaternion(0, 0, 0, 0), Quaternion(1, 2, 3, 4));
  for (float c : zero.q) EXPECT_EQ(c, 0.0f);
}

// A zero or non-finite r is no rotation: rotate() returns *this unchanged.
TEST(QuaternionBadInput, RotateByZeroOrNonFiniteIsNoRotation) {
  const Quaternion v(0.0f, 1.0f, 2.0f, 3.0f);
  expectSame(v.rotate(Quaternion(0, 0, 0, 0)), v);
  expectSame(v.rotate(Quaternion(kNaN, 0, 0, 0)), v);
  expectSame(v.rotate(Quaternion(0, kInf, 0, 0)), v);
}

// A huge or tiny (but finite) r is the same rotation as r/|r|.
TEST(QuaternionBadInput, RotateByHugeOrTinyQuaternionIsTheSameRotation) {
  const Quaternion v(0.0f, 1.0f, 0.0f, 0.0f);
  const float h = std::sqrt(0.5f);
  for (float scale : {1e-30f, 1e30f}) {
    const Quaternion out = v.rotate(Quaternion(h * scale, 0.0f, 0.0f, h * scale));  // 90° about z
    EXPECT_NEAR(out.q[1], 0.0f, 8.0f * kEps) << "scale " << scale;
    EXPECT_NEAR(out.q[2], 1.0f, 8.0f * kEps) << "scale " << scale;
  }
}

// rotate() also works on a quaternion with a non-zero scalar part: the scalar part is kept
// (r·(w, v)·r⁻¹ = (w, R·v)), the vector part rotated.
TEST(QuaternionBadInput, RotateKeepsTheScalarPart) {
  const Quaternion r = Quaternion().setFromAngleAxis(90.0f, 0.0f, 0.0f, 1.0f);
  const Quaternion out = Quaternion(2.0f, 1.0f, 0.0f, 0.0f).rotate(r);
  EXPECT_NEAR(out.q[0], 2.0f, 8.0f * kEps);
  EXPECT_NEAR(out.q[2], 1.0f, 8.0f * kEps);
}

// toRotationMatrix assumes a unit quaternion; for q = s·u (u unit) it gives the matrix of a
// rotation only when s = 1. Stated, with a check: a scaled quaternion is NOT orthonormal, so
// callers normalise first (every quaternion the trackers hold is normalised).
TEST(QuaternionBadInput, ToRotationMatrixNeedsAUnitQuaternion) {
  float m[9];
  Quaternion(2.0f, 0.0f, 0.0f, 0.0f).toRotationMatrix(m);  // the identity rotation, scaled by 2
  EXPECT_EQ(m[0], 1.0f);  // 1 − 2(y² + z²) ignores w: still 1
  Quaternion(0.0f, 2.0f, 0.0f, 0.0f).toRotationMatrix(m);  // 180° about x, scaled by 2
  EXPECT_EQ(m[0], 1.0f);
  EXPECT_EQ(m[4], -7.0f);  // 1 − 2·4 instead of −1
}

// At and beyond the poles the Euler angles stay finite and in range, for a slightly non-unit
// quaternion too (the sine of the pitch is clamped to [−1, 1] before asin).
TEST(QuaternionBadInput, ToEulerYXZClampsThePitchSine) {
  const float h = std::sqrt(0.5f) * 1.0001f;  // 90° about x, 1e-4 too long
  // Not 0 before the call: the pole branch must write roll 0 itself (scripts/mutate found that
  // deleting its `rollDeg = 0.0f;` went unnoticed while roll started at 0 here).
  float pitch = 12.0f, yaw = 34.0f, roll = 56.0f;
  Quaternion(h, h, 0.0f, 0.0f).toEulerYXZ(pitch, yaw, roll);
  EXPECT_TRUE(std::isfinite(pitch) && std::isfinite(yaw) && std::isfinite(roll));
  EXPECT_EQ(pitch, 90.0f);
  EXPECT_EQ(roll, 0.0f);
}

// conjugate, dot, toRotationMatrix and toEulerYXZ are plain arithmetic on the components: a NaN
// component comes out as NaN (they do not invent a value; the trackers never hold such a q).
TEST(QuaternionBadInput, PlainArithmeticPassesNaNThrough) {
  const Quaternion bad(1.0f, kNaN, 0.0f, 0.0f);
  EXPECT_TRUE(std::isnan(bad.conjugate().q[1]));
  EXPECT_TRUE(std::isnan(bad.dot(Quaternion())));  // NaN·0 is NaN in IEEE arithmetic
  float m[9];
  bad.toRotationMatrix(m);
  EXPECT_TRUE(std::isnan(m[4]));
  float pitch = 0.0f, yaw = 0.0f, roll = 0.0f;
  bad.toEulerYXZ(pitch, yaw, roll);
  EXPECT_TRUE(std::isnan(pitch) || std::isnan(yaw) || std::isnan(roll));
}
