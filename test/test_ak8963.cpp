// The AK8963 driver (lib/Mpu9250 VrduinoAk8963) and the 9D device path (Mpu9250Device) against
// the register-level simulated AK8963 behind the simulated MPU-9250's bypass.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "SampleSource.h"
#include "SimClock.h"
#include "SimulatedMpu9250.h"
#include "VrduinoAk8963.h"
#include "VrduinoMpu9250.h"
#include "VrduinoMpu9250Device.h"
#include "support/ReadLogBus.h"

namespace {

// A board at rest with a little noise on the gyro and accelerometer (the MPU driver calls
// identical frames frozen) and a settable field in the accelerometer/gyro axes.
class FieldSource : public SampleSource {
 public:
  PhysicalSample sampleAt(double) override {
    PhysicalSample p;
    state = state * 1664525u + 1013904223u;
    const double u = static_cast<double>(state >> 8) / 16777216.0 - 0.5;
    p.gyrDps[0] = 0.3 * u;
    p.accMps2[1] = 9.81 + 0.05 * u;
    return p;
  }
  bool hasMagneticField() const override { return withField; }
  void magneticFieldAt(double timeS, double out[3]) override {
    times.push_back(timeS);
    for (int i = 0; i < 3; ++i) out[i] = field[i];
  }
  bool withField = true;
  double field[3] = {20.0, -30.0, 40.0};
  std::vector<double> times;
  uint32_t state = 7;
};

struct Rig {
  Rig() : chip(clock, &source), imu(chip, clock), mag(chip, clock) { clock.setAutoAdvanceUs(1); }
  bool startImu() { return imu.begin() == Mpu9250::kOk; }
  SimClock clock{5000};
  FieldSource source;
  SimulatedMpu9250 chip;
  Mpu9250 imu;
  Ak8963 mag;
};

// Reads through the driver every 1 ms (as after each 1 kHz IMU sample) for ms milliseconds.
int readFor(Rig& r, int ms, Scalar last[3]) {
  int fresh = 0;
  for (int i = 0; i < ms; ++i) {
    r.clock.advanceUs(1000);
    if (r.mag.read(last)) ++fresh;
  }
  return fresh;
}

}  // namespace

TEST(Ak8963, InitSequenceBypassWiaFuseRomThenContinuous100Hz16Bit) {
  Rig r;
  ASSERT_TRUE(r.startImu());
  r.chip.clearWrites();
  ASSERT_EQ(r.mag.begin(), Ak8963::kOk) << r.mag.lastError();
  EXPECT_STREQ(r.mag.lastError(), "");
  EXPECT_EQ(r.mag.whoAmI(), 0x48);
  // Bypass on the MPU first, then the AK8963's modes, each from power-down.
  std::vector<std::vector<int>> writes;
  for (const auto& w : r.chip.writes()) writes.push_back({w.address, w.reg, w.value});
  const std::vector<std::vector<int>> expected = {
      {0x68, 0x37, 0x02}, {0x0C, 0x0A, 0x00}, {0x0C, 0x0A, 0x0F}, {0x0C, 0x0A, 0x00}, {0x0C, 0x0A, 0x16}};
  EXPECT_EQ(writes, expected);
  // Every mode write after power-down came at least 100 µs later: the chip took each of them.
  EXPECT_EQ(r.chip.magnetometer().ignoredModeWrites(), 0u);
  const auto& log = r.chip.writes();
  for (size_t i = 2; i < log.size(); ++i) EXPECT_GE(log[i].timeUs - log[i - 1].timeUs, 100u) << i;
  EXPECT_EQ(r.chip.magnetometer().mode(), 0x06);
  EXPECT_EQ(r.chip.magnetometer().registerValue(0x0A), 0x16);
}

