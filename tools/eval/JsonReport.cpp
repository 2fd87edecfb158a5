#include <cmath>
#include <cstdio>
#include <string>

#include "Report.h"

namespace vreval {

namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string str(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", u);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

void writeJsonReport(std::ostream& out, const Evaluation& ev) {
  out << "{\n  \"metric\": \"BROAD 6D, heading-aligned; degrees; drift in deg/min\",\n  \"filters\": [";
  for (std::size_t f = 0; f < ev.runs.size(); ++f) {
    const FilterRun& run = ev.runs[f];
    out << (f ? "," : "") << "\n    {\n      \"label\": " << str(run.label) << ",\n      \"filter\": " << str(run.info->name)
        << ",\n      \"settings\": {";
    bool first = true;
    for (const auto& kv : run.values) {
      out << (first ? "" : ", ") << str(kv.first) << ": " << number(kv.second);
      first = false;
    }
    out << "},\n      \"trials\": [";
    for (std::size_t t = 0; t < ev.trials.size(); ++t) {
      const vrmetric::TrialScore& s = ev.trials[t].results[f].score;
      out << (t ? "," : "") << "\n        {\"trial\": " << str(ev.trials[t].name) << ", \"samples\": " << s.samples
          << ", \"inclination_deg\": " << number(s.inclinationDeg) << ", \"total_deg\": " << number(s.totalDeg)
          << ", \"heading_deg\": " << number(s.headingDeg)
          << ", \"heading_drift_deg_per_min\": " << number(s.headingDriftDegPerMin) << "}";
    }
    const vrmetric::Summary& m = ev.summaries[f];
    out << "\n      ],\n      \"mean\": {\"trials\": " << m.trials << ", \"inclination_deg\": " << number(m.inclinationDeg)
        << ", \"total_deg\": " << number(m.totalDeg) << ", \"heading_deg\": " << number(m.headingDeg)
        << ", \"heading_drift_abs_deg_per_min\": " << number(m.headingDriftDegPerMin) << "}\n    }";
  }
  out << "\n  ]\n}\n";
}

}  // namespace vreval
