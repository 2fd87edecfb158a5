// VrduinoApp with the real MPU-9250 driver (Mpu9250Device) on the register-level simulated chip:
// the sketch's error lines for a wrong or missing chip, retries, a chip going silent, full rate.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "SampleSource.h"
#include "support/VirtualBoard.h"

namespace {

// A board at rest with a little noise (the driver calls identical frames "frozen").
class RestSource : public SampleSource {
 public:
  PhysicalSample sampleAt(double) override {
    PhysicalSample p;
    state = state * 1664525u + 1013904223u;
    const double u = static_cast<double>(state >> 8) / 16777216.0 - 0.5;
    p.gyrDps[0] = 0.8 + 0.3 * u;
    p.gyrDps[1] = -0.4 - 0.2 * u;
    p.gyrDps[2] = 0.2 * u;
    p.accMps2[0] = 0.02 * u;
    p.accMps2[1] = 9.81 + 0.03 * u;
    p.accMps2[2] = -0.02 * u;
    return p;
  }
  uint32_t state = 99;
};

struct RestSourceHolder {
  RestSource source;
};
// The virtual board at rest, without a magnetometer (test/support/VirtualBoard.h).
struct ChipRig : RestSourceHolder, VirtualBoard {
  ChipRig() : VirtualBoard(&source, false) {}
};

}  // namespace

TEST(AppMpu9250, WrongWhoAmIIsReportedAndRetriedUntilTheRightChipAnswers) {
  ChipRig rig;
  rig.chip.setWhoAmI(0x12);
  rig.start();
  std::vector<std::string> lines = rig.serial.takeLines();
  EXPECT_TRUE(containsLine(lines,
                           "# ERROR: MPU-9250 not found at 0x68 (WHO_AM_I read 0x12, expected 0x71 or 0x73); "
                           "retrying every 1000 ms"));
  lines = rig.runMs(3050);
  EXPECT_EQ(countPrefix(lines, "# ERROR: MPU-9250 not found at 0x68 (WHO_AM_I read 0x12"), 3);
  for (const auto& l : lines) EXPECT_TRUE(startsWith(l, "#")) << "data from a missing IMU: " << l;
  rig.chip.setWhoAmI(0x73);  // an MPU-9255 is accepted too
  lines = rig.runMs(1000);
  EXPECT_TRUE(containsLine(lines, "# IMU: ready"));
  lines = rig.runMs(2500);
  EXPECT_TRUE(containsLine(lines, "# calibration done: gyro bias "));
  EXPECT_NEAR(rig.app->calibration().gyrBias[0], 0.8f, 0.07f);  // within one LSB (0.061 deg/s)
  EXPECT_NEAR(rig.app->calibration().gyrBias[1], -0.4f, 0.07f);
  EXPECT_TRUE(containsLine(lines, "nReads/sec: 1000") || containsLine(lines, "nReads/sec: 999"));
}

TEST(AppMpu9250, AbsentChipSaysWhoAmICouldNotBeRead) {
  ChipRig rig;
  rig.chip.setFault(SimulatedMpu9250::Fault::kAbsent);
  rig.start();
  const std::vector<std::string> lines = rig.serial.takeLines();
  bool found = false;
  for (const auto& l : lines)
    if (startsWith(l, "# ERROR: MPU-9250 not found at 0x68 (WHO_AM_I read failed: ")) found = true;
  EXPECT_TRUE(found);
  EXPECT_FALSE(rig.app->imuReady());
}

TEST(AppMpu9250, ChipGoingSilentMidRunIsReportedAndRecovered) {
  ChipRig rig;
  rig.settings.streamMode = protocol::StreamMode::Qc;
  rig.start();
  std::vector<std::string> lines = rig.runMs(2000);
  EXPECT_GE(countPrefix(lines, "QC "), 150);
  rig.chip.setFault(SimulatedMpu9250::Fault::kSilent);
  lines = rig.runMs(500);
  EXPECT_TRUE(containsLine(lines, "# ERROR: MPU-9250: ")) << (lines.empty() ? "" : lines.back());
  EXPECT_FALSE(rig.app->imuReady());
  lines = rig.runMs(1000);
  EXPECT_EQ(countPrefix(lines, "QC "), 0);
  rig.chip.setFault(SimulatedMpu9250::Fault::kNone);
  lines = rig.runMs(1500);
  EXPECT_TRUE(containsLine(lines, "# IMU: ready"));
  EXPECT_GE(countPrefix(lines, "QC "), 50);
}

TEST(AppMpu9250, FiltersRunAtTheChipsFullRate) {
  ChipRig rig;
  rig.start();
  rig.runMs(5000);
  EXPECT_NEAR(static_cast<double>(rig.app->readsPerSecond()), 1000.0, 2.0);
  EXPECT_TRUE(rig.app->imuReady());
}

TEST(AppMpu9250, TheHeadTrackerTakesItsSaturationLimitsFromTheDriversRanges) {
  // The driver's default ranges, ±8 g and ±2000 °/s: readings at 99.5 % of them count as clipped.
  ChipRig rig;
  EXPECT_FLOAT_EQ(rig.device.accRangeMps2(), 8.0f * 9.80665f);
  EXPECT_FLOAT_EQ(rig.device.gyrRangeDps(), 2000.0f);
  rig.start();
  EXPECT_NEAR(rig.app->headTracker().settings().accSaturationMps2, 78.06f, 0.01f);
  EXPECT_NEAR(rig.app->headTracker().settings().gyrSaturationDps, 1990.0f, 0.01f);
}
