// The `#` lines of the magnetometer calibration (docs/protocol.md, "Magnetometer calibration"),
// each one complete line into buf (a protocol::kMaxLineChars buffer suffices; numbers beyond
// ±1000000 print as a bound), returning its length as the protocol's format*() functions do.
// All follow the Serial Plotter rule: a word ending in ':' and no token with text on both sides of
// a ':'. The visualizer (web/shared/protocol.js, parseMagCalibration) reads them.
//
//   # magcal: turn the board slowly through all orientations, upside down too, for 20 s
//   # magcal: 12.5 s left, coverage 46 % (11 of 24 directions)
//   # magcal: accepted, field 48.2 uT, rms error 1.7 %, coverage 100 %, offset 25.1 -40.0 12.0 uT, axes 0.92 to 1.10; stored in EEPROM
//   # WARNING: magcal: refused, too few orientations seen (coverage 58 %, limit 75 %); turn ...; send m to try again
#ifndef VRDUINO_MAG_CALIBRATION_LINES_H
#define VRDUINO_MAG_CALIBRATION_LINES_H

#include <stddef.h>

#include "VrduinoMagCalibration.h"
#include "VrduinoMagCalibrationCheck.h"
#include "VrduinoMagCalibrator.h"
#include "VrduinoMagFitMonitor.h"

namespace magcal {

size_t formatStart(char* buf, size_t cap, Scalar durationS);
// centreKnown false (no direction counted yet, MagCalibrator::centreKnown) adds the hint
// "; no centre yet: turn it further, upside down too" inside the parenthesis.
size_t formatProgress(char* buf, size_t cap, Scalar secondsLeft, int binsSeen, int bins, bool centreKnown);
// The end of a session: accepted (stored: whether the EEPROM write succeeded) or refused.
size_t formatResult(char* buf, size_t cap, const MagCalibrator& session, bool stored);
// Start-up: the record found in EEPROM, or why there is none.
size_t formatLoaded(char* buf, size_t cap, const MagCalibration& cal);
size_t formatNotLoaded(char* buf, size_t cap, const char* reason);
size_t formatRefusedRecord(char* buf, size_t cap, const MagCalibrationCheck& why);
// In use: the calibration no longer fits the board (monitor.misfit()), so it is put aside.
size_t formatMisfit(char* buf, size_t cap, const MagFitMonitor& monitor);

}  // namespace magcal

#endif
