// The text report of vrduino-eval --cross-validate.
#ifndef VRDUINO_TOOLS_CROSS_VALIDATION_REPORT_H
#define VRDUINO_TOOLS_CROSS_VALIDATION_REPORT_H

#include <ostream>
#include <string>

#include "CrossValidation.h"

namespace vreval {

// "tau_acc_s=1.5 tau_sensitivity_s=0".
std::string describePoint(const vrfilters::OptionValues& point);

// Per trial the cross-validated figures, the fixed defaults' figures and the setting chosen; their
// means; each adaptive axis's rule check; the point the search picks on all trials (training
// figures). printTable: the whole grid table first.
void writeCrossValidationReport(std::ostream& out, const std::string& filterName, const Grid& grid, const CvTable& table,
                                bool printTable);

}  // namespace vreval

#endif
