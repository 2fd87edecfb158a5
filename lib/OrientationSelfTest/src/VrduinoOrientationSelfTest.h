// The course's quaternion and orientation-math unit tests, as plain C++ that runs on the board
// (the sketch's test mode) and on the host (test/test_self_test.cpp runs the same cases).
//
//   class SerialPrinter : public SelfTestPrinter {
//     void line(const char* text) override { Serial.println(text); }
//   } printer;
//   SelfTestResult r = runOrientationSelfTests(&printer);   // one line per case: PASS/FAIL name
//   char summary[32];
//   formatSelfTestSummary(r, summary, sizeof summary);      // "total passes: 23/23"
//   Serial.println(summary);
//
// Every expected value is worked out by hand or from a mathematical identity (the comments in
// VrduinoOrientationSelfTest.cpp say how), never taken from the code under test. No heap, no printf,
// no exceptions; numbers in failure lines are formatted here.
#ifndef VRDUINO_ORIENTATION_SELF_TEST_H
#define VRDUINO_ORIENTATION_SELF_TEST_H

#include <stddef.h>
#include <stdint.h>

#include "VrduinoScalar.h"

// Where the self-tests write their lines (without line ending). On the board: Serial.
class SelfTestPrinter {
 public:
  virtual void line(const char* text) = 0;

 protected:
  ~SelfTestPrinter() = default;
};

// Counts of test cases: a case passes when every check in it passed (and it made at least one).
struct SelfTestResult {
  uint16_t passes;
  uint16_t total;
  bool allPassed() const { return total > 0 && passes == total; }
};

// Handed to each case: the checks record failures; the first failure of a case is printed.
class SelfTestContext {
 public:
  explicit SelfTestContext(SelfTestPrinter* printer) : out(printer) {}

  // |actual − expected| ≤ tolerance (false for NaN). `what` names the quantity in the report.
  bool near(Scalar actual, Scalar expected, Scalar tolerance, const char* what);
  bool check(bool condition, const char* what);

  // Used by the runner.
  void begin(const char* caseName);
  bool passed() const { return failures == 0 && checks > 0; }
  uint16_t checkCount() const { return checks; }

 private:
  void fail(const char* what, bool withValues, Scalar actual, Scalar expected);

  SelfTestPrinter* out;
  const char* name = "";
  uint16_t checks = 0;
  uint16_t failures = 0;
};

typedef void (*SelfTestFunction)(SelfTestContext& t);

struct SelfTestCase {
  const char* name;
  SelfTestFunction run;
};

// Runs `count` cases in order, printing "PASS <name>" or "FAIL <name>: <what> ..." for each
// (printer may be null: nothing is printed). A case that makes no check fails ("no checks").
SelfTestResult runSelfTestCases(const SelfTestCase* cases, uint16_t count, SelfTestPrinter* printer);

// The built-in cases (Quaternion and OrientationMath), e.g. to run them with extra ones.
const SelfTestCase* orientationSelfTestCases(uint16_t& count);

// The entry point for the sketch's test mode: runs every built-in case.
SelfTestResult runOrientationSelfTests(SelfTestPrinter* printer);

// "total passes: N/M" into buf (always NUL-terminated; 24 bytes are enough).
void formatSelfTestSummary(const SelfTestResult& result, char* buf, size_t size);

#endif
