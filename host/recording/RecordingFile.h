// Recordings of IMU samples, optionally with true orientation: the CSV format of the project's
// recordings (docs/evaluation.md):
//
//   # first comment line: names the trial and its sample rate
//   t_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2[,mag_*_uT][,magcal_*_uT][,truth_w,...][,scored]
//   0.000000,-0.061,...
//
// Columns are found by header NAME, in any order; unknown columns are ignored.
// Required: t_s, gyr_{x,y,z}_dps, acc_{x,y,z}_mps2. Optional: mag_{x,y,z}_uT (all three or none;
// the field as the sensor gives it: BROAD's are calibrated by the IMU's maker, a VRduino's are raw,
// factory-adjusted, without hard/soft-iron correction), magcal_{x,y,z}_uT (all three or none; the
// field after the board's own hard/soft-iron calibration, all three `nan` where it had none in use),
// truth_{w,x,y,z} (all four or none; unit quaternion sensor → ENU z-up world, `nan` where unknown),
// scored (0 or 1). `nan` is accepted only in the truth and magcal columns; every other value must be finite.
// Time must not go backwards (equal times are allowed: a zero step). Every value must fit a float
// (|v| ≤ 3.4e38: the filters compute in float). A truth quaternion must have length 1 ± 0.1 (a
// zero one is refused; `nan` marks a dropout). A UTF-8 byte-order mark at the start is skipped
// (columns count after it); a NUL byte anywhere, or a line longer than kMaxRecordingLineChars, is
// an error, so reading needs memory for the samples only, whatever the file holds.
//
// Host-only (STL, exceptions). Values are kept in double precision; filters convert to Scalar.
#ifndef VRDUINO_HOST_RECORDING_H
#define VRDUINO_HOST_RECORDING_H

#include <cmath>
#include <cstddef>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace vrrec {

// Longest line accepted, in bytes (a row of every column is under 300).
const std::size_t kMaxRecordingLineChars = 65536;

struct RecordingSample {
  double t = 0.0;                       // s since the first sample (any origin is accepted)
  double gyr[3] = {0.0, 0.0, 0.0};      // deg/s, sensor axes, raw (bias not removed)
  double acc[3] = {0.0, 0.0, 0.0};      // m/s², sensor axes, specific force (+9.81 up at rest)
  double mag[3] = {0.0, 0.0, 0.0};      // µT, sensor axes; 0 when the recording has no mag columns
  double magCal[3] = {NAN, NAN, NAN};   // µT, the board's calibrated field; NaN when unknown or absent
  double truth[4] = {0.0, 0.0, 0.0, 0.0};  // w,x,y,z sensor → ENU (z-up); NaN when unknown or absent
  bool scored = false;                  // scored by the metric; false when there is no scored column
};

struct Recording {
  std::string path;                   // the file it was read from ("" when built in memory)
  std::vector<std::string> comments;  // the '#' lines in order, without the '#' and one leading space
  bool hasMag = false;
  bool hasMagCal = false;             // magcal_*_uT columns
  bool hasTruth = false;
  bool hasScored = false;
  std::vector<RecordingSample> samples;

  // A short name for tables: the file name without folder and ".csv"; "recording" when no path.
  std::string name() const;

  // The sample rate in Hz: from the first comment ("sample rate 285.714286 Hz") if it says so,
  // otherwise from the mean time step; 0 when neither is known.
  double sampleRateHz() const;
};

// A problem in a recording. what() is "FILE:LINE:COLUMN: MESSAGE" (line and column 1-based; the
// column is the character position of the offending field, and the message names the header
// column, e.g. "non-numeric value 'abc' in column gyr_x_dps"). line and column are 0 when they do
// not apply (a file that cannot be opened); what() is then "FILE: MESSAGE".
class RecordingError : public std::runtime_error {
 public:
  RecordingError(const std::string& file, std::size_t line, std::size_t column, const std::string& message);
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  std::size_t column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::size_t line_;
  std::size_t column_;
  std::string message_;
};

// Reads and checks a whole recording file. Throws RecordingError on any problem: the file cannot be
// opened, no header line, a required column missing, a duplicate column, a wrong number of fields,
// a non-numeric field, a non-finite value outside the truth columns, a value beyond the float range,
// a truth quaternion that is not of unit length, a scored value other than 0/1, time going
// backwards, a NUL byte, a line longer than kMaxRecordingLineChars.
Recording readRecording(const std::string& path);

// The same on text already in memory; fileName is used in messages and stored as path.
Recording parseRecording(const std::string& text, const std::string& fileName);

// Writes rows one at a time (for tools that record live): the comments and the header at
// construction, then one row per write(). Numbers are written in the shortest form that reads back
// to the same double (0.0035, -0.0611, 9.81); NaN is written "nan". The stream must outlive it.
class RecordingWriter {
 public:
  RecordingWriter(std::ostream& out, const std::vector<std::string>& comments, bool hasMag, bool hasTruth,
                  bool hasScored, bool hasMagCal = false);
  void write(const RecordingSample& sample);

 private:
  std::ostream& out_;
  bool hasMag_, hasTruth_, hasScored_, hasMagCal_;
};

// Writes a whole recording: the comments, a header with the required columns and the optional ones
// the recording has (hasMag, hasMagCal, hasTruth, hasScored), then one row per sample; reads back equal.
void writeRecording(std::ostream& out, const Recording& recording);

// The same into a file; throws RecordingError (line 0) when it cannot be written.
void writeRecordingFile(const std::string& path, const Recording& recording);

}  // namespace vrrec

#endif
