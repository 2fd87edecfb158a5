// libFuzzer target: the trackers' update functions (OrientationTracker's course filters and the
// recommended HeadTracker, 6D and 9D) on samples made from the input: raw float bits (NaN,
// infinity, denormals, 3.4e38) or values from a table of extremes, time steps from 0 µs to a whole
// uint32_t wrap, magnetometer fields of the same kind (or a steady 50 µT one), and resets. After
// every sample every output must be finite and every quaternion a unit rotation: the estimate may
// be wrong for absurd input, but never garbage. The magnetometer calibration's fit check
// (MagFitMonitor) gets the same fields: a misfit it reports has finite figures, stronger ≥ weaker.
#include <cstdint>
#include <cstring>

#include "FuzzCheck.h"
#include "VrduinoHeadTracker.h"
#include "VrduinoMagFitMonitor.h"
#include "VrduinoOrientationTracker.h"
#include "ScriptedImu.h"
#include "SimClock.h"

namespace {

struct Reader {
  const uint8_t* p;
  size_t n;
  bool get(void* out, size_t k) {
    if (n < k) return false;
    std::memcpy(out, p, k);
    p += k;
    n -= k;
    return true;
  }
};

const float kExtremes[] = {0.0f, -0.0f, 1e-45f, 1e-30f, 1.0f, -1.0f, 9.81f, -9.81f, 2000.0f, -2000.0f, 1e20f,
                           -1e20f, 3.4e38f, -3.4e38f, 1e38f, INFINITY, -INFINITY, NAN};

float nextValue(Reader& r) {
  uint8_t mode = 0;
  if (!r.get(&mode, 1)) return 0.0f;
  if (mode < 128) {  // a value from the table of extremes, scaled a little
    return kExtremes[mode % (sizeof kExtremes / sizeof kExtremes[0])] * (1.0f + static_cast<float>(mode / 18) * 0.25f);
  }
  float v = 0.0f;
  r.get(&v, sizeof v);  // raw bits: any float
  return v;
}

uint32_t nextStepUs(Reader& r) {
  uint8_t mode = 0;
  if (!r.get(&mode, 1)) return 1000;
  switch (mode % 8) {
    case 0: return 0;
    case 1: return 1;
    case 2: return 0xFFFFFFFFu;        // one µs short of a full wrap: a step "backwards"
    case 3: return 0x80000000u;        // half the counter
    case 4: {
      uint32_t v = 0;
      r.get(&v, sizeof v);
      return v;
    }
    default: return 1000u * (mode / 8u + 1u);  // 1 .. 32 ms
  }
}

void checkOutputs(const OrientationTracker& t, const HeadTracker& h) {
  FUZZ_CHECK(isUnitRotation(t.getQuaternionGyr()), "QG %g %g %g %g", t.getQuaternionGyr().q[0],
             t.getQuaternionGyr().q[1], t.getQuaternionGyr().q[2], t.getQuaternionGyr().q[3]);
  FUZZ_CHECK(isUnitRotation(t.getQuaternionComp()), "QC %g %g %g %g", t.getQuaternionComp().q[0],
             t.getQuaternionComp().q[1], t.getQuaternionComp().q[2], t.getQuaternionComp().q[3]);
  FUZZ_CHECK(isUnitRotation(h.orientation()), "QH %g %g %g %g", h.orientation().q[0], h.orientation().q[1],
             h.orientation().q[2], h.orientation().q[3]);
  FUZZ_CHECK(std::isfinite(t.getFlatlandRollGyr()) && std::isfinite(t.getFlatlandRollAcc()) &&
                 std::isfinite(t.getFlatlandRollComp()),
             "flatland %g %g %g", t.getFlatlandRollGyr(), t.getFlatlandRollAcc(), t.getFlatlandRollComp());
  for (int i = 0; i < 3; ++i) FUZZ_CHECK(std::isfinite(t.getEulerAcc()[i]), "euler[%d] %g", i, t.getEulerAcc()[i]);
  FUZZ_CHECK(std::isfinite(t.getDeltaT()) && t.getDeltaT() >= 0.0f, "deltaT %g", t.getDeltaT());
  Scalar bias[3];
  h.gyrBias(bias);
  for (int i = 0; i < 3; ++i) FUZZ_CHECK(std::isfinite(bias[i]), "head gyro bias[%d] %g", i, bias[i]);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Reader r{data, size};
  uint8_t setup = 0;
  r.get(&setup, 1);
  uint32_t startUs = 0;
  r.get(&startUs, sizeof startUs);  // e.g. just before the wrap
  const Scalar alpha = static_cast<Scalar>(setup % 11) / 10.0f;
  ScriptedImu imu;
  SimClock clock(startUs);
  OrientationTracker tracker(imu, clock, alpha);
  HeadTracker head;
  HeadTrackerSettings nine;
  nine.magnetic.enabled = 1.0f;
  if (setup & 0x40) nine.magnetic.maxCorrectionRateDps = 0.0f;  // also without the rate limit
  HeadTracker head9(nine);
  MagFitMonitorSettings fitSettings;
  fitSettings.minSecondsPerBin = 0.05f;  // 5 readings: the comparison is reached within the input
  fitSettings.windowS = 0.2f;
  MagFitMonitor fit(fitSettings);
  if (setup & 0x80) {
    Scalar bias[3] = {nextValue(r), nextValue(r), nextValue(r)};
    tracker.setImuBias(bias);  // non-finite is refused
    if (setup & 0x20) {  // as the sketch's calibration at rest, or as a stored one
      head.setGyrBiasMeasuredAtRest(bias);
      head9.setGyrBiasMeasuredAtRest(bias);
    } else {
      head.setGyrBias(bias);
      head9.setGyrBias(bias);
    }
  }
  for (int step = 0; step < 400 && r.n > 0; ++step) {
    ImuSample s{};
    for (int i = 0; i < 3; ++i) s.gyr[i] = nextValue(r);
    for (int i = 0; i < 3; ++i) s.acc[i] = nextValue(r);
    imu.add(s);
    clock.advanceUs(nextStepUs(r));
    if (tracker.updateImuVariables()) tracker.updateOrientation();
    // HeadTracker gets the same sample with a time step of its own (any float, also negative).
    const Scalar dt = (step % 3 == 0) ? nextValue(r) : tracker.getDeltaT();
    head.update(s.gyr, s.acc, dt);
    head9.update(s.gyr, s.acc, dt);
    checkOutputs(tracker, head);
    checkOutputs(tracker, head9);
    uint8_t magMode = 0;
    if (r.get(&magMode, 1) && magMode % 4 == 0) {
      // A field: steady (Earth-like, so the 9D heading takes its normal branches) or from the input.
      Scalar m[3] = {20.0f, -40.0f, 15.0f};
      if (magMode & 0x10)
        for (Scalar& c : m) c = nextValue(r);
      head9.updateMagnetometer(m);
      checkOutputs(tracker, head9);
      fit.add(m);
      if (fit.misfit()) {
        FUZZ_CHECK(std::isfinite(fit.highMicroTesla()) && std::isfinite(fit.lowMicroTesla()) &&
                       fit.highMicroTesla() >= fit.lowMicroTesla() && fit.lowMicroTesla() >= 0.0f,
                   "misfit %g %g", fit.highMicroTesla(), fit.lowMicroTesla());
      }
    }
    uint8_t control = 0;
    if (r.get(&control, 1)) {
      if (control == 0xF0) tracker.resetOrientation();
      if (control == 0xF1) head.reset();
      if (control == 0xF3) head9.reset();
      if (control == 0xF4) fit.clear();
      if (control == 0xF2) tracker.resetTime();
    }
  }
  return 0;
}
