// Online estimation of the gyro's sensitivity error: a 3×3 matrix E (scale errors on the
// diagonal, cross-axis sensitivity and gyro-to-accelerometer misalignment off it) such that the
// true rate is (I + E)·ω for the measured, bias-corrected rate ω.
//
// Why it is observable without a magnetometer: with an error Ẽ = E − Ê left, the integrated
// orientation drifts away from the truth at the world-frame rate −R·Ẽ·ω (R = sensor → world).
// The tilt corrector removes the horizontal part of that drift; its correction is minus the
// two-stage low-pass of the drift (the corrector's closed loop is exactly that filter, see
// docs/head-tracker.md), so per block, in rad/s,
//     c ≈ Σ_ab Ẽ_ab · ψ_ab,   ψ_ab = LP2(R[:,a]·ω_b) (horizontal world rows only).
// A normalised LMS step Ê_ab += (T/τ)·ψ_abᵀ·c / max(P, P_min) then moves Ê towards E with time
// constant τ (tauSensitivityS) at typical excitation, where P is a low-pass of the mean
// regressor power and P_min that of a turn at sensitivityMinRateDps: with less motion the step
// shrinks with the power, below half that rate it is zero, and at rest it is not taken at all,
// so the estimate cannot wander with sensor noise when there is little to learn from.
// At any instant only the rows of E for the body axes that lie horizontal are seen; as the head
// turns, all of them are. Elements are clamped to the physical limits (MPU-9250: scale ±3 %,
// cross-axis ±2 %).
//
// The estimate is applied by the tracker once per block, as the small rotation Ê·∫ω dt.
#ifndef VRDUINO_HEAD_TRACKER_GYRO_SENSITIVITY_ESTIMATOR_H
#define VRDUINO_HEAD_TRACKER_GYRO_SENSITIVITY_ESTIMATOR_H

#include "HeadTrackerSettings.h"

namespace headtracker {

class GyroSensitivityEstimator {
 public:
  explicit GyroSensitivityEstimator(const HeadTrackerSettings& settings);

  // Ê = 0 and the regressor filters cleared.
  void reset();
  // Only the regressor filters cleared (the tracker restarts its tilt filter); Ê is kept.
  void clearRegressor();

  // True if the estimation is switched on (tauSensitivityS > 0).
  bool enabled() const { return enabled_; }
  // True if Ê must be applied: estimation on, or a non-zero Ê set.
  bool active() const { return enabled_ || set_; }

  // out = Ê·v.
  void apply(const Scalar v[3], Scalar out[3]) const;

  // One block: rows the horizontal rows (world x and z) of the rotation matrix sensor → world,
  // row-major [x0 x1 x2 z0 z1 z2]; rateRadPerS the block's mean rate (bias removed, rad/s); gain
  // the tilt corrector's per-stage low-pass gain for this block.
  void trackRegressor(const Scalar rows[6], const Scalar rateRadPerS[3], Scalar gain);

  // One learning step from the tilt correction applied in the block (rad, world frame, y = 0)
  // over blockS seconds. The caller calls it only in motion with the tilt filter settled.
  void update(const Scalar correctionRad[3], Scalar blockS);

  // Ê, row-major (true rate = (I + Ê)·measured).
  const Scalar* matrix() const { return e_; }

  // Sets Ê (row-major, clamped to the limits), e.g. from a previous session.
  void set(const Scalar matrix[9]);

 private:
  void clamp();
  bool enabled_;
  bool set_;  // a non-zero Ê was set
  Scalar invTau_;        // 1/tauSensitivityS
  Scalar minPower_;      // P_min, (rad/s)²
  Scalar scaleClip_, crossClip_;
  Scalar e_[9];
  Scalar psi1_[18], psi2_[18];  // two-stage low-pass of the regressors, [h][a][b], h = x, z
  Scalar power_;                // low-pass of the mean regressor power, (rad/s)²
};

}  // namespace headtracker

#endif
