// vrduino-eval: scores filters on recordings with truth using the BROAD metric (docs/evaluation.md).
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "CommandLine.h"
#include "CrossValidation.h"
#include "CrossValidationReport.h"
#include "Evaluation.h"
#include "FilterRegistry.h"
#include "Report.h"

namespace {

const char* const kUsage =
    "usage: vrduino-eval [--filter NAME[,NAME...]]... [filter options] [--json] [--plot FILE.html]\n"
    "                    [--threads N] [--quiet] [--resample HZ] FILE_OR_DIR...\n"
    "       vrduino-eval --cross-validate [--filter NAME] [--grid OPTION=V1,V2,...]... [--cv-table]\n"
    "                    [filter options] [--threads N] [--quiet] [--resample HZ] FILE_OR_DIR...\n"
    "\n"
    "Runs filters on recordings with truth (CSV, see docs/evaluation.md) and scores them with the BROAD\n"
    "metric: inclination error, heading-aligned total error (RMS per trial, degrees) and heading drift\n"
    "(deg/min); a set of trials is summarised by the mean of the per-trial figures (drift: mean of the\n"
    "absolute per-trial drift). A folder stands for every *.csv in it.\n"
    "\n"
    "  --filter SPEC     filters to compare, comma-separated or repeated; default: every filter. A SPEC is\n"
    "                    NAME or NAME:OPTION=VALUE[:OPTION=VALUE...], e.g. comp:alpha=0.9995, so one\n"
    "                    run can compare a filter at several settings\n"
    "  --OPTION VALUE    a filter setting (below) for every selected filter that has it\n"
    "  --json            print the figures as JSON instead of tables\n"
    "  --plot FILE.html  also write a self-contained HTML report: per trial, each filter's inclination\n"
    "                    and heading error over time above the motion\n"
    "  --threads N       trials evaluated in parallel (default 2)\n"
    "  --quiet           no progress lines on stderr\n"
    "  --resample HZ     resample every recording first: a lower rate must be the recording's divided by a\n"
    "                    whole number (the gyro averaged over each block, the last sample's accelerometer;\n"
    "                    285.7 Hz -> 142.9 or 95.2), a higher one is made by\n"
    "                    holding the gyro and interpolating the accelerometer and the truth (e.g. 1000)\n"
    "  --help            this text\n"
    "\n"
    "Cross-validation (one filter, default recommended; recommended-9d has its own grid):\n"
    "  --cross-validate  leave one trial out: every point of a small grid of settings is run once on every\n"
    "                    trial; each trial is then scored with the point that has the lowest mean\n"
    "                    inclination + mean total error on the OTHER trials (recommended-9d: + 1 min x\n"
    "                    mean |heading drift|, the mode is there to hold north). Prints per trial these\n"
    "                    cross-validated figures next to the fixed defaults' (filter options given on the\n"
    "                    command line change the defaults and the base of every point), their means, the\n"
    "                    rule check of each data-adaptive component and the point chosen on all trials.\n"
    "                    The headline is nested: in each fold the rule also runs on the other trials only\n"
    "  --grid OPT=V,...  replace the declared grid's axes (below) by these (repeat for more axes); the\n"
    "                    filter's objective stays\n"
    "  --cv-table        also print the figures of every grid point on every trial\n"
    "\n"
    "Exit status: 0 on success, 1 for a bad recording (the message names file, line and column),\n"
    "2 for a bad command line.\n\n";

using vrfilters::UsageError;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!s.empty() && s.back() == sep) parts.push_back("");
  return parts;
}

