#include "BenchOperations.h"

#include <string.h>

#include "BenchSamples.h"
#include "CourseFilterTrig.h"
#include "MadgwickImu.h"
#include "VrduinoOrientationMath.h"
#include "VrduinoOrientationTracker.h"
#include "VrduinoQuaternion.h"
#include "VrduinoHeadTracker.h"
#include "VrduinoSerialProtocol.h"

namespace {

// The course's default gyro weight; read through a volatile so no call is specialised for it.
volatile Scalar gAlpha = 0.9f;

// Results land here: plain stores to globals, cheap, and the compiler must keep them.
Quaternion gSinkQ;
Scalar gSinkS = 0.0f;
uint32_t gSinkU = 0;

// The sample at index i, then i moves to the next one (the table loops).
inline const BenchSample& takeSample(uint32_t& i) {
  const BenchSample& s = kBenchSamples[i];
  if (++i == kBenchSampleCount) i = 0;
  return s;
}

// --- empty loop: what every figure includes besides the operation --------------------------------
void resetNothing() {}
void runEmpty(uint32_t n) {
  uint32_t i = 0;
  while (n--) gSinkS = takeSample(i).acc[0];
}

// --- quaternion multiply and normalise -------------------------------------------------------
const int kTableSize = 16;  // power of two
Quaternion gDeltas[kTableSize], gNearUnit[kTableSize], gState;
void resetQuaternionTables() {
  for (int k = 0; k < kTableSize; ++k) {
    const BenchSample& s = kBenchSamples[k];
    gDeltas[k].setFromAngleAxis(0.1f * static_cast<Scalar>(k + 1), s.gyr[0], s.gyr[1], s.gyr[2]);
    // What normalize() meets on the per-sample path: a product of unit quaternions, |q|² = 1 ± 1e-6.
    gNearUnit[k] = gDeltas[k];
    const Scalar stretch = 1.0f + 1e-7f * static_cast<Scalar>(k - kTableSize / 2);
    for (Scalar& c : gNearUnit[k].q) c *= stretch;
  }
  gState = Quaternion();
}
void runMultiply(uint32_t n) {
  Quaternion q = gState;
  for (uint32_t k = 0; k < n; ++k) q = Quaternion::multiply(q, gDeltas[k & (kTableSize - 1)]);
  gSinkQ = q;
}
void runNormalize(uint32_t n) {
  for (uint32_t k = 0; k < n; ++k) {
    Quaternion q = gNearUnit[k & (kTableSize - 1)];
    gSinkQ = q.normalize();
  }
}

// --- the flatland trio -----------------------------------------------------------------------
Scalar gRollAcc[kTableSize];
Scalar gRoll;
void resetFlat() {
  gRoll = 0.0f;
  for (int k = 0; k < kTableSize; ++k) gRollAcc[k] = computeFlatlandRollAcc(kBenchSamples[k].acc);
}
void runFlatGyr(uint32_t n) {
  uint32_t i = 0;
  Scalar roll = gRoll;
  while (n--) {
    const BenchSample& s = takeSample(i);
    roll = computeFlatlandRollGyr(roll, s.gyr, s.dtS);
  }
  gSinkS = roll;
}
void runFlatAcc(uint32_t n) {
  uint32_t i = 0;
  while (n--) gSinkS = computeFlatlandRollAcc(takeSample(i).acc);
}
void runAccPitch(uint32_t n) {
  uint32_t i = 0;
  while (n--) gSinkS = computeAccPitch(takeSample(i).acc);
}
void runFlatComp(uint32_t n) {
  uint32_t i = 0;
  Scalar roll = gRoll;
  const Scalar alpha = gAlpha;
  for (uint32_t k = 0; k < n; ++k) {
    const BenchSample& s = takeSample(i);
    roll = computeFlatlandRollComp(roll, s.gyr, gRollAcc[k & (kTableSize - 1)], s.dtS, alpha);
  }
  gSinkS = roll;
}

// --- the course's quaternion filters, optimised (lib) and straightforward (reference) -------------
Quaternion gQ;
Scalar gQRef[4];
void resetQuat() {
  gQ = Quaternion();
  gQRef[0] = 1.0f;
  gQRef[1] = gQRef[2] = gQRef[3] = 0.0f;
}
void runQuatGyr(uint32_t n) {
  uint32_t i = 0;
  while (n--) {
    const BenchSample& s = takeSample(i);
    updateQuaternionGyr(gQ, s.gyr, s.dtS);
  }
  gSinkQ = gQ;
}
void runQuatComp(uint32_t n) {
  uint32_t i = 0;
  const Scalar alpha = gAlpha;
  while (n--) {
    const BenchSample& s = takeSample(i);
    updateQuaternionComp(gQ, s.gyr, s.acc, s.dtS, alpha);
  }
  gSinkQ = gQ;
}
void runRefGyr(uint32_t n) {
  uint32_t i = 0;
  while (n--) {
    const BenchSample& s = takeSample(i);
    reference::trigGyrUpdate(gQRef, s.gyr, s.dtS);
  }
  gSinkS = gQRef[0];
}
void runRefComp(uint32_t n) {
  uint32_t i = 0;
  const Scalar alpha = gAlpha;
  while (n--) {
    const BenchSample& s = takeSample(i);
    reference::trigCompUpdate(gQRef, s.gyr, s.acc, s.dtS, alpha);
  }
  gSinkS = gQRef[0];
}

// --- Madgwick IMU, the well-known filter to beat ----------------------------------------------
MadgwickImu gMadgwick(0.1f);
void resetMadgwick() { gMadgwick.reset(); }
void runMadgwick(uint32_t n) {
  uint32_t i = 0;
  while (n--) {
    const BenchSample& s = takeSample(i);
    gMadgwick.update(s.gyr, s.acc, s.dtS);
  }
  gSinkQ = gMadgwick.orientationZUp();
}

// --- the recommended filter ------------------------------------------------------------------
HeadTracker gHead;
void resetHead() { gHead = HeadTracker(); }
void runHead(uint32_t n) {
  uint32_t i = 0;
  while (n--) {
    const BenchSample& s = takeSample(i);
    gHead.update(s.gyr, s.acc, s.dtS);
  }
  gSinkQ = gHead.orientation();
}

// --- the same, warmed up, without and with the magnetometer (9D) -------------------------------
// The field a calibrated magnetometer would give on the table's motion (50 µT, dip 60°, north −z),
// at every 10th sample (100 Hz at 1 kHz): computed in the reset from the 6D tracker's own
// orientation, so the 9D path sees an undisturbed field and takes its normal branch.
const uint32_t kMagEvery = 10;
const uint32_t kMagCount = 64;  // ≥ kBenchSampleCount / kMagEvery
Scalar gMag[kMagCount][3];
HeadTracker gHeadWarm;
uint32_t gWarmIndex = 0;
void runWarm(HeadTracker& t, uint32_t n, bool nineD) {
  uint32_t i = gWarmIndex, magLeft = 0, magIndex = i / kMagEvery;
  while (n--) {
    const BenchSample& s = kBenchSamples[i];
    t.update(s.gyr, s.acc, s.dtS);
    if (nineD) {
      if (magLeft == 0) {
        t.updateMagnetometer(gMag[magIndex]);
        magLeft = kMagEvery;
        if (++magIndex * kMagEvery >= kBenchSampleCount) magIndex = 0;
      }
      --magLeft;
    }
    if (++i == kBenchSampleCount) i = 0;
  }
  gWarmIndex = i;
}
void resetWarm(bool nineD) {
  // The field table: the 6D orientation over one pass of the table (from a tracker run 3 passes).
  HeadTracker probe;
  gWarmIndex = 0;
  runWarm(probe, 3 * kBenchSampleCount, false);
  const Scalar field[3] = {0.0f, -43.30127f, -25.0f};
  for (uint32_t k = 0; k * kMagEvery < kBenchSampleCount && k < kMagCount; ++k) {
    const Quaternion q = probe.orientation();
    // field in sensor axes: q⁻¹ · B · q, for the orientation at sample k·10 of the next pass.
    Quaternion b(0.0f, field[0], field[1], field[2]);
    const Quaternion m = Quaternion::multiply(Quaternion::multiply(Quaternion(q).inverse(), b), q);
    gMag[k][0] = m.q[1];
    gMag[k][1] = m.q[2];
    gMag[k][2] = m.q[3];
    runWarm(probe, kMagEvery, false);
  }
  // The measured tracker: warmed up for 1.5 s (in 9D past the start, where the first steady field
  // sets the heading), then timed; the target bench counts the difference between N and 2N updates
  // (bench/target/main.cpp), so the samples that count are the N after the first N. The tilt's
  // start-up ramp lasts tauAccS (2 s); while it lasts a block costs one float division more
  // (tiltInverseTau), a few instructions per sample.
  HeadTrackerSettings settings;
  settings.magnetic.enabled = nineD ? 1.0f : 0.0f;
  settings.magnetic.samplePeriodS = 0.01f;
  gHeadWarm = HeadTracker(settings);
  gWarmIndex = 0;
  runWarm(gHeadWarm, 3 * kBenchSampleCount, nineD);
}
void resetHeadWarm6d() { resetWarm(false); }
void resetHeadWarm9d() { resetWarm(true); }
void runHeadWarm6d(uint32_t n) {
  runWarm(gHeadWarm, n, false);
  gSinkQ = gHeadWarm.orientation();
}
void runHeadWarm9d(uint32_t n) {
  runWarm(gHeadWarm, n, true);
  gSinkQ = gHeadWarm.orientation();
}

// --- the whole course update: OrientationTracker fed by the sample table and its time ----------
// Not test/support's ScriptedImu or host/sim's SimClock: this code also runs bare-metal (no heap,
// no STL), and the clock here is only the table's time, so the measured count holds nothing but
// the tracker's own work (a SimClock's 64-bit bookkeeping would add to every figure).
class TableImu : public ImuSource {
 public:
  uint32_t index = 0;
  uint32_t timeUs = 0;
  bool read(ImuSample& s) override {
    const BenchSample& b = takeSample(index);
    memcpy(s.gyr, b.gyr, sizeof s.gyr);
    memcpy(s.acc, b.acc, sizeof s.acc);
    timeUs += b.dtUs;
    return true;
  }
};
class TableClock : public Clock {
 public:
  explicit TableClock(const TableImu& source) : imu(source) {}
  uint32_t micros() override { return imu.timeUs; }

