// The VRduino serial protocol (docs/protocol.md): command bytes in, stream lines out.
//
// Every format*() function writes one complete line, ending in '\n' and NUL-terminated, into a
// caller-provided buffer and returns its length (without the NUL), or 0 when the buffer was too
// small (the buffer then holds an empty string). A buffer of protocol::kMaxLineChars always
// suffices, whatever the values. Numbers follow the rules in VrduinoLineWriter.h.
#ifndef VRDUINO_SERIAL_PROTOCOL_H
#define VRDUINO_SERIAL_PROTOCOL_H

#include <stddef.h>
#include <stdint.h>

#include "VrduinoLineWriter.h"
#include "VrduinoQuaternion.h"
#include "VrduinoScalar.h"

namespace protocol {

// Stream modes; the value is the command byte minus '0'.
enum class StreamMode : uint8_t { Info = 0, Flat = 1, ThreeD = 2, Gyr = 3, Acc = 4, Qc = 5, Raw = 6, Head = 7 };
const int kStreamModeCount = 8;

// "INFO", "FLAT", "THREED", "GYR", "ACC", "QC", "RAW", "HEAD".
const char* streamModeName(StreamMode mode);

struct Command {
  enum Type : uint8_t { None, SetMode, Reset, Bias, Help, MagCalibration };
  Type type;
  StreamMode mode;  // meaningful for SetMode only
};

// '0'..'7' SetMode, 'r' Reset, 'b' Bias, 'm' MagCalibration, '?' Help; anything else (CR, LF,
// upper case, other bytes, -1 for "no byte") is None.
Command parseCommand(int byte);

// Decimals of each field (docs/protocol.md).
const int kDecimals = 3;         // the default
const int kVarianceDecimals = 5; // GYR_VAR, ACC_VAR
const int kRawAccDecimals = 4;   // RAW accelerometer
const int kHeadQuatDecimals = 4; // HEAD quaternions
const int kHeadRateDecimals = 2; // HEAD angular rate
const int kMagDecimals = 2;      // magnetometer fields, µT (the AK8963's step is 0.15 µT), and the dip, degrees
// Magnetometer values in RAW and MAG lines are clamped to ±kMagLimitUt (the AK8963 measures
// ±4912 µT), so those lines stay far below the longest line (HEAD) whatever the values.
const Scalar kMagLimitUt = 99999.99f;

// The longest line is HEAD: "HEAD ", a 10-digit time, 8 + 3 numbers each after a space, '\n', NUL.
const size_t kMaxLineChars = 5 + 10 + 8 * (1 + LineWriter::maxNumberChars(kHeadQuatDecimals)) +
                             3 * (1 + LineWriter::maxNumberChars(kHeadRateDecimals)) + 2;

// INFO, once a second.
size_t formatReadsPerSecond(char* buf, size_t cap, uint32_t readsPerSecond);  // "nReads/sec: N"
size_t formatGyrBias(char* buf, size_t cap, const Scalar bias[3]);            // "GYR_BIAS: x y z"
size_t formatGyrVariance(char* buf, size_t cap, const Scalar variance[3]);    // "GYR_VAR: x y z"
size_t formatAccBias(char* buf, size_t cap, const Scalar bias[3]);            // "ACC_BIAS: x y z"
size_t formatAccVariance(char* buf, size_t cap, const Scalar variance[3]);    // "ACC_VAR: x y z"

// FLAT: "FLAT gyr:G acc:A comp:C" (degrees).
size_t formatFlat(char* buf, size_t cap, Scalar rollGyr, Scalar rollAcc, Scalar rollComp);

// THREED: "QG w x y z", "EA pitch yaw roll", "QC w x y z", "QH w x y z"; QC is also mode 5.
size_t formatQuaternionGyr(char* buf, size_t cap, const Quaternion& q);
size_t formatEulerAcc(char* buf, size_t cap, const Scalar pitchYawRollDeg[3]);
size_t formatQuaternionComp(char* buf, size_t cap, const Quaternion& q);
size_t formatQuaternionHead(char* buf, size_t cap, const Quaternion& q);

// GYR: "GYR: x y z" (deg/s, bias removed). ACC: "ACC: x y z" (m/s²).
size_t formatGyr(char* buf, size_t cap, const Scalar gyrDps[3]);
size_t formatAcc(char* buf, size_t cap, const Scalar accMps2[3]);

// RAW: "RAW t gx gy gz ax ay az" (µs; deg/s before bias removal; m/s² with 4 decimals), then on
// a board with a working magnetometer "mx my mz" (magRawUt: µT, sensor axes, factory-adjusted, no
// hard/soft-iron correction: what a recording keeps), then, when a calibration is set, "cx cy cz"
// (magCalibratedUt: the same field hard/soft-iron corrected, µT); 2 decimals, clamped to
// ±kMagLimitUt. magCalibratedUt is printed only with magRawUt.
size_t formatRaw(char* buf, size_t cap, uint32_t timeUs, const Scalar gyrDps[3], const Scalar accMps2[3],
                 const Scalar* magRawUt = nullptr, const Scalar* magCalibratedUt = nullptr);

// INFO, once a second, the magnetometer: "MAG: none" (no magnetometer, or not working), or
// "MAG: STATE N D" with STATE "uncalibrated" or "calibrated" (9D build), or "unused" (6D build:
// the heading ignores the magnetometer, calibrated or not), N the field norm in µT and D its dip
// (inclination below the horizontal, degrees), both of the calibrated field when calibrated.
enum class MagState : uint8_t { None, Uncalibrated, Calibrated, Unused };
const char* magStateName(MagState state);  // "none", "uncalibrated", "calibrated", "unused"
size_t formatMagInfo(char* buf, size_t cap, MagState state, Scalar normUt, Scalar dipDeg);

// HEAD: "HEAD t hw hx hy hz cw cx cy cz wx wy wz" (µs; quaternions 4 decimals; deg/s 2 decimals).
size_t formatHead(char* buf, size_t cap, uint32_t timeUs, const Quaternion& head, const Quaternion& comp,
                  const Scalar rateDps[3]);

// "# mode: N NAME", the acknowledgement of a mode change.
size_t formatModeAck(char* buf, size_t cap, StreamMode mode);

// The command list printed for '?': several complete "# " lines, each ending in '\n'.
extern const char kHelpText[];

}  // namespace protocol

#endif
