// The magnetometer calibration's `#` lines: exactly those of test/data/magcal-lines.txt (which the
// page parser's test reads too), and all Serial Plotter-neutral.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include "VrduinoMagCalibrationLines.h"
#include "VrduinoMagCalibrator.h"
#include "VrduinoSerialProtocol.h"
#include "support/SerialPlotterRule.h"

namespace {

std::map<std::string, std::string> golden() {
  std::ifstream in(VRDUINO_TEST_DATA_DIR "/magcal-lines.txt");
  std::map<std::string, std::string> lines;
  for (std::string l; std::getline(in, l);) {
    const size_t bar = l.find('|');
    if (l.empty() || l[0] == '#' || bar == std::string::npos) continue;
    lines[l.substr(0, bar)] = l.substr(bar + 1) + "\n";
  }
  return lines;
}

// A session fed only samples without a magnetometer reading (refused after 2 s), or readings on a
// flat circle (refused for coverage).
MagCalibrator finished(bool planar) {
  MagCalibrator cal;
  cal.start(0);
  for (uint32_t k = 1; k <= 25000; ++k) {
    ImuSample s{};
    if (planar && k % 10 == 0) {
      const float a = 0.01f * static_cast<float>(k);
      s.mag[0] = 20.0f + 30.0f * std::cos(a);
      s.mag[1] = 30.0f * std::sin(a);
      s.mag[2] = -40.0f;
      s.magFresh = true;
    }
    if (cal.add(s, k * 1000u) == MagCalibrator::Finished) break;
  }
  return cal;
}

}  // namespace

TEST(MagCalibrationLines, AreTheSharedExamples) {
  const std::map<std::string, std::string> g = golden();
  ASSERT_EQ(g.size(), 9u) << "test/data/magcal-lines.txt not read";
  char buf[protocol::kMaxLineChars];
  ASSERT_GT(magcal::formatStart(buf, sizeof buf, 20.0f), 0u);
  EXPECT_EQ(buf, g.at("START"));
  ASSERT_GT(magcal::formatProgress(buf, sizeof buf, 19.5f, 0, 24, true), 0u);
  EXPECT_EQ(buf, g.at("PROGRESS 19.5 0"));
  ASSERT_GT(magcal::formatProgress(buf, sizeof buf, 18.0f, 0, 24, false), 0u);
  EXPECT_EQ(buf, g.at("PROGRESS 18.0 0 NO_CENTRE"));
  ASSERT_GT(magcal::formatProgress(buf, sizeof buf, 10.0f, 11, 24, true), 0u);
  EXPECT_EQ(buf, g.at("PROGRESS 10.0 11"));
  ASSERT_GT(magcal::formatProgress(buf, sizeof buf, 0.5f, 24, 24, true), 0u);
  EXPECT_EQ(buf, g.at("PROGRESS 0.5 24"));
  const MagCalibrator none = finished(false);
  ASSERT_EQ(none.verdict().fault, MagCalibrationCheck::NoSamples);
  ASSERT_GT(magcal::formatResult(buf, sizeof buf, none, false), 0u);
  EXPECT_EQ(buf, g.at("REFUSED_NO_SAMPLES"));
  const MagCalibrator flat = finished(true);
  ASSERT_EQ(flat.verdict().fault, MagCalibrationCheck::PoorCoverage);
  ASSERT_GT(magcal::formatResult(buf, sizeof buf, flat, false), 0u);
  EXPECT_EQ(buf, g.at("REFUSED_PLANAR"));
  // The calibration in use found not to fit: 60 µT facing +x, 40 µT facing +y, in both sets.
  MagFitMonitor monitor;
  bool found = false;
  for (int i = 0; i < 2000 && !found; ++i) {
    const Scalar alongX[3] = {60.0f, 0.0f, 0.0f}, alongY[3] = {0.0f, 40.0f, 0.0f};
    found = monitor.add(i % 1000 < 500 ? alongX : alongY);
  }
  ASSERT_TRUE(found);
  ASSERT_GT(magcal::formatMisfit(buf, sizeof buf, monitor), 0u);
  EXPECT_EQ(buf, g.at("MISFIT"));
  // The accepted line's numbers depend on the fit; its form is this one (test_app_magnetometer.cpp
  // makes real ones).
  const std::regex accepted(
      R"(# magcal: accepted, field -?\d+\.\d uT, rms error \d+\.\d %, coverage \d+ %, offset( -?\d+\.\d){3} uT, axes \d+\.\d\d to \d+\.\d\d; stored in EEPROM\n)");
  EXPECT_TRUE(std::regex_match(g.at("ACCEPTED"), accepted));
  for (const auto& kv : g) EXPECT_TRUE(serialPlotterSeries(kv.second.substr(0, kv.second.size() - 1)).empty()) << kv.second;
}

TEST(MagCalibrationLines, AbsurdNumbersStayShortAndEveryFaultHasItsWords) {
  char buf[protocol::kMaxLineChars];
  ASSERT_GT(magcal::formatProgress(buf, sizeof buf, 3e38f, 24, 24, false), 0u);
  EXPECT_NE(std::string(buf).find(">1000000 s left"), std::string::npos) << buf;
  MagCalibrationCheck why;
  for (int f = MagCalibrationCheck::Plausible; f <= MagCalibrationCheck::Residual; ++f) {
    why.fault = static_cast<MagCalibrationCheck::Fault>(f);
    why.value = -3e38f;
    why.limit = 3e38f;
    const size_t n = magcal::formatRefusedRecord(buf, sizeof buf, why);
    ASSERT_GT(n, 0u) << f;
    EXPECT_LT(n, 300u) << buf;
    EXPECT_EQ(std::string(buf).find('?'), std::string::npos) << buf;
    EXPECT_TRUE(serialPlotterSeries(std::string(buf, n - 1)).empty()) << buf;
  }
}
