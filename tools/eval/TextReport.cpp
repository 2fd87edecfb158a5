#include <cmath>
#include <cstdio>
#include <string>

#include "Report.h"

namespace vreval {

namespace {

std::string fixed(double v, int decimals) {
  if (std::isnan(v)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

std::string padRight(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

std::string padLeft(const std::string& s, std::size_t width) {
  return s.size() >= width ? " " + s : std::string(width - s.size(), ' ') + s;
}

}  // namespace

void writeTextReport(std::ostream& out, const Evaluation& ev) {
  std::size_t nameWidth = 24;
  for (const TrialEvaluation& t : ev.trials) nameWidth = std::max(nameWidth, t.name.size() + 2);
  std::size_t labelWidth = 12;
  for (const FilterRun& r : ev.runs) labelWidth = std::max(labelWidth, r.label.size() + 2);
  const std::string head = padLeft("inclination °", 15) + padLeft("total °", 10) + padLeft("heading °", 11) +
                           padLeft("drift °/min", 13) + padLeft("samples", 9);
  for (std::size_t f = 0; f < ev.runs.size(); ++f) {
    out << "filter " << ev.runs[f].label << "\n";
    out << padRight("trial", nameWidth) << head << "\n";
    for (const TrialEvaluation& t : ev.trials) {
      const vrmetric::TrialScore& s = t.results[f].score;
      out << padRight(t.name, nameWidth) << padLeft(fixed(s.inclinationDeg, 2), 15) << padLeft(fixed(s.totalDeg, 2), 10)
          << padLeft(fixed(s.headingDeg, 2), 11) << padLeft(fixed(s.headingDriftDegPerMin, 2), 13)
          << padLeft(std::to_string(s.samples), 9) << "\n";
    }
    const vrmetric::Summary& m = ev.summaries[f];
    out << padRight("mean of " + std::to_string(m.trials) + " trials", nameWidth) << padLeft(fixed(m.inclinationDeg, 2), 15)
        << padLeft(fixed(m.totalDeg, 2), 10) << padLeft(fixed(m.headingDeg, 2), 11)
        << padLeft(fixed(m.headingDriftDegPerMin, 2), 13) << "   (drift: mean of |per-trial drift|)\n\n";
  }
  out << "summary (mean of per-trial figures; drift = mean of |per-trial drift|)\n";
  out << padRight("filter", labelWidth) << padLeft("inclination °", 15) << padLeft("total °", 10) << padLeft("heading °", 11)
      << padLeft("drift °/min", 13) << "\n";
  for (std::size_t f = 0; f < ev.runs.size(); ++f) {
    const vrmetric::Summary& m = ev.summaries[f];
    out << padRight(ev.runs[f].label, labelWidth) << padLeft(fixed(m.inclinationDeg, 2), 15)
        << padLeft(fixed(m.totalDeg, 2), 10) << padLeft(fixed(m.headingDeg, 2), 11)
        << padLeft(fixed(m.headingDriftDegPerMin, 2), 13) << "\n";
  }
}

}  // namespace vreval
