#include "FilterRegistry.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "BuiltinFilters.h"

namespace vrfilters {

const std::vector<FilterInfo>& filterRegistry() {
  static const std::vector<FilterInfo> filters = {
      recommendedFilterInfo(),
      recommended9dFilterInfo(),
      complementaryFilterInfo(),
      gyrFilterInfo(),
      madgwickFilterInfo(),
  };
  return filters;
}

const FilterInfo* findFilter(const std::string& name) {
  for (const FilterInfo& f : filterRegistry())
    if (f.name == name) return &f;
  return nullptr;
}

std::string defaultFilterName() { return "recommended"; }

OptionValues resolveOptions(const FilterInfo& filter, const OptionValues& given) {
  OptionValues values;
  for (const FilterOption& o : filter.options) {
    const auto it = given.find(o.name);
    const double v = it == given.end() ? o.defaultValue : it->second;
    const std::string unit = o.unit == "1" ? "" : " " + o.unit;  // "1": a plain number
    if (!std::isfinite(v) || v < o.minValue || v > o.maxValue) {
      std::ostringstream m;
      m << "--" << o.name << " " << v << " is outside the range of filter " << filter.name << ": " << o.minValue
        << " to " << o.maxValue << unit;
      throw std::invalid_argument(m.str());
    }
    if (o.unit == "samples" && v != std::floor(v)) {
      std::ostringstream m;
      m << "--" << o.name << " " << v << " is not a whole number of samples";
      throw std::invalid_argument(m.str());
    }
    values[o.name] = v;
  }
  return values;
}

double parseOptionValue(const std::string& optionName, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end == begin || *end != '\0' || !std::isfinite(v)) {
    throw std::invalid_argument("--" + optionName + ": '" + text + "' is not a finite number");
  }
  return v;
}

bool isFilterOption(const std::string& name) {
  for (const FilterInfo& f : filterRegistry())
    for (const FilterOption& o : f.options)
      if (o.name == name) return true;
  return false;
}

std::string describeFilters() {
  std::ostringstream out;
  out << "Filters and their settings (--OPTION VALUE):\n";
  for (const FilterInfo& f : filterRegistry()) {
    out << "\n  " << f.name << "\n      " << f.description << "\n";
    for (const FilterOption& o : f.options) {
      out << "    --" << o.name << " VALUE   [" << o.unit << "; default " << o.defaultValue << "; " << o.minValue
          << " to " << o.maxValue << "]\n        " << o.description << "\n";
    }
  }
  return out.str();
}

std::vector<Quaternion> runFilter(const FilterInfo& filter, const OptionValues& given,
                                  const vrrec::Recording& recording, std::string* note) {
  const OptionValues values = resolveOptions(filter, given);
  std::unique_ptr<Filter> f = filter.create(values);
  f->start(recording);
  if (note) *note = f->note();
  std::vector<Quaternion> out;
  out.reserve(recording.samples.size());
  for (std::size_t i = 0; i < recording.samples.size(); ++i) {
    const double dt = i == 0 ? 0.0 : recording.samples[i].t - recording.samples[i - 1].t;
    f->update(recording.samples[i], static_cast<Scalar>(dt));
    out.push_back(f->orientation());
  }
  return out;
}

}  // namespace vrfilters
