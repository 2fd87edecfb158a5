// The Arduino IDE 2 Serial Plotter's line rule (npm package arduino-serial-plotter-webapp 0.2.0,
// its msgAggregatorWorker; docs/protocol.md "Messages"), written out for the C++ tests so they can
// check the lines where the firmware makes them. The web test serialplotter-legend.test.js runs
// the real package on a whole virtual-board session; this copy only lets a C++ failure point at the
// line that went wrong.
//   - a line whose first ':' is after position 0 is "labelled": it is split on runs of ',', ' ' and
//     '\t'; each token is split at ':' and adds a series named by the part before the first ':'
//     when that part and the one after it are both non-empty;
//   - any other line is "unlabelled": its i-th non-empty token adds the series "value i".
#ifndef VRDUINO_TEST_SERIAL_PLOTTER_RULE_H
#define VRDUINO_TEST_SERIAL_PLOTTER_RULE_H

#include <string>
#include <vector>

// The names of the series `line` (without its line ending) adds to the plotter's legend, in order.
inline std::vector<std::string> serialPlotterSeries(const std::string& line) {
  std::vector<std::string> tokens;
  std::string current;
  bool inDelimiter = false;  // a run of delimiters is one separator, as in line.split(/[, \t]+/)
  for (char c : line) {
    const bool delimiter = c == ',' || c == ' ' || c == '\t';
    if (delimiter && !inDelimiter) {
      tokens.push_back(current);
      current.clear();
    } else if (!delimiter) {
      current += c;
    }
    inDelimiter = delimiter;
  }
  tokens.push_back(current);
  std::vector<std::string> names;
  const std::string::size_type colon = line.find(':');
  if (colon != std::string::npos && colon > 0) {
    for (const std::string& t : tokens) {
      const std::string::size_type c = t.find(':');
      if (c == std::string::npos) continue;  // no value: dropped
      const std::string name = t.substr(0, c);
      const std::string::size_type next = t.find(':', c + 1);
      const std::string value = t.substr(c + 1, next == std::string::npos ? std::string::npos : next - c - 1);
      if (!name.empty() && !value.empty()) names.push_back(name);
    }
  } else {
    for (size_t i = 0; i < tokens.size(); ++i)
      if (!tokens[i].empty()) names.push_back("value " + std::to_string(i + 1));
  }
  return names;
}

#endif
