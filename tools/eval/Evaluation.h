// What vrduino-eval computes: every filter run on every trial and scored with the BROAD metric.
#ifndef VRDUINO_TOOLS_EVALUATION_H
#define VRDUINO_TOOLS_EVALUATION_H

#include <string>
#include <vector>

#include "BroadMetric.h"
#include "FilterRegistry.h"
#include "RecordingFile.h"

namespace vreval {

// One filter with its settings, as given on the command line ("comp" or "comp:alpha=0.9995").
struct FilterRun {
  std::string label;                 // as shown in the tables
  const vrfilters::FilterInfo* info = nullptr;
  vrfilters::OptionValues values;    // complete (resolveOptions)
};

// The motion of a trial, per sample, for the plots.
struct Motion {
  std::vector<double> t;              // s
  std::vector<double> rateDps;        // |gyr|
  std::vector<double> accExcessMps2;  // |acc| − 9.81
  std::vector<bool> scored;
};

struct TrialEvaluation {
  std::string name;
  std::string path;
  Motion motion;
  std::vector<vrmetric::TrialResult> results;  // one per filter, in the order of the runs
  std::vector<std::string> notes;              // the filters' notes (Filter::note), "" for none
  double seconds = 0.0;                        // wall time spent on this trial
};

struct Evaluation {
  std::vector<FilterRun> runs;
  std::vector<TrialEvaluation> trials;
  // Mean figures per filter (summarize of the per-trial scores).
  std::vector<vrmetric::Summary> summaries;
};

// Runs every filter on every recording, `threads` trials at a time. Progress lines go to
// progress (nullptr: none). Recordings are read inside, one trial at a time per thread; throws
// vrrec::RecordingError for a bad file.
// resampleHz > 0: every recording is first resampled to that rate (Resample.h).
Evaluation evaluate(const std::vector<std::string>& files, const std::vector<FilterRun>& runs, int threads,
                    bool keepSeries, std::FILE* progress, double resampleHz = 0.0);

// Reads a recording for scoring: it must have truth and a scored column; resampled when
// resampleHz > 0. Throws vrrec::RecordingError.
vrrec::Recording loadTrial(const std::string& path, double resampleHz);

// Scores a filter's estimates (one per sample of rec) against rec's truth with the BROAD metric.
vrmetric::TrialResult scoreEstimates(const vrrec::Recording& rec, const std::vector<Quaternion>& estimates);

}  // namespace vreval

#endif