 private:
  const TableImu& imu;
};
TableImu gImu;
TableClock gClock(gImu);
OrientationTracker gTracker(gImu, gClock, 0.9f);
void resetTracker() {
  gImu.index = 0;
  gImu.timeUs = 4000000000u;  // the µs counter wraps during the run
  gTracker.setAlphaIntervalUs(10000);  // alpha per 10 ms, as the sketch sets it (VrduinoSettings)
  gTracker.resetOrientation();
  gTracker.resetTime();
  const Scalar bias[3] = {0.35f, -0.21f, 0.12f};
  gTracker.setImuBias(bias);
}
void runTracker(uint32_t n) {
  while (n--)
    if (gTracker.updateImuVariables()) gTracker.updateOrientation();
  gSinkQ = gTracker.getQuaternionComp();
}

// --- formatting one QC line --------------------------------------------------------------------
char gLine[protocol::kMaxLineChars];
void runQcLine(uint32_t n) {
  for (uint32_t k = 0; k < n; ++k) gSinkU += protocol::formatQuaternionComp(gLine, sizeof gLine, gDeltas[k & (kTableSize - 1)]);
}

}  // namespace

// The C names the size measurement links against.
#define VRDUINO_BENCH_ENTRY(id, fn) \
  extern "C" void bench_run_##id(uint32_t n) { fn(n); }
