#include "Recording.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>

#include "SimMath.h"

namespace {

const double kHalfSqrt2 = 0.70710678118654752440;  // cos 45° = sin 45°

const char* const kColumns[] = {"t_s",        "gyr_x_dps",  "gyr_y_dps",  "gyr_z_dps",
                                "acc_x_mps2", "acc_y_mps2", "acc_z_mps2", "truth_w",
                                "truth_x",    "truth_y",    "truth_z",    "scored"};
const int kColumnCount = 12;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool parseNumber(const std::string& text, double& value) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  char* end = nullptr;
  value = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size();
}

}  // namespace

std::vector<RecordedSample> generateRecording(const SyntheticMotionSettings& motionSettings,
                                              const SensorModelSettings& sensor, double rateHz,
                                              double durationS) {
  std::vector<RecordedSample> out;
  if (!(rateHz > 0) || !(durationS > 0)) return out;
  const SyntheticMotion motion(motionSettings);
  SensorModel model(sensor);
  const long n = static_cast<long>(std::floor(durationS * rateHz + 1e-9));
  out.reserve(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / rateHz;
    const MotionState truth = motion.at(t);
    const PhysicalSample m = model.measure(truth);
    RecordedSample s;
    s.t_s = t;
    for (int k = 0; k < 3; ++k) {
      s.gyr_dps[k] = m.gyr_dps[k];
      s.acc_mps2[k] = m.acc_mps2[k];
    }
    for (int k = 0; k < 4; ++k) s.truth[k] = truth.q[k];
    // Scored after the first initial rest (in a looped motion, the later rests count too).
    s.scored = t >= motion.initialRestS();
    out.push_back(s);
  }
  return out;
}

void truthYupToZup(const double qYup[4], double qZup[4]) {
  const double a[4] = {kHalfSqrt2, kHalfSqrt2, 0, 0};
  simmath::multiply(a, qYup, qZup);
}

void truthZupToYup(const double qZup[4], double qYup[4]) {
  const double a[4] = {kHalfSqrt2, -kHalfSqrt2, 0, 0};
  simmath::multiply(a, qZup, qYup);
}

bool writeRecordingCsv(std::ostream& out, const std::vector<RecordedSample>& samples,
                       const std::string& description, double rateHz) {
  char buffer[320];
  std::snprintf(buffer, sizeof buffer,
                "# source: %s; sample rate %.6g Hz; truth maps sensor axes to an ENU z-up world "
                "(truth = (cos 45°, sin 45°, 0, 0) ⊗ q_yup)\n",
                description.c_str(), rateHz);
  out << buffer;
  for (int i = 0; i < kColumnCount; ++i) out << (i ? "," : "") << kColumns[i];
  out << "\n";
  for (const RecordedSample& s : samples) {
    double q[4];
    truthYupToZup(s.truth, q);
    const bool known = std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]) &&
                       std::isfinite(q[3]);
    int n = std::snprintf(buffer, sizeof buffer, "%.6f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,", s.t_s,
                          s.gyr_dps[0], s.gyr_dps[1], s.gyr_dps[2], s.acc_mps2[0], s.acc_mps2[1],
                          s.acc_mps2[2]);
    if (known) {
      n += std::snprintf(buffer + n, sizeof buffer - static_cast<std::size_t>(n),
                         "%.7f,%.7f,%.7f,%.7f,", q[0], q[1], q[2], q[3]);
    } else {
      n += std::snprintf(buffer + n, sizeof buffer - static_cast<std::size_t>(n),
                         "nan,nan,nan,nan,");
    }
    std::snprintf(buffer + n, sizeof buffer - static_cast<std::size_t>(n), "%d\n",
                  s.scored ? 1 : 0);
    out << buffer;
  }
  return static_cast<bool>(out);
}

bool writeRecordingCsvFile(const std::string& path, const std::vector<RecordedSample>& samples,
                           const std::string& description, double rateHz, std::string* error) {
  std::ofstream out(path);
  if (!out) {
    if (error) *error = "cannot open " + path + " for writing";
    return false;
  }
  if (!writeRecordingCsv(out, samples, description, rateHz)) {
    if (error) *error = "writing " + path + " failed";
    return false;
  }
  out.close();
  if (!out) {
    if (error) *error = "writing " + path + " failed";
    return false;
  }
  return true;
}

