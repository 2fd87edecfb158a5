#include "CrossValidation.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "Evaluation.h"
#include "ParallelFor.h"

namespace vreval {

std::vector<vrfilters::OptionValues> Grid::points() const {
  std::vector<vrfilters::OptionValues> out(1);
  for (const GridAxis& axis : axes) {
    std::vector<vrfilters::OptionValues> next;
    for (const vrfilters::OptionValues& p : out) {
      for (double v : axis.values) {
        vrfilters::OptionValues q = p;
        q[axis.option] = v;
        next.push_back(q);
      }
    }
    out.swap(next);
  }
  return out;
}

Grid recommendedGrid() {
  Grid g;
  // Tilt: the gravity low-pass time constant (VQF's default is 3 s, ours was 1.5 s), around the
  // range where linear acceleration and gyro drift trade off.
  g.axes.push_back(GridAxis{"tau_acc_s", {1.0, 1.5, 2.0, 3.0}, false, 0.0});
  // The data-adaptive components, each on or off: the gyro-scale estimation (at the time constant
  // chosen in the first version), whether its correction also turns the heading or only the tilt,
  // and the bias estimation in motion.
  g.axes.push_back(GridAxis{"tau_sensitivity_s", {0.0, 10.0}, true, 0.0});
  g.axes.push_back(GridAxis{"sensitivity_heading", {0.0, 1.0}, true, 0.0});
  g.axes.push_back(GridAxis{"tau_bias_motion_s", {0.0, 300.0}, true, 0.0});
  return g;
}

Grid recommended9dGrid() {
  Grid g;
  // The heading correction's time constant around VQF's 10 s (its magnetometer time constant, and
  // this mode's first default), a factor 2 each way: shorter follows the field's local deviations,
  // longer lets the gyro drift show.
  g.axes.push_back(GridAxis{"tau_mag_s", {5.0, 10.0, 20.0}, false, 0.0});
  // The 9D mode is there to hold north, so its objective counts the drift: + 1 min · |drift|
  // (issue 13's three figures; decided in the round after the first 9D validation, see
  // docs/head-tracker.md, "9D").
  g.driftWeightMin = 1.0;
  // The data-adaptive parts, each on or off: the gyro bias learnt from the heading corrections (at
  // 40 s: 4 · tau_mag_s for VQF's 10 s, the critically damped loop; more damped for shorter ones).
  g.axes.push_back(GridAxis{"tau_mag_gyr_bias_s", {0.0, 40.0}, true, 0.0});
  // The one 6D setting looked at again: the learnt gyro scale applied to the heading too. In 6D it
  // failed the rule (two trials worse by 40 %, the heading then turned by a scale error nothing
  // checked); in 9D the magnetometer checks the heading, and a smaller gyro heading drift is less
  // for the heading correction to lag behind.
  g.axes.push_back(GridAxis{"sensitivity_heading", {0.0, 1.0}, true, 0.0});
  return g;
}

Grid declaredGrid(const std::string& filterName) {
  if (filterName == "recommended") return recommendedGrid();
  if (filterName == "recommended-9d") return recommended9dGrid();
  return Grid();
}

bool isAdaptiveOption(const std::string& option) {
  for (const Grid& g : {recommendedGrid(), recommended9dGrid()})
    for (const GridAxis& a : g.axes)
      if (a.adaptive && a.option == option) return true;
  return false;
}

GridAxis parseGridAxis(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("--grid: expected OPTION=V1,V2,..., got '" + text + "'");
  GridAxis axis;
  axis.option = text.substr(0, eq);
  std::istringstream in(text.substr(eq + 1));
  std::string part;
  while (std::getline(in, part, ',')) axis.values.push_back(vrfilters::parseOptionValue(axis.option, part));
  if (axis.values.empty()) throw std::invalid_argument("--grid " + axis.option + ": no values");
  return axis;
}

namespace {

vrmetric::TrialScore score(const vrfilters::FilterInfo& filter, const vrfilters::OptionValues& values,
                           const vrrec::Recording& rec) {
  return scoreEstimates(rec, vrfilters::runFilter(filter, values, rec)).score;
}

}  // namespace

CvTable runGrid(std::size_t trialCount, const TrialLoader& load, const vrfilters::FilterInfo& filter,
                const vrfilters::OptionValues& base, const Grid& grid, int threads, std::FILE* progress) {
  const std::vector<vrfilters::OptionValues> points = grid.points();
  CvTable table;
  table.points = points;
  table.driftWeightMin = grid.driftWeightMin;
  table.trials.resize(trialCount);
  table.scores.assign(trialCount, std::vector<vrmetric::TrialScore>(points.size()));
  table.fixed.resize(trialCount);
  // Every point's complete option set, checked before any work.
  std::vector<vrfilters::OptionValues> resolved;
  for (const vrfilters::OptionValues& p : points) {
    vrfilters::OptionValues v = base;
    for (const auto& kv : p) v[kv.first] = kv.second;
    resolved.push_back(vrfilters::resolveOptions(filter, v));
  }
  const vrfilters::OptionValues fixed = vrfilters::resolveOptions(filter, base);
  std::atomic<std::size_t> done(0);
  std::mutex mutex;  // progress lines
  const auto start = std::chrono::steady_clock::now();
  parallelFor(trialCount, threads, [&](std::size_t i) {
    const vrrec::Recording rec = load(i);
    table.trials[i] = rec.name();
    table.fixed[i] = score(filter, fixed, rec);
    for (std::size_t p = 0; p < resolved.size(); ++p) table.scores[i][p] = score(filter, resolved[p], rec);
    const std::size_t finished = done.fetch_add(1) + 1;
    if (progress) {
      std::lock_guard<std::mutex> lock(mutex);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(progress, "[cv %zu/%zu] %s: %zu grid points + defaults scored (%.1f s so far)\n", finished,
                   trialCount, table.trials[i].c_str(), resolved.size(), s);
      std::fflush(progress);
    }
  });
  return table;
}

double objective(const vrmetric::Summary& s, double driftWeightMin) {
  return s.inclinationDeg + s.totalDeg + driftWeightMin * s.headingDriftDegPerMin;
}

std::size_t selectPoint(const CvTable& table, const std::vector<bool>& useTrial, const std::vector<bool>& allowedPoint) {
  std::size_t best = table.points.size();
  double bestJ = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < table.points.size(); ++p) {
    if (!allowedPoint.empty() && !allowedPoint[p]) continue;
    std::vector<vrmetric::TrialScore> s;
    for (std::size_t t = 0; t < table.trials.size(); ++t)
      if (useTrial[t]) s.push_back(table.scores[t][p]);
    const double j = objective(vrmetric::summarize(s), table.driftWeightMin);
    if (j < bestJ) {  // NaN never wins
      bestJ = j;
      best = p;
    }
  }
  if (best == table.points.size()) throw std::invalid_argument("cross-validation: no grid point has finite figures");
  return best;
}