VRDUINO_BENCH_ENTRY(empty, runEmpty)
VRDUINO_BENCH_ENTRY(quat_multiply, runMultiply)
VRDUINO_BENCH_ENTRY(quat_normalize, runNormalize)
VRDUINO_BENCH_ENTRY(flat_gyr, runFlatGyr)
VRDUINO_BENCH_ENTRY(flat_acc, runFlatAcc)
VRDUINO_BENCH_ENTRY(flat_comp, runFlatComp)
VRDUINO_BENCH_ENTRY(acc_pitch, runAccPitch)
VRDUINO_BENCH_ENTRY(quat_gyr, runQuatGyr)
VRDUINO_BENCH_ENTRY(quat_comp, runQuatComp)
VRDUINO_BENCH_ENTRY(trig_gyr, runRefGyr)
VRDUINO_BENCH_ENTRY(trig_comp, runRefComp)
VRDUINO_BENCH_ENTRY(madgwick, runMadgwick)
VRDUINO_BENCH_ENTRY(head_tracker, runHead)
VRDUINO_BENCH_ENTRY(head_tracker_warm, runHeadWarm6d)
VRDUINO_BENCH_ENTRY(head_tracker_9d, runHeadWarm9d)
VRDUINO_BENCH_ENTRY(update_orientation, runTracker)
VRDUINO_BENCH_ENTRY(qc_line, runQcLine)

