#include "Evaluation.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>

#include "ParallelFor.h"
#include "Resample.h"

namespace vreval {

namespace {

const double kGravity = 9.81;  // m/s², for the |acc| − g trace only

Motion motionOf(const vrrec::Recording& rec) {
  Motion m;
  const std::size_t n = rec.samples.size();
  m.t.resize(n);
  m.rateDps.resize(n);
  m.accExcessMps2.resize(n);
  m.scored.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const vrrec::RecordingSample& s = rec.samples[i];
    m.t[i] = s.t;
    m.rateDps[i] = std::sqrt(s.gyr[0] * s.gyr[0] + s.gyr[1] * s.gyr[1] + s.gyr[2] * s.gyr[2]);
    m.accExcessMps2[i] = std::sqrt(s.acc[0] * s.acc[0] + s.acc[1] * s.acc[1] + s.acc[2] * s.acc[2]) - kGravity;
    m.scored[i] = s.scored;
  }
  return m;
}

TrialEvaluation evaluateTrial(const std::string& path, const std::vector<FilterRun>& runs, bool keepSeries,
                              std::FILE* progress, std::mutex& progressMutex, std::size_t index, std::size_t count,
                              double resampleHz) {
  const auto start = std::chrono::steady_clock::now();
  const vrrec::Recording rec = loadTrial(path, resampleHz);
  TrialEvaluation trial;
  trial.name = rec.name();
  trial.path = path;
  if (keepSeries) trial.motion = motionOf(rec);
  for (const FilterRun& run : runs) {
    if (progress) {
      std::lock_guard<std::mutex> lock(progressMutex);
      std::fprintf(progress, "[trial %zu/%zu] %s: %s\n", index + 1, count, trial.name.c_str(), run.label.c_str());
      std::fflush(progress);
    }
    std::string note;
    vrmetric::TrialResult r = scoreEstimates(rec, vrfilters::runFilter(*run.info, run.values, rec, &note));
    trial.notes.push_back(note);
    if (!keepSeries) r.series = vrmetric::ErrorSeries();
    trial.results.push_back(std::move(r));
  }
  trial.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return trial;
}

}  // namespace

vrmetric::TrialResult scoreEstimates(const vrrec::Recording& rec, const std::vector<Quaternion>& estimates) {
  const std::size_t n = rec.samples.size();
  std::vector<double> t(n);
  std::vector<vrmetric::Quatd> q(n), truth(n);
  std::vector<bool> scored(n);
  for (std::size_t i = 0; i < n; ++i) {
    const vrrec::RecordingSample& s = rec.samples[i];
    t[i] = s.t;
    truth[i] = vrmetric::Quatd{s.truth[0], s.truth[1], s.truth[2], s.truth[3]};
    scored[i] = s.scored;
    q[i] = vrmetric::Quatd{estimates[i].q[0], estimates[i].q[1], estimates[i].q[2], estimates[i].q[3]};
  }
  return vrmetric::scoreTrial(t, q, truth, scored);
}

vrrec::Recording loadTrial(const std::string& path, double resampleHz) {
  vrrec::Recording rec = vrrec::readRecording(path);
  if (!rec.hasTruth) throw vrrec::RecordingError(path, 0, 0, "has no truth columns (truth_w..truth_z): nothing to score");
  if (!rec.hasScored) throw vrrec::RecordingError(path, 0, 0, "has no scored column: nothing to score");
  if (resampleHz > 0.0) rec = resampleRecording(rec, resampleHz);
  // The metric uses the scored samples with finite truth: without one the trial has no figures, and
  // leaving it out of the means quietly would report fewer trials than given.
  // The same test as the metric's (vrmetric::scoreTrial).
  bool any = false;
  for (const vrrec::RecordingSample& s : rec.samples)
    if (s.scored && hostmath::isFinite(vrmetric::Quatd{s.truth[0], s.truth[1], s.truth[2], s.truth[3]})) {
      any = true;
      break;
    }
  if (!any)
    throw vrrec::RecordingError(path, 0, 0,
                                "no sample is scored (scored 1 with finite truth_w..truth_z): nothing to score");
  return rec;
}

Evaluation evaluate(const std::vector<std::string>& files, const std::vector<FilterRun>& runs, int threads,
                    bool keepSeries, std::FILE* progress, double resampleHz) {
  Evaluation ev;
  ev.runs = runs;
  ev.trials.resize(files.size());
  std::mutex mutex;  // progress lines
  parallelFor(files.size(), threads, [&](std::size_t i) {
    ev.trials[i] = evaluateTrial(files[i], runs, keepSeries, progress, mutex, i, files.size(), resampleHz);
  });
  for (std::size_t f = 0; f < runs.size(); ++f) {
    std::vector<vrmetric::TrialScore> scores;
    for (const TrialEvaluation& trial : ev.trials) scores.push_back(trial.results[f].score);
    ev.summaries.push_back(vrmetric::summarize(scores));
  }
  return ev;
}

}  // namespace vreval