// The simulated AK8963 places its registers with the driver's own constants, so a wrong address
// there would go unnoticed; these are the datasheet's (facts.md, AK8963): WIA 0x00, the factory
// adjustment ASAX..ASAZ at 0x10-0x12 (3 bytes), CNTL1 0x0A read back, and each sample one burst
// ST1 (0x02), the data at 0x03-0x08, ST2 (0x09): 8 bytes from 0x02. The counts matter too: WIA and
// CNTL1 are read into a one-byte variable.
TEST(Ak8963, ReadsTheDatasheetsRegisters) {
  Rig r;
  ASSERT_TRUE(r.startImu());
  ReadLogBus bus(r.chip);
  Ak8963 mag(bus, r.clock);
  ASSERT_EQ(mag.begin(), Ak8963::kOk) << mag.lastError();
  const std::vector<std::vector<int>> setup = {
      {0x68, 0x37, 1}, {0x0C, 0x00, 1}, {0x0C, 0x10, 3}, {0x0C, 0x0A, 1}};
  EXPECT_EQ(bus.reads, setup);
  bus.reads.clear();
  Scalar field[3] = {0, 0, 0};
  int fresh = 0;
  for (int i = 0; i < 30; ++i) {
    r.clock.advanceUs(1000);
    if (mag.read(field)) ++fresh;
  }
  ASSERT_GT(fresh, 0);
  ASSERT_FALSE(bus.reads.empty());
  for (const auto& read : bus.reads) EXPECT_EQ(read, (std::vector<int>{0x0C, 0x02, 8}));
}

TEST(Ak8963, FactorySensitivityAdjustmentIsReadAndApplied) {
  Rig r;
  r.chip.magnetometer().setAsa(0xB0, 0x50, 0x80);  // factors 1.1875, 0.8125, 1.0 (chip x, y, z)
  ASSERT_TRUE(r.startImu());
  ASSERT_EQ(r.mag.begin(), Ak8963::kOk);
  EXPECT_EQ(r.mag.asa(0), 0xB0);
  EXPECT_EQ(r.mag.asa(1), 0x50);
  EXPECT_EQ(r.mag.asa(2), 0x80);
  EXPECT_FLOAT_EQ(r.mag.adjustment(0), 1.1875f);
  EXPECT_FLOAT_EQ(r.mag.adjustment(1), 0.8125f);
  EXPECT_FLOAT_EQ(r.mag.adjustment(2), 1.0f);
  Scalar field[3] = {0, 0, 0};
  ASSERT_GT(readFor(r, 30, field), 0);
  // Within the quantisation (0.15 µT × factor, half of it per axis) of the true field.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(field[i], r.source.field[i], 0.1) << i;
  // Without the adjustment the chip's words would be off by the factors: accel x (= chip y) by 19 %.
  const int16_t chipY = static_cast<int16_t>(r.chip.magnetometer().registerValue(0x05) |
                                             (r.chip.magnetometer().registerValue(0x06) << 8));
  EXPECT_GT(std::fabs(chipY * 0.15 - r.source.field[0]), 3.0);
}

TEST(Ak8963, AxesAreChangedToTheAccelerometerGyrFrame) {
  Rig r;
  r.chip.magnetometer().setAsa(128, 128, 128);  // factor 1: words are field / 0.15 µT
  r.source.field[0] = 15.0;
  r.source.field[1] = -30.0;
  r.source.field[2] = 45.0;
  ASSERT_TRUE(r.startImu());
  ASSERT_EQ(r.mag.begin(), Ak8963::kOk);
  Scalar field[3] = {0, 0, 0};
  ASSERT_GT(readFor(r, 30, field), 0);
  const SimulatedAk8963& chip = r.chip.magnetometer();
  auto word = [&](uint8_t reg) { return static_cast<int16_t>(chip.registerValue(reg) | (chip.registerValue(reg + 1) << 8)); };
  EXPECT_EQ(word(0x03), -200);  // chip x = accel y = −30 µT
  EXPECT_EQ(word(0x05), 100);   // chip y = accel x = 15 µT
  EXPECT_EQ(word(0x07), -300);  // chip z = −accel z
  EXPECT_FLOAT_EQ(field[0], 15.0f);
  EXPECT_FLOAT_EQ(field[1], -30.0f);
  EXPECT_FLOAT_EQ(field[2], 45.0f);
  // The static conversion on its own: little-endian words, 0.15 µT, the swap and the sign.
  const uint8_t data[6] = {0x64, 0x00, 0x38, 0xFF, 0xE8, 0x03};  // chip x 100, y −200, z 1000
  const Scalar one[3] = {1, 1, 1};
  Scalar out[3];
  Ak8963::convert(data, one, out);
  EXPECT_FLOAT_EQ(out[0], -30.0f);
  EXPECT_FLOAT_EQ(out[1], 15.0f);
  EXPECT_FLOAT_EQ(out[2], -150.0f);
}

