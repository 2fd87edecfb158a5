// vrduino-eval's outputs: the text table, the JSON document and the HTML report.
#ifndef VRDUINO_TOOLS_REPORT_H
#define VRDUINO_TOOLS_REPORT_H

#include <ostream>
#include <string>

#include "Evaluation.h"

namespace vreval {

// Per filter: one row per trial and the mean; then one summary row per filter.
void writeTextReport(std::ostream& out, const Evaluation& ev);

// The same figures as JSON: {"metric": ..., "filters": [{"label", "filter", "settings", "trials":
// [{"trial", "samples", "inclination_deg", "total_deg", "heading_deg", "heading_drift_deg_per_min"}],
// "mean": {..., "heading_drift_abs_deg_per_min"}}]}. NaN is written null.
void writeJsonReport(std::ostream& out, const Evaluation& ev);

// A self-contained HTML page (inline SVG, no scripts): the summary table and, per trial, each
// filter's inclination and heading error over time above the motion (|angular rate|, |acc| − g).
// Needs an Evaluation made with keepSeries.
void writeHtmlReport(std::ostream& out, const Evaluation& ev);

}  // namespace vreval

#endif
