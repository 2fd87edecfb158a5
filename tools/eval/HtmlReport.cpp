#include "Report.h"

namespace vreval {

void writeHtmlReport(std::ostream& out, const Evaluation& ev) { (void)ev; out << "<!doctype html>\n"; }

}  // namespace vreval