TEST(Ak8963, SamplesArriveAt100HzEvenWhenTheChipClockIsOffAndNoneIsLost) {
  for (double periodUs : {10000.0, 9800.0, 10200.0}) {
    Rig r;
    r.chip.magnetometer().setPeriod100HzUs(periodUs);
    ASSERT_TRUE(r.startImu());
    ASSERT_EQ(r.mag.begin(), Ak8963::kOk);
    const uint64_t before = r.chip.magnetometer().measurements();
    Scalar field[3];
    const int fresh = readFor(r, 10000, field);
    const uint64_t taken = r.chip.magnetometer().measurements() - before;
    EXPECT_NEAR(fresh, 1e7 / periodUs, 2) << periodUs;
    EXPECT_EQ(r.chip.magnetometer().lostMeasurements(), 0u) << periodUs;
    EXPECT_EQ(r.mag.overrunCount(), 0u) << periodUs;
    EXPECT_NEAR(static_cast<double>(fresh), static_cast<double>(taken), 1.0);
    // At most two early bursts per sample (a chip 2 % slow): one to three 8-byte reads per sample.
    EXPECT_LE(r.mag.notReadyCount(), 2u * static_cast<uint32_t>(fresh) + 1u) << periodUs;
  }
}

TEST(Ak8963, St2IsReadAfterEverySampleSoTheDataIsNeverLeftLocked) {
  Rig r;
  ASSERT_TRUE(r.startImu());
  ASSERT_EQ(r.mag.begin(), Ak8963::kOk);
  Scalar field[3];
  for (int i = 0; i < 200; ++i) {
    r.clock.advanceUs(1000);
    if (r.mag.read(field)) {
      // A new measurement completing now must be latched: only possible when ST2 was read.
      r.clock.advanceUs(10000);
      uint8_t st1 = 0;
      ASSERT_TRUE(r.chip.readRegister(0x0C, 0x02, st1));
      EXPECT_TRUE(st1 & 0x01) << "sample " << i;
    }
  }
  EXPECT_GT(r.mag.sampleCount(), 5u);
}

TEST(Ak8963, OverflowSamplesAreDroppedAndCounted) {
  Rig r;
  ASSERT_TRUE(r.startImu());
  ASSERT_EQ(r.mag.begin(), Ak8963::kOk);
  Scalar field[3] = {1, 2, 3};
  ASSERT_GT(readFor(r, 50, field), 0);
  const uint32_t before = r.mag.sampleCount();
  r.source.field[0] = 3000.0;  // |x| + |y| + |z| ≥ 4912 µT: a magnet on the chip
  r.source.field[1] = -2500.0;
  Scalar kept[3];
  std::memcpy(kept, field, sizeof kept);
  EXPECT_EQ(readFor(r, 100, field), 0);
  EXPECT_GE(r.mag.overflowCount(), 9u);
  EXPECT_EQ(r.mag.sampleCount(), before);
  EXPECT_EQ(std::memcmp(kept, field, sizeof kept), 0) << "an overflow sample must not reach the caller";
  EXPECT_FALSE(r.mag.failed()) << "overflow is not a failure";
  r.source.field[0] = 20.0;
  r.source.field[1] = -30.0;
  EXPECT_GT(readFor(r, 50, field), 3);
  EXPECT_NEAR(field[0], 20.0, 0.2);
}

TEST(Ak8963, MissingMagnetometerIsABusErrorWithAMessage) {
  Rig r;
  r.source.withField = false;  // nothing answers at 0x0C
  ASSERT_TRUE(r.startImu());
  EXPECT_EQ(r.mag.begin(), Ak8963::kBusError);
  EXPECT_TRUE(r.mag.failed());
  EXPECT_NE(std::string(r.mag.lastError()).find("0x0C"), std::string::npos) << r.mag.lastError();
  Scalar field[3];
  EXPECT_EQ(readFor(r, 30, field), 0);
}

TEST(Ak8963, WithoutTheBypassTheMagnetometerIsNotOnTheBus) {
  Rig r;
  ASSERT_TRUE(r.startImu());
  uint8_t v = 0;
  EXPECT_FALSE(r.chip.readRegister(0x0C, 0x00, v));
  ASSERT_EQ(r.mag.begin(), Ak8963::kOk);
  EXPECT_TRUE(r.chip.readRegister(0x0C, 0x00, v));
  EXPECT_EQ(v, 0x48);
  // The IMU's reset clears INT_PIN_CFG: the magnetometer is gone until begin() again.
  ASSERT_TRUE(r.startImu());
  EXPECT_FALSE(r.chip.readRegister(0x0C, 0x00, v));
}

