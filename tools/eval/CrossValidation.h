// Leave-one-trial-out cross-validation (vrduino-eval --cross-validate, docs/evaluation.md).
//
// Each filter setting of a small declared grid is run once on every trial and scored (the table).
// Then, for each trial k, the grid point with the lowest objective on the other trials is chosen
// and trial k is scored with it: a figure for k that nothing about k was used to choose. The
// selection is only arithmetic over the table, so a grid of P points costs P runs per trial.
//
// Objective (declared with the grid, one number in degrees): mean inclination + mean total error
// over the training trials (mean of per-trial RMS, as the BROAD summary), plus, for a filter that
// can hold its heading (9D), the mean |heading drift| times driftWeightMin: the heading the drift
// turns in that many minutes. Ties go to the earlier grid point.
#ifndef VRDUINO_TOOLS_CROSS_VALIDATION_H
#define VRDUINO_TOOLS_CROSS_VALIDATION_H

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "BroadMetric.h"
#include "FilterRegistry.h"
#include "RecordingFile.h"

namespace vreval {

// One setting searched over, with the values tried.
struct GridAxis {
  std::string option;          // a filter option name, e.g. "tau_acc_s"
  std::vector<double> values;  // in the order listed (earlier wins ties)
  // A data-adaptive component switched on and off by this axis (offValue = off): its rule is
  // checked (checkComponent) and reported.
  bool adaptive = false;
  double offValue = 0.0;
};

struct Grid {
  std::vector<GridAxis> axes;
  // The objective's drift term in minutes (0: inclination + total only). 6D: 0, because no 6D
  // filter can observe the heading it drifts in; 9D: 1 (the mode exists to hold north).
  double driftWeightMin = 0.0;
  // Every combination, the last axis varying fastest; each point holds only the grid's options.
  std::vector<vrfilters::OptionValues> points() const;
};

// The declared grid for the `recommended` filter (docs/evaluation.md lists it with the reasons).
Grid recommendedGrid();

// The declared grid for `recommended-9d` (docs/head-tracker.md, "9D"): the 9D settings and
// sensitivity_heading (the other 6D ones stay at the recommended defaults).
Grid recommended9dGrid();

// The declared grid of a filter by name (recommended, recommended-9d); an empty grid for others.
Grid declaredGrid(const std::string& filterName);

// Whether the option is a data-adaptive component in one of the declared grids (an axis given with
// --grid then counts as adaptive too, with the same off value 0).
bool isAdaptiveOption(const std::string& option);

// "tau_acc_s=1,1.5,2" → an axis (std::invalid_argument for a bad value or an empty list).
GridAxis parseGridAxis(const std::string& text);

// The figures of every grid point on every trial, and of the fixed settings.
struct CvTable {
  std::vector<std::string> trials;                         // names
  std::vector<vrfilters::OptionValues> points;             // grid settings
  std::vector<std::vector<vrmetric::TrialScore>> scores;   // [trial][point]
  std::vector<vrmetric::TrialScore> fixed;                 // [trial]: the fixed (default) settings
  double driftWeightMin = 0.0;                             // the grid's objective (runGrid copies Grid::driftWeightMin)
};

// Reads trial i (called once per trial, from worker threads).
using TrialLoader = std::function<vrrec::Recording(std::size_t index)>;

// Runs filter with base values overridden by each point of the grid, and with base alone, on
// every trial; trials in `threads` parallel threads, progress lines to progress (nullptr: none).
// The table takes the grid's objective (driftWeightMin). An empty grid has one point: base alone.
// Throws what the loader throws, std::invalid_argument for a point outside an option's range.
CvTable runGrid(std::size_t trialCount, const TrialLoader& load, const vrfilters::FilterInfo& filter,
                const vrfilters::OptionValues& base, const Grid& grid, int threads, std::FILE* progress);

// The objective of a summary (lower is better), degrees: inclination + total + driftWeightMin · |drift|.
double objective(const vrmetric::Summary& s, double driftWeightMin);

// The allowed grid point with the lowest objective over the trials marked in use.
std::size_t selectPoint(const CvTable& table, const std::vector<bool>& useTrial, const std::vector<bool>& allowedPoint);

// One held-out trial: the point chosen on the others and the trial's figures with it.
struct CvFold {
  std::size_t trial = 0;
  std::size_t point = 0;
  vrmetric::TrialScore score;
};

// Leave-one-trial-out over the allowed points (empty: all).
std::vector<CvFold> leaveOneTrialOut(const CvTable& table, const std::vector<bool>& allowedPoint = {});

std::vector<vrmetric::TrialScore> scoresOf(const std::vector<CvFold>& folds);

// The rule for a data-adaptive component: on by default only if, in cross-validation with
// the rest of the grid searched, having it on improves the mean objective and worsens no trial's
// inclination or total error by more than 10 % against having it off.
struct ComponentCheck {
  std::string option;
  std::vector<CvFold> on, off;
  vrmetric::Summary onMean, offMean;
  double worstRatio = 0.0;   // largest on/off ratio of a trial's inclination or total
  std::string worstTrial;
  bool improvesMean = false;
  bool passes = false;
};
// allowedPoint restricts both sides (empty: all points).
ComponentCheck checkComponent(const CvTable& table, const GridAxis& axis, const std::vector<bool>& allowedPoint = {});

// The rule applied to every adaptive axis of the grid by backward elimination: check each
// component not yet fixed (the others searched); if some fail, fix to off the one whose "off"
// costs least (the lowest cross-validated objective with it off; so a refinement of another
// component is fixed before that component), and check the rest again; stop when all that are
// left pass.
struct RuleOutcome {
  std::vector<std::vector<ComponentCheck>> rounds;  // the checks of each round
  std::vector<std::string> fixedOff;                 // in the order they were fixed
  std::vector<bool> allowedPoint;                    // the grid points left
};
RuleOutcome applyComponentRule(const CvTable& table, const Grid& grid);

// The table without trial k (its figures and its name), for a decision made inside a fold.
CvTable withoutTrial(const CvTable& table, std::size_t k);

// Leave one trial out with the rule nested inside each fold: for held-out trial k the rule is
// applied on the other trials only (their own leave-one-out inside), then the point is chosen on
// them among what the rule left, and k is scored with it. Nothing about k decides anything, the
// on/off decisions included. fixedOff[k] lists what the rule turned off in fold k.
struct NestedFolds {
  std::vector<CvFold> folds;
  std::vector<std::vector<std::string>> fixedOff;  // [fold]
};
NestedFolds nestedLeaveOneTrialOut(const CvTable& table, const Grid& grid);

}  // namespace vreval

#endif
