// VrduinoApp with the MPU-9250 and its AK8963 (Mpu9250Device with an Ak8963) on the simulated
// chip: RAW lines carry the field, INFO has the MAG line, a missing magnetometer is told once and
// the 6D stream goes on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "MagnetometerModel.h"
#include "ModelSampleSource.h"
#include "support/VirtualBoard.h"

namespace {

SensorModelSettings unbiasedAccelerometer() {
  SensorModelSettings s;
  for (double& b : s.accelBiasMps2) b = 0.0;
  for (double& k : s.accelScale) k = 1.0;
  return s;
}

SyntheticMotionSettings rest(double yawDeg) {
  SyntheticMotionSettings m;
  m.amplitudeScale = 0.0;
  m.translationScale = 0.0;
  m.restYawDeg = yawDeg;
  return m;
}

std::unique_ptr<ModelSampleSource> restingBoard(bool withMagnetometer, double yawDeg) {
  return std::unique_ptr<ModelSampleSource>(
      withMagnetometer ? new ModelSampleSource(SyntheticMotion(rest(yawDeg)), SensorModel(unbiasedAccelerometer()),
                                               MagnetometerModel(MagnetometerModelSettings::ideal()))
                       : new ModelSampleSource(SyntheticMotion(rest(yawDeg)), SensorModel(unbiasedAccelerometer())));
}

struct MagSourceHolder {
  std::unique_ptr<ModelSampleSource> source;
};
// The virtual board at rest (test/support/VirtualBoard.h), its device reading the AK8963, which
// answers only when the source has a field; yawDeg: its heading from magnetic north.
struct MagRig : MagSourceHolder, VirtualBoard {
  explicit MagRig(bool withMagnetometer, double yawDeg = 0.0)
      : MagSourceHolder{restingBoard(withMagnetometer, yawDeg)}, VirtualBoard(source.get(), true, 2000) {}
  void start(protocol::StreamMode mode) {
    settings.streamMode = mode;
    VirtualBoard::start();
  }
};

std::vector<double> numbers(const std::string& line) {
  std::istringstream in(line);
  std::string word;
  std::vector<double> v;
  in >> word;
  while (in >> word) v.push_back(std::strtod(word.c_str(), nullptr));
  return v;
}

}  // namespace

TEST(AppMagnetometer, RawLinesCarryTheFieldInMicroTesla) {
  MagRig rig(true);
  rig.start(protocol::StreamMode::Raw);
  std::vector<std::string> lines = rig.serial.takeLines();
  EXPECT_TRUE(containsLine(lines, "# magnetometer: AK8963 ready, 100 Hz"));
  lines = rig.runMs(2000);
  double expected[3];
  MagnetometerModel(MagnetometerModelSettings::ideal()).trueField(rig.source->lastMagneticTruth(), expected);
  int raw = 0, before = 0;
  for (const std::string& l : lines) {
    if (!startsWith(l, "RAW ")) continue;
    const std::vector<double> v = numbers(l);
    if (raw == 0 && v.size() == 7u) {  // before the magnetometer's first sample: no made-up field
      ++before;
      continue;
    }
    ++raw;
    ASSERT_EQ(v.size(), 10u) << l;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(v[7 + i], expected[i], 0.25) << l;  // at rest: one field
  }
  EXPECT_LE(before, 11) << "the first sample comes 10 ms after the start";
  EXPECT_GT(raw, 1900);
}

TEST(AppMagnetometer, InfoShowsTheMagnetometerNormAndDip) {
  // The dip is the same whichever way the board faces (its heading sets where north is in the
  // tracker's world, so there the field's horizontal part has x and z components).
  for (const double yawDeg : {0.0, 40.0, -120.0}) {
    MagRig rig(true, yawDeg);
    rig.start(protocol::StreamMode::Info);
    const std::vector<std::string> lines = rig.runMs(4000);
    int mag = 0;
    for (const std::string& l : lines) {
      if (!startsWith(l, "MAG: ")) continue;
      ++mag;
      ASSERT_TRUE(startsWith(l, "MAG: uncalibrated ")) << l;
      std::istringstream in(l.substr(std::string("MAG: uncalibrated ").size()));
      double norm = 0, dip = 0;
      in >> norm >> dip;
      EXPECT_NEAR(norm, 50.0, 0.3) << l;
      EXPECT_NEAR(dip, 60.0, 2.0) << l << " facing " << yawDeg;  // the tilt from the noisy accelerometer
    }
    EXPECT_GE(mag, 3);
    EXPECT_EQ(countPrefix(lines, "MAG: "), countPrefix(lines, "nReads/sec: "));
  }
}

TEST(AppMagnetometer, InfoOfA6DBuildSaysTheMagnetometerIsUnused) {
  // magnetometer9D false: the heading never uses the field, so INFO must not read "uncalibrated"
  // (which the page turns into "send m to calibrate") nor "calibrated" (a magnetic heading).
  MagRig rig(true);
  rig.settings.magnetometer9D = false;
  rig.start(protocol::StreamMode::Info);
  const std::vector<std::string> lines = rig.runMs(3000);
  int mag = 0;
  for (const std::string& l : lines) {
    if (!startsWith(l, "MAG: ")) continue;
    ++mag;
    ASSERT_TRUE(startsWith(l, "MAG: unused ")) << l;
    const std::vector<double> v = numbers(l.substr(std::string("MAG: ").size()));
    ASSERT_EQ(v.size(), 2u) << l;
    EXPECT_NEAR(v[0], 50.0, 0.3) << l;  // the field is still measured and shown
  }
  EXPECT_GE(mag, 2);
}

TEST(AppMagnetometer, WithoutAMagnetometerTheBoardSaysSoOnceAndStreams6D) {
  MagRig rig(false);
  rig.start(protocol::StreamMode::Raw);
  std::vector<std::string> lines = rig.serial.takeLines();
  const std::vector<std::string> more = rig.runMs(5000);  // two retries of the magnetometer
  lines.insert(lines.end(), more.begin(), more.end());
  EXPECT_EQ(countPrefix(lines, "# magnetometer: AK8963 magnetometer does not answer at I2C address 0x0C"), 1);
  EXPECT_TRUE(containsLine(lines, "heading from the gyro only (6D)"));
  EXPECT_EQ(countPrefix(lines, "# ERROR"), 0);
  int raw = 0;
  for (const std::string& l : lines) {
    if (!startsWith(l, "RAW ")) continue;
    ++raw;
    EXPECT_EQ(numbers(l).size(), 7u) << "the 6D RAW line: " << l;
  }
  EXPECT_GT(raw, 4900);
  MagRig info(false);
  info.start(protocol::StreamMode::Info);
  const std::vector<std::string> infoLines = info.runMs(2500);
  EXPECT_TRUE(containsLine(infoLines, "MAG: none"));
  EXPECT_NEAR(static_cast<double>(info.app->readsPerSecond()), 1000.0, 2.0);
}

TEST(AppMagnetometer, TheFullRateIsKeptWithTheMagnetometer) {
  MagRig rig(true);
  rig.start(protocol::StreamMode::Info);
  rig.runMs(5000);
  EXPECT_NEAR(static_cast<double>(rig.app->readsPerSecond()), 1000.0, 2.0);
  EXPECT_EQ(rig.chip.magnetometer().lostMeasurements(), 0u);
  EXPECT_GT(rig.mag.sampleCount(), 490u);
}
