// Rotation quaternions for the VRduino: scalar first, q[4] = (w, x, y, z), Hamilton product.
//
// A unit quaternion q describes the orientation of the board: it maps a vector given in sensor
// coordinates to world coordinates, v_world = q · v_sensor · q⁻¹ (see rotate()).
//
// Operations that change the quaternion (setFromAngleAxis, normalize, inverse) change *this and
// return a reference to it, so they chain: Quaternion().setFromAngleAxis(90, 0, 1, 0).inverse().
// Degenerate input (zero, non-finite, huge or tiny) never makes setFromAngleAxis, normalize,
// inverse or rotate give NaN: each says what it does instead. The plain arithmetic (multiply,
// conjugate, dot, toRotationMatrix, toEulerYXZ) passes a NaN component through.
#ifndef VRDUINO_QUATERNION_H
#define VRDUINO_QUATERNION_H

#include "VrduinoScalar.h"

class Quaternion {
 public:
  Scalar q[4];  // w, x, y, z

  // The identity rotation (1, 0, 0, 0).
  Quaternion();
  Quaternion(Scalar w, Scalar x, Scalar y, Scalar z);

  // A rotation by angleDeg degrees about the axis (vx, vy, vz), right-handed.
  // The axis should be unit length; an axis whose squared length is off by more than 1e-4 is
  // normalised here. A zero or non-finite axis, or a non-finite angle, gives the identity.
  Quaternion& setFromAngleAxis(Scalar angleDeg, Scalar vx, Scalar vy, Scalar vz);

  // Euclidean norm sqrt(w² + x² + y² + z²), also for components so large or small that their
  // squares would overflow or underflow a float; inf or NaN when a component is.
  Scalar length() const;

  // A copy of *this (the course's API), so that a changing operation can be applied to the copy:
  // q.clone().inverse() is q⁻¹ and leaves q as it is.
  Quaternion clone() const;

  // Scales *this to unit length (any finite, non-zero quaternion, however large or small).
  // A zero quaternion, or one with a non-finite component, becomes the identity.
  Quaternion& normalize();

  // Sets *this to its multiplicative inverse conj(q) / |q|² (for a unit quaternion, the opposite
  // rotation). A zero quaternion, one with a non-finite component, or one whose inverse is not a
  // finite non-zero float quaternion, becomes the identity.
  Quaternion& inverse();

  // The Hamilton product a · b (first b, then a, when both act as rotations on a vector).
  // Static, so it is callable as Quaternion::multiply(a, b) and as Quaternion().multiply(a, b).
  static Quaternion multiply(const Quaternion& a, const Quaternion& b);

  // r · this · r⁻¹: *this (typically a vector quaternion (0, x, y, z)) rotated by r.
  // *this is left unchanged. r need not be unit length (r⁻¹ is the true inverse). A zero or
  // non-finite r is no rotation: the result is *this.
  Quaternion rotate(const Quaternion& r) const;

  // (w, −x, −y, −z): the inverse of a unit quaternion, without the division.
  Quaternion conjugate() const;

  // w·w' + x·x' + y·y' + z·z'; |dot| = cos(half the angle between two unit rotations).
  Scalar dot(const Quaternion& other) const;

  // The 3×3 rotation matrix of this unit quaternion, row-major: m[3·row + col], v_world = M·v_sensor.
  void toRotationMatrix(Scalar m[9]) const;

  // Euler angles in degrees for the world y-up convention of the course (three.js order 'YXZ':
  // q = Ry(yaw) · Rx(pitch) · Rz(roll)). pitch is in [−90, 90]; at the poles roll is folded into yaw.
  void toEulerYXZ(Scalar& pitchDeg, Scalar& yawDeg, Scalar& rollDeg) const;
};

#endif
