// The MPU-9250 driver against the register-level simulated chip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "ModelSampleSource.h"
#include "VrduinoMpu9250.h"
#include "SimClock.h"
#include "SimulatedMpu9250.h"
#include "support/ReadLogBus.h"

namespace {

const float kG = 9.80665f;

// Always the same physical values (optionally with a changing x rate, so frames differ).
class ConstantSource : public SampleSource {
 public:
  PhysicalSample value;
  bool vary = true;
  int calls = 0;
  PhysicalSample sampleAt(double) override {
    ++calls;
    PhysicalSample p = value;
    if (vary) p.gyrDps[0] += 0.1 * (calls % 7);
    return p;
  }
};

struct Rig {
  SimClock clock{1000};
  ConstantSource source;
  SimulatedMpu9250 chip{clock, &source};
  Mpu9250Settings settings;
  Rig() {
    clock.setAutoAdvanceUs(3);  // every micros() call takes 3 µs: busy-waits end
    source.value.gyrDps[0] = 10;
    source.value.gyrDps[1] = -250.5;
    source.value.gyrDps[2] = 1000;
    source.value.accMps2[0] = 0;
    source.value.accMps2[1] = 9.80665;
    source.value.accMps2[2] = -19.6133;
    source.value.temperature_c = 31;
  }
};

// Reads until a sample arrives or maxUs of simulated time pass.
bool readWithin(Mpu9250& imu, SimClock& clock, ImuSample& s, uint32_t maxUs) {
  const uint64_t end = clock.elapsedUs() + maxUs;
  while (clock.elapsedUs() < end) {
    if (imu.read(s)) return true;
    clock.advanceUs(50);
  }
  return false;
}

}  // namespace

TEST(Mpu9250, InitSequenceResetsSelectsPllAndConfiguresForHeadMotion) {
  Rig rig;
  Mpu9250 imu(rig.chip, rig.clock);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk) << imu.lastError();
  EXPECT_FALSE(imu.failed());
  EXPECT_STREQ(imu.lastError(), "");
  EXPECT_EQ(imu.whoAmI(), 0x71);

  const auto& w = rig.chip.writes();
  const uint8_t expected[][2] = {{0x6B, 0x80}, {0x6B, 0x01}, {0x6C, 0x00}, {0x1A, 0x01},
                                 {0x19, 0x00}, {0x1B, 0x18}, {0x1C, 0x10}, {0x1D, 0x02},
                                 {0x38, 0x01}};
  ASSERT_EQ(w.size(), sizeof expected / sizeof expected[0]);
  for (size_t i = 0; i < w.size(); ++i) {
    EXPECT_EQ(w[i].address, 0x68) << i;
    EXPECT_EQ(w[i].reg, expected[i][0]) << i;
    EXPECT_EQ(w[i].value, expected[i][1]) << i;
  }
  // The chip was given its 100 ms after the reset before it was spoken to again.
  EXPECT_GE(static_cast<uint32_t>(w[1].timeUs - w[0].timeUs), 100000u);
  // 1 kHz output.
  EXPECT_DOUBLE_EQ(rig.chip.samplePeriodUs(), 1000.0);
  EXPECT_EQ(rig.chip.registerValue(0x1B), 0x18);
}

TEST(Mpu9250, SettingsChooseOtherRangesFiltersAndAddress) {
  SimClock clock;
  clock.setAutoAdvanceUs(3);
  ConstantSource source;
  SimulatedMpu9250 chip(clock, &source, 0x69);
  Mpu9250Settings s;
  s.address = 0x69;
  s.gyrRange = mpu9250::kGyr1000Dps;
  s.accelRange = mpu9250::kAccel16G;
  s.gyrDlpf = mpu9250::kGyrDlpf92Hz;
  s.accelDlpf = mpu9250::kAccelDlpf45Hz;
  s.sampleRateDivider = 1;
  Mpu9250 imu(chip, clock, s);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk) << imu.lastError();
  EXPECT_EQ(chip.registerValue(0x1B), 0x10);
  EXPECT_EQ(chip.registerValue(0x1C), 0x18);
  EXPECT_EQ(chip.registerValue(0x1A), 0x02);
  EXPECT_EQ(chip.registerValue(0x1D), 0x03);
  EXPECT_DOUBLE_EQ(chip.samplePeriodUs(), 2000.0);
}

