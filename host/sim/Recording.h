// Recordings with truth generated from SyntheticMotion + SensorModel, and their conversion to and
// from vrrec::Recording (host/recording), the one reader and writer of the project's recording CSV
// format (docs/evaluation.md):
//
//   # source: <description>; sample rate <R> Hz; truth ...
//   timeS,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2,truth_w,truth_x,truth_y,truth_z,scored
//
// Worlds: in memory (RecordedSample::truth) the truth maps sensor axes to the project's y-up world,
// like every filter. In a vrrec::Recording (and so in the file) it maps to an ENU z-up world like
// the BROAD files, so one evaluation tool scores both: truth_zup = (cos 45°, sin 45°, 0, 0) ⊗ q_yup
// (+90° about x, taking +y to +z). toRecording applies that change and fromRecording undoes it.
#ifndef VRDUINO_SIM_RECORDING_H
#define VRDUINO_SIM_RECORDING_H

#include <cmath>

#include <string>
#include <vector>

#include "MagnetometerModel.h"
#include "RecordingFile.h"
#include "SensorModel.h"
#include "SyntheticMotion.h"

struct RecordedSample {
  double timeS = 0;                  // time since the first sample, s
  double gyrDps[3] = {0, 0, 0};   // measured angular rate, sensor axes, deg/s, bias not removed
  double accMps2[3] = {0, 0, 0};  // measured specific force, sensor axes, m/s²
  double magUt[3] = {0, 0, 0};    // measured magnetic field, sensor axes, µT (0 when the recording has none)
  // The calibrated field, µT: generated, the field without the board's iron and noise (what a
  // perfect calibration gives); read, the magcal_*_uT columns. NaN when unknown (none in use, no columns).
  double magCalUt[3] = {NAN, NAN, NAN};
  double truth[4] = {1, 0, 0, 0};  // true orientation sensor→world (y-up), w x y z; NaN = unknown
  bool scored = true;              // part of the scored (movement) phase
};

// Samples the motion at rateHz for durationS seconds (t = 0, 1/rate, ...) through the sensor
// model. scored is false during the motion's initial rest. With magnetometer, magUt is the field
// it measures at each sample (MagnetometerModel: q⁻¹·B_world, hard/soft iron, noise, scripted
// disturbances; at the recording's rate, not quantised like the AK8963) and magCalUt the field
// without the board's iron and noise (the disturbances kept); otherwise 0.
std::vector<RecordedSample> generateRecording(const SyntheticMotionSettings& motion,
                                              const SensorModelSettings& sensor, double rateHz,
                                              double durationS,
                                              const MagnetometerModelSettings* magnetometer = nullptr);

// The fixed world change between the y-up world and the ENU z-up world of the CSV files.
void truthYupToZup(const double qYup[4], double qZup[4]);
void truthZupToYup(const double qZup[4], double qYup[4]);

// A recording to write with vrrec::writeRecording / writeRecordingFile: the first comment is
// "source: <source>; sample rate <rateHz> Hz; truth maps sensor axes to an ENU z-up world ...",
// columns t_s, gyr, acc, with withMag the mag_*_uT columns (sensor axes, µT, as the board measures
// it) and, when some sample has a calibrated field, magcal_*_uT (magCalUt; nan where unknown),
// truth (z-up; NaN when any component is unknown), scored.
// Values are rounded to the precision of the files: t to 1 µs, gyr and acc to 1e-5, mag to 1e-3,
// truth to 1e-7 (far below the sensor's resolution; short rows: a minute at 1 kHz is about 6 MB).
vrrec::Recording toRecording(const std::vector<RecordedSample>& samples, double rateHz,
                             const std::string& source, bool withMag = false);

// The samples of a recording read with vrrec::readRecording / parseRecording: timeS from the first
// sample's time, truth changed to the y-up world (NaN when the recording has none or it is
// unknown), scored true for every sample when the recording has no scored column, magUt from the
// mag_*_uT columns (0 without them; recording.hasMag says which), magCalUt from magcal_*_uT (NaN
// where unknown or without them). The rate is
// recording.sampleRateHz().
std::vector<RecordedSample> fromRecording(const vrrec::Recording& recording);

#endif