// "comp:alpha=0.9995" → the filter and its own settings.
vreval::FilterRun parseSpec(const std::string& spec, const vrfilters::OptionValues& global) {
  const std::vector<std::string> parts = split(spec, ':');
  if (parts.empty() || parts[0].empty()) throw UsageError("--filter: empty filter name");
  vreval::FilterRun run;
  run.label = spec;
  run.info = vrfilters::findFilter(parts[0]);
  if (run.info == nullptr) throw UsageError("--filter: unknown filter '" + parts[0] + "' (see --help)");
  vrfilters::OptionValues values = global;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const std::size_t eq = parts[i].find('=');
    if (eq == std::string::npos) throw UsageError("--filter " + spec + ": expected OPTION=VALUE, got '" + parts[i] + "'");
    const std::string name = parts[i].substr(0, eq);
    bool known = false;
    for (const vrfilters::FilterOption& o : run.info->options) known = known || o.name == name;
    if (!known) throw UsageError("--filter " + spec + ": filter " + run.info->name + " has no option '" + name + "'");
    try {
      values[name] = vrfilters::parseOptionValue(name, parts[i].substr(eq + 1));
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  try {
    run.values = vrfilters::resolveOptions(*run.info, values);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return run;
}

std::vector<std::string> collectFiles(const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      std::vector<std::string> found;
      for (const fs::directory_entry& e : fs::directory_iterator(in, ec)) {
        if (e.is_regular_file(ec) && e.path().extension() == ".csv") found.push_back(e.path().string());
      }
      if (ec) throw vrrec::RecordingError(in, 0, 0, "cannot list the folder: " + ec.message());
      if (found.empty()) throw vrrec::RecordingError(in, 0, 0, "the folder holds no *.csv recording");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else {
      files.push_back(in);  // readRecording reports a missing file
    }
  }
  return files;
}

int crossValidation(const std::vector<std::string>& specs, const vrfilters::OptionValues& global,
                    const std::vector<std::string>& globalNames, std::vector<vreval::GridAxis> axes, bool printTable,
                    bool json, const std::string& plotPath, int threads, bool quiet, double resampleHz,
                    const std::vector<std::string>& inputs) {
  if (json || !plotPath.empty()) throw UsageError("--cross-validate prints a text report only (no --json, no --plot)");
  if (specs.size() > 1) throw UsageError("--cross-validate takes one filter (--filter NAME)");
  const std::string name = specs.empty() ? std::string("recommended") : specs[0];
  if (name.find(':') != std::string::npos)
    throw UsageError("--cross-validate: give the filter's fixed settings as options (--OPTION VALUE), not in --filter");
  const vrfilters::FilterInfo* info = vrfilters::findFilter(name);
  if (info == nullptr) throw UsageError("--filter: unknown filter '" + name + "' (see --help)");
  for (const std::string& n : globalNames) {
    bool has = false;
    for (const vrfilters::FilterOption& o : info->options) has = has || o.name == n;
    if (!has) throw UsageError("--" + n + " is not a setting of filter " + name);
  }
  // The filter's declared grid; --grid replaces its axes, not its objective.
  vreval::Grid grid = vreval::declaredGrid(name);
  if (!axes.empty()) {
    grid.axes = axes;
  } else if (grid.axes.empty()) {
    throw UsageError("--cross-validate: filter " + name + " has no declared grid; give one with --grid OPTION=V1,V2,...");
  }
  for (vreval::GridAxis& a : grid.axes) {
    bool has = false;
    for (const vrfilters::FilterOption& o : info->options) has = has || o.name == a.option;
    if (!has) throw UsageError("--grid: filter " + name + " has no option '" + a.option + "'");
    if (!axes.empty() && vreval::isAdaptiveOption(a.option)) a.adaptive = true;
  }
  const std::vector<vrfilters::OptionValues> points = grid.points();
  try {  // every point within the options' ranges before the long work
    for (const vrfilters::OptionValues& p : points) {
      vrfilters::OptionValues v = global;
      for (const auto& kv : p) v[kv.first] = kv.second;
      vrfilters::resolveOptions(*info, v);
    }
    vrfilters::resolveOptions(*info, global);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const std::vector<std::string> files = collectFiles(inputs);
  if (files.size() < 3) throw UsageError("--cross-validate needs at least 3 trials, got " + std::to_string(files.size()));
  if (!quiet)
    std::fprintf(stderr, "cross-validation: %zu trials x %zu grid points (+ defaults) of %s on %d threads\n",
                 files.size(), points.size(), name.c_str(), threads);
  const vreval::CvTable table = vreval::runGrid(
      files.size(), [&](std::size_t i) { return vreval::loadTrial(files[i], resampleHz); }, *info, global, grid,
      threads, quiet ? nullptr : stderr);
  vreval::writeCrossValidationReport(std::cout, name, grid, table, printTable);
  std::cout.flush();
  return std::cout ? 0 : 1;
}

int run(int argc, char** argv) {
  std::vector<std::string> specs, inputs;
  vrfilters::OptionValues global;
  std::vector<std::string> globalNames;
  bool json = false, quiet = false;
  std::string plotPath;
  int threads = 2;
  bool crossValidate = false, cvTable = false;
  std::vector<vreval::GridAxis> gridAxes;
  double resampleHz = 0.0;
  vrfilters::ArgCursor args(argc, argv);
  while (args.next()) {
    const std::string& arg = args.arg();
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      for (const char* filterName : {"recommended", "recommended-9d"}) {
        std::cout << "Declared cross-validation grid of " << filterName << " (* = data-adaptive, off = 0):\n  ";
        const vreval::Grid grid = vreval::declaredGrid(filterName);
        for (std::size_t a = 0; a < grid.axes.size(); ++a) {
          std::cout << (a ? " x " : "") << grid.axes[a].option << (grid.axes[a].adaptive ? "*" : "") << " {";
          for (std::size_t v = 0; v < grid.axes[a].values.size(); ++v) std::cout << (v ? "," : "") << grid.axes[a].values[v];
          std::cout << "}";
        }
        std::cout << "; objective: mean inclination + mean total";
        if (grid.driftWeightMin > 0.0) std::cout << " + " << grid.driftWeightMin << " min x mean |drift|";
        std::cout << "\n";
      }
      std::cout << "(recommended-9d: its other 6D settings stay at the recommended defaults; the BROAD metric is the same for 6D\n"
                   "and 9D filters: one constant heading offset per trial is removed, which for a 9D filter is the\n"
                   "offset between magnetic north and the reference's frame, so heading error and drift show how\n"
                   "well it holds north)\n\n"
                << vrfilters::describeFilters();
      return 0;
    } else if (arg == "--filter") {
      for (const std::string& s : split(args.value(), ',')) specs.push_back(s);
    } else if (arg == "--json") {
      json = true;
    } else if (arg == "--quiet") {
      quiet = true;
    } else if (arg == "--plot") {
      plotPath = args.value();
      if (plotPath.empty()) throw UsageError("--plot needs a file name");
    } else if (arg == "--cross-validate") {
      crossValidate = true;
    } else if (arg == "--cv-table") {
      cvTable = true;
    } else if (arg == "--grid") {
      try {
        gridAxes.push_back(vreval::parseGridAxis(args.value()));
      } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
      }
    } else if (arg == "--resample") {
      const std::string v = args.value();
      char* end = nullptr;
      const double hz = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(hz >= 1.0 && hz <= 100000.0))
        throw UsageError("--resample: expected a rate in Hz from 1 to 100000, got '" + v + "'");
      resampleHz = hz;
    } else if (arg == "--threads") {
      const std::string v = args.value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 1 || n > 64) throw UsageError("--threads: expected 1 to 64, got '" + v + "'");
      threads = static_cast<int>(n);
    } else if (args.isLongOption()) {
      args.takeFilterSetting(global, globalNames);
    } else if (args.isPositional()) {
      inputs.push_back(args.raw());
    } else {
      throw UsageError("unknown option " + arg + " (see --help)");
    }
  }
  if (inputs.empty()) throw UsageError("no recording given");
  if (!crossValidate && (cvTable || !gridAxes.empty()))
    throw UsageError(std::string(cvTable ? "--cv-table" : "--grid") + " needs --cross-validate");
  if (crossValidate) return crossValidation(specs, global, globalNames, gridAxes, cvTable, json, plotPath,
                                            threads, quiet, resampleHz, inputs);
  if (specs.empty()) {
    for (const vrfilters::FilterInfo& f : vrfilters::filterRegistry()) specs.push_back(f.name);
  }
  std::vector<vreval::FilterRun> runs;
  for (const std::string& s : specs) runs.push_back(parseSpec(s, global));
  for (const std::string& name : globalNames) {
    bool used = false;
    for (const vreval::FilterRun& r : runs)
      for (const vrfilters::FilterOption& o : r.info->options) used = used || o.name == name;
    if (!used) throw UsageError("--" + name + " is not a setting of any selected filter");
  }
  const std::vector<std::string> files = collectFiles(inputs);
  const vreval::Evaluation ev =
      vreval::evaluate(files, runs, threads, !plotPath.empty(), quiet ? nullptr : stderr, resampleHz);
  // The filters' notes (a 9D filter that ran as 6D, ...): on stderr, even with --quiet, since they
  // say what the figures mean.
  for (const vreval::TrialEvaluation& t : ev.trials)
    for (std::size_t i = 0; i < t.notes.size() && i < ev.runs.size(); ++i)
      if (!t.notes[i].empty())
        std::fprintf(stderr, "vrduino-eval: note: %s, %s: %s\n", t.name.c_str(), ev.runs[i].label.c_str(), t.notes[i].c_str());
  if (json) {
    vreval::writeJsonReport(std::cout, ev);
  } else {
    vreval::writeTextReport(std::cout, ev);
  }
  if (!plotPath.empty()) {
    std::ofstream out(plotPath, std::ios::binary);
    if (out) vreval::writeHtmlReport(out, ev);
    out.flush();
    if (!out) throw vrrec::RecordingError(plotPath, 0, 0, "cannot write the HTML report");
    if (!quiet) std::fprintf(stderr, "wrote %s\n", plotPath.c_str());
  }
  std::cout.flush();
  return std::cout ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "vrduino-eval: %s\n(run vrduino-eval --help for the options)\n", e.what());
    return 2;
  } catch (const vrrec::RecordingError& e) {
    std::fprintf(stderr, "vrduino-eval: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vrduino-eval: %s\n", e.what());
    return 1;
  }
}