// facts.md (MPU-9250 table): CONFIG DLPF_CFG 1..6 = 184, 92, 41, 20, 10, 5 Hz (bits 2:0); the
// accelerometer's A_DLPFCFG in ACCEL_CONFIG2 likewise. The slowest settings (6, binary 110) need
// all three bits: the register must hold the value chosen, not a part of it.
TEST(Mpu9250, TheSlowestFiltersAreWrittenWithAllThreeBits) {
  SimClock clock;
  clock.setAutoAdvanceUs(3);
  ConstantSource source;
  SimulatedMpu9250 chip(clock, &source);
  struct Case {
    mpu9250::GyrDlpf gyr;  // the settings, and the DLPF_CFG / A_DLPF_CFG value they must write
    mpu9250::AccelDlpf accel;
    uint8_t bits;
  };
  for (const Case c : {Case{mpu9250::kGyrDlpf5Hz, mpu9250::kAccelDlpf5Hz, 0x06},
                       Case{mpu9250::kGyrDlpf20Hz, mpu9250::kAccelDlpf21Hz, 0x04}}) {
    Mpu9250Settings s;
    s.gyrDlpf = c.gyr;
    s.accelDlpf = c.accel;
    Mpu9250 imu(chip, clock, s);
    ASSERT_EQ(imu.begin(), Mpu9250::kOk) << imu.lastError();
    EXPECT_EQ(chip.registerValue(0x1A), c.bits);
    EXPECT_EQ(chip.registerValue(0x1D), c.bits);
  }
}

class WrongWhoAmI : public ::testing::TestWithParam<int> {};

TEST_P(WrongWhoAmI, IsRefusedWithTheValueInTheMessageAndNoWrites) {
  Rig rig;
  rig.chip.setWhoAmI(static_cast<uint8_t>(GetParam()));
  Mpu9250 imu(rig.chip, rig.clock);
  EXPECT_EQ(imu.begin(), Mpu9250::kWrongId);
  EXPECT_TRUE(imu.failed());
  EXPECT_EQ(imu.error(), Mpu9250::kWrongId);
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02X", GetParam());
  EXPECT_NE(std::string(imu.lastError()).find(hex), std::string::npos) << imu.lastError();
  EXPECT_NE(std::string(imu.lastError()).find("0x71"), std::string::npos);
  EXPECT_TRUE(rig.chip.writes().empty());  // an unknown chip is not reset or configured
  rig.clock.advanceUs(5000);
  ImuSample s{};
  EXPECT_FALSE(imu.read(s));
}

INSTANTIATE_TEST_SUITE_P(Values, WrongWhoAmI, ::testing::Values(0x00, 0xFF, 0x70, 0x68, 0x48, 0x72));

TEST(Mpu9250, AcceptsTheMpu9255) {
  Rig rig;
  rig.chip.setWhoAmI(0x73);
  Mpu9250 imu(rig.chip, rig.clock);
  EXPECT_EQ(imu.begin(), Mpu9250::kOk) << imu.lastError();
  EXPECT_EQ(imu.whoAmI(), 0x73);
}

TEST(Mpu9250, ReadReturnsFalseAndLeavesTheSampleAloneUntilDataIsReady) {
  Rig rig;
  Mpu9250 imu(rig.chip, rig.clock);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk);
  rig.clock.setAutoAdvanceUs(0);  // time stands still: no new sample can be due
  ImuSample s;
  for (int i = 0; i < 3; ++i) s.gyr[i] = s.acc[i] = 123.0f;
  const uint32_t transactionsBefore = rig.chip.transactionCount();
  EXPECT_FALSE(imu.read(s));
  EXPECT_EQ(rig.chip.transactionCount(), transactionsBefore + 1);  // only INT_STATUS was read
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s.gyr[i], 123.0f);
    EXPECT_EQ(s.acc[i], 123.0f);
  }
  rig.clock.advanceUs(1000);
  EXPECT_TRUE(imu.read(s));
  EXPECT_FALSE(imu.read(s));  // INT_STATUS read cleared data-ready
  rig.clock.advanceUs(1000);
  EXPECT_TRUE(imu.read(s));
  EXPECT_EQ(imu.sampleCount(), 2u);
  EXPECT_FALSE(imu.failed());
}

