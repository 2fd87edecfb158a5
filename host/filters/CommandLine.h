// The command-line conventions the filter tools share (vrduino-replay, vrduino-eval): options are
// "--name value" or "--name=value", and any filter setting can be given as "--setting value".
#ifndef VRDUINO_FILTERS_COMMAND_LINE_H
#define VRDUINO_FILTERS_COMMAND_LINE_H

#include <stdexcept>
#include <string>
#include <vector>

#include "FilterRegistry.h"

namespace vrfilters {

// A mistake on the command line; the tools print it with a pointer to --help and exit with 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Walks argv one argument at a time, splitting "--name=value".
class ArgCursor {
 public:
  ArgCursor(int argc, char** argv) : argc_(argc), argv_(argv) {}

  // Moves to the next argument; false after the last one.
  bool next() {
    if (++i_ >= argc_) return false;
    arg_ = argv_[i_];
    inline_ = false;
    value_.clear();
    if (arg_.rfind("--", 0) == 0) {
      const std::size_t eq = arg_.find('=');
      if (eq != std::string::npos) {
        value_ = arg_.substr(eq + 1);
        arg_ = arg_.substr(0, eq);
        inline_ = true;
      }
    }
    return true;
  }

  // The argument, without an inline "=value".
  const std::string& arg() const { return arg_; }
  // The argument exactly as given.
  const char* raw() const { return argv_[i_]; }
  // "--something": an option (a tool's own, or a filter setting).
  bool isLongOption() const { return arg_.size() > 2 && arg_.rfind("--", 0) == 0; }
  // Neither an option nor "-x": an input file ("-" counts as a file name).
  bool isPositional() const { return arg_ == "-" || arg_.rfind("-", 0) != 0; }

  // The option's value: the inline one, or the next argument (consumed).
  std::string value() {
    if (inline_) return value_;
    if (i_ + 1 >= argc_) throw UsageError(arg_ + " needs a value");
    return argv_[++i_];
  }

  // Takes the current "--setting value" as a filter setting into values (and its name into names);
  // throws UsageError for a name that no filter has or a bad value.
  void takeFilterSetting(OptionValues& values, std::vector<std::string>& names) {
    const std::string name = arg_.substr(2);
    if (!isFilterOption(name)) throw UsageError("unknown option " + arg_ + " (see --help)");
    try {
      values[name] = parseOptionValue(name, value());
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    names.push_back(name);
  }

 private:
  int argc_;
  char** argv_;
  int i_ = 0;
  std::string arg_, value_;
  bool inline_ = false;
};

}  // namespace vrfilters

#endif
