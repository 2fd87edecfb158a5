// Whether the magnetometer calibration in use still fits the board, watched while it is used.
//
// With the right calibration |calibrated field| is the same whichever way the board faces. An
// offset the calibration does not remove — a magnet, a speaker or a battery fixed to the board
// after it was calibrated (a headset), or the calibration of another board — adds its component
// along the field's direction, so the field reads stronger facing some ways than others; a head
// that only turns and nods shows the horizontal part of such an offset. The monitor keeps the mean
// |field| per direction of the field in sensor axes (the 24 bins of VrduinoDirectionBins.h) and
// reports a misfit when two directions differ by more than maxDifference of their mean.
// A field that is merely different where the board is now (another room) is the same in every
// direction and is no misfit; the bins fade (halved every fadeS), so after a move the old place
// leaves them within minutes (and the app starts again when the 9D heading accepts a new field).
// A magnet in the room makes the field depend on where the board is and when, not on its
// direction, so the readings are kept in two sets (each windowS of readings goes to one of them,
// chosen by a Weyl sequence),
// and the difference must show between the same directions in both: a magnet carried past, or
// lying near for a few seconds, is in one set only. A bin counts after minSecondsPerBin of
// readings in each set.
//
// 2 × 24 sums and counts (288 bytes); per reading a square root and a bin look-up, and every
// second 48 divisions.
#ifndef VRDUINO_MAG_FIT_MONITOR_H
#define VRDUINO_MAG_FIT_MONITOR_H

#include <stdint.h>

#include "VrduinoDirectionBins.h"
#include "VrduinoScalar.h"

struct MagFitMonitorSettings {
  // Time between two readings (s): the AK8963's continuous mode 2 is 100 Hz.
  Scalar samplePeriodS = 0.01f;
  // Readings a bin needs in each set before it is compared, in seconds of readings: long enough
  // that a bin crossed on the way elsewhere does not decide.
  Scalar minSecondsPerBin = 2.0f;
  // Each windowS (s) of readings goes to one of the two sets: longer than a magnet carried past
  // takes, short enough that a head turning about shows its directions in both within minutes.
  Scalar windowS = 10.0f;
  // Every fadeS (s) of readings every bin's sum and count are halved: the means lean on the last
  // few minutes, so the field of a place left behind fades from the bins the head no longer
  // turns through, and a misfit is judged on the board as it is now.
  Scalar fadeS = 120.0f;
  // Largest difference between the mean |field| of two directions, as a fraction of their mean.
  // 0.2: twice the 9D heading's norm tolerance (10 %, MagneticHeadingSettings): beyond it no
  // reference norm lets the heading's disturbance test accept the field in every direction, and
  // what it still uses pulls the heading by up to atan(offset / horizontal field) (an offset of
  // 10 µT across a horizontal field of 25 µT: 22°). On the 15 BROAD recordings (with their own
  // calibration, every reading in one set; a private check with the library, not a project
  // command) the largest difference between bins seen for 2 s is 9 % on undisturbed trials and
  // 19 % with a magnet near or a phone on the sensor, and the monitor never fires.
  Scalar maxDifference = 0.2f;
};

class MagFitMonitor {
 public:
  explicit MagFitMonitor(const MagFitMonitorSettings& settings = MagFitMonitorSettings());

  // Forgets every reading (a new calibration is in use).
  void clear();

  // One calibrated reading, µT, sensor axes. True at the reading that first shows the misfit
  // (afterwards misfit() stays true until clear()). Readings that are not finite or below 1 µT
  // are ignored.
  bool add(const Scalar calibratedMicroTesla[3]);

  bool misfit() const { return misfit_; }
  // The mean |field| of the two directions that showed it, µT (the stronger, the weaker; each the
  // value of the set that makes the difference smaller); 0 before.
  Scalar highMicroTesla() const { return high_; }
  Scalar lowMicroTesla() const { return low_; }
  // How many bins had enough readings in both sets at the latest comparison (0: none compared yet).
  int binsCompared() const { return binsCompared_; }
  const MagFitMonitorSettings& settings() const { return settings_; }

 private:
  bool check();

  MagFitMonitorSettings settings_;
  uint16_t minCount_;
  uint32_t windowReadings_, checkReadings_, fadeReadings_;
  uint32_t readings_;  // since clear()
  Scalar sum_[2][kDirectionBins];
  uint16_t count_[2][kDirectionBins];
  bool misfit_;
  Scalar high_, low_;
  int binsCompared_;
};

#endif