TEST(Mpu9250, ConvertsKnownRawWords) {
  // accel x y z, temperature, gyro x y z, big-endian
  const uint8_t data[14] = {0x10, 0x00,   // +4096
                            0xF8, 0x00,   // −2048
                            0x80, 0x00,   // −32768
                            0x0D, 0x0B,   // 3339
                            0x00, 0xA4,   // +164
                            0x80, 0x00,   // −32768
                            0x7F, 0xFF};  // +32767
  ImuSample s{};
  float temperature = 0;
  Mpu9250::convert(data, 16.4f, 4096.0f, s, temperature);
  EXPECT_NEAR(s.acc[0], kG, 1e-5f);
  EXPECT_NEAR(s.acc[1], -0.5f * kG, 1e-5f);
  EXPECT_NEAR(s.acc[2], -8.0f * kG, 1e-4f);
  EXPECT_NEAR(s.gyr[0], 10.0f, 1e-5f);
  EXPECT_NEAR(s.gyr[1], -32768.0f / 16.4f, 1e-3f);
  EXPECT_NEAR(s.gyr[2], 32767.0f / 16.4f, 1e-3f);
  EXPECT_NEAR(temperature, 3339.0f / 333.87f + 21.0f, 1e-4f);
  Mpu9250::convert(data, 131.0f, 16384.0f, s, temperature);
  EXPECT_NEAR(s.acc[0], 0.25f * kG, 1e-5f);
  EXPECT_NEAR(s.gyr[0], 164.0f / 131.0f, 1e-5f);
}

TEST(Mpu9250, DeliversThePhysicalValuesThroughTheChip) {
  Rig rig;
  rig.source.vary = false;
  Mpu9250 imu(rig.chip, rig.clock);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk);
  ImuSample s{};
  ASSERT_TRUE(readWithin(imu, rig.clock, s, 5000));
  const float gyrLsb = 1.0f / 16.4f, accLsb = kG / 4096.0f;
  EXPECT_NEAR(s.gyr[0], 10.0f, gyrLsb);
  EXPECT_NEAR(s.gyr[1], -250.5f, gyrLsb);
  EXPECT_NEAR(s.gyr[2], 1000.0f, gyrLsb);
  EXPECT_NEAR(s.acc[0], 0.0f, accLsb);
  EXPECT_NEAR(s.acc[1], kG, accLsb);
  EXPECT_NEAR(s.acc[2], -2.0f * kG, accLsb);
  EXPECT_NEAR(imu.temperatureC(), 31.0f, 0.01f);
}

TEST(Mpu9250, ValuesBeyondTheRangeSaturate) {
  Rig rig;
  rig.source.vary = false;
  rig.source.value.gyrDps[0] = 300;  // beyond ±250 °/s
  rig.source.value.accMps2[2] = -30;  // beyond ±2 g
  Mpu9250Settings settings;
  settings.gyrRange = mpu9250::kGyr250Dps;
  settings.accelRange = mpu9250::kAccel2G;
  Mpu9250 imu(rig.chip, rig.clock, settings);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk);
  ImuSample s{};
  ASSERT_TRUE(readWithin(imu, rig.clock, s, 5000));
  EXPECT_NEAR(s.gyr[0], 32767.0f / 131.0f, 1e-3f);
  EXPECT_NEAR(s.acc[2], -2.0f * kG, 1e-3f);
  EXPECT_NEAR(s.acc[1], kG, kG / 16384.0f);
}