bool readRecordingCsv(std::istream& in, std::vector<RecordedSample>& samples, std::string* error,
                      double* rateHz) {
  samples.clear();
  auto failWith = [&](long line, const std::string& what) {
    if (error) *error = "line " + std::to_string(line) + ": " + what;
    samples.clear();
    return false;
  };
  std::string line;
  long lineNumber = 0;
  double commentRate = 0;
  int index[kColumnCount];
  std::fill(index, index + kColumnCount, -1);
  std::size_t fieldCount = 0;
  bool haveHeader = false;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    if (line[0] == '#') {
      const auto p = line.find("sample rate ");
      if (p != std::string::npos && commentRate == 0) {
        commentRate = std::strtod(line.c_str() + p + 12, nullptr);
        if (!(commentRate > 0) || !std::isfinite(commentRate)) commentRate = 0;
      }
      continue;
    }
    const std::vector<std::string> fields = split(line);
    if (!haveHeader) {
      haveHeader = true;
      fieldCount = fields.size();
      for (std::size_t f = 0; f < fields.size(); ++f) {
        const std::string name = trim(fields[f]);
        for (int c = 0; c < kColumnCount; ++c) {
          if (name == kColumns[c]) index[c] = static_cast<int>(f);
        }
      }
      for (int c = 0; c < 7; ++c) {
        if (index[c] < 0) return failWith(lineNumber, std::string("no column ") + kColumns[c]);
      }
      continue;
    }
    if (fields.size() != fieldCount) {
      return failWith(lineNumber, "expected " + std::to_string(fieldCount) + " fields, found " +
                                      std::to_string(fields.size()));
    }
    double v[kColumnCount];
    for (int c = 0; c < kColumnCount; ++c) {
      v[c] = std::numeric_limits<double>::quiet_NaN();
      if (index[c] < 0) continue;
      const std::string& text = fields[static_cast<std::size_t>(index[c])];
      if (!parseNumber(text, v[c])) {
        return failWith(lineNumber, "'" + trim(text) + "' in column " + kColumns[c] +
                                        " is not a number");
      }
      if (c < 7 && !std::isfinite(v[c])) {
        return failWith(lineNumber, std::string("non-finite value in column ") + kColumns[c]);
      }
    }
    RecordedSample s;
    s.t_s = v[0];
    for (int k = 0; k < 3; ++k) {
      s.gyr_dps[k] = v[1 + k];
      s.acc_mps2[k] = v[4 + k];
    }
    const double qz[4] = {v[7], v[8], v[9], v[10]};
    if (std::isfinite(qz[0]) && std::isfinite(qz[1]) && std::isfinite(qz[2]) &&
        std::isfinite(qz[3])) {
      truthZupToYup(qz, s.truth);
    } else {
      for (double& q : s.truth) q = std::numeric_limits<double>::quiet_NaN();
    }
    s.scored = index[11] < 0 ? true : (std::isfinite(v[11]) && v[11] != 0);
    samples.push_back(s);
  }
  if (!haveHeader) return failWith(lineNumber, "no header line (empty file?)");
  if (rateHz) {
    *rateHz = commentRate;
    if (commentRate == 0 && samples.size() >= 2) {
      std::vector<double> steps;
      for (std::size_t i = 1; i < samples.size(); ++i)
        steps.push_back(samples[i].t_s - samples[i - 1].t_s);
      std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2),
                       steps.end());
      const double median = steps[steps.size() / 2];
      *rateHz = median > 0 ? 1.0 / median : 0;
    }
  }
  if (error) error->clear();
  return true;
}

bool readRecordingCsvFile(const std::string& path, std::vector<RecordedSample>& samples,
                          std::string* error, double* rateHz) {
  std::ifstream in(path);
  if (!in) {
    if (error) *error = "cannot open " + path;
    return false;
  }
  if (!readRecordingCsv(in, samples, error, rateHz)) {
    if (error) *error = path + ": " + *error;
    return false;
  }
  return true;
}
