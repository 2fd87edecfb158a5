// Madgwick's IMU orientation filter (gyro + accelerometer, no magnetometer), written from the
// update equations published in S. Madgwick, "An efficient orientation filter for inertial and
// inertial/magnetic sensor arrays", report, University of Bristol, 2010 (eqs. 25, 33, 42-44):
//   q̇ = ½ q ⊗ (0, ω) − β ∇f / |∇f|,   f = Rᵀ(q)·ĝ − â  (its gradient-descent step toward gravity),
//   q ← normalize(q + q̇·Δt).
// A reference for the benchmark and the evaluation tool, in portable float C++ (no heap).
//
// FRAMES. Madgwick's world is z-up. This class keeps his equations unchanged internally and converts
// at the interface: orientation() returns q mapping sensor coordinates to the toolkit's y-up world
// (x the same, world y = Madgwick's z, world z = −Madgwick's y), i.e. q_yup = c ⊗ q_zup with c the
// rotation by −90° about x. The sensor frame is untouched. At start q_zup is the identity, so
// orientation() is the board lying with its sensor z axis up.
#ifndef VRDUINO_BENCH_MADGWICK_IMU_H
#define VRDUINO_BENCH_MADGWICK_IMU_H

#include "VrduinoQuaternion.h"

class MadgwickImu {
 public:
  // beta: gain of the gradient step, rad/s (Madgwick's β = √(3/4)·ω_β, ω_β the gyro error; his
  // suggested value for the IMU case is 0.1).
  explicit MadgwickImu(Scalar beta = 0.1f);

  // One sample: gyro in deg/s (sensor axes), accelerometer in any unit (only its direction is used;
  // an all-zero vector skips the correction), time step in s.
  void update(const Scalar gyrDps[3], const Scalar acc[3], Scalar dt);

  // Sensor → y-up world (see FRAMES above).
  Quaternion orientation() const;
  // Sensor → Madgwick's z-up world, his own quaternion.
  const Quaternion& orientationZUp() const { return q_; }

  void reset() { q_ = Quaternion(); }
  void setBeta(Scalar beta) { beta_ = beta; }
  Scalar beta() const { return beta_; }

 private:
  Scalar beta_;
  Quaternion q_;  // sensor → z-up world
};

#endif
