// vrduino-replay: runs one filter over a recording and writes its orientation per sample as CSV.
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "CommandLine.h"
#include "FilterRegistry.h"
#include "RecordingFile.h"

namespace {

const char* const kUsage =
    "usage: vrduino-replay [--filter NAME] [filter options] RECORDING.csv\n"
    "\n"
    "Runs one filter over a recording (CSV, see docs/evaluation.md) and writes to stdout a header\n"
    "t_s,w,x,y,z and one row per input sample: the estimated orientation, a unit quaternion mapping\n"
    "sensor coordinates to the y-up world (scalar first).\n"
    "\n"
    "  --filter NAME     the filter to run (below)\n"
    "  --OPTION VALUE    a setting of that filter (also --OPTION=VALUE)\n"
    "  --help            this text\n"
    "\n"
    "Exit status: 0 on success, 1 for a bad recording (the message names file, line and column),\n"
    "2 for a bad command line.\n\n";

using vrfilters::UsageError;

int run(int argc, char** argv) {
  std::string filterName = vrfilters::defaultFilterName();
  const std::string usage = std::string(kUsage) + "Without --filter: " + filterName + ".\n\n" + vrfilters::describeFilters();
  std::string input;
  vrfilters::OptionValues given;
  std::vector<std::string> givenNames;
  vrfilters::ArgCursor args(argc, argv);
  while (args.next()) {
    const std::string& arg = args.arg();
    if (arg == "--help" || arg == "-h") {
      std::cout << usage;
      return 0;
    } else if (arg == "--filter") {
      filterName = args.value();
    } else if (args.isLongOption()) {
      args.takeFilterSetting(given, givenNames);
    } else if (!args.isPositional()) {
      throw UsageError("unknown option " + arg + " (see --help)");
    } else {
      if (!input.empty()) throw UsageError("one recording only (got " + input + " and " + arg + ")");
      input = arg;
    }
  }
  // The filter first: a recording given as its name (--filter FILE.csv) is named as such, not
  // reported as "no recording".
  const vrfilters::FilterInfo* filter = vrfilters::findFilter(filterName);
  if (filter == nullptr) throw UsageError("unknown filter '" + filterName + "' (see --help)");
  if (input.empty()) throw UsageError("no recording given");
  for (const std::string& name : givenNames) {
    bool known = false;
    for (const vrfilters::FilterOption& o : filter->options) known = known || o.name == name;
    if (!known) throw UsageError("--" + name + " is not a setting of filter " + filter->name);
  }
  try {
    vrfilters::resolveOptions(*filter, given);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const vrrec::Recording rec = vrrec::readRecording(input);
  std::string note;
  const std::vector<Quaternion> q = vrfilters::runFilter(*filter, given, rec, &note);
  if (!note.empty()) std::fprintf(stderr, "vrduino-replay: %s: %s: %s\n", input.c_str(), filter->name.c_str(), note.c_str());
  std::string out;
  out.reserve(rec.samples.size() * 56 + 16);
  out += "t_s,w,x,y,z\n";
  char line[160];
  for (std::size_t i = 0; i < q.size(); ++i) {
    const int n = std::snprintf(line, sizeof line, "%.6f,%.7f,%.7f,%.7f,%.7f\n", rec.samples[i].t,
                                static_cast<double>(q[i].q[0]), static_cast<double>(q[i].q[1]),
                                static_cast<double>(q[i].q[2]), static_cast<double>(q[i].q[3]));
    out.append(line, static_cast<std::size_t>(n));
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, "vrduino-replay: cannot write the output\n");
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "vrduino-replay: %s\n(run vrduino-replay --help for the options)\n", e.what());
    return 2;
  } catch (const vrrec::RecordingError& e) {
    std::fprintf(stderr, "vrduino-replay: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vrduino-replay: %s\n", e.what());
    return 1;
  }
}
