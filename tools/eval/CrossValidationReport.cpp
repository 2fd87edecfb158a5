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
  out << "each trial is scored with the grid point that minimises mean inclination + mean total (deg)";
  if (table.driftWeightMin > 0.0) out << " + " << num(table.driftWeightMin, 1) << " min x mean |drift| (deg/min)";
  out << " over the other " << (n - 1) << " trials\n\n";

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

  // The rule for the data-adaptive components first: it decides which points remain.
  const RuleOutcome rule = applyComponentRule(table, grid);
  for (std::size_t r = 0; r < rule.rounds.size(); ++r) {
    out << "data-adaptive components, round " << (r + 1) << " (rule: on by default only if, cross-validated with the\n"
        << "rest of the grid searched, it lowers the mean objective and worsens no trial's inclination or total\n"
        << "by more than 10 %; cross-validated means incl. / total / drift)\n";
    for (const ComponentCheck& c : rule.rounds[r]) {
      out << "  " << pad(c.option, 22, false) << " on:" << figures(c.onMean) << "   off:" << figures(c.offMean)
          << "   worst trial " << c.worstTrial << " on/off " << num(c.worstRatio, 3) << ", mean "
          << (c.improvesMean ? "better" : "not better") << " => " << (c.passes ? "passes" : "fails") << "\n";
    }
    if (r < rule.fixedOff.size()) out << "  => " << rule.fixedOff[r] << " fixed off; the rest checked again\n";
    out << "\n";
  }

  auto writeFolds = [&](const std::vector<CvFold>& folds, const std::vector<std::vector<std::string>>* offs) {
    out << pad("trial", w, false) << pad("cross-validated: incl.", 22, true) << pad("total", 7, true)
        << pad("drift", 8, true) << "   | fixed defaults: incl.  total   drift | setting chosen on the other trials\n";
    for (std::size_t i = 0; i < folds.size(); ++i) {
      const CvFold& f = folds[i];
      out << pad(table.trials[f.trial], w, false) << pad("", 8, true) << figures(f.score) << "   |" << pad("", 16, true)
          << figures(table.fixed[f.trial]) << " | " << describePoint(table.points[f.point]);
      if (offs) {
        out << " (rule in this fold: ";
        if ((*offs)[i].empty()) out << "all pass";
        for (std::size_t j = 0; j < (*offs)[i].size(); ++j) out << (j ? ", " : "") << (*offs)[i][j] << " off";
        out << ")";
      }
      out << "\n";
    }
    out << pad("mean of " + std::to_string(n) + " trials", w, false) << pad("", 8, true)
        << figures(vrmetric::summarize(scoresOf(folds))) << "   |" << pad("", 16, true)
        << figures(vrmetric::summarize(table.fixed)) << " | (drift: mean of |per-trial drift|)\n\n";
  };
  out << "cross-validated figures, the rule nested in each fold (for each held-out trial the rule and the\n"
      << "search ran on the other " << (n - 1) << " trials only: nothing about a trial chose its setting):\n";
  const NestedFolds nested = nestedLeaveOneTrialOut(table, grid);
  writeFolds(nested.folds, &nested.fixedOff);
  out << "for comparison, the rule decided once on all " << n << " trials (above; its decisions saw every trial),\n"
      << "then the search left one trial out";
  for (const std::string& o : rule.fixedOff) out << " (" << o << " off)";
  out << ":" << figures(vrmetric::summarize(scoresOf(leaveOneTrialOut(table, rule.allowedPoint)))) << "\n";
  if (!rule.fixedOff.empty()) {
    const vrmetric::Summary all = vrmetric::summarize(scoresOf(leaveOneTrialOut(table)));
    out << "for comparison, cross-validated over the whole grid (the rule not applied):" << figures(all) << "\n";
  }
  out << "\n";

  std::vector<bool> every(n, true);
  const std::size_t chosen = selectPoint(table, every, rule.allowedPoint);
  std::vector<vrmetric::TrialScore> col;
  for (std::size_t t = 0; t < n; ++t) col.push_back(table.scores[t][chosen]);
  out << "the same search on all " << n << " trials (rule applied) chooses: " << describePoint(table.points[chosen]) << "\n"
      << "  its figures on these trials (training figures, not a validation):" << figures(vrmetric::summarize(col)) << "\n";
}

}  // namespace vreval
