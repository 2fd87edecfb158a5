// The filters the tools (vrduino-replay, vrduino-eval) can run on a recording, each with a name,
// a description and settings with units. A filter runs sample by sample and gives, after each
// sample, its orientation estimate mapping sensor coordinates to the y-up world.
//
// Adding a filter: write a FilterInfo factory in its own file (see GyrFilter.cpp), declare it in
// BuiltinFilters.h and list it in filterRegistry() (FilterRegistry.cpp). Its options become
// command-line options `--NAME VALUE` of both tools and are listed by their --help.
#ifndef VRDUINO_HOST_FILTER_REGISTRY_H
#define VRDUINO_HOST_FILTER_REGISTRY_H

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "VrduinoQuaternion.h"
#include "RecordingFile.h"

namespace vrfilters {

// One setting of a filter.
struct FilterOption {
  std::string name;         // the command-line name without "--", with its unit: "alpha", "tau_acc_s"
  std::string unit;         // "1" for a plain number, "s", "deg/s", "m/s^2", ...
  std::string description;  // one line
  double defaultValue = 0.0;
  double minValue = 0.0;    // accepted range, inclusive
  double maxValue = 0.0;
};

// Option values by name. resolveOptions() gives a complete set (every option of the filter).
using OptionValues = std::map<std::string, double>;

// One running instance of a filter.
class Filter {
 public:
  virtual ~Filter() = default;
  // Called once before the first sample. A filter that needs what a board would measure before it
  // starts tracking (the comp filter's 1000-sample gyro calibration at rest) takes it from here.
  virtual void start(const vrrec::Recording& recording) { (void)recording; }
  // One sample; deltaT is the time since the previous sample in s (0 for the first one).
  virtual void update(const vrrec::RecordingSample& sample, Scalar deltaT) = 0;
  // The estimate after the latest sample: sensor → y-up world.
  virtual Quaternion orientation() const = 0;
  // After start(): one sentence for the user when the recording is used otherwise than they may
  // expect (e.g. a 9D filter running as 6D for want of a calibrated field); empty when none.
  virtual std::string note() const { return std::string(); }
};

struct FilterInfo {
  std::string name;
  std::string description;
  std::vector<FilterOption> options;
  // Makes a fresh instance; values holds every option of this filter (from resolveOptions).
  std::function<std::unique_ptr<Filter>(const OptionValues& values)> create;
};

// Every filter, in the order --help lists them.
const std::vector<FilterInfo>& filterRegistry();

// The filter called name, or nullptr.
const FilterInfo* findFilter(const std::string& name);

// The filter vrduino-replay runs without --filter: the project's recommended one when it is built
// in, otherwise the course's complementary filter.
std::string defaultFilterName();

// The filter's options with the given values where given and the defaults elsewhere. Values of
// options the filter does not have are ignored (several filters share one command line). Throws
// std::invalid_argument naming the option when a value is outside its range or not finite.
OptionValues resolveOptions(const FilterInfo& filter, const OptionValues& given);

// Parses a command-line value for an option: a finite number. Throws std::invalid_argument
// ("--alpha: 'abc' is not a number") otherwise.
double parseOptionValue(const std::string& optionName, const std::string& text);

// True when some registered filter has an option of this name.
bool isFilterOption(const std::string& name);

// The --help text: each filter with its description and its options (unit, default, range).
std::string describeFilters();

// Runs a filter over a whole recording: one estimate per sample. deltaT is the difference of
// consecutive sample times, column t_s (0 for the first sample); with note, the filter's note()
// (empty when it has none). Throws std::invalid_argument as resolveOptions does.
std::vector<Quaternion> runFilter(const FilterInfo& filter, const OptionValues& given,
                                  const vrrec::Recording& recording, std::string* note = nullptr);

}  // namespace vrfilters

#endif
