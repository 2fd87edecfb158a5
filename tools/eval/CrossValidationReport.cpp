// vrduino-eval --cross-validate: the text report of a cross-validation (CrossValidation.h).
#include "CrossValidationReport.h"

#include <cmath>
#include <cstdio>

namespace vreval {

namespace {

std::string num(double v, int decimals = 2) {
  if (std::isnan(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::string pad(const std::string& s, std::size_t w, bool left) {
  if (s.size() >= w) return left ? " " + s : s + " ";
  return left ? std::string(w - s.size(), ' ') + s : s + std::string(w - s.size(), ' ');
}

std::string figures(const vrmetric::TrialScore& s) {
  return pad(num(s.inclinationDeg), 7, true) + pad(num(s.totalDeg), 7, true) + pad(num(s.headingDriftDegPerMin), 8, true);
}

std::string figures(const vrmetric::Summary& s) {
  return pad(num(s.inclinationDeg), 7, true) + pad(num(s.totalDeg), 7, true) + pad(num(s.headingDriftDegPerMin), 8, true);
}

}  // namespace

std::string describePoint(const vrfilters::OptionValues& p) {
  std::string s;
  for (const auto& kv : p) {
    char b[64];
    std::snprintf(b, sizeof b, "%s%s=%g", s.empty() ? "" : " ", kv.first.c_str(), kv.second);
    s += b;
  }
  return s;
}

void writeCrossValidationReport(std::ostream& out, const std::string& filterName, const Grid& grid, const CvTable& table,
                                bool printTable) {
  const std::size_t n = table.trials.size();
  std::size_t w = 24;
  for (const std::string& t : table.trials) w = std::max(w, t.size() + 2);
  out << "cross-validation, leave one trial out: filter " << filterName << ", " << table.points.size()
      << " grid points (";
  for (std::size_t a = 0; a < grid.axes.size(); ++a) {
    out << (a ? " x " : "") << grid.axes[a].option << " {";
    for (std::size_t v = 0; v < grid.axes[a].values.size(); ++v) {
      char b[32];
      std::snprintf(b, sizeof b, "%s%g", v ? "," : "", grid.axes[a].values[v]);
      out << b;
    }
    out << "}";
  }
  out << ")\n";
  out << "each trial is scored with the grid point that minimises mean inclination + mean total (deg) over the other "
      << (n - 1) << " trials\n\n";

  if (printTable) {
    out << "table: every grid point on every trial (inclination ° / total ° / drift °/min)\n";
    for (std::size_t p = 0; p < table.points.size(); ++p) {
      out << "point " << p << ": " << describePoint(table.points[p]) << "\n";
      for (std::size_t t = 0; t < n; ++t) out << "  " << pad(table.trials[t], w, false) << figures(table.scores[t][p]) << "\n";
      std::vector<vrmetric::TrialScore> col;
      for (std::size_t t = 0; t < n; ++t) col.push_back(table.scores[t][p]);
      out << "  " << pad("mean", w, false) << figures(vrmetric::summarize(col)) << "\n";
    }
    out << "\n";
  }

  const std::vector<CvFold> folds = leaveOneTrialOut(table);
  out << pad("trial", w, false) << pad("cross-validated: incl.", 22, true) << pad("total", 7, true)
      << pad("drift", 8, true) << "   | fixed defaults: incl.  total   drift | setting chosen on the other trials\n";
  for (const CvFold& f : folds) {
    out << pad(table.trials[f.trial], w, false) << pad("", 8, true) << figures(f.score) << "   |" << pad("", 16, true)
        << figures(table.fixed[f.trial]) << " | " << describePoint(table.points[f.point]) << "\n";
  }
  out << pad("mean of " + std::to_string(n) + " trials", w, false) << pad("", 8, true)
      << figures(vrmetric::summarize(scoresOf(folds))) << "   |" << pad("", 16, true)
      << figures(vrmetric::summarize(table.fixed)) << " | (drift: mean of |per-trial drift|)\n\n";

  for (const GridAxis& axis : grid.axes) {
    if (!axis.adaptive) continue;
    bool hasOn = false, hasOff = false;
    for (double v : axis.values) (v == axis.offValue ? hasOff : hasOn) = true;
    if (!hasOn || !hasOff) continue;
    const ComponentCheck c = checkComponent(table, axis);
    out << "data-adaptive component " << axis.option << " (rule: on by default only if, cross-validated, it lowers the\n"
        << "mean objective and worsens no trial's inclination or total by more than 10 %)\n";
    out << "  cross-validated with it on : " << figures(c.onMean) << "\n";
    out << "  cross-validated with it off: " << figures(c.offMean) << "\n";
    out << "  worst trial: " << c.worstTrial << ", on/off = " << num(c.worstRatio, 3) << "; mean objective "
        << (c.improvesMean ? "lower" : "not lower") << " with it on => "
        << (c.passes ? "passes: may be on by default" : "fails: off by default") << "\n\n";
  }

  std::vector<bool> all(n, true);
  const std::size_t chosen = selectPoint(table, all, {});
  std::vector<vrmetric::TrialScore> col;
  for (std::size_t t = 0; t < n; ++t) col.push_back(table.scores[t][chosen]);
  out << "the same search on all " << n << " trials chooses: " << describePoint(table.points[chosen]) << "\n"
      << "  its figures on these trials (training figures, not a validation):" << figures(vrmetric::summarize(col)) << "\n";
}

}  // namespace vreval