std::vector<CvFold> leaveOneTrialOut(const CvTable& table, const std::vector<bool>& allowedPoint) {
  if (table.trials.size() < 2) throw std::invalid_argument("cross-validation needs at least two trials");
  std::vector<CvFold> folds;
  for (std::size_t k = 0; k < table.trials.size(); ++k) {
    std::vector<bool> use(table.trials.size(), true);
    use[k] = false;
    CvFold f;
    f.trial = k;
    f.point = selectPoint(table, use, allowedPoint);
    f.score = table.scores[k][f.point];
    folds.push_back(f);
  }
  return folds;
}

std::vector<vrmetric::TrialScore> scoresOf(const std::vector<CvFold>& folds) {
  std::vector<vrmetric::TrialScore> s;
  for (const CvFold& f : folds) s.push_back(f.score);
  return s;
}

ComponentCheck checkComponent(const CvTable& table, const GridAxis& axis, const std::vector<bool>& allowedPoint) {
  ComponentCheck c;
  c.option = axis.option;
  std::vector<bool> on(table.points.size()), off(table.points.size());
  for (std::size_t p = 0; p < table.points.size(); ++p) {
    const double v = table.points[p].at(axis.option);
    const bool allowed = allowedPoint.empty() || allowedPoint[p];
    off[p] = allowed && v == axis.offValue;
    on[p] = allowed && v != axis.offValue;
  }
  c.on = leaveOneTrialOut(table, on);
  c.off = leaveOneTrialOut(table, off);
  c.onMean = vrmetric::summarize(scoresOf(c.on));
  c.offMean = vrmetric::summarize(scoresOf(c.off));
  c.improvesMean = objective(c.onMean, table.driftWeightMin) < objective(c.offMean, table.driftWeightMin);
  for (std::size_t k = 0; k < c.on.size(); ++k) {
    const double ri = c.on[k].score.inclinationDeg / c.off[k].score.inclinationDeg;
    const double rt = c.on[k].score.totalDeg / c.off[k].score.totalDeg;
    const double r = std::fmax(ri, rt);
    if (r > c.worstRatio || std::isnan(r)) {
      c.worstRatio = r;
      c.worstTrial = table.trials[k];
    }
  }
  c.passes = c.improvesMean && c.worstRatio <= 1.10;
  return c;
}