TEST(Ak8963, WrongIdAndSilentChipAreReported) {
  {
    Rig r;
    r.chip.magnetometer().setWhoAmI(0x00);
    ASSERT_TRUE(r.startImu());
    EXPECT_EQ(r.mag.begin(), Ak8963::kWrongId);
    EXPECT_EQ(r.mag.whoAmI(), 0x00);
    EXPECT_NE(std::string(r.mag.lastError()).find("WIA"), std::string::npos);
  }
  {
    Rig r;
    r.chip.magnetometer().setFault(SimulatedAk8963::Fault::kSilent);
    ASSERT_TRUE(r.startImu());
    ASSERT_EQ(r.mag.begin(), Ak8963::kOk);  // it answers
    Scalar field[3];
    EXPECT_EQ(readFor(r, 200, field), 0);
    EXPECT_EQ(r.mag.error(), Ak8963::kSilent);
    EXPECT_NE(std::string(r.mag.lastError()).find("stopped giving data"), std::string::npos);
  }
  {
    Rig r;  // the IMU does not answer: the bypass cannot be switched on
    r.chip.setFault(SimulatedMpu9250::Fault::kAbsent);
    EXPECT_EQ(r.mag.begin(), Ak8963::kBypassFailed);
  }
}

// whoAmI() is the WIA of the latest begin(), 0 when it could not be read (VrduinoAk8963.h): a
// retry that cannot reach the chip must not keep showing the 0x48 of an earlier success.
TEST(Ak8963, WhoAmIIsZeroAfterABeginThatCouldNotReadIt) {
  Rig r;
  ASSERT_TRUE(r.startImu());
  ASSERT_EQ(r.mag.begin(), Ak8963::kOk);
  EXPECT_EQ(r.mag.whoAmI(), 0x48);
  r.chip.setFault(SimulatedMpu9250::Fault::kAbsent);  // the IMU (and its bypass) is gone
  EXPECT_EQ(r.mag.begin(), Ak8963::kBypassFailed);
  EXPECT_EQ(r.mag.whoAmI(), 0x00);
}

TEST(Ak8963, BusErrorsAreRecoveredThenReportedWhenPersistentAndBeginRestarts) {
  Rig r;
  ASSERT_TRUE(r.startImu());
  ASSERT_EQ(r.mag.begin(), Ak8963::kOk);
  Scalar field[3];
  ASSERT_GT(readFor(r, 30, field), 0);
  // A few failed transactions: recovered, samples go on.
  r.chip.failNextTransactions(2);
  EXPECT_GT(readFor(r, 100, field), 5);
  EXPECT_FALSE(r.mag.failed());
  EXPECT_GE(r.mag.recoverCount(), 2u);
  // Gone for good: failed after maxBusErrors bursts in a row.
  r.chip.magnetometer().setFault(SimulatedAk8963::Fault::kAbsent);
  EXPECT_EQ(readFor(r, 200, field), 0);
  EXPECT_EQ(r.mag.error(), Ak8963::kBusError);
  // Back: begin() restarts it.
  r.chip.magnetometer().setFault(SimulatedAk8963::Fault::kNone);
  ASSERT_EQ(r.mag.begin(), Ak8963::kOk);
  EXPECT_GT(readFor(r, 100, field), 5);
}

// --- the device path: Mpu9250Device with an Ak8963 ------------------------------------------

namespace {

struct DeviceRig : Rig {
  explicit DeviceRig(uint32_t retrySamples = 500) : device(imu, &mag, retrySamples) {}
  // IMU samples for ms milliseconds; counts the samples, the fresh magnetometer ones, the notices.
  void run(int ms) {
    for (int i = 0; i < ms; ++i) {
      r_advance();
      s.magFresh = true;  // a reused sample: the device must clear a stale flag
      if (device.read(s)) {
        ++samples;
        if (s.magFresh) ++fresh;
      }
      if (const char* n = device.notice()) notices.push_back(n);
    }
  }
  void r_advance() { clock.advanceUs(1000); }
  Mpu9250Device device;
  ImuSample s{};
  int samples = 0, fresh = 0;
  std::vector<std::string> notices;
};

}  // namespace

TEST(Mpu9250DeviceMagnetometer, FillsMagAt100HzBesideThe1kHzSamples) {
  DeviceRig d;
  ASSERT_TRUE(d.device.begin());
  if (const char* n = d.device.notice()) d.notices.push_back(n);
  ASSERT_EQ(d.notices.size(), 1u);
  EXPECT_EQ(d.notices[0].rfind("magnetometer: AK8963 ready", 0), 0u) << d.notices[0];
  EXPECT_FALSE(d.device.magnetometerRunning()) << "not before its first sample: mag would be a made-up 0";
  d.run(2000);
  EXPECT_TRUE(d.device.magnetometerRunning());
  EXPECT_NEAR(d.samples, 2000, 3);
  EXPECT_NEAR(d.fresh, 200, 2);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(d.s.mag[i], d.source.field[i], 0.1) << i;
  EXPECT_EQ(d.notices.size(), 1u);
}

