// VrduinoApp with a magnetometer: the guided calibration 'm' (progress, verdict, EEPROM record),
// the calibration applied to the readings from then on, and refusals (a disturbed field, a
// damaged record). The fake IMU's motion fills ImuSample.mag every 10 ms, as the AK8963 does at
// 100 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "VrduinoApp.h"
#include "VrduinoCalibrationStore.h"
#include "VrduinoMagCalibrationStore.h"
#include "support/ScriptedBoard.h"
#include "support/MagneticScene.h"
#include "support/SerialPlotterRule.h"

namespace {

// The scripted board (test/support/ScriptedBoard.h) with a magnetometer that tumbles on request.
struct MagRig : ScriptedBoard {
  explicit MagRig(VrduinoSettings s = VrduinoSettings()) : ScriptedBoard(s) {
    imu.motion = [this](double t, ImuSample& sample) {
      if (!magnetometer) return;
      const long ms = std::lround(t * 1000.0);
      if (ms % 10 != 0) return;
      // The board tumbles over the sphere every 20 s from turnStartS on; before, it lies still.
      const double u = std::fmin(std::fmax((t - turnStartS) / 20.0, 0.0), 1.0);
      double dir[3], extra[3] = {0, 0, 0};
      MagneticScene::spiralDirection(u, dir);
      if (magnetUT > 0.0 && t > turnStartS + 6.0 && t < turnStartS + 14.0) {
        const double a = 6.283185307179586 * 8.0 * u;
        extra[0] = magnetUT * std::cos(a);
        extra[1] = -magnetUT * std::sin(a);
      }
      scene.reading(dir, sample.mag, extra);
      sample.magFresh = true;
    };
  }
  // 'm', then 20.5 s of turning; returns every line.
  std::vector<std::string> calibrate() {
    turnStartS = imu.elapsedS;
    std::vector<std::string> lines = command("m");
    const std::vector<std::string> rest = runMs(20500);
    lines.insert(lines.end(), rest.begin(), rest.end());
    return lines;
  }

