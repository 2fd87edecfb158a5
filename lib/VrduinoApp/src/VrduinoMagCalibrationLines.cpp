#include "VrduinoMagCalibrationLines.h"

#include <math.h>

#include "VrduinoLineWriter.h"

namespace magcal {

namespace {

// decimals, or a bound when absurdly large (a failed fit can give 1e30).
void number(LineWriter& w, Scalar v, int decimals) {
  const Scalar kShown = 1.0e6f;
  if (v > kShown) w.text(">1000000");
  else if (v < -kShown) w.text("<-1000000");
  else w.fixed(v, decimals);
}

void percent(LineWriter& w, Scalar fraction, int decimals) {
  number(w, 100.0f * fraction, decimals);
  w.text(" %");
}

// " (what VALUE UNIT, limit LIMIT UNIT)", the value and the limit as numbers or as percentages.
void valueAndLimit(LineWriter& w, const char* what, const MagCalibrationCheck& c, int valueDecimals,
                   int limitDecimals, const char* unit, bool asPercent) {
  w.text(" (").text(what).text(" ");
  if (asPercent) percent(w, c.value, valueDecimals);
  else number(w, c.value, valueDecimals);
  w.text(unit).text(", limit ");
  if (asPercent) percent(w, c.limit, limitDecimals);
  else number(w, c.limit, limitDecimals);
  w.text(unit).text(")");
}

// "(what VALUE, limit LIMIT)" for the faults that carry numbers.
void faultFigures(LineWriter& w, const MagCalibrationCheck& c) {
  switch (c.fault) {
    case MagCalibrationCheck::NoSamples:
      w.text(" (").unsignedInt(static_cast<uint32_t>(c.value)).text(" readings, need ");
      w.unsignedInt(static_cast<uint32_t>(c.limit)).text(")");
      break;
    case MagCalibrationCheck::FieldNorm: valueAndLimit(w, "field", c, 1, 0, " uT", false); break;
    case MagCalibrationCheck::Offset: valueAndLimit(w, "offset", c, 1, 0, " uT", false); break;
    case MagCalibrationCheck::Anisotropy: valueAndLimit(w, "axis ratio", c, 2, 2, "", false); break;
    case MagCalibrationCheck::PoorCoverage: valueAndLimit(w, "coverage", c, 0, 0, "", true); break;
    case MagCalibrationCheck::Residual: valueAndLimit(w, "rms error", c, 1, 1, "", true); break;
    case MagCalibrationCheck::Plausible:
    case MagCalibrationCheck::Degenerate:
    case MagCalibrationCheck::NotEllipsoid:
    case MagCalibrationCheck::NonFinite:
      break;
  }
}

}  // namespace

size_t formatStart(char* buf, size_t cap, Scalar durationS) {
  LineWriter w(buf, cap);
  w.text("# magcal: turn the board slowly through all orientations, upside down too, for ");
  number(w, durationS, 0);
  w.text(" s");
  return w.finishLine();
}

size_t formatProgress(char* buf, size_t cap, Scalar secondsLeft, int binsSeen, int bins, bool centreKnown) {
  LineWriter w(buf, cap);
  w.text("# magcal: ");
  number(w, secondsLeft, 1);
  w.text(" s left, coverage ");
  percent(w, bins > 0 ? static_cast<Scalar>(binsSeen) / static_cast<Scalar>(bins) : 0.0f, 0);
  w.text(" (").unsignedInt(static_cast<uint32_t>(binsSeen)).text(" of ").unsignedInt(static_cast<uint32_t>(bins));
  w.text(" directions");
  // Without a centre nothing is counted: 0 % then says "turn it further", not "no direction seen".
  if (!centreKnown) w.text("; no centre yet: turn it further, upside down too");
  w.text(")");
  return w.finishLine();
}

size_t formatResult(char* buf, size_t cap, const MagCalibrator& session, bool stored) {
  LineWriter w(buf, cap);
  const MagCalibration& c = session.result();
  if (session.state() == MagCalibrator::Accepted) {
    w.text(stored ? "# magcal: accepted, field " : "# WARNING: magcal: accepted, field ");
    number(w, c.fieldMicroTesla, 1);
    w.text(" uT, rms error ");
    percent(w, c.rmsRelative, 1);
    w.text(", coverage ");
    percent(w, c.coverage, 0);
    w.text(", offset");
    for (int i = 0; i < 3; ++i) {
      w.space();
      number(w, c.offsetMicroTesla[i], 1);
    }
    w.text(" uT, axes ");
    const Scalar* axes = session.axesMicroTesla();
    const Scalar inv = c.fieldMicroTesla > 0.0f ? 1.0f / c.fieldMicroTesla : 0.0f;
    number(w, axes[0] * inv, 2);
    w.text(" to ");
    number(w, axes[2] * inv, 2);
    w.text(stored ? "; stored in EEPROM" : "; in use but could not be stored in EEPROM");
    return w.finishLine();
  }
  const MagCalibrationCheck& v = session.verdict();
  w.text("# WARNING: magcal: refused, ").text(magCalibrationFaultText(v.fault));
  faultFigures(w, v);
  w.text("; ").text(magCalibrationAdvice(v.fault));
  w.text("; keeping the previous magnetometer calibration; send m to try again");
  return w.finishLine();
}

size_t formatLoaded(char* buf, size_t cap, const MagCalibration& c) {
  LineWriter w(buf, cap);
  w.text("# magnetometer calibration loaded from EEPROM: field ");
  number(w, c.fieldMicroTesla, 1);
  w.text(" uT, rms error ");
  percent(w, c.rmsRelative, 1);
  w.text(", offset");
  for (int i = 0; i < 3; ++i) {
    w.space();
    number(w, c.offsetMicroTesla[i], 1);
  }
  w.text(" uT");
  return w.finishLine();
}

size_t formatNotLoaded(char* buf, size_t cap, const char* reason) {
  LineWriter w(buf, cap);
  w.text("# no stored magnetometer calibration: ").text(reason).text("; send m to calibrate");
  return w.finishLine();
}

size_t formatRefusedRecord(char* buf, size_t cap, const MagCalibrationCheck& why) {
  LineWriter w(buf, cap);
  w.text("# WARNING: stored magnetometer calibration refused: ").text(magCalibrationFaultText(why.fault));
  faultFigures(w, why);
  w.text("; send m to calibrate");
  return w.finishLine();
}

size_t formatMisfit(char* buf, size_t cap, const MagFitMonitor& m) {
  LineWriter w(buf, cap);
  const Scalar high = m.highMicroTesla(), low = m.lowMicroTesla();
  const Scalar mean = 0.5f * (high + low);
  w.text("# WARNING: magcal: the calibration does not fit this board any more (the field reads ");
  number(w, high, 1);
  w.text(" uT one way, ");
  number(w, low, 1);
  w.text(" uT another: ");
  percent(w, mean > 0.0f ? (high - low) / mean : 0.0f, 1);
  w.text(", limit ");
  percent(w, m.settings().maxDifference, 0);
  w.text("); a magnet on the board since? Not used now, heading from the gyro alone; send m to calibrate "
         "the board as it is now");
  return w.finishLine();
}

}  // namespace magcal
