// Calibration: the rest calibration's motion checks and the EEPROM record (CRC, version, blank).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "VrduinoCalibrationCheck.h"
#include "VrduinoCalibrationStore.h"
#include "VrduinoCrc16.h"
#include "VrduinoRestCalibration.h"
#include "support/RamStorage.h"

namespace {

CalibrationValues sampleValues() {
  CalibrationValues v;
  const float gb[3] = {0.8125f, -1.2345f, 3.5f}, gv[3] = {0.0289f, 0.031f, 0.027f};
  const float ab[3] = {0.05f, 9.79f, -0.08f}, av[3] = {0.0016f, 0.0014f, 0.0019f};
  for (int i = 0; i < 3; ++i) {
    v.gyrBias[i] = gb[i];
    v.gyrVariance[i] = gv[i];
    v.accBias[i] = ab[i];
    v.accVariance[i] = av[i];
  }
  return v;
}

bool sameBits(const CalibrationValues& a, const CalibrationValues& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Rewrites the CRC of a record at base so that a deliberate change of another field is the only defect.
void fixCrc(RamStorage& s, size_t base) {
  const uint16_t crc = crc16(&s.bytes[base], kCalibrationRecordBytes - 2);
  s.bytes[base + kCalibrationRecordBytes - 2] = static_cast<uint8_t>(crc >> 8);
  s.bytes[base + kCalibrationRecordBytes - 1] = static_cast<uint8_t>(crc & 0xFF);
}

// An MPU-9250 at rest or in motion, with the datasheet noise over the driver's bands.
struct NoisyImu {
  explicit NoisyImu(uint32_t seed) : rng(seed) {}
  std::mt19937 rng;
  std::normal_distribution<float> unit{0.0f, 1.0f};
  float gyrNoise = 0.17f;  // deg/s rms (0.01 °/s/√Hz, 184 Hz band)
  float accNoise = 0.04f;  // m/s² rms (300 µg/√Hz, 99 Hz band)
  float gyrBias[3] = {1.5f, -2.25f, 0.75f};
  ImuSample at(const float rateDps[3], const float accMps2[3]) {
    ImuSample s;
    for (int i = 0; i < 3; ++i) {
      s.gyr[i] = rateDps[i] + gyrBias[i] + gyrNoise * unit(rng);
      s.acc[i] = accMps2[i] + accNoise * unit(rng);
    }
    return s;
  }
  ImuSample still() {
    const float r[3] = {0.0f, 0.0f, 0.0f}, a[3] = {0.1f, 9.8f, -0.2f};
    return at(r, a);
  }
};

RestCalibration::State runCalibration(RestCalibration& cal, const std::vector<ImuSample>& samples) {
  cal.start();
  for (size_t i = 0; i < samples.size(); ++i) {
    const bool done = cal.add(samples[i]);
    if (done) {
      EXPECT_EQ(i + 1, samples.size()) << "finished early";
      return cal.state();
    }
  }
  return cal.state();
}

}  // namespace

TEST(Crc16, CheckValueAndEverySingleBitError) {
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc16(check, sizeof check), 0x29B1);
  uint8_t data[52];
  for (int i = 0; i < 52; ++i) data[i] = static_cast<uint8_t>(i * 37 + 11);
  const uint16_t good = crc16(data, sizeof data);
  for (int bit = 0; bit < 52 * 8; ++bit) {
    data[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    EXPECT_NE(crc16(data, sizeof data), good) << bit;
    data[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
  }
  EXPECT_EQ(crc16Update(crc16(data, 20), data + 20, 32), good);  // incremental = one go
}

TEST(CalibrationStore, SaveThenLoadGivesTheSameBits) {
  RamStorage eeprom(2048);
  const CalibrationValues v = sampleValues();
  ASSERT_TRUE(saveCalibration(eeprom, v));
  CalibrationValues out;
  EXPECT_EQ(loadCalibration(eeprom, out), CalibrationLoad::Loaded);
  EXPECT_TRUE(sameBits(out, v));
  EXPECT_EQ(eeprom.bytes[0], 'V');
  EXPECT_EQ(eeprom.bytes[2], kCalibrationRecordVersion);
  EXPECT_EQ(eeprom.bytes[3], 48);
  EXPECT_EQ(eeprom.bytes[kCalibrationRecordBytes], 0xFF) << "wrote past the record";
}

TEST(CalibrationStore, RewritingTheSameValuesWritesNoCell) {
  RamStorage eeprom(2048);
  CalibrationValues v = sampleValues();
  ASSERT_TRUE(saveCalibration(eeprom, v));
  const int first = eeprom.writes;
  EXPECT_GT(first, 40);
  ASSERT_TRUE(saveCalibration(eeprom, v));
  EXPECT_EQ(eeprom.writes, first);
  v.gyrBias[0] += 0.5f;  // one float and the CRC change
  ASSERT_TRUE(saveCalibration(eeprom, v));
  EXPECT_LE(eeprom.writes - first, 4 + 2);
  CalibrationValues out;
  ASSERT_EQ(loadCalibration(eeprom, out), CalibrationLoad::Loaded);
  EXPECT_TRUE(sameBits(out, v));
}

TEST(CalibrationStore, BlankEepromIsNotUsed) {
  RamStorage eeprom(2048);
  CalibrationValues out = sampleValues();
  const CalibrationValues before = out;
  EXPECT_EQ(loadCalibration(eeprom, out), CalibrationLoad::Blank);
  EXPECT_TRUE(sameBits(out, before));
}

TEST(CalibrationStore, EveryCorruptedByteIsDetectedAndNothingChanges) {
  RamStorage eeprom(2048);
  ASSERT_TRUE(saveCalibration(eeprom, sampleValues()));
  const std::vector<uint8_t> good = eeprom.bytes;
  for (size_t i = 0; i < kCalibrationRecordBytes; ++i) {
    for (uint8_t flip : {0x01, 0x80, 0xFF}) {
      eeprom.bytes = good;
      eeprom.bytes[i] ^= flip;
      CalibrationValues out;
      const CalibrationValues before = out;
      EXPECT_NE(loadCalibration(eeprom, out), CalibrationLoad::Loaded) << "byte " << i;
      EXPECT_TRUE(sameBits(out, before));
    }
  }
  eeprom.bytes = good;
  eeprom.bytes[10] ^= 0x04;
  CalibrationValues out;
  EXPECT_EQ(loadCalibration(eeprom, out), CalibrationLoad::BadChecksum);
}

TEST(CalibrationStore, WrongVersionLengthMagicOrValuesAreNotUsed) {
  RamStorage eeprom(2048);
  CalibrationValues out;
  ASSERT_TRUE(saveCalibration(eeprom, sampleValues()));
  const std::vector<uint8_t> good = eeprom.bytes;

  eeprom.bytes[2] = kCalibrationRecordVersion + 1;
  fixCrc(eeprom, 0);
  EXPECT_EQ(loadCalibration(eeprom, out), CalibrationLoad::WrongVersion);

  eeprom.bytes = good;
  eeprom.bytes[3] = 47;
  fixCrc(eeprom, 0);
  EXPECT_EQ(loadCalibration(eeprom, out), CalibrationLoad::WrongLength);

  eeprom.bytes = good;
  eeprom.bytes[0] = 'X';
  fixCrc(eeprom, 0);
  EXPECT_EQ(loadCalibration(eeprom, out), CalibrationLoad::NoRecord);

  CalibrationValues bad = sampleValues();
  bad.gyrBias[1] = NAN;
  ASSERT_TRUE(saveCalibration(eeprom, bad));  // a valid record of invalid values
  EXPECT_EQ(loadCalibration(eeprom, out), CalibrationLoad::BadValues);
  bad = sampleValues();
  bad.accVariance[2] = -1.0f;
  ASSERT_TRUE(saveCalibration(eeprom, bad));
  EXPECT_EQ(loadCalibration(eeprom, out), CalibrationLoad::BadValues);
  EXPECT_TRUE(sameBits(out, CalibrationValues()));
  for (CalibrationLoad r : {CalibrationLoad::Loaded, CalibrationLoad::Blank, CalibrationLoad::NoRecord,
                            CalibrationLoad::WrongVersion, CalibrationLoad::WrongLength, CalibrationLoad::BadChecksum,
                            CalibrationLoad::BadValues, CalibrationLoad::TooSmall})
    EXPECT_GT(std::strlen(calibrationLoadText(r)), 4u);
}

// A valid checksum proves the bytes, not the values: implausible ones are refused and say why.
// Limits from the MPU-9250 datasheet: gyro zero-rate offset up to ±30 °/s over temperature.
TEST(CalibrationStore, ValidChecksumOverImplausibleValuesIsRefused) {
  RamStorage eeprom(2048);
  struct Case {
    const char* name;
    void (*change)(CalibrationValues&);
    CalibrationCheck::Fault fault;
  } cases[] = {
      {"bias 1e30", [](CalibrationValues& v) { v.gyrBias[1] = 1.0e30f; }, CalibrationCheck::GyrBias},
      {"bias -51", [](CalibrationValues& v) { v.gyrBias[2] = -51.0f; }, CalibrationCheck::GyrBias},
      {"bias max float", [](CalibrationValues& v) { v.gyrBias[0] = 3.4e38f; }, CalibrationCheck::GyrBias},
      {"gyro variance 1e30", [](CalibrationValues& v) { v.gyrVariance[0] = 1.0e30f; }, CalibrationCheck::GyrVariance},
      {"acc variance 1", [](CalibrationValues& v) { v.accVariance[1] = 1.0f; }, CalibrationCheck::AccVariance},
      {"no gravity", [](CalibrationValues& v) { v.accBias[0] = v.accBias[1] = v.accBias[2] = 0.0f; }, CalibrationCheck::Gravity},
      {"acc 1e30", [](CalibrationValues& v) { v.accBias[2] = 1.0e30f; }, CalibrationCheck::Gravity},
      {"nan", [](CalibrationValues& v) { v.accBias[2] = NAN; }, CalibrationCheck::NonFinite},
      {"negative variance", [](CalibrationValues& v) { v.gyrVariance[2] = -0.5f; }, CalibrationCheck::NegativeVariance},
      {"negative variance x", [](CalibrationValues& v) { v.gyrVariance[0] = -0.5f; }, CalibrationCheck::NegativeVariance},
      {"negative acc variance x", [](CalibrationValues& v) { v.accVariance[0] = -1e-6f; }, CalibrationCheck::NegativeVariance},
  };
  for (const Case& c : cases) {
    CalibrationValues bad = sampleValues();
    c.change(bad);
    ASSERT_TRUE(saveCalibration(eeprom, bad)) << c.name;
    CalibrationValues out;
    CalibrationCheck why;
    EXPECT_EQ(loadCalibration(eeprom, out, 0, &why), CalibrationLoad::BadValues) << c.name;
    EXPECT_EQ(why.fault, c.fault) << c.name;
    EXPECT_GT(std::strlen(calibrationFaultText(why.fault)), 8u);
    EXPECT_TRUE(sameBits(out, CalibrationValues())) << c.name << ": out must be unchanged";
  }
  // Within the datasheet range (30 °/s over temperature), at the margin and at the limit itself
  // (maxGyrBiasDps is the largest accepted |bias|): used.
  for (const float bias : {30.0f, -30.0f, 49.9f, 50.0f, -50.0f}) {
    CalibrationValues ok = sampleValues();
    ok.gyrBias[0] = bias;
    ASSERT_TRUE(saveCalibration(eeprom, ok));
    CalibrationValues out;
    EXPECT_EQ(loadCalibration(eeprom, out), CalibrationLoad::Loaded) << bias;
    EXPECT_EQ(out.gyrBias[0], bias);
  }
}

// The gravity range's bounds are accepted values (minGravityMps2 .. maxGravityMps2, inclusive); a
// mean along one axis keeps |mean acc| exact (the square root of a rounded square is the value).
TEST(CalibrationStore, GravityAtTheBoundsOfItsRangeIsUsed) {
  RamStorage eeprom(2048);
  const RestCalibrationSettings limits;
  for (const float g : {limits.minGravityMps2, limits.maxGravityMps2, -limits.maxGravityMps2}) {
    CalibrationValues v = sampleValues();
    v.accBias[0] = v.accBias[2] = 0.0f;
    v.accBias[1] = g;
    ASSERT_TRUE(saveCalibration(eeprom, v));
    CalibrationValues out;
    CalibrationCheck why;
    EXPECT_EQ(loadCalibration(eeprom, out, 0, &why), CalibrationLoad::Loaded)
        << g << ": " << calibrationFaultText(why.fault);
  }
}

// The default limits are those VrduinoRestCalibration.h derives from the datasheet noise: a gyro
// std of 1 °/s and an accelerometer std of 0.2 m/s² per axis are the largest accepted (the limit
// itself included), 5 % more is refused, and the variance limit reported is the std limit squared.
TEST(CalibrationCheck, DefaultMotionLimitsAreTheDocumentedOnes) {
  CalibrationValues v = sampleValues();
  v.gyrVariance[1] = 1.0f * 1.0f;
  v.accVariance[2] = 0.2f * 0.2f;
  EXPECT_TRUE(checkCalibration(v).plausible()) << calibrationFaultText(checkCalibration(v).fault);
  CalibrationValues gyr = v;
  gyr.gyrVariance[1] = 1.05f * 1.05f;
  const CalibrationCheck g = checkCalibration(gyr);
  EXPECT_EQ(g.fault, CalibrationCheck::GyrVariance);
  EXPECT_EQ(g.axis, 1);
  EXPECT_EQ(g.limit, 1.0f);
  CalibrationValues acc = v;
  acc.accVariance[2] = 0.21f * 0.21f;
  const CalibrationCheck a = checkCalibration(acc);
  EXPECT_EQ(a.fault, CalibrationCheck::AccVariance);
  EXPECT_EQ(a.axis, 2);
  EXPECT_EQ(a.limit, 0.2f * 0.2f);
}

TEST(CalibrationStore, BaseAddressAndTooSmallStorage) {
  RamStorage eeprom(100);
  const CalibrationValues v = sampleValues();
  EXPECT_FALSE(saveCalibration(eeprom, v, 100 - kCalibrationRecordBytes + 1));
  EXPECT_EQ(eeprom.writes, 0);
  ASSERT_TRUE(saveCalibration(eeprom, v, 100 - kCalibrationRecordBytes));
  CalibrationValues out;
  EXPECT_EQ(loadCalibration(eeprom, out, 0), CalibrationLoad::NoRecord);  // partly overlapping bytes
  EXPECT_EQ(loadCalibration(eeprom, out, 100 - kCalibrationRecordBytes), CalibrationLoad::Loaded);
  RamStorage tiny(kCalibrationRecordBytes - 1);
  EXPECT_EQ(loadCalibration(tiny, out), CalibrationLoad::TooSmall);
  EXPECT_FALSE(saveCalibration(tiny, v));
}

TEST(CalibrationStore, FailingStorageIsReported) {
  class StuckStorage : public RamStorage {
   public:
    StuckStorage() : RamStorage(2048) {}
    void write(size_t, uint8_t) override {}  // worn-out cells keep their old value
  } eeprom;
  EXPECT_FALSE(saveCalibration(eeprom, sampleValues()));
  // One worn-out cell, whichever of the record's 54 it is, the first and the last included: the
  // read-back finds it and the save says it failed (never "stored in EEPROM" for a broken record).
  class OneStuckCell : public RamStorage {
   public:
    explicit OneStuckCell(size_t at) : RamStorage(2048), stuck_(at) {}
    void write(size_t address, uint8_t value) override {
      if (address != stuck_) RamStorage::write(address, value);
    }

   private:
    size_t stuck_;
  };
  for (size_t at = 0; at < kCalibrationRecordBytes; ++at) {
    OneStuckCell cell(at);
    EXPECT_FALSE(saveCalibration(cell, sampleValues())) << "cell " << at;
  }
}

TEST(RestCalibration, StillBoardIsAcceptedAndTheBiasIsMeasured) {
  for (uint32_t seed = 1; seed <= 40; ++seed) {
    NoisyImu imu(seed);
    std::vector<ImuSample> samples;
    for (int i = 0; i < 1000; ++i) samples.push_back(imu.still());
    RestCalibration cal;
    ASSERT_EQ(runCalibration(cal, samples), RestCalibration::Accepted) << "seed " << seed << " gyr std "
                                                                       << cal.gyrStdMax() << " acc std "
                                                                       << cal.accStdMax();
    EXPECT_EQ(cal.count(), 1000u);
    for (int i = 0; i < 3; ++i) {
      // The mean of 1000 samples scatters by 0.17/√1000 = 0.0054 deg/s.
      EXPECT_NEAR(cal.values().gyrBias[i], imu.gyrBias[i], 0.03f);
      EXPECT_NEAR(cal.values().gyrVariance[i], 0.17f * 0.17f, 0.006f);
      EXPECT_NEAR(cal.values().accVariance[i], 0.04f * 0.04f, 0.0004f);
    }
    EXPECT_NEAR(cal.gravity(), std::sqrt(0.01f + 96.04f + 0.04f), 0.01f);
  }
}

TEST(RestCalibration, HandTremorIsRejectedAsMotion) {
  NoisyImu imu(7);
  std::vector<ImuSample> samples;
  for (int i = 0; i < 1000; ++i) {
    const float t = static_cast<float>(i) * 1e-3f;
    const float r[3] = {3.0f * std::sin(2.0f * 3.14159f * 8.0f * t), 0.0f, 0.0f};  // 8 Hz, 3 deg/s
    const float a[3] = {0.0f, 9.81f, 0.0f};
    samples.push_back(imu.at(r, a));
  }
  RestCalibration cal;
  EXPECT_EQ(runCalibration(cal, samples), RestCalibration::RejectedGyrMotion);
  EXPECT_GT(cal.gyrStdMax(), 2.0f);
  EXPECT_FALSE(cal.accepted());
}

// The warning line shows the largest per-axis standard deviation: a tremor about any one axis,
// the others still, is what it reports (within the 1000-sample estimate's scatter of ±5 %).
TEST(RestCalibration, TheReportedStdIsThatOfTheAxisThatMoved) {
  for (int axis = 0; axis < 3; ++axis) {
    NoisyImu imu(21 + static_cast<uint32_t>(axis));
    std::vector<ImuSample> samples;
    for (int i = 0; i < 1000; ++i) {
      float r[3] = {0.0f, 0.0f, 0.0f};
      r[axis] = 4.0f * std::sin(2.0f * 3.14159265f * 8.0f * static_cast<float>(i) * 1e-3f);  // 8 Hz, std 4/√2 °/s
      const float a[3] = {0.1f, 9.8f, -0.2f};
      samples.push_back(imu.at(r, a));
    }
    RestCalibration cal;
    EXPECT_EQ(runCalibration(cal, samples), RestCalibration::RejectedGyrMotion) << "axis " << axis;
    const float expected = std::sqrt(8.0f + imu.gyrNoise * imu.gyrNoise);
    EXPECT_NEAR(cal.gyrStdMax(), expected, 0.05f * expected) << "axis " << axis;
  }
}

// An unbiased variance needs two samples: fewer asked for are raised to two.
TEST(RestCalibration, AtLeastTwoSamples) {
  for (const uint32_t asked : {0u, 1u}) {
    RestCalibrationSettings few;
    few.samples = asked;
    RestCalibration cal(few);
    EXPECT_EQ(cal.settings().samples, 2u) << asked;
    NoisyImu imu(3);
    cal.start();
    EXPECT_FALSE(cal.add(imu.still())) << asked << ": finished on one sample";
    EXPECT_TRUE(cal.add(imu.still())) << asked;
    EXPECT_EQ(cal.state(), RestCalibration::Accepted) << asked;
  }
}

TEST(RestCalibration, SlowSteadyTurnIsCaughtByTheAccelerometer) {
  // 20 deg/s about z for 1 s: the gyro variance is only noise, but gravity moves by 20°.
  NoisyImu imu(8);
  std::vector<ImuSample> samples;
  for (int i = 0; i < 1000; ++i) {
    const float ang = 20.0f * 3.14159265f / 180.0f * static_cast<float>(i) * 1e-3f;
    const float r[3] = {0.0f, 0.0f, 20.0f};
    const float a[3] = {9.81f * std::sin(ang), 9.81f * std::cos(ang), 0.0f};
    samples.push_back(imu.at(r, a));
  }
  RestCalibration cal;
  EXPECT_EQ(runCalibration(cal, samples), RestCalibration::RejectedAccMotion);
  EXPECT_LT(cal.gyrStdMax(), 1.0f);
}

TEST(RestCalibration, TapsAndDeadAccelerometerAreRejected) {
  NoisyImu imu(9);
  std::vector<ImuSample> samples;
  for (int i = 0; i < 1000; ++i) {
    ImuSample s = imu.still();
    if (i % 250 < 10) s.acc[1] += 20.0f;  // four 10 ms taps of 2 g
    samples.push_back(s);
  }
  RestCalibration cal;
  EXPECT_EQ(runCalibration(cal, samples), RestCalibration::RejectedAccMotion);

  std::vector<ImuSample> zeros(1000);
  for (auto& s : zeros)
    for (int i = 0; i < 3; ++i) s.gyr[i] = s.acc[i] = 0.0f;
  EXPECT_EQ(runCalibration(cal, zeros), RestCalibration::RejectedGravity);
  EXPECT_LT(cal.gravity(), 1.0f);
}

TEST(RestCalibration, SkipsNonFiniteSamplesAndRestarts) {
  NoisyImu imu(10);
  RestCalibration cal;
  ImuSample s = imu.still();
  EXPECT_FALSE(cal.add(s)) << "not running";
  EXPECT_EQ(cal.state(), RestCalibration::Idle);
  cal.start();
  for (int i = 0; i < 500; ++i) EXPECT_FALSE(cal.add(imu.still()));
  ImuSample bad = imu.still();
  bad.gyr[2] = NAN;
  EXPECT_FALSE(cal.add(bad));
  bad = imu.still();
  bad.acc[0] = INFINITY;
  EXPECT_FALSE(cal.add(bad));
  EXPECT_EQ(cal.count(), 500u);
  cal.start();  // restart from zero
  EXPECT_EQ(cal.count(), 0u);
  for (int i = 0; i < 999; ++i) ASSERT_FALSE(cal.add(imu.still()));
  EXPECT_TRUE(cal.running());
  EXPECT_TRUE(cal.add(imu.still()));
  EXPECT_EQ(cal.state(), RestCalibration::Accepted);
  EXPECT_FALSE(cal.add(imu.still())) << "finished: further samples do nothing";
  cal.start();
  cal.abort();
  EXPECT_EQ(cal.state(), RestCalibration::Idle);
  EXPECT_FALSE(cal.running());
}

TEST(RestCalibration, LimitsAreSettings) {
  RestCalibrationSettings strict;
  strict.samples = 100;
  strict.maxGyrStdDps = 0.1f;  // below the noise: a still board fails
  NoisyImu imu(11);
  std::vector<ImuSample> samples;
  for (int i = 0; i < 100; ++i) samples.push_back(imu.still());
  RestCalibration cal(strict);
  EXPECT_EQ(runCalibration(cal, samples), RestCalibration::RejectedGyrMotion);
  RestCalibrationSettings loose = strict;
  loose.maxGyrStdDps = 0.5f;
  RestCalibration cal2(loose);
  EXPECT_EQ(runCalibration(cal2, samples), RestCalibration::Accepted);
}

// A still board whose gyro reads a steady value beyond the offset range (stuck axis, turntable):
// zero variance, but not a bias. The measured values are kept for the message.
TEST(RestCalibration, GyrMeanBeyondTheOffsetRangeIsRejected) {
  NoisyImu imu(7);
  imu.gyrBias[1] = 120.0f;
  std::vector<ImuSample> samples;
  for (int i = 0; i < 1000; ++i) samples.push_back(imu.still());
  RestCalibration cal;
  EXPECT_EQ(runCalibration(cal, samples), RestCalibration::RejectedGyrBias);
  EXPECT_FALSE(cal.accepted());
  EXPECT_EQ(cal.gyrBiasAxis(), 1);
  EXPECT_NEAR(cal.values().gyrBias[1], 120.0f, 0.1f);
  // The over-temperature offset of the datasheet (30 °/s) is still a bias.
  imu.gyrBias[1] = -30.0f;
  samples.clear();
  for (int i = 0; i < 1000; ++i) samples.push_back(imu.still());
  EXPECT_EQ(runCalibration(cal, samples), RestCalibration::Accepted);
}

// Samples so large (finite, 3e38) that their sums overflow: rejected, never accepted as inf/nan.
TEST(RestCalibration, OverflowingSamplesAreRejected) {
  RestCalibration cal;
  cal.start();
  ImuSample s{};
  for (int i = 0; i < 3; ++i) s.gyr[i] = 3.0e38f;
  s.acc[1] = 9.8f;
  bool done = false;
  for (int i = 0; i < 1000 && !done; ++i) done = cal.add(s);
  ASSERT_TRUE(done);
  EXPECT_FALSE(cal.accepted());
}