RuleOutcome applyComponentRule(const CvTable& table, const Grid& grid) {
  RuleOutcome r;
  r.allowedPoint.assign(table.points.size(), true);
  std::vector<const GridAxis*> open;
  for (const GridAxis& a : grid.axes) {
    bool hasOn = false, hasOff = false;
    for (double v : a.values) (v == a.offValue ? hasOff : hasOn) = true;
    if (a.adaptive && hasOn && hasOff) open.push_back(&a);
  }
  while (!open.empty()) {
    std::vector<ComponentCheck> round;
    std::size_t worst = open.size();
    for (std::size_t i = 0; i < open.size(); ++i) {
      round.push_back(checkComponent(table, *open[i], r.allowedPoint));
      const ComponentCheck& c = round.back();
      // Of the failing ones, the one whose "off" costs least (lowest cross-validated objective
      // with it off) goes first: a refinement of another component goes before that component.
      if (!c.passes && (worst == open.size() || objective(c.offMean, table.driftWeightMin) <
                                                       objective(round[worst].offMean, table.driftWeightMin)))
        worst = i;
    }
    r.rounds.push_back(round);
    if (worst == open.size()) break;  // all pass
    const GridAxis& a = *open[worst];
    for (std::size_t p = 0; p < table.points.size(); ++p)
      if (table.points[p].at(a.option) != a.offValue) r.allowedPoint[p] = false;
    r.fixedOff.push_back(a.option);
    open.erase(open.begin() + static_cast<std::ptrdiff_t>(worst));
  }
  return r;
}

CvTable withoutTrial(const CvTable& table, std::size_t k) {
  CvTable t;
  t.points = table.points;
  t.driftWeightMin = table.driftWeightMin;
  for (std::size_t i = 0; i < table.trials.size(); ++i) {
    if (i == k) continue;
    t.trials.push_back(table.trials[i]);
    t.scores.push_back(table.scores[i]);
    if (i < table.fixed.size()) t.fixed.push_back(table.fixed[i]);
  }
  return t;
}

NestedFolds nestedLeaveOneTrialOut(const CvTable& table, const Grid& grid) {
  // The rule's own leave-one-out needs two trials, so the outer fold needs three.
  if (table.trials.size() < 3) throw std::invalid_argument("nested cross-validation needs at least three trials");
  NestedFolds out;
  for (std::size_t k = 0; k < table.trials.size(); ++k) {
    const RuleOutcome rule = applyComponentRule(withoutTrial(table, k), grid);
    std::vector<bool> use(table.trials.size(), true);
    use[k] = false;
    CvFold f;
    f.trial = k;
    f.point = selectPoint(table, use, rule.allowedPoint);
    f.score = table.scores[k][f.point];
    out.folds.push_back(f);
    out.fixedOff.push_back(rule.fixedOff);
  }
  return out;
}

}  // namespace vreval