TEST(Mpu9250DeviceMagnetometer, MissingMagnetometerLeaves6DWorkingAndSaysSoOnce) {
  DeviceRig d(300);
  d.source.withField = false;
  ASSERT_TRUE(d.device.begin()) << "the IMU starts without its magnetometer";
  EXPECT_FALSE(d.device.failed());
  EXPECT_FALSE(d.device.magnetometerRunning());
  if (const char* n = d.device.notice()) d.notices.push_back(n);
  d.run(3000);  // ten retries
  EXPECT_NEAR(d.samples, 3000, 3);
  EXPECT_EQ(d.fresh, 0);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(d.s.mag[i], 0.0f);
  ASSERT_EQ(d.notices.size(), 1u) << "said once, the retries are silent";
  const std::string& n = d.notices[0];
  EXPECT_EQ(n.rfind("magnetometer: ", 0), 0u) << n;
  EXPECT_NE(n.find("0x0C"), std::string::npos) << n;
  EXPECT_NE(n.find("6D"), std::string::npos) << n;
  // The Serial Plotter rule (docs/protocol.md): no token with text on both sides of a ':'.
  size_t start = 0;
  const std::string line = "# " + n;
  while (start < line.size()) {
    size_t end = line.find(' ', start);
    if (end == std::string::npos) end = line.size();
    const std::string token = line.substr(start, end - start);
    const size_t colon = token.find(':');
    EXPECT_TRUE(colon == std::string::npos || colon == 0 || colon + 1 == token.size()) << token;
    start = end + 1;
  }
}

TEST(Mpu9250DeviceMagnetometer, AMagnetometerThatFailsIsRetriedAndComesBack) {
  DeviceRig d(500);
  ASSERT_TRUE(d.device.begin());
  d.notices.clear();
  (void)d.device.notice();
  d.run(500);
  EXPECT_GT(d.fresh, 40);
  d.chip.magnetometer().setFault(SimulatedAk8963::Fault::kAbsent);
  const int freshBefore = d.fresh;
  d.run(2000);
  EXPECT_NEAR(d.samples, 2500, 4) << "the IMU goes on";
  EXPECT_LE(d.fresh - freshBefore, 1);
  ASSERT_EQ(d.notices.size(), 1u);
  EXPECT_NE(d.notices[0].find("6D"), std::string::npos) << d.notices[0];
  EXPECT_FALSE(d.device.magnetometerRunning());
  d.chip.magnetometer().setFault(SimulatedAk8963::Fault::kNone);
  const int freshMid = d.fresh;
  d.run(1000);
  EXPECT_TRUE(d.device.magnetometerRunning());
  EXPECT_GT(d.fresh - freshMid, 40);
  ASSERT_EQ(d.notices.size(), 2u);
  EXPECT_EQ(d.notices[1].rfind("magnetometer: AK8963 ready", 0), 0u) << d.notices[1];
}

TEST(Mpu9250DeviceMagnetometer, WithoutAMagnetometerMagFreshIsAlwaysFalse) {
  Rig r;
  Mpu9250Device device(r.imu);
  ASSERT_TRUE(device.begin());
  EXPECT_EQ(device.notice(), nullptr);
  ImuSample s{};
  int samples = 0;
  for (int i = 0; i < 100; ++i) {
    r.clock.advanceUs(1000);
    s.magFresh = true;
    if (device.read(s)) {
      ++samples;
      EXPECT_FALSE(s.magFresh);
    }
  }
  EXPECT_GT(samples, 90);
  EXPECT_FALSE(device.magnetometerRunning());
}

TEST(Mpu9250DeviceMagnetometer, TheImuRestartTurnsTheBypassBackOn) {
  DeviceRig d;
  ASSERT_TRUE(d.device.begin());
  d.run(100);
  ASSERT_TRUE(d.device.begin());  // e.g. after the IMU went silent: the reset clears INT_PIN_CFG
  EXPECT_TRUE(d.chip.bypassOn());
  const int before = d.fresh;
  d.run(200);
  EXPECT_GT(d.fresh - before, 15);
}
