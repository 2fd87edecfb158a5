// Rest detection on block averages.
//
// Per sample it only sums the gyro, the accelerometer and their squares. Once per block (a few
// milliseconds, HeadTrackerSettings::slowPeriodS) it compares the block's mean and spread with
// low-pass-filtered values: the board is still while the RMS deviation of the gyro and of the
// accelerometer from their low-pass values stays below the thresholds and the low-pass gyro is
// a plausible bias (in the box of VrduinoBiasBox.h); it is at rest once it has been still for
// restMinS and the low-pass gyro is near the bias learnt at an earlier rest (if there was one). For the gyro
// bias a second verdict smooths the accelerometer's block means first (restAccSmoothingS) and leaves out their
// spread: vibration is not rotation.
#ifndef VRDUINO_HEAD_TRACKER_REST_DETECTOR_H
#define VRDUINO_HEAD_TRACKER_REST_DETECTOR_H

#include "VrduinoHeadTrackerSettings.h"
#include "VrduinoLowPass.h"

namespace headtracker {

class RestDetector {
 public:
  explicit RestDetector(const HeadTrackerSettings& settings);
  void reset();

  // Adds one sample (gyro deg/s, accelerometer m/s², |acc|² precomputed) to the current block.
  void add(const Scalar gyrDps[3], const Scalar accMps2[3], Scalar accSquared) {
    State& s = state_;
    for (int i = 0; i < 3; ++i) {
      s.gyrSum[i] += gyrDps[i];
      s.accSum[i] += accMps2[i];
    }
    s.gyrSquares += gyrDps[0] * gyrDps[0] + gyrDps[1] * gyrDps[1] + gyrDps[2] * gyrDps[2];
    s.accSquares += accSquared;
    ++s.count;
  }

  // Ends the block, which lasted blockS seconds; updates the rest state. The board is still only
  // while the low-pass gyro is a plausible bias on every axis: in the box of calibrationDps
  // (GyrBiasEstimator::calibration; VrduinoBiasBox.h). With toleranceDps ≥ 0 a rest also needs
  // it within that of biasDps (the bias learnt at an earlier rest,
  // GyrBiasEstimator::restToleranceDps): a slow steady turn is not a rest.
  void endBlock(Scalar blockS, const Scalar biasDps[3], Scalar toleranceDps, const Scalar calibrationDps[3]);

  // At rest: still, and no linear acceleration at all (the gravity filter may trust the
  // accelerometer more).
  bool atRest() const { return state_.stillS >= minS_ && state_.nearBias; }
  // Not turning (the gyro bias may be learnt): the same test with the accelerometer smoothed by
  // restAccSmoothingS first, so vibration or taps do not hide the rest; = atRest() when it is 0.
  bool gyrAtRest() const { return state_.gyrStillS >= minS_ && state_.nearBias; }
  // Still for the bias's verdict, whether or not the low-pass gyro is near the bias learnt before
  // (= gyrAtRest() without that check; true without gyrAtRest(): a slow steady turn, a sway, or a
  // bias that changed beyond the allowance).
  bool gyrStill() const { return state_.gyrStillS >= minS_; }
  // The low-pass-filtered gyro, deg/s: at rest, the bias seen over the last restTauS.
  const Scalar* gyrLowPass() const { return state_.gyrLp.output(); }
  // The mean gyro of the block just ended, deg/s.
  const Scalar* blockGyrMean() const { return state_.gyrMean; }
  int blockCount() const { return state_.lastCount; }

  // Everything that changes from sample to sample (part of HeadTrackerState).
  struct State {
    // The current block's sums: gyro (deg/s), accelerometer (m/s²), their squared lengths.
    Scalar gyrSum[3], accSum[3], gyrSquares, accSquares;
    int count, lastCount;  // samples in the current block, in the block just ended
    LowPass<3> gyrLp, accLp;  // low-pass of the block means, deg/s and m/s²
    Scalar gyrMean[3];        // mean gyro of the block just ended, deg/s
    bool primed;              // the low-pass filters have been started from a block mean
    Scalar stillS;            // how long the board has been still, s (0 in motion)
    LowPass<3> accSmooth;     // the block means smoothed by restAccSmoothingS while the gyro is still, m/s²
    bool smoothPrimed;        // accSmooth has been started since the gyro became still
    Scalar gyrStillS;        // how long the gyro has been still with the smoothed accelerometer, s
    bool nearBias;           // the low-pass gyro is near the bias learnt at an earlier rest (or none to compare with)
    Scalar biasAllowedDps;   // the largest allowance for that of the current still period, deg/s (restarts in motion)
  };
  const State& state() const { return state_; }
  void setState(const State& state) { state_ = state; }

 private:
  // In the box of calibrationDps on every axis (VrduinoBiasBox.h); false for NaN.
  bool plausibleBias(const Scalar gyrDps[3], const Scalar calibrationDps[3]) const;
  // Coefficients derived from the settings.
  Scalar minS_, invTau_, invSmoothingTau_, gyrThreshold2_, accThreshold2_, clipDps_;
  bool smoothAcc_;
  State state_;
};

}  // namespace headtracker

#endif
