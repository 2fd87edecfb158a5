#include "VrduinoSerialProtocol.h"

namespace protocol {

namespace {

size_t vectorLine(char* buf, size_t cap, const char* label, const Scalar v[3], int decimals) {
  LineWriter w(buf, cap);
  w.text(label);
  for (int i = 0; i < 3; ++i) w.space().fixed(v[i], decimals);
  return w.finishLine();
}

// A magnetometer value within ±kMagLimitUt (NaN stays NaN and prints "nan").
Scalar magValue(Scalar v) {
  if (v > kMagLimitUt) return kMagLimitUt;
  if (v < -kMagLimitUt) return -kMagLimitUt;
  return v;
}

size_t quaternionLine(char* buf, size_t cap, const char* label, const Quaternion& q) {
  LineWriter w(buf, cap);
  w.text(label);
  for (int i = 0; i < 4; ++i) w.space().fixed(q.q[i], kDecimals);
  return w.finishLine();
}

}  // namespace

const char* streamModeName(StreamMode mode) {
  switch (mode) {
    case StreamMode::Info: return "INFO";
    case StreamMode::Flat: return "FLAT";
    case StreamMode::ThreeD: return "THREED";
    case StreamMode::Gyr: return "GYR";
    case StreamMode::Acc: return "ACC";
    case StreamMode::Qc: return "QC";
    case StreamMode::Raw: return "RAW";
    case StreamMode::Head: return "HEAD";
  }
  return "?";
}

Command parseCommand(int byte) {
  Command c{Command::None, StreamMode::Info};
  if (byte >= '0' && byte < '0' + kStreamModeCount) {
    c.type = Command::SetMode;
    c.mode = static_cast<StreamMode>(byte - '0');
  } else if (byte == 'r') {
    c.type = Command::Reset;
  } else if (byte == 'b') {
    c.type = Command::Bias;
  } else if (byte == 'm') {
    c.type = Command::MagCalibration;
  } else if (byte == '?') {
    c.type = Command::Help;
  }
  return c;
}

size_t formatReadsPerSecond(char* buf, size_t cap, uint32_t readsPerSecond) {
  LineWriter w(buf, cap);
  w.text("nReads/sec: ").unsignedInt(readsPerSecond);
  return w.finishLine();
}

size_t formatGyrBias(char* buf, size_t cap, const Scalar bias[3]) {
  return vectorLine(buf, cap, "GYR_BIAS:", bias, kDecimals);
}
size_t formatGyrVariance(char* buf, size_t cap, const Scalar variance[3]) {
  return vectorLine(buf, cap, "GYR_VAR:", variance, kVarianceDecimals);
}
size_t formatAccBias(char* buf, size_t cap, const Scalar bias[3]) {
  return vectorLine(buf, cap, "ACC_BIAS:", bias, kDecimals);
}
size_t formatAccVariance(char* buf, size_t cap, const Scalar variance[3]) {
  return vectorLine(buf, cap, "ACC_VAR:", variance, kVarianceDecimals);
}

size_t formatFlat(char* buf, size_t cap, Scalar rollGyr, Scalar rollAcc, Scalar rollComp) {
  LineWriter w(buf, cap);
  w.text("FLAT gyr:").fixed(rollGyr, kDecimals);
  w.text(" acc:").fixed(rollAcc, kDecimals);
  w.text(" comp:").fixed(rollComp, kDecimals);
  return w.finishLine();
}

size_t formatQuaternionGyr(char* buf, size_t cap, const Quaternion& q) { return quaternionLine(buf, cap, "QG", q); }
size_t formatQuaternionComp(char* buf, size_t cap, const Quaternion& q) { return quaternionLine(buf, cap, "QC", q); }
size_t formatQuaternionHead(char* buf, size_t cap, const Quaternion& q) { return quaternionLine(buf, cap, "QH", q); }
size_t formatEulerAcc(char* buf, size_t cap, const Scalar pitchYawRollDeg[3]) {
  return vectorLine(buf, cap, "EA", pitchYawRollDeg, kDecimals);
}

size_t formatGyr(char* buf, size_t cap, const Scalar gyrDps[3]) { return vectorLine(buf, cap, "GYR:", gyrDps, kDecimals); }
size_t formatAcc(char* buf, size_t cap, const Scalar accMps2[3]) { return vectorLine(buf, cap, "ACC:", accMps2, kDecimals); }

size_t formatRaw(char* buf, size_t cap, uint32_t timeUs, const Scalar gyrDps[3], const Scalar accMps2[3],
                 const Scalar* magRawUt, const Scalar* magCalibratedUt) {
  LineWriter w(buf, cap);
  w.text("RAW ").unsignedInt(timeUs);
  for (int i = 0; i < 3; ++i) w.space().fixed(gyrDps[i], kDecimals);
  for (int i = 0; i < 3; ++i) w.space().fixed(accMps2[i], kRawAccDecimals);
  if (magRawUt != nullptr) {
    for (int i = 0; i < 3; ++i) w.space().fixed(magValue(magRawUt[i]), kMagDecimals);
    if (magCalibratedUt != nullptr) {
      for (int i = 0; i < 3; ++i) w.space().fixed(magValue(magCalibratedUt[i]), kMagDecimals);
    }
  }
  return w.finishLine();
}

const char* magStateName(MagState state) {
  switch (state) {
    case MagState::None: return "none";
    case MagState::Uncalibrated: return "uncalibrated";
    case MagState::Calibrated: return "calibrated";
    case MagState::Unused: return "unused";
  }
  return "none";
}

size_t formatMagInfo(char* buf, size_t cap, MagState state, Scalar normUt, Scalar dipDeg) {
  LineWriter w(buf, cap);
  w.text("MAG: ").text(magStateName(state));
  if (state != MagState::None) {
    w.space().fixed(magValue(normUt), kMagDecimals);
    w.space().fixed(magValue(dipDeg), kMagDecimals);
  }
  return w.finishLine();
}

size_t formatHead(char* buf, size_t cap, uint32_t timeUs, const Quaternion& head, const Quaternion& comp,
                  const Scalar rateDps[3]) {
  LineWriter w(buf, cap);
  w.text("HEAD ").unsignedInt(timeUs);
  for (int i = 0; i < 4; ++i) w.space().fixed(head.q[i], kHeadQuatDecimals);
  for (int i = 0; i < 4; ++i) w.space().fixed(comp.q[i], kHeadQuatDecimals);
  for (int i = 0; i < 3; ++i) w.space().fixed(rateDps[i], kHeadRateDecimals);
  return w.finishLine();
}

size_t formatModeAck(char* buf, size_t cap, StreamMode mode) {
  LineWriter w(buf, cap);
  w.text("# mode: ").unsignedInt(static_cast<uint32_t>(mode)).space().text(streamModeName(mode));
  return w.finishLine();
}

const char kHelpText[] =
    "# commands: single bytes, anything else is ignored\n"
    "#   0-7: stream mode 0 INFO, 1 FLAT, 2 THREED, 3 GYR, 4 ACC, 5 QC, 6 RAW, 7 HEAD\n"
    "#   r: reset every orientation estimate\n"
    "#   b: measure bias and variance again (hold the board still for 1 s)\n"
    "#   m: magnetometer calibration (turn the board through all orientations for 20 s)\n"
    "#   ?: this list\n";

}  // namespace protocol