TEST(Mpu9250, MissingImuGivesABusErrorAfterTryingToRecover) {
  Rig rig;
  rig.chip.setFault(SimulatedMpu9250::Fault::kAbsent);
  Mpu9250 imu(rig.chip, rig.clock);
  EXPECT_EQ(imu.begin(), Mpu9250::kBusError);
  const std::string message = imu.lastError();
  EXPECT_NE(message.find("does not answer"), std::string::npos) << message;
  EXPECT_NE(message.find("0x68"), std::string::npos) << message;
  EXPECT_GE(rig.chip.recoverCount(), 1u);
  EXPECT_EQ(imu.recoverCount(), rig.chip.recoverCount());
  ImuSample s{};
  rig.clock.advanceUs(2000);
  EXPECT_FALSE(imu.read(s));
  // The IMU is plugged in: the retry succeeds.
  rig.chip.setFault(SimulatedMpu9250::Fault::kNone);
  EXPECT_EQ(imu.begin(), Mpu9250::kOk) << imu.lastError();
  EXPECT_TRUE(readWithin(imu, rig.clock, s, 5000));
}

TEST(Mpu9250, SilentImuIsReportedWithinTheTimeout) {
  Rig rig;
  rig.chip.setFault(SimulatedMpu9250::Fault::kSilent);
  Mpu9250 imu(rig.chip, rig.clock);
  const uint64_t start = rig.clock.elapsedUs();
  EXPECT_EQ(imu.begin(), Mpu9250::kSilent);
  EXPECT_NE(std::string(imu.lastError()).find("no data"), std::string::npos) << imu.lastError();
  EXPECT_NE(std::string(imu.lastError()).find("50 ms"), std::string::npos) << imu.lastError();
  // reset wait + clock wait + timeout, not a hang
  EXPECT_LT(rig.clock.elapsedUs() - start, 200000u);
}

TEST(Mpu9250, StuckBusIsRecovered) {
  Rig rig;
  rig.chip.setFault(SimulatedMpu9250::Fault::kStuckBus);
  Mpu9250 imu(rig.chip, rig.clock);
  EXPECT_EQ(imu.begin(), Mpu9250::kOk) << imu.lastError();
  EXPECT_EQ(rig.chip.recoverCount(), 1u);
  EXPECT_EQ(imu.busErrorCount(), 1u);
}

TEST(Mpu9250, ChipThatIsStillResettingIsReportedNotAwaitedForever) {
  Rig rig;
  rig.chip.setResetBusyUs(300000);  // longer than the driver's 100 ms wait
  Mpu9250 imu(rig.chip, rig.clock);
  EXPECT_EQ(imu.begin(), Mpu9250::kBusError);
  EXPECT_NE(std::string(imu.lastError()).find("after its reset"), std::string::npos)
      << imu.lastError();
}

TEST(Mpu9250, BusErrorsWhileRunningAreRecoveredThenReportedWhenPersistent) {
  Rig rig;
  Mpu9250 imu(rig.chip, rig.clock);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk);
  ImuSample s{};
  const uint32_t recoveriesBefore = rig.chip.recoverCount();
  rig.chip.failNextTransactions(2);
  rig.clock.advanceUs(1000);
  EXPECT_FALSE(imu.read(s));
  EXPECT_FALSE(imu.read(s));
  EXPECT_FALSE(imu.failed());
  EXPECT_EQ(rig.chip.recoverCount(), recoveriesBefore + 2);
  EXPECT_TRUE(readWithin(imu, rig.clock, s, 3000));

  rig.chip.failNextTransactions(1000);
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(imu.read(s));
  EXPECT_FALSE(imu.failed());
  EXPECT_FALSE(imu.read(s));  // the fifth in a row
  EXPECT_TRUE(imu.failed());
  EXPECT_EQ(imu.error(), Mpu9250::kBusError);
  EXPECT_NE(std::string(imu.lastError()).find("5 failed reads"), std::string::npos)
      << imu.lastError();
  rig.chip.failNextTransactions(0);
  rig.clock.advanceUs(2000);
  EXPECT_FALSE(imu.read(s));  // stays failed until begin()
  EXPECT_EQ(imu.begin(), Mpu9250::kOk);
  EXPECT_TRUE(readWithin(imu, rig.clock, s, 3000));
}