  MagneticScene scene;
  bool magnetometer = true;
  double turnStartS = 1.0e9;
  double magnetUT = 0.0;
};

std::vector<std::string> matching(const std::vector<std::string>& lines, const std::string& prefix) {
  std::vector<std::string> out;
  for (const auto& l : lines)
    if (startsWith(l, prefix)) out.push_back(l);
  return out;
}

double norm3(const Scalar v[3]) {
  return std::sqrt(static_cast<double>(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
}

}  // namespace

TEST(AppMagnetometer, GuidedCalibrationIsStoredAndApplied) {
  MagRig rig;
  rig.start();
  const std::vector<std::string> startup = rig.serial.takeLines();
  EXPECT_TRUE(containsLine(startup, "# no stored magnetometer calibration: EEPROM blank; send m to calibrate"));
  rig.runMs(1200);  // the gyro calibration at rest
  EXPECT_FALSE(rig.app->hasMagCalibration());
  EXPECT_EQ(rig.app->magSamplesCalibrated(), 0u) << "readings calibrated without a calibration";

  const std::vector<std::string> lines = rig.calibrate();
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "# magcal: turn the board slowly through all orientations, upside down too, for 20 s");
  const std::vector<std::string> progress = matching(lines, "# magcal: ");
  const std::regex form(
      R"(# magcal: (\d+\.\d) s left, coverage (\d+) % \((\d+) of 24 directions(; no centre yet: turn it further, upside down too)?\))");
  double lastLeft = 21.0;
  int lastBins = -1, progressLines = 0, withoutCentre = 0;
  for (const std::string& l : progress) {
    std::smatch m;
    if (!std::regex_match(l, m, form)) continue;
    ++progressLines;
    const double left = std::stod(m[1]);
    EXPECT_LT(left, lastLeft) << l;
    lastLeft = left;
    lastBins = std::stoi(m[3]);
    EXPECT_EQ(std::stoi(m[2]), std::lround(100.0 * lastBins / 24.0)) << l;
    if (m[4].matched) {
      // Until the readings have a centre nothing is counted, and the line says why.
      ++withoutCentre;
      EXPECT_EQ(lastBins, 0) << l;
      EXPECT_EQ(withoutCentre, progressLines) << "only at the start: " << l;
    }
  }
  EXPECT_EQ(progressLines, 39) << "one line every 0.5 s of the 20 s";
  EXPECT_GT(withoutCentre, 0) << "the first 0.5 s have no centre";
  EXPECT_LT(withoutCentre, 20) << "a board turned through all orientations has one within 10 s";
  EXPECT_EQ(lastBins, 24);
  const std::vector<std::string> result = matching(lines, "# magcal: accepted, field ");
  ASSERT_EQ(result.size(), 1u) << (progress.empty() ? "" : progress.back());
  EXPECT_NE(result[0].find("; stored in EEPROM"), std::string::npos) << result[0];
  // Every figure of the accepted line is there (docs/protocol.md): field, rms error, coverage, offset
  // and the axis ratios.
  EXPECT_TRUE(std::regex_match(result[0], std::regex(R"(# magcal: accepted, field \d+\.\d uT, rms error \d+\.\d %, )"
                                                     R"(coverage \d+ %, offset( -?\d+\.\d){3} uT, axes \d+\.\d\d to )"
                                                     R"(\d+\.\d\d; stored in EEPROM)")))
      << result[0];
  for (const std::string& l : lines) EXPECT_TRUE(serialPlotterSeries(l).empty()) << "'" << l << "' adds a series";

  ASSERT_TRUE(rig.app->hasMagCalibration());
  EXPECT_FALSE(rig.app->magCalibrating());
  const double field = 48.0 * std::cbrt(rig.scene.determinant());
  EXPECT_NEAR(rig.app->magCalibration().fieldMicroTesla, field, 0.5);
  MagCalibration stored;
  ASSERT_EQ(loadMagCalibration(rig.eeprom, stored, kMagCalibrationRecordOffset), CalibrationLoad::Loaded);
  EXPECT_EQ(std::memcmp(&stored, &rig.app->magCalibration(), sizeof stored), 0);
  CalibrationValues gyro;
  EXPECT_EQ(loadCalibration(rig.eeprom, gyro), CalibrationLoad::Loaded) << "the gyro record beside it was damaged";

  // Applied from now on: whatever the orientation, |calibrated| is the field (the raw norm is not).
  const uint32_t before = rig.app->magSamplesCalibrated();
  rig.turnStartS = rig.imu.elapsedS;
  double worst = 0.0, rawSpread = 0.0;
  for (int k = 0; k < 200; ++k) {
    rig.runMs(10);
    worst = std::fmax(worst, std::fabs(norm3(rig.app->calibratedMag()) - field));
    rawSpread = std::fmax(rawSpread, std::fabs(norm3(rig.imu.last.mag) - field));
  }
  EXPECT_EQ(rig.app->magSamplesCalibrated() - before, 200u);
  EXPECT_LT(worst, 2.5) << "µT";
  EXPECT_GT(rawSpread, 20.0) << "the uncalibrated readings should be far off (hard iron)";

  // The next power-up loads it.
  MagRig again;
  again.eeprom = rig.eeprom;
  again.start();
  const std::vector<std::string> boot = again.serial.takeLines();
  EXPECT_TRUE(containsLine(boot, "# magnetometer calibration loaded from EEPROM: field ")) << boot.size();
  EXPECT_TRUE(again.app->hasMagCalibration());
  EXPECT_EQ(std::memcmp(&again.app->magCalibration(), &stored, sizeof stored), 0);
}

TEST(AppMagnetometer, CalibrationOnADisturbedFieldIsRefusedAndTheOldOneKept) {
  MagRig rig;
  rig.start();
  rig.runMs(1200);
  rig.calibrate();
  ASSERT_TRUE(rig.app->hasMagCalibration());
  const MagCalibration good = rig.app->magCalibration();
  const std::vector<uint8_t> eeprom = rig.eeprom.bytes;

  rig.magnetUT = 30.0;  // a phone or speaker brought near for 8 of the 20 s
  const std::vector<std::string> lines = rig.calibrate();
  const std::vector<std::string> refused = matching(lines, "# WARNING: magcal: refused, ");
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_NE(refused[0].find("move away from magnets"), std::string::npos) << refused[0];
  EXPECT_NE(refused[0].find("keeping the previous magnetometer calibration; send m to try again"), std::string::npos);
  EXPECT_TRUE(serialPlotterSeries(refused[0]).empty());
  EXPECT_EQ(std::memcmp(&rig.app->magCalibration(), &good, sizeof good), 0) << "a refused fit was applied";
  EXPECT_EQ(rig.eeprom.bytes, eeprom) << "a refused fit was stored";
}

TEST(AppMagnetometer, PlanarTurnAndMissingMagnetometerAreRefusedWithTheReason) {
  MagRig rig;
  rig.start();
  rig.runMs(1200);
  rig.scene.fieldMicroTesla = 48.0;
  // Turning on a table only: the field's direction circles about the vertical.
  rig.imu.motion = [&rig](double t, ImuSample& s) {
    if (std::lround(t * 1000.0) % 10 != 0) return;
    const double a = 6.283185307179586 * 0.3 * t;
    const double dir[3] = {0.5 * std::cos(a), 0.5 * std::sin(a), -0.8660254};
    rig.scene.reading(dir, s.mag);
    s.magFresh = true;
  };
  std::vector<std::string> lines = rig.calibrate();
  ASSERT_EQ(matching(lines, "# WARNING: magcal: refused, too few orientations seen (coverage ").size(), 1u);
  EXPECT_FALSE(rig.app->hasMagCalibration());

  rig.imu.motion = nullptr;  // an IMU without magnetometer
  lines = rig.command("m");
  const std::vector<std::string> rest = rig.runMs(2100);
  EXPECT_EQ(matching(rest, "# magcal: ").size(), 3u) << "0.5, 1.0, 1.5 s";
  ASSERT_EQ(matching(rest, "# WARNING: magcal: refused, too few magnetometer samples (0 readings, need 200)").size(), 1u);
  EXPECT_FALSE(rig.app->magCalibrating());
}

TEST(AppMagnetometer, DamagedOrImplausibleRecordIsRefusedAtStartUp) {
  MagRig rig;
  MagCalibration c;
  for (int i = 0; i < 3; ++i) c.offsetMicroTesla[i] = 10.0f;
  c.fieldMicroTesla = 45.0f;
  c.rmsRelative = 0.01f;
  c.coverage = 1.0f;
  ASSERT_TRUE(saveMagCalibration(rig.eeprom, c, kMagCalibrationRecordOffset));
  rig.eeprom.bytes[kMagCalibrationRecordOffset + 10] ^= 0x04;
  rig.start();
  std::vector<std::string> boot = rig.serial.takeLines();
  EXPECT_TRUE(containsLine(boot, "# no stored magnetometer calibration: checksum mismatch; send m to calibrate"));
  EXPECT_FALSE(rig.app->hasMagCalibration());

  MagRig far;
  c.fieldMicroTesla = 150.0f;  // valid checksum, no Earth field
  ASSERT_TRUE(saveMagCalibration(far.eeprom, c, kMagCalibrationRecordOffset));
  far.start();
  boot = far.serial.takeLines();
  EXPECT_TRUE(containsLine(boot, "# WARNING: stored magnetometer calibration refused: field strength outside 20..80 uT "
                                 "(field 150.0 uT, limit 80 uT); send m to calibrate"));
  EXPECT_FALSE(far.app->hasMagCalibration());
  for (const auto& l : boot) EXPECT_TRUE(serialPlotterSeries(l).empty()) << l;
}

TEST(AppMagnetometer, SixDSettingPrintsNothingAboutTheMagnetometer) {
  VrduinoSettings s;
  s.magnetometer9D = false;
  MagRig rig(s);
  rig.start();
  const std::vector<std::string> boot = rig.serial.takeLines();
  EXPECT_FALSE(containsLine(boot, "magnetometer")) << "6D start-up mentions the magnetometer";
  EXPECT_FALSE(containsLine(boot, "magcal"));
}

TEST(AppMagnetometer, SessionStartedWhileTheImuIsMissingRunsItsFullTimeOnceItIsBack) {
  MagRig rig;
  rig.imu.present = false;
  rig.start();
  rig.runMs(1500);
  EXPECT_EQ(rig.command("m").size(), 1u);
  EXPECT_TRUE(rig.app->magCalibrating());
  rig.runMs(3000);  // no IMU, no samples: the session waits
  EXPECT_TRUE(rig.app->magCalibrating());
  rig.imu.present = true;
  rig.turnStartS = 0.0;  // the fake's motion time starts with its first sample
  const std::vector<std::string> lines = rig.runMs(21500);
  EXPECT_EQ(matching(lines, "# magcal: accepted, field ").size(), 1u) << lines.size();
  int progress = 0;
  for (const auto& l : lines) progress += l.find(" s left, coverage ") != std::string::npos ? 1 : 0;
  EXPECT_EQ(progress, 39) << "the 20 s counted from the IMU's return";
  EXPECT_TRUE(rig.app->hasMagCalibration());
}
