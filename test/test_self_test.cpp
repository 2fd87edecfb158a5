// The on-board self-tests (lib/OrientationSelfTest) run on the host: every built-in case passes,
// the report has one line per case and the summary the sketch prints, and the runner really
// counts a failing case as a failure (so the board's "total passes: N/M" can show a fault).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "VrduinoOrientationSelfTest.h"

namespace {

class Collect : public SelfTestPrinter {
 public:
  void line(const char* text) override { lines.emplace_back(text); }
  std::vector<std::string> lines;
};

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

void brokenCase(SelfTestContext& t) {
  t.near(1.0f, 1.0f, 0.0f, "fine");
  t.near(2.0f + 2.0f, 5.0f, 1e-6f, "two plus two");
}
void nanCase(SelfTestContext& t) { t.near(__builtin_nanf(""), 0.0f, 1e30f, "nan is never near"); }
void emptyCase(SelfTestContext&) {}
void passingCase(SelfTestContext& t) { t.check(true, "ok"); }

}  // namespace

TEST(SelfTest, EveryBuiltInCasePasses) {
  Collect out;
  const SelfTestResult r = runOrientationSelfTests(&out);
  uint16_t count = 0;
  orientationSelfTestCases(count);
  EXPECT_GE(count, 15);
  EXPECT_EQ(r.total, count);
  EXPECT_EQ(r.passes, r.total);
  EXPECT_TRUE(r.allPassed());
  ASSERT_EQ(out.lines.size(), count);
  for (const std::string& l : out.lines) EXPECT_TRUE(startsWith(l, "PASS ")) << l;
  char summary[32];
  formatSelfTestSummary(r, summary, sizeof summary);
  EXPECT_EQ(std::string(summary), "total passes: " + std::to_string(count) + "/" + std::to_string(count));
}

TEST(SelfTest, RunsWithoutAPrinter) {
  const SelfTestResult r = runOrientationSelfTests(nullptr);
  EXPECT_TRUE(r.allPassed());
}

// The built-in cases plus deliberately broken ones: each broken case is counted as a failure,
// reported once with its name, the quantity and the values; the others still pass.
TEST(SelfTest, ABrokenCaseIsCountedAsAFailure) {
  uint16_t count = 0;
  const SelfTestCase* builtIn = orientationSelfTestCases(count);
  std::vector<SelfTestCase> cases(builtIn, builtIn + count);
  cases.push_back({"broken.arithmetic", brokenCase});
  cases.push_back({"broken.nan", nanCase});
  cases.push_back({"broken.empty", emptyCase});
  cases.push_back({"fine.after", passingCase});
  Collect out;
  const SelfTestResult r = runSelfTestCases(cases.data(), static_cast<uint16_t>(cases.size()), &out);
  EXPECT_EQ(r.total, count + 4);
  EXPECT_EQ(r.passes, count + 1);
  EXPECT_FALSE(r.allPassed());
  ASSERT_EQ(out.lines.size(), cases.size());
  EXPECT_EQ(out.lines[count], "FAIL broken.arithmetic: two plus two got 4.000000 expected 5.000000");
  EXPECT_EQ(out.lines[count + 1], "FAIL broken.nan: nan is never near got nan expected 0.000000");
  EXPECT_EQ(out.lines[count + 2], "FAIL broken.empty: no checks");
  EXPECT_EQ(out.lines[count + 3], "PASS fine.after");
  char summary[32];
  formatSelfTestSummary(r, summary, sizeof summary);
  EXPECT_EQ(std::string(summary), "total passes: " + std::to_string(count + 1) + "/" + std::to_string(count + 4));
}

// No cases: nothing passes, and "all passed" is false (an empty run proves nothing).
TEST(SelfTest, NoCasesIsNotAPass) {
  const SelfTestResult r = runSelfTestCases(nullptr, 0, nullptr);
  EXPECT_EQ(r.total, 0);
  EXPECT_FALSE(r.allPassed());
}

// The summary is cut to the buffer and always NUL-terminated; a zero-size buffer is untouched.
TEST(SelfTest, SummaryRespectsTheBufferSize) {
  const SelfTestResult r = {7, 19};
  char small[8];
  formatSelfTestSummary(r, small, sizeof small);
  EXPECT_EQ(std::string(small), "total p");
  char none[1] = {'x'};
  formatSelfTestSummary(r, none, 0);
  EXPECT_EQ(none[0], 'x');
}

// Numbers in failure lines: sign, six decimals with rounding carry, infinities, huge values.
TEST(SelfTest, FailureLinesFormatNumbers) {
  struct Case {
    float actual;
    const char* text;
  };
  static const Case kNumbers[] = {{-0.0000004f, "got -0.000000"},
                                  {1.9999999f, "got 2.000000"},
                                  {-123.25f, "got -123.250000"},
                                  {__builtin_inff(), "got inf"},
                                  {-__builtin_inff(), "got -inf"},
                                  {3e9f, "got >1e9"}};
  for (const Case& c : kNumbers) {
    static float value;
    value = c.actual;
    Collect out;
    const SelfTestCase one[] = {{"n", [](SelfTestContext& t) { t.near(value, 1e30f, 0.0f, "v"); }}};
    runSelfTestCases(one, 1, &out);
    ASSERT_EQ(out.lines.size(), 1u);
    EXPECT_NE(out.lines[0].find(c.text), std::string::npos) << out.lines[0];
  }
}