const BenchOperation kBenchOperations[] = {
    {"empty", "loop over the sample table only (included in every figure)", resetNothing, bench_run_empty},
    {"quat_multiply", "Quaternion::multiply", resetQuaternionTables, bench_run_quat_multiply},
    {"quat_normalize", "Quaternion::normalize of a near-unit quaternion", resetQuaternionTables,
     bench_run_quat_normalize},
    {"flat_gyr", "computeFlatlandRollGyr", resetFlat, bench_run_flat_gyr},
    {"flat_acc", "computeFlatlandRollAcc (integer atan2 on the M4, atan2f on the M7)", resetFlat, bench_run_flat_acc},
    {"flat_comp", "computeFlatlandRollComp", resetFlat, bench_run_flat_comp},
    {"acc_pitch", "computeAccPitch (integer sqrt + atan2 on the M4, sqrtf + atan2f on the M7)", resetNothing, bench_run_acc_pitch},
    {"quat_gyr", "updateQuaternionGyr (Q30 kernel on the M4, float on the M7)", resetQuat, bench_run_quat_gyr},
    {"quat_comp", "updateQuaternionComp (course filter, Q30 kernel on the M4, float on the M7)", resetQuat, bench_run_quat_comp},
    {"trig_gyr", "reference: gyro step with sinf/cosf/sqrtf", resetQuat, bench_run_trig_gyr},
    {"trig_comp", "reference: straightforward course filter (sinf/cosf/acosf/sqrtf)", resetQuat,
     bench_run_trig_comp},
    {"madgwick", "reference: Madgwick IMU (beta 0.1)", resetMadgwick, bench_run_madgwick},
    {"head_tracker", "HeadTracker::update (recommended filter)", resetHead, bench_run_head_tracker},
    {"head_tracker_warm", "HeadTracker::update, warmed up 1.5 s (6D)", resetHeadWarm6d, bench_run_head_tracker_warm},
    {"head_tracker_9d", "HeadTracker 9D, warmed up 1.5 s: update + updateMagnetometer every 10th", resetHeadWarm9d,
     bench_run_head_tracker_9d},
    {"update_orientation", "OrientationTracker::updateImuVariables + updateOrientation", resetTracker,
     bench_run_update_orientation},
    {"qc_line", "protocol::formatQuaternionComp (one QC line)", resetQuaternionTables, bench_run_qc_line},
};
const uint32_t kBenchOperationCount = sizeof(kBenchOperations) / sizeof(kBenchOperations[0]);

uint32_t benchResultChecksum() {
  uint32_t h = gSinkU;
  uint32_t bits;
  for (Scalar c : gSinkQ.q) {
    memcpy(&bits, &c, sizeof bits);
    h = h * 31u + bits;
  }
  memcpy(&bits, &gSinkS, sizeof bits);
  return h * 31u + bits;
}