TEST(Mpu9250, ImuThatGoesSilentWhileRunningIsDetected) {
  Rig rig;
  Mpu9250 imu(rig.chip, rig.clock);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk);
  ImuSample s{};
  ASSERT_TRUE(readWithin(imu, rig.clock, s, 3000));
  rig.chip.setFault(SimulatedMpu9250::Fault::kSilent);
  uint64_t start = rig.clock.elapsedUs();
  while (!imu.failed() && rig.clock.elapsedUs() - start < 1000000) {
    EXPECT_FALSE(imu.read(s));
    rig.clock.advanceUs(500);
  }
  EXPECT_EQ(imu.error(), Mpu9250::kSilent);
  EXPECT_GE(rig.clock.elapsedUs() - start, 49000u);
  EXPECT_LE(rig.clock.elapsedUs() - start, 52000u);
  EXPECT_NE(std::string(imu.lastError()).find("stopped giving data"), std::string::npos);
  rig.chip.setFault(SimulatedMpu9250::Fault::kNone);
  EXPECT_EQ(imu.begin(), Mpu9250::kOk);
}

TEST(Mpu9250, FrozenDataIsDetected) {
  Rig rig;
  rig.source.vary = false;  // a noise-free constant: every frame identical
  Mpu9250Settings settings;
  settings.frozenFrameLimit = 20;
  Mpu9250 imu(rig.chip, rig.clock, settings);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk);
  ImuSample s{};
  int delivered = 0;
  for (int i = 0; i < 100 && !imu.failed(); ++i) {
    rig.clock.advanceUs(1000);
    if (imu.read(s)) ++delivered;
  }
  EXPECT_EQ(imu.error(), Mpu9250::kFrozen);
  EXPECT_EQ(delivered, 20);  // the first frame and 19 identical ones
  EXPECT_NE(std::string(imu.lastError()).find("frozen"), std::string::npos);
}

TEST(Mpu9250, AllZeroFramesAreNeverDeliveredAndReportedAfterTheTimeout) {
  Rig rig;
  rig.source.vary = false;
  rig.source.value = PhysicalSample();
  rig.source.value.temperature_c = 21.0;  // raw temperature 0 too
  Mpu9250 imu(rig.chip, rig.clock);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk);
  ImuSample s{};
  int delivered = 0;
  for (int i = 0; i < 200 && !imu.failed(); ++i) {
    rig.clock.advanceUs(1000);
    if (imu.read(s)) ++delivered;
  }
  EXPECT_EQ(delivered, 0);
  EXPECT_EQ(imu.error(), Mpu9250::kFrozen);
  EXPECT_NE(std::string(imu.lastError()).find("all-zero"), std::string::npos) << imu.lastError();
}

TEST(Mpu9250, RunsAcrossTheWrapOfTheMicrosecondCounter) {
  SimClock clock(0xFFFFFFFFu - 150000u);  // wraps during begin() and soon after
  clock.setAutoAdvanceUs(3);
  ConstantSource source;
  source.value.accMps2[1] = 9.81;
  SimulatedMpu9250 chip(clock, &source);
  Mpu9250 imu(chip, clock);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk) << imu.lastError();
  clock.setAutoAdvanceUs(0);  // from here on only the steps below pass time
  ImuSample s{};
  int delivered = 0;
  for (int i = 0; i < 400; ++i) {
    clock.advanceUs(500);
    if (imu.read(s)) ++delivered;
  }
  EXPECT_FALSE(imu.failed()) << imu.lastError();
  EXPECT_NEAR(delivered, 200, 1);
  EXPECT_LT(clock.nowUs(), 400000u);  // the counter did wrap
}

TEST(Mpu9250, NotStartedReadsNothing) {
  Rig rig;
  Mpu9250 imu(rig.chip, rig.clock);
  EXPECT_EQ(imu.error(), Mpu9250::kNotStarted);
  EXPECT_STRNE(imu.lastError(), "");
  rig.clock.advanceUs(5000);
  ImuSample s{};
  EXPECT_FALSE(imu.read(s));
  EXPECT_EQ(rig.chip.transactionCount(), 0u);
}

