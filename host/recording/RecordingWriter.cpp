// The writer of Recording.h: the same CSV format the reader accepts.
#include <charconv>
#include <cmath>
#include <fstream>
#include <ostream>

#include "RecordingFile.h"

namespace vrrec {

namespace {

void put(std::ostream& out, double v) {
  if (std::isnan(v)) {
    out << "nan";
    return;
  }
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.write(buffer, r.ptr - buffer);
}

}  // namespace

RecordingWriter::RecordingWriter(std::ostream& out, const std::vector<std::string>& comments, bool hasMag,
                                 bool hasTruth, bool hasScored, bool hasMagCal)
    : out_(out), hasMag_(hasMag), hasTruth_(hasTruth), hasScored_(hasScored), hasMagCal_(hasMagCal) {
  for (const std::string& c : comments) out_ << "# " << c << '\n';
  out_ << "t_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2";
  if (hasMag_) out_ << ",mag_x_uT,mag_y_uT,mag_z_uT";
  if (hasMagCal_) out_ << ",magcal_x_uT,magcal_y_uT,magcal_z_uT";
  if (hasTruth_) out_ << ",truth_w,truth_x,truth_y,truth_z";
  if (hasScored_) out_ << ",scored";
  out_ << '\n';
}

void RecordingWriter::write(const RecordingSample& s) {
  put(out_, s.t);
  for (double v : s.gyr) out_ << ',', put(out_, v);
  for (double v : s.acc) out_ << ',', put(out_, v);
  if (hasMag_) for (double v : s.mag) out_ << ',', put(out_, v);
  if (hasMagCal_) for (double v : s.magCal) out_ << ',', put(out_, v);
  if (hasTruth_) for (double v : s.truth) out_ << ',', put(out_, v);
  if (hasScored_) out_ << ',' << (s.scored ? '1' : '0');
  out_ << '\n';
}

void writeRecording(std::ostream& out, const Recording& recording) {
  RecordingWriter w(out, recording.comments, recording.hasMag, recording.hasTruth, recording.hasScored,
                    recording.hasMagCal);
  for (const RecordingSample& s : recording.samples) w.write(s);
}

void writeRecordingFile(const std::string& path, const Recording& recording) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw RecordingError(path, 0, 0, "cannot create the file");
  writeRecording(out, recording);
  out.flush();
  if (!out) throw RecordingError(path, 0, 0, "cannot write the file");
}

}  // namespace vrrec
