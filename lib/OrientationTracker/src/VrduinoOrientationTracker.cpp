#include "VrduinoOrientationTracker.h"

#include "VrduinoOrientationMath.h"

namespace {
bool isFinite(Scalar v) { return v - v == 0.0f; }
bool sampleFinite(const ImuSample& s) {
  for (int i = 0; i < 3; ++i)
    if (!isFinite(s.gyr[i]) || !isFinite(s.acc[i])) return false;
  return true;
}
}  // namespace

// Definitions of the class constants, for code that takes their address or binds them to a
// reference (C++14 needs them; in C++17 the constexpr one is implicitly inline).
const uint32_t OrientationTracker::kCalibrationSamples;
const uint32_t OrientationTracker::kMaxFailedReads;
#if __cplusplus < 201703L
constexpr Scalar OrientationTracker::kMaxDeltaT;
#endif

OrientationTracker::OrientationTracker(ImuSource& imuSource, Clock& clk, Scalar alphaImuFilter)
    : imu(imuSource), clock(clk), alpha(alphaImuFilter) {}

bool OrientationTracker::measureImuBiasVariance() {
  ImuStatistics stats;
  uint32_t failed = 0;
  while (stats.count() < kCalibrationSamples) {
    ImuSample s;
    // A read without a sample and a non-finite sample both count as a failed read: an IMU that
    // only returns garbage must not keep this loop running forever.
    if (!imu.read(s) || !sampleFinite(s)) {
      if (++failed >= kMaxFailedReads) return false;
      continue;
    }
    failed = 0;
    stats.add(s);
  }
  setImuBiasVariance(stats);
  return true;
}

bool OrientationTracker::setImuBiasVariance(const ImuStatistics& stats) {
  if (stats.count() == 0) return false;
  stats.gyrMean(gyrBias);
  stats.gyrVariance(gyrVariance);
  stats.accMean(accBias);
  stats.accVariance(accVariance);
  haveTimeImu = false;
  return true;
}

bool OrientationTracker::setImuBias(const Scalar bias[3]) {
  for (int i = 0; i < 3; ++i)
    if (!isFinite(bias[i])) return false;
  for (int i = 0; i < 3; ++i) gyrBias[i] = bias[i];
  return true;
}

bool OrientationTracker::updateImuVariables() {
  ImuSample s;
  if (!imu.read(s) || !sampleFinite(s)) return false;
  const uint32_t now = clock.micros();
  for (int i = 0; i < 3; ++i) {
    gyr[i] = s.gyr[i] - gyrBias[i];
    acc[i] = s.acc[i];
  }
  if (haveTimeImu) {
    const uint32_t elapsedUs = now - previousTimeImu;  // wrap-safe in uint32_t
    deltaT = static_cast<Scalar>(elapsedUs) * 1e-6f;
    if (deltaT > kMaxDeltaT) deltaT = kMaxDeltaT;
  } else {
    deltaT = 0.0f;
    haveTimeImu = true;
  }
  previousTimeImu = now;
  return true;
}

void OrientationTracker::updateOrientation() {
  flatlandRollGyr = computeFlatlandRollGyr(flatlandRollGyr, gyr, deltaT);
  flatlandRollAcc = computeFlatlandRollAcc(acc);
  flatlandRollComp = computeFlatlandRollComp(flatlandRollComp, gyr, flatlandRollAcc, deltaT, alpha);
  updateQuaternionGyr(quaternionGyr, gyr, deltaT);
  eulerAcc[0] = computeAccPitch(acc);
  eulerAcc[1] = 0.0f;
  eulerAcc[2] = flatlandRollAcc;  // computeAccRoll(acc) is computeFlatlandRollAcc(acc): one atan2f, not two
  updateQuaternionComp(quaternionComp, gyr, acc, deltaT, alpha);
}

void OrientationTracker::resetOrientation() {
  flatlandRollGyr = flatlandRollAcc = flatlandRollComp = 0.0f;
  quaternionGyr = Quaternion();
  eulerAcc[0] = eulerAcc[1] = eulerAcc[2] = 0.0f;
  quaternionComp = Quaternion();
}