namespace {

// Passes everything to the chip except writes to one register, which are acknowledged but lost.
class LosingBus : public ForwardingBus {
 public:
  LosingBus(I2cBus& inner, uint8_t lost) : ForwardingBus(inner), lost_(lost) {}
  bool writeRegisters(uint8_t a, uint8_t reg, const uint8_t* d, uint8_t n) override {
    if (reg == lost_) return true;
    return ForwardingBus::writeRegisters(a, reg, d, n);
  }

 private:
  uint8_t lost_;
};

// Passes everything to the chip, but the 14 data bytes read from ACCEL_XOUT_H are replaced by a
// chosen frame (the temperature's low byte counts up, so consecutive frames differ). The chip's
// own conversion shares the driver's sensitivity table, so only a frame made here tells whether
// the driver divides by the datasheet's sensitivities.
class FrameBus : public ForwardingBus {
 public:
  explicit FrameBus(I2cBus& inner) : ForwardingBus(inner) {}
  bool readRegisters(uint8_t a, uint8_t reg, uint8_t* d, uint8_t n) override {
    if (!ForwardingBus::readRegisters(a, reg, d, n)) return false;
    if (reg == 0x3B && n == 14) {
      for (int i = 0; i < 14; ++i) d[i] = frame[i];
      d[7] = static_cast<uint8_t>(frame[7] + ++count);
    }
    return true;
  }
  uint8_t frame[14] = {};
  uint8_t count = 0;
};

}  // namespace

// The simulated chip places its registers with the driver's own constants, so a wrong address
// there would go unnoticed; these are the datasheet's (facts.md, MPU-9250 table): WHO_AM_I 0x75
// (1 byte), INT_STATUS 0x3A (1 byte, bit 0 data ready), then the 14 data bytes from 0x3B. The counts
// matter too: the driver reads single registers into one-byte variables.
TEST(Mpu9250, ReadsTheDatasheetsRegisters) {
  Rig rig;
  ReadLogBus bus(rig.chip);
  Mpu9250 imu(bus, rig.clock);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk) << imu.lastError();
  ASSERT_FALSE(bus.reads.empty());
  EXPECT_EQ(bus.reads.front(), (std::vector<int>{0x68, 0x75, 1}));
  // The configuration read back, register by register, in the order written.
  const int config[] = {0x6C, 0x1A, 0x19, 0x1B, 0x1C, 0x1D, 0x38};
  ASSERT_GE(bus.reads.size(), 1u + 7u + 1u);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(bus.reads[1 + i], (std::vector<int>{0x68, config[i], 1})) << i;
  for (size_t i = 8; i < bus.reads.size(); ++i) EXPECT_EQ(bus.reads[i], (std::vector<int>{0x68, 0x3A, 1})) << i;
  bus.reads.clear();
  rig.clock.advanceUs(1000);
  ImuSample s{};
  ASSERT_TRUE(imu.read(s));
  const std::vector<std::vector<int>> sample = {{0x68, 0x3A, 1}, {0x68, 0x3B, 14}};
  EXPECT_EQ(bus.reads, sample);
}

