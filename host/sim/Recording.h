// Recordings with truth: generated from SyntheticMotion + SensorModel, and read/written as the CSV
// format of the project's recordings (the columns of the BROAD benchmark trials as plain CSV):
//
//   # source: <description>; sample rate <R> Hz; truth ...
//   t_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2,truth_w,truth_x,truth_y,truth_z,scored
//
// Worlds: in memory (RecordedSample::truth) the truth maps sensor axes to the project's y-up world,
// like every filter. In the CSV file it maps to an ENU z-up world like the BROAD files, so one
// evaluation tool scores both: truth_zup = (cos 45°, sin 45°, 0, 0) ⊗ q_yup (+90° about x, taking
// +y to +z). The writer applies that change and the reader undoes it.
#ifndef VRDUINO_SIM_RECORDING_H
#define VRDUINO_SIM_RECORDING_H

#include <iosfwd>
#include <string>
#include <vector>

#include "SensorModel.h"
#include "SyntheticMotion.h"

struct RecordedSample {
  double t_s = 0;                  // time since the first sample, s
  double gyr_dps[3] = {0, 0, 0};   // measured angular rate, sensor axes, deg/s, bias not removed
  double acc_mps2[3] = {0, 0, 0};  // measured specific force, sensor axes, m/s²
  double truth[4] = {1, 0, 0, 0};  // true orientation sensor→world (y-up), w x y z; NaN = unknown
  bool scored = true;              // part of the scored (movement) phase
};

// Samples the motion at rateHz for durationS seconds (t = 0, 1/rate, ...) through the sensor
// model. scored is false during the motion's initial rest.
std::vector<RecordedSample> generateRecording(const SyntheticMotionSettings& motion,
                                              const SensorModelSettings& sensor, double rateHz,
                                              double durationS);

// The fixed world change between the y-up world and the ENU z-up world of the CSV files.
void truthYupToZup(const double qYup[4], double qZup[4]);
void truthZupToYup(const double qZup[4], double qYup[4]);

// Writes the comment line ("# source: <description>; sample rate <rateHz> Hz; truth ..."), the
// header and one row per sample. Returns false when the stream failed.
bool writeRecordingCsv(std::ostream& out, const std::vector<RecordedSample>& samples,
                       const std::string& description, double rateHz);
bool writeRecordingCsvFile(const std::string& path, const std::vector<RecordedSample>& samples,
                           const std::string& description, double rateHz, std::string* error);

// Reads a recording in that format (also the BROAD files: extra columns such as mag_* are ignored;
// truth and scored are optional). Columns are found by their header names. Truth is converted to
// the y-up world. rateHz (optional) gets the rate named in a comment, or 1 / median step.
// Returns false with a message naming the line on malformed input.
bool readRecordingCsv(std::istream& in, std::vector<RecordedSample>& samples, std::string* error,
                      double* rateHz = nullptr);
bool readRecordingCsvFile(const std::string& path, std::vector<RecordedSample>& samples,
                          std::string* error, double* rateHz = nullptr);

#endif