// facts.md (MPU-9250 table): GYRO_CONFIG / ACCEL_CONFIG bits 4:3 select ±250/500/1000/2000 °/s
// → 131/65.5/32.8/16.4 LSB per °/s and ±2/4/8/16 g → 16384/8192/4096/2048 LSB per g. For every
// range the register gets FS_SEL << 3 and a known raw word comes out divided by that sensitivity.
// Bound: 1e-5 relative, float rounding of one division and one multiplication (a wrong table
// entry is off by 2x or more; 32.8 against 32.768 would still be 1e-3 off).
TEST(Mpu9250, EachFullScaleRangeUsesTheDatasheetSensitivity) {
  const float gyrLsbPerDps[4] = {131.0f, 65.5f, 32.8f, 16.4f};
  const float accLsbPerG[4] = {16384.0f, 8192.0f, 4096.0f, 2048.0f};
  for (int r = 0; r < 4; ++r) {
    Rig rig;
    FrameBus bus(rig.chip);
    // accel x +8192, y -1000, z +2048; gyro x +1000, y -3000, z +32000 (big-endian)
    const uint8_t frame[14] = {0x20, 0x00, 0xFC, 0x18, 0x08, 0x00, 0x00, 0x00,
                               0x03, 0xE8, 0xF4, 0x48, 0x7D, 0x00};
    for (int i = 0; i < 14; ++i) bus.frame[i] = frame[i];
    Mpu9250Settings settings;
    settings.gyrRange = static_cast<mpu9250::GyrRange>(r);
    settings.accelRange = static_cast<mpu9250::AccelRange>(r);
    Mpu9250 imu(bus, rig.clock, settings);
    ASSERT_EQ(imu.begin(), Mpu9250::kOk) << imu.lastError();
    EXPECT_EQ(rig.chip.registerValue(0x1B), r << 3) << r;
    EXPECT_EQ(rig.chip.registerValue(0x1C), r << 3) << r;
    ImuSample s{};
    ASSERT_TRUE(readWithin(imu, rig.clock, s, 5000)) << r;
    const float rawAcc[3] = {8192.0f, -1000.0f, 2048.0f};
    const float rawGyr[3] = {1000.0f, -3000.0f, 32000.0f};
    for (int i = 0; i < 3; ++i) {
      const float acc = rawAcc[i] / accLsbPerG[r] * kG;
      const float gyr = rawGyr[i] / gyrLsbPerDps[r];
      EXPECT_NEAR(s.acc[i], acc, 1e-5f * std::fabs(acc)) << "range " << r << " axis " << i;
      EXPECT_NEAR(s.gyr[i], gyr, 1e-5f * std::fabs(gyr)) << "range " << r << " axis " << i;
    }
  }
}

TEST(Mpu9250, ConfigurationThatDoesNotReadBackIsReported) {
  Rig rig;
  LosingBus bus(rig.chip, 0x1B);  // GYRO_CONFIG stays 0x00 (±250 °/s)
  Mpu9250 imu(bus, rig.clock);
  EXPECT_EQ(imu.begin(), Mpu9250::kConfigMismatch);
  EXPECT_STREQ(imu.lastError(), "MPU-9250 register 0x1B reads 0x00, written 0x18");
  ImuSample s{};
  rig.clock.advanceUs(2000);
  EXPECT_FALSE(imu.read(s));
}

TEST(Mpu9250, AtRestThroughTheSensorModelTheMeanIsGravityPlusBias) {
  SimClock clock;
  clock.setAutoAdvanceUs(2);
  SyntheticMotionSettings still;
  still.initialRestS = 10.0;
  const SensorModelSettings sensor;
  ModelSampleSource source{SyntheticMotion(still), SensorModel(sensor)};
  SimulatedMpu9250 chip(clock, &source);
  Mpu9250 imu(chip, clock);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk);
  const uint64_t missedInSetup = chip.samplesMissed();  // the chip measured while being set up
  double gyr[3] = {0, 0, 0}, acc[3] = {0, 0, 0};
  int n = 0;
  ImuSample s{};
  while (n < 2000) {
    clock.advanceUs(100);
    if (!imu.read(s)) {
      ASSERT_FALSE(imu.failed()) << imu.lastError();
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      gyr[k] += static_cast<double>(s.gyr[k]);
      acc[k] += static_cast<double>(s.acc[k]);
    }
    ++n;
  }
  const MotionState truth = source.lastTruth();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(gyr[k] / n, sensor.gyrBiasDps[k], 0.02) << k;
    EXPECT_NEAR(acc[k] / n, sensor.accelScale[k] * truth.accMps2[k] + sensor.accelBiasMps2[k], 0.01)
        << k;
  }
  EXPECT_LE(chip.samplesMissed() - missedInSetup, 1u);  // polled every 0.1 ms: none lost
}
