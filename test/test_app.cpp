// VrduinoApp: the sketch's whole behaviour on the host, with fake IMU, clock, serial and EEPROM.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "VrduinoCalibrationStore.h"
#include "VrduinoSerialProtocol.h"
#include "VrduinoSimulatedImu.h"
#include "HostQuaternion.h"
#include "VrduinoApp.h"
#include "app_fakes.h"
#include "support/ScriptedBoard.h"
#include "support/SerialPlotterRule.h"

using protocol::StreamMode;

namespace {

using Rig = ScriptedBoard;  // test/support/ScriptedBoard.h

VrduinoSettings withMode(StreamMode m) {
  VrduinoSettings s;
  s.streamMode = m;
  return s;
}

CalibrationValues storedValues() {
  CalibrationValues v;
  const float gb[3] = {1.25f, -2.5f, 0.5f};
  for (int i = 0; i < 3; ++i) {
    v.gyrBias[i] = gb[i];
    v.gyrVariance[i] = 0.01f;
    v.accBias[i] = i == 1 ? 9.8f : 0.0f;
    v.accVariance[i] = 0.001f;
  }
  return v;
}

void shake(double t, ImuSample& s) {  // hand-held: 5 Hz wobble of 20 deg/s
  s.gyr[0] = static_cast<float>(20.0 * std::sin(2.0 * 3.14159265 * 5.0 * t));
}

std::vector<std::string> dataLines(const std::vector<std::string>& lines) {
  std::vector<std::string> d;
  for (const auto& l : lines)
    if (!startsWith(l, "#")) d.push_back(l);
  return d;
}

}  // namespace

TEST(App, PowerUpWithBlankEepromCalibratesAndStores) {
  Rig rig;
  rig.start();
  std::vector<std::string> lines = rig.serial.takeLines();
  EXPECT_TRUE(containsLine(lines, "send ? for"));
  EXPECT_TRUE(containsLine(lines, "alphaImuFilter 0.900 per 10 ms"));
  EXPECT_TRUE(containsLine(lines, "# no stored calibration: EEPROM blank"));
  EXPECT_TRUE(containsLine(lines, "# calibrating: hold the board still (1000 samples)"));
  EXPECT_TRUE(containsLine(lines, "# IMU: ready"));
  EXPECT_TRUE(rig.app->calibrating());
  lines = rig.runMs(1100);
  EXPECT_FALSE(rig.app->calibrating());
  ASSERT_TRUE(containsLine(lines, "# calibration done: gyro bias 1.50")) << lines.size();
  EXPECT_TRUE(containsLine(lines, "stored in EEPROM"));
  CalibrationValues stored;
  ASSERT_EQ(loadCalibration(rig.eeprom, stored), CalibrationLoad::Loaded);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(stored.gyrBias[i], rig.imu.bias[i], 0.02f);
    EXPECT_EQ(rig.app->tracker().getGyrBias()[i], stored.gyrBias[i]);
    EXPECT_EQ(rig.app->calibration().gyrBias[i], stored.gyrBias[i]);
  }
  EXPECT_NEAR(stored.accBias[1], 9.81f, 0.01f);
  // After the start-up calibration the estimates start from the identity with the right bias:
  // at rest the gyro quaternion stays there.
  rig.runMs(2000);
  EXPECT_GT(rig.app->tracker().getQuaternionGyr().q[0], 0.99999f);
}

// A board whose gyro zero-rate offset is beyond the MPU-9250's ±5 °/s at 25 °C (it may reach
// ±30 °/s over temperature): the start-up calibration accepts it, and the recommended tracker uses
// it as measured. It used to clip it to 5 °/s, so QH turned at the remaining 7 °/s at rest.
TEST(App, TheHeadTrackerUsesAStartUpCalibrationBeyondFiveDegreesPerSecond) {
  Rig rig;
  rig.imu.bias[1] = 12.0f;
  rig.start();
  rig.runMs(1100);
  ASSERT_FALSE(rig.app->calibrating());
  ASSERT_NEAR(rig.app->calibration().gyrBias[1], 12.0f, 0.05f);
  rig.runMs(20000);
  Scalar b[3];
  rig.app->headTracker().gyrBias(b);
  EXPECT_NEAR(b[1], 12.0f, 0.05f);
  EXPECT_TRUE(rig.app->headTracker().gyrAtRest());
  const Quaternion q = rig.app->headOrientation();
  const double turnedDeg = 2.0 * std::acos(std::min(1.0, std::fabs(static_cast<double>(q.q[0])))) * 57.29577951308232;
  EXPECT_LT(turnedDeg, 0.5) << "QH after 20 s at rest";
}

// The start-up calibration, measured at rest, is the head tracker's reference for its next rest
// (HeadTracker::setGyrBiasMeasuredAtRest): a swivel chair turning steadily at 3 °/s right after it
// is no rest, and QH follows the turn. Taken like a stored calibration (not trusted for the rest
// check), the turn became the first rest and was learnt as bias: QH stood still.
TEST(App, ASteadyTurnRightAfterTheStartUpCalibrationIsFollowed) {
  Rig rig;
  rig.imu.motion = [](double t, ImuSample& s) {
    if (t > 1.2 && t < 41.2) s.gyr[1] = 3.0f;
  };
  rig.start();
  rig.runMs(1100);
  ASSERT_FALSE(rig.app->calibrating());
  rig.runMs(45000);
  const Quaternion q = rig.app->headOrientation();
  const double turnedDeg = 2.0 * std::atan2(static_cast<double>(q.q[2]), static_cast<double>(q.q[0])) * 57.29577951308232;
  EXPECT_NEAR(turnedDeg, 120.0, 2.0);
  Scalar b[3];
  rig.app->headTracker().gyrBias(b);
  EXPECT_NEAR(b[1], rig.imu.bias[1], 0.05f);
}

TEST(App, StoredCalibrationIsUsedAndKeptWhenTheStartUpCalibrationSeesMotion) {
  Rig rig;
  ASSERT_TRUE(saveCalibration(rig.eeprom, storedValues()));
  rig.imu.motion = shake;
  rig.start();
  std::vector<std::string> lines = rig.serial.takeLines();
  EXPECT_TRUE(containsLine(lines, "# calibration loaded from EEPROM: gyro bias 1.250 -2.500 0.500 deg/s"));
  EXPECT_EQ(rig.app->tracker().getGyrBias()[0], 1.25f);
  const int writesBefore = rig.eeprom.writes;
  lines = rig.runMs(1100);
  ASSERT_TRUE(containsLine(lines, "# WARNING: board moved during calibration (gyro std "));
  EXPECT_TRUE(containsLine(lines, "limit 1.000); keeping the previous calibration; send b to try again"));
  EXPECT_EQ(rig.app->tracker().getGyrBias()[0], 1.25f);
  EXPECT_EQ(rig.app->calibration().gyrVariance[0], 0.01f);
  EXPECT_EQ(rig.eeprom.writes, writesBefore) << "a rejected calibration must not be stored";
  // INFO shows the values in use.
  lines = rig.runMs(1000);
  EXPECT_TRUE(containsLine(lines, "GYR_BIAS: 1.250 -2.500 0.500"));
  EXPECT_TRUE(containsLine(lines, "GYR_VAR: 0.01000 0.01000 0.01000"));
}

// issue 10: a record with a valid checksum but a gyro bias of 1e30 deg/s was trusted, and when the
// start-up calibration was then rejected (the board moved) it stayed: GYR printed 31..39-digit
// values and QG/QC never left the identity (the trackers refuse such rates). Now it is refused
// with a message naming the value, the board keeps zero bias, and the lines stay sane.
TEST(App, StoredCalibrationWithAbsurdBiasIsRefusedEvenWhenTheStartUpCalibrationFails) {
  for (const float absurd : {1.0e30f, 3.0e38f, -1.0e30f, -400.0f}) {
    Rig rig(withMode(StreamMode::Gyr));
    CalibrationValues bad = storedValues();
    bad.gyrBias[0] = absurd;
    ASSERT_TRUE(saveCalibration(rig.eeprom, bad));  // written with a valid checksum
    rig.imu.motion = shake;
    rig.start();
    std::vector<std::string> lines = rig.serial.takeLines();
    EXPECT_TRUE(containsLine(lines, "# WARNING: stored calibration refused: gyro bias beyond the MPU-9250's "
                                    "zero-rate offset range (x "))
        << absurd;
    EXPECT_TRUE(containsLine(lines, "deg/s, limit +-50)"));
    // An absurd value is shown as a bound, either way (-1e30 would print 32 characters).
    if (absurd > 1.0e6f) {
      EXPECT_TRUE(containsLine(lines, "(x >1000000 deg/s, limit")) << absurd;
    } else if (absurd < -1.0e6f) {
      EXPECT_TRUE(containsLine(lines, "(x <-1000000 deg/s, limit")) << absurd;
    }
    EXPECT_FALSE(containsLine(lines, "calibration loaded from EEPROM"));
    EXPECT_EQ(rig.app->tracker().getGyrBias()[0], 0.0f);
    lines = rig.runMs(1100);
    ASSERT_TRUE(containsLine(lines, "# WARNING: board moved during calibration"));
    EXPECT_EQ(rig.app->calibration().gyrBias[0], 0.0f);
    // GYR lines: raw rate minus zero bias, a few deg/s (shake of 20 deg/s plus the device bias).
    int gyr = 0;
    for (const std::string& l : lines) {
      float x, y, z;
      if (std::sscanf(l.c_str(), "GYR: %f %f %f", &x, &y, &z) == 3) {
        ++gyr;
        EXPECT_LT(std::fabs(x), 30.0f) << l;
        EXPECT_LE(l.size(), 40u) << l;
      }
    }
    EXPECT_GE(gyr, 100);
    // The gyro estimate follows the shake instead of sitting at the identity.
    float smallestW = 1.0f;
    for (int i = 0; i < 100; ++i) {
      rig.runMs(10);
      smallestW = std::fmin(smallestW, rig.app->tracker().getQuaternionGyr().q[0]);
    }
    EXPECT_LT(smallestW, 0.9999f);
  }
}

// A rest calibration that reads a steady 300 deg/s (a stuck axis or a turntable) is not a bias.
TEST(App, CalibrationOfAStuckGyrAxisIsRejectedWithAMessage) {
  Rig rig;
  rig.imu.bias[2] = 300.0f;
  rig.start();
  rig.serial.takeLines();
  const std::vector<std::string> lines = rig.runMs(1100);
  float reads = 0.0f;
  for (const std::string& l : lines) std::sscanf(l.c_str(), "# WARNING: gyro z reads %f", &reads);
  EXPECT_NEAR(reads, 300.0f, 0.05f);
  EXPECT_TRUE(containsLine(lines, "deg/s at rest, beyond the MPU-9250's offset range (limit +-50): a stuck axis or a "
                                  "steady turn; keeping the previous calibration; send b to try again"));
  EXPECT_EQ(rig.app->calibration().gyrBias[2], 0.0f);
  CalibrationValues stored;
  EXPECT_EQ(loadCalibration(rig.eeprom, stored), CalibrationLoad::Blank) << "a rejected calibration must not be stored";
}

TEST(App, CorruptedEepromRecordsAreNotUsed) {
  struct Case {
    const char* name;
    std::function<void(RamStorage&)> damage;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"bad checksum", [](RamStorage& e) { e.bytes[20] ^= 0x10; }, "checksum mismatch"},
      {"wrong version", [](RamStorage& e) { e.bytes[2] = 7; }, "record of another format version"},
      {"blank", [](RamStorage& e) { std::fill(e.bytes.begin(), e.bytes.end(), 0xFF); }, "EEPROM blank"},
      {"zeros", [](RamStorage& e) { std::fill(e.bytes.begin(), e.bytes.end(), 0x00); }, "no calibration record"},
  };
  for (const Case& c : cases) {
    Rig rig;
    ASSERT_TRUE(saveCalibration(rig.eeprom, storedValues()));
    c.damage(rig.eeprom);
    rig.imu.motion = shake;  // and the start-up calibration fails, so nothing replaces the record
    rig.start();
    std::vector<std::string> lines = rig.serial.takeLines();
    EXPECT_TRUE(containsLine(lines, std::string("# no stored calibration: ") + c.message)) << c.name;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(rig.app->tracker().getGyrBias()[i], 0.0f) << c.name;
    rig.runMs(1100);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(rig.app->tracker().getGyrBias()[i], 0.0f) << c.name;
  }
}

TEST(App, ManualBiasWhenMeasureImuBiasIsOff) {
  VrduinoSettings s;
  s.measureImuBias = false;
  s.gyrBiasSet[0] = 1.5f;
  s.gyrBiasSet[1] = -2.25f;
  s.gyrBiasSet[2] = 0.75f;
  Rig rig(s);
  ASSERT_TRUE(saveCalibration(rig.eeprom, storedValues()));
  const int writes = rig.eeprom.writes;
  rig.start();
  std::vector<std::string> lines = rig.serial.takeLines();
  EXPECT_TRUE(containsLine(lines, "# measureImuBias = false: using gyrBiasSet 1.500 -2.250 0.750 deg/s"));
  EXPECT_FALSE(rig.app->calibrating());
  EXPECT_EQ(rig.app->tracker().getGyrBias()[1], -2.25f);
  rig.runMs(1500);
  EXPECT_EQ(rig.eeprom.writes, writes);
  EXPECT_EQ(rig.app->tracker().getGyrBias()[1], -2.25f);
}

TEST(App, EveryCommandByte) {
  Rig rig(withMode(StreamMode::Info));
  rig.start();
  rig.runMs(1200);  // start-up calibration done
  for (int byte = 0; byte < 256; ++byte) {
    const StreamMode before = rig.app->streamMode();
    const bool calibratingBefore = rig.app->calibrating();
    const std::vector<std::string> lines = rig.command(std::string(1, static_cast<char>(byte)));
    if (byte >= '0' && byte <= '7') {
      ASSERT_EQ(lines.size(), 1u);
      EXPECT_EQ(lines[0], std::string("# mode: ") + static_cast<char>(byte) + " " +
                              protocol::streamModeName(static_cast<StreamMode>(byte - '0')));
      EXPECT_EQ(static_cast<int>(rig.app->streamMode()), byte - '0');
      rig.command("0");
    } else if (byte == 'r') {
      EXPECT_EQ(lines, std::vector<std::string>{"# orientation: reset"});
    } else if (byte == 'b') {
      EXPECT_EQ(lines, std::vector<std::string>{"# calibrating: hold the board still (1000 samples)"});
      EXPECT_TRUE(rig.app->calibrating());
      rig.runMs(1100);
      EXPECT_FALSE(rig.app->calibrating());
    } else if (byte == 'm') {
      EXPECT_EQ(lines, std::vector<std::string>{
                           "# magcal: turn the board slowly through all orientations, upside down too, for 20 s"});
      EXPECT_TRUE(rig.app->magCalibrating());
      rig.runMs(2100);  // this fake IMU has no magnetometer: the session gives up after 2 s
      EXPECT_FALSE(rig.app->magCalibrating());
    } else if (byte == '?') {
      EXPECT_GE(lines.size(), 4u);
      for (const auto& l : lines) EXPECT_TRUE(startsWith(l, "# ")) << l;
    } else {
      EXPECT_TRUE(lines.empty()) << "byte " << byte << " printed " << lines[0];
      EXPECT_EQ(rig.app->streamMode(), before) << byte;
      EXPECT_EQ(rig.app->calibrating(), calibratingBefore) << byte;
    }
  }
}

// A flood of input (a paste, a runaway host) cannot starve the IMU: one loop() handles at most 64
// command bytes and still reads the waiting sample; the rest wait for the next loops, in order.
TEST(App, AFloodOfInputIsHandledAFewBytesPerLoop) {
  Rig rig(withMode(StreamMode::Info));
  rig.start();
  rig.runMs(1500);
  rig.serial.send(std::string(1000, '\n') + "3");
  const uint32_t filtered = rig.app->samplesFiltered();
  rig.clock.advanceUs(1000);  // a sample is waiting
  rig.app->loop();
  EXPECT_EQ(rig.app->samplesFiltered(), filtered + 1);
  EXPECT_GE(rig.serial.in.size(), 1001u - 64u);
  EXPECT_EQ(rig.app->streamMode(), StreamMode::Info);
  for (int i = 0; i < 20; ++i) rig.app->loop();
  EXPECT_TRUE(rig.serial.in.empty());
  EXPECT_EQ(rig.app->streamMode(), StreamMode::Gyr);
}

TEST(App, GarbageBytesBetweenSamplesChangeNothing) {
  Rig rig(withMode(StreamMode::Qc));
  rig.start();
  rig.runMs(1500);
  const Quaternion before = rig.app->tracker().getQuaternionComp();
  const uint32_t filtered = rig.app->samplesFiltered();
  std::string garbage = "\r\n\r\nxyzRB89 \t\x01\x7f\xff\xfe";
  for (int i = 0; i < 200; ++i) garbage += static_cast<char>((i * 97 + 13) % 256 == '?' ? 'x' : (i * 97 + 13) % 256);
  for (char& c : garbage)
    if ((c >= '0' && c <= '7') || c == 'r' || c == 'b' || c == 'm' || c == '?') c = 'x';
  rig.serial.send(garbage);
  for (int i = 0; i < 10; ++i) rig.app->loop();  // no time passes: no sample, just the bytes
  EXPECT_TRUE(rig.serial.takeLines().empty());
  EXPECT_TRUE(rig.serial.in.empty());
  EXPECT_EQ(rig.app->streamMode(), StreamMode::Qc);
  EXPECT_EQ(rig.app->samplesFiltered(), filtered);
  EXPECT_EQ(std::memcmp(before.q, rig.app->tracker().getQuaternionComp().q, sizeof before.q), 0);
}

TEST(App, CommandsDuringCalibration) {
  Rig rig(withMode(StreamMode::Info));
  rig.start();
  rig.runMs(1200);
  rig.imu.motion = [](double t, ImuSample& s) { s.gyr[1] = t < 1.7 ? 30.0f : 0.0f; };  // a turn, then rest
  rig.runMs(400);
  rig.command("b");
  rig.runMs(300);
  ASSERT_TRUE(rig.app->calibrating());
  // A mode change applies at once, while the calibration keeps running.
  std::vector<std::string> lines = rig.command("3");
  EXPECT_EQ(lines, std::vector<std::string>{"# mode: 3 GYR"});
  lines = rig.runMs(100);
  EXPECT_GE(countPrefix(lines, "GYR: "), 9);
  EXPECT_TRUE(rig.app->calibrating());
  // 'r' works during a calibration.
  EXPECT_LT(rig.app->tracker().getQuaternionGyr().q[0], 0.9999f);
  EXPECT_EQ(rig.command("r"), std::vector<std::string>{"# orientation: reset"});
  EXPECT_EQ(rig.app->tracker().getQuaternionGyr().q[0], 1.0f);
  EXPECT_TRUE(rig.app->calibrating());
  // 'b' restarts it: the result comes 1000 samples after the second 'b', not the first.
  rig.command("b");
  lines = rig.runMs(800);
  EXPECT_TRUE(rig.app->calibrating()) << "finished before 1000 samples after the restart";
  EXPECT_FALSE(containsLine(lines, "calibration done"));
  lines = rig.runMs(300);
  EXPECT_FALSE(rig.app->calibrating());
  EXPECT_TRUE(containsLine(lines, "# calibration done"));
}

TEST(App, CalibrationRejectedUnderMotionKeepsThePreviousValues) {
  Rig rig(withMode(StreamMode::Qc));
  rig.start();
  rig.runMs(1200);
  const CalibrationValues good = rig.app->calibration();
  const std::vector<uint8_t> eepromBefore = rig.eeprom.bytes;
  rig.imu.motion = shake;
  rig.command("b");
  std::vector<std::string> lines = rig.runMs(1100);
  ASSERT_TRUE(containsLine(lines, "# WARNING: board moved during calibration"));
  EXPECT_EQ(std::memcmp(&good, &rig.app->calibration(), sizeof good), 0);
  EXPECT_EQ(rig.app->tracker().getGyrBias()[2], good.gyrBias[2]);
  EXPECT_EQ(rig.eeprom.bytes, eepromBefore);
  // Data kept flowing during the calibration.
  EXPECT_GE(countPrefix(lines, "QC "), 100);
}

TEST(App, EveryModeLineHasTheDocumentedFormat) {
  const std::string n3 = "-?\\d+\\.\\d{3}", n4 = "-?\\d+\\.\\d{4}", n5 = "-?\\d+\\.\\d{5}", n2 = "-?\\d+\\.\\d{2}";
  const std::string v3 = " " + n3 + " " + n3 + " " + n3;
  struct M {
    StreamMode mode;
    std::vector<std::string> patterns;  // the lines of one output, in order
  };
  const std::vector<M> modes = {
      {StreamMode::Info,
       {"nReads/sec: \\d+", "GYR_BIAS:" + v3, "GYR_VAR: " + n5 + " " + n5 + " " + n5, "ACC_BIAS:" + v3,
        "ACC_VAR: " + n5 + " " + n5 + " " + n5, "MAG: none"}},  // the fake IMU has no magnetometer
      {StreamMode::Flat, {"FLAT gyr:" + n3 + " acc:" + n3 + " comp:" + n3}},
      {StreamMode::ThreeD, {"QG" + v3 + " " + n3, "EA" + v3, "QC" + v3 + " " + n3, "QH" + v3 + " " + n3}},
      {StreamMode::Gyr, {"GYR:" + v3}},
      {StreamMode::Acc, {"ACC:" + v3}},
      {StreamMode::Qc, {"QC" + v3 + " " + n3}},
      {StreamMode::Raw, {"RAW \\d+ " + n3 + " " + n3 + " " + n3 + " " + n4 + " " + n4 + " " + n4}},
      {StreamMode::Head, {"HEAD \\d+( " + n4 + "){8}( " + n2 + "){3}"}},
  };
  for (const M& m : modes) {
    Rig rig(withMode(m.mode));
    rig.imu.motion = [](double t, ImuSample& s) {
      if (t > 1.5) s.gyr[2] = -45.0f;  // turning after the calibration
    };
    rig.start();
    rig.runMs(1200);
    const std::vector<std::string> lines = dataLines(rig.runMs(2000));
    ASSERT_GE(lines.size(), m.patterns.size()) << protocol::streamModeName(m.mode);
    for (size_t i = 0; i < lines.size(); ++i) {
      const std::string& pattern = m.patterns[i % m.patterns.size()];
      EXPECT_TRUE(std::regex_match(lines[i], std::regex(pattern)))
          << protocol::streamModeName(m.mode) << ": '" << lines[i] << "' !~ " << pattern;
    }
  }
}

// The USB serial of the Teensy 3.x holds a partly filled packet up to 5 ms unless flushed: every
// loop() that writes ends with exactly one flush, after its last byte (so THREED's four lines of a
// sample go out together, not as four packets, and nothing waits for the flush timer).
TEST(App, EachLineGroupIsFlushedOnceAtItsEnd) {
  for (StreamMode mode : {StreamMode::Info, StreamMode::ThreeD, StreamMode::Raw, StreamMode::Head}) {
    Rig rig(withMode(mode));
    rig.start();
    EXPECT_EQ(rig.serial.writtenAtFlush, rig.serial.written) << "setup() output flushed";
    int loopsWriting = 0;
    for (int i = 0; i < 2 * 2500; ++i) {
      const size_t writtenBefore = rig.serial.written;
      const int flushesBefore = rig.serial.flushes;
      rig.clock.advanceUs(500);
      if (i == 1000) rig.serial.send("?");  // a reply to a command is a line group too
      rig.app->loop();
      if (rig.serial.written == writtenBefore) {
        EXPECT_EQ(rig.serial.flushes, flushesBefore) << "no flush without output";
        continue;
      }
      ++loopsWriting;
      ASSERT_EQ(rig.serial.flushes, flushesBefore + 1) << protocol::streamModeName(mode) << " loop " << i;
      ASSERT_EQ(rig.serial.writtenAtFlush, rig.serial.written) << "the flush comes after the group's last byte";
    }
    const std::vector<std::string> lines = rig.serial.takeLines();
    EXPECT_GT(loopsWriting, mode == StreamMode::Info ? 2 : 100) << protocol::streamModeName(mode);
    if (mode == StreamMode::ThreeD) {
      EXPECT_GE(dataLines(lines).size(), 4u * static_cast<size_t>(loopsWriting - 30)) << "four lines per flush";
    }
  }
}

TEST(App, LinesCarryTheLatestSample) {
  Rig rig(withMode(StreamMode::Raw));
  rig.imu.motion = [](double t, ImuSample& s) { s.gyr[0] = t > 1.2 ? static_cast<float>(10.0 * t) : 0.0f; };
  rig.start();
  rig.runMs(1500);
  ASSERT_NEAR(rig.app->tracker().getGyrBias()[1], -2.25f, 0.05f);
  // RAW: time of the sample, gyro BEFORE bias removal, accelerometer, for every sample.
  rig.clock.advanceUs(1000);
  rig.app->loop();
  std::vector<std::string> lines = rig.serial.takeLines();
  ASSERT_EQ(lines.size(), 1u);
  char expected[protocol::kMaxLineChars];
  protocol::formatRaw(expected, sizeof expected, rig.app->tracker().getPreviousTimeImu(), rig.imu.last.gyr,
                      rig.imu.last.acc);
  EXPECT_EQ(lines[0] + "\n", expected);
  EXPECT_EQ(rig.app->tracker().getPreviousTimeImu(), rig.clock.nowUs());
  // GYR: bias removed.
  rig.command("3");
  rig.runMs(20);
  rig.clock.advanceUs(10000);
  rig.app->loop();
  lines = rig.serial.takeLines();
  ASSERT_EQ(lines.size(), 1u);
  protocol::formatGyr(expected, sizeof expected, rig.app->tracker().getGyr());
  EXPECT_EQ(lines[0] + "\n", expected);
  EXPECT_NEAR(rig.app->tracker().getGyr()[1], 0.0f, 0.3f);
  // HEAD: sample time, both quaternions, rate.
  rig.command("7");
  rig.runMs(20);
  rig.clock.advanceUs(10000);
  rig.app->loop();
  lines = rig.serial.takeLines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(startsWith(lines[0], "HEAD " + std::to_string(rig.clock.nowUs()) + " ")) << lines[0];
  // Its rate is the sample's, with the gyro bias removed: the turn about x (more than 15 deg/s by
  // now), nothing about y and z.
  std::vector<double> fields;
  for (size_t at = 0; (at = lines[0].find(' ', at)) != std::string::npos; ++at) fields.push_back(std::atof(lines[0].c_str() + at + 1));
  ASSERT_EQ(fields.size(), 12u) << lines[0];
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(fields[9 + i], rig.imu.last.gyr[i] - rig.imu.bias[i], 0.1) << "axis " << i << ": " << lines[0];
  EXPECT_GT(fields[9], 15.0) << lines[0];
}

TEST(App, OutputRateIsDecoupledFromTheSampleRate) {
  struct Case {
    StreamMode mode;
    uint32_t rateHz;
    uint32_t imuPeriodUs;
    const char* prefix;
    int perSecond;
  };
  const Case cases[] = {
      {StreamMode::Qc, 100, 1000, "QC ", 100},   {StreamMode::Qc, 50, 1000, "QC ", 50},
      {StreamMode::Flat, 100, 1000, "FLAT ", 100}, {StreamMode::ThreeD, 100, 1000, "QH ", 100},
      {StreamMode::Head, 250, 1000, "HEAD ", 250}, {StreamMode::Raw, 100, 1000, "RAW ", 1000},
      {StreamMode::Qc, 0, 1000, "QC ", 1000},    {StreamMode::Qc, 100, 2000, "QC ", 100},
      {StreamMode::Info, 100, 1000, "nReads/sec: 1000", 1}, {StreamMode::Info, 100, 2000, "nReads/sec: 500", 1},
      // A period (3333 us) that is not a whole number of samples: the schedule keeps its phase
      // (due times 3333 us apart, each line at the first sample after), 300 lines/s as asked,
      // not one line per 4 samples (250/s) as a schedule restarted at each line would give.
      {StreamMode::Qc, 300, 1000, "QC ", 300},
  };
  for (const Case& c : cases) {
    VrduinoSettings s = withMode(c.mode);
    s.streamRateHz = c.rateHz;
    Rig rig(s, 5000, c.imuPeriodUs);
    rig.start();
    rig.runMs(2500);
    const std::vector<std::string> lines = rig.runMs(10000);
    const int n = countPrefix(lines, c.prefix);
    EXPECT_NEAR(n, 10 * c.perSecond, 1) << c.prefix << " at " << c.rateHz << " Hz";
  }
  // The filters ran on every sample all the while.
  Rig rig(withMode(StreamMode::Qc));
  rig.start();
  rig.runMs(3000);
  EXPECT_NEAR(static_cast<double>(rig.app->samplesFiltered()), 3000.0, 2.0);
  EXPECT_EQ(rig.app->readsPerSecond(), 1000u);
}

// A mode command applies at once: the new mode's first line goes out with the first sample after
// the command, not when the old mode's schedule would have sent its next line (up to a period,
// 10 ms here, later); from there the new mode keeps its own rate.
TEST(App, ANewModesFirstLineGoesOutWithTheNextSample) {
  Rig rig(withMode(StreamMode::Flat));  // 100 lines/s, a sample every 1000 us
  rig.start();
  rig.runMs(1500);
  // One loop (500 us) at a time until a FLAT line has just gone out: the next is 10 samples away.
  std::vector<std::string> lines;
  for (int i = 0; i < 40 && countPrefix(lines, "FLAT ") == 0; ++i) {
    rig.clock.advanceUs(500);
    rig.app->loop();
    lines = rig.serial.takeLines();
  }
  ASSERT_EQ(countPrefix(lines, "FLAT "), 1);
  EXPECT_EQ(rig.command("3"), std::vector<std::string>{"# mode: 3 GYR"});  // no sample in that loop
  const uint32_t before = rig.app->samplesFiltered();
  lines.clear();
  while (rig.app->samplesFiltered() == before) {
    rig.clock.advanceUs(500);
    rig.app->loop();
    const std::vector<std::string> more = rig.serial.takeLines();
    lines.insert(lines.end(), more.begin(), more.end());
  }
  EXPECT_EQ(rig.app->samplesFiltered(), before + 1);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(startsWith(lines[0], "GYR: ")) << lines[0];
  EXPECT_EQ(countPrefix(lines, "FLAT "), 0);
  // Then 100 GYR lines a second, counted from that first one.
  lines = rig.runMs(1000);
  EXPECT_NEAR(countPrefix(lines, "GYR: "), 100, 1);
}

// A gap in the samples that ends exactly on the due time of the line after next (here 20 ms
// after a line at 100 lines/s): the line goes out then, and the next one a period later, not with
// the sample right after it.
TEST(App, AfterAGapOfExactlyTwoPeriodsTheNextLineIsAPeriodLater) {
  Rig rig(withMode(StreamMode::Head));  // 100 lines/s, a sample every 1000 us
  rig.start();
  rig.runMs(1500);
  auto loopOnce = [&rig]() {  // one loop of 500 us
    rig.clock.advanceUs(500);
    rig.app->loop();
    return rig.serial.takeLines();
  };
  std::vector<std::string> lines;
  for (int i = 0; i < 40 && countPrefix(lines, "HEAD ") == 0; ++i) lines = loopOnce();
  ASSERT_EQ(countPrefix(lines, "HEAD "), 1);
  rig.imu.silent = true;
  for (int i = 0; i < 39; ++i) loopOnce();  // 19.5 ms without a sample
  rig.imu.silent = false;
  ASSERT_EQ(countPrefix(loopOnce(), "HEAD "), 1);  // the sample 20 ms after that line
  int soon = 0;
  for (int i = 0; i < 18; ++i) soon += countPrefix(loopOnce(), "HEAD ");  // the 9 ms after it
  EXPECT_EQ(soon, 0);
  int then = 0;
  for (int i = 0; i < 4; ++i) then += countPrefix(loopOnce(), "HEAD ");
  EXPECT_EQ(then, 1);
}

TEST(App, MissingImuGivesErrorsOncePerSecondAndNoData) {
  Rig rig(withMode(StreamMode::Qc));
  rig.imu.present = false;
  rig.start();
  std::vector<std::string> lines = rig.serial.takeLines();
  EXPECT_TRUE(containsLine(lines, "# ERROR: fake IMU not found; retrying every 1000 ms"));
  lines = rig.runMs(5000);
  EXPECT_TRUE(dataLines(lines).empty()) << "made-up data from a missing IMU: " << dataLines(lines)[0];
  EXPECT_EQ(countPrefix(lines, "# ERROR: fake IMU not found"), 5);
  EXPECT_FALSE(rig.app->imuReady());
  EXPECT_TRUE(rig.app->calibrating()) << "the calibration waits for the IMU";
  // Commands still work.
  const std::string help = protocol::kHelpText;
  EXPECT_EQ(rig.command("?").size(), static_cast<size_t>(std::count(help.begin(), help.end(), '\n')));
  // The IMU appears: it is found on the next retry and everything starts.
  rig.imu.present = true;
  lines = rig.runMs(1000);
  EXPECT_TRUE(containsLine(lines, "# IMU: ready"));
  lines = rig.runMs(1500);
  EXPECT_TRUE(containsLine(lines, "# calibration done"));
  EXPECT_GE(countPrefix(lines, "QC "), 140);
}

TEST(App, ImuGoingSilentMidRunIsReportedAndRecovers) {
  Rig rig(withMode(StreamMode::Qc));
  rig.start();
  rig.runMs(2000);
  rig.imu.silent = true;
  std::vector<std::string> lines = rig.runMs(240);
  EXPECT_FALSE(containsLine(lines, "# ERROR"));
  lines = rig.runMs(20);
  EXPECT_TRUE(containsLine(lines, "# ERROR: IMU silent: no sample for 250 ms; retrying every 1000 ms"));
  lines = rig.runMs(3000);
  EXPECT_TRUE(dataLines(lines).empty());
  EXPECT_GE(countPrefix(lines, "# ERROR: IMU silent"), 2);
  rig.imu.silent = false;
  lines = rig.runMs(1300);
  EXPECT_TRUE(containsLine(lines, "# IMU: ready"));
  EXPECT_GE(countPrefix(lines, "QC "), 20);
  EXPECT_LE(rig.app->tracker().getDeltaT(), 0.0011f);
}

// A calibration under way when the IMU goes silent starts again when it is back: the samples from
// before the gap do not count (the board may have been moved meanwhile), so it takes its 1000
// samples after the "# IMU: ready", not what was left of them.
TEST(App, ACalibrationInterruptedByTheImuStartsAgainWhenItIsBack) {
  Rig rig(withMode(StreamMode::Info));
  rig.start();
  rig.runMs(500);  // half of the start-up calibration
  ASSERT_TRUE(rig.app->calibrating());
  rig.imu.silent = true;
  std::vector<std::string> lines = rig.runMs(300);
  ASSERT_TRUE(containsLine(lines, "# ERROR: IMU silent"));
  rig.imu.silent = false;
  lines.clear();
  for (int i = 0; i < 30 && !containsLine(lines, "# IMU: ready"); ++i) lines = rig.runMs(100);
  ASSERT_TRUE(containsLine(lines, "# IMU: ready"));
  EXPECT_FALSE(containsLine(lines, "# calibration done"));
  lines = rig.runMs(850);
  EXPECT_TRUE(rig.app->calibrating());
  EXPECT_FALSE(containsLine(lines, "# calibration done"));
  lines = rig.runMs(300);
  EXPECT_FALSE(rig.app->calibrating());
  EXPECT_TRUE(containsLine(lines, "# calibration done: gyro bias"));
}

// Only the start-up calibration restarts the estimates (from the identity, with the right bias):
// a 'b' later in the session gives a new bias and leaves the orientation where it is.
TEST(App, ALaterCalibrationKeepsTheOrientation) {
  Rig rig(withMode(StreamMode::Info));
  rig.imu.motion = [](double t, ImuSample& s) {  // a 90 deg turn about y from 2 s to 3 s
    if (t >= 2.0 && t < 3.0) s.gyr[1] = 90.0f;
  };
  rig.start();
  std::vector<std::string> lines = rig.runMs(1100);
  ASSERT_TRUE(containsLine(lines, "# calibration done"));
  rig.runMs(2500);  // turned, then still
  const float w = rig.app->headOrientation().q[0];
  ASSERT_NEAR(w, std::cos(0.25 * 3.14159265), 0.01);
  rig.command("b");
  lines = rig.runMs(1100);
  ASSERT_TRUE(containsLine(lines, "# calibration done"));
  EXPECT_NEAR(rig.app->headOrientation().q[0], w, 0.001);
  EXPECT_NEAR(rig.app->tracker().getQuaternionGyr().q[0], w, 0.01);
}

TEST(App, SampleClockWrapOverA72MinuteRun) {
  // 73 minutes at 1 kHz from micros() = 0: the 32-bit sample clock wraps at 71.58 min.
  VrduinoSettings s = withMode(StreamMode::Info);
  Rig rig(s, 0);
  rig.imu.noiseAmp = 0.0f;
  rig.start();
  rig.serial.takeLines();
  const uint64_t totalMs = 73ull * 60ull * 1000ull;
  bool wrapped = false;
  uint32_t previousT = 0;
  int badDeltaT = 0, infoSets = 0, badRates = 0;
  for (uint64_t ms = 0; ms < totalMs; ++ms) {
    rig.clock.advanceUs(1000);
    rig.app->loop();
    const uint32_t t = rig.app->tracker().getPreviousTimeImu();
    if (t < previousT) wrapped = true;
    previousT = t;
    if (ms > 0 && std::fabs(rig.app->tracker().getDeltaT() - 0.001f) > 1e-6f) ++badDeltaT;
    if (ms % 1000 == 999) {
      for (const std::string& l : rig.serial.takeLines()) {
        if (!startsWith(l, "nReads/sec: ")) continue;
        ++infoSets;
        if (l != "nReads/sec: 1000") ++badRates;
      }
    }
  }
  EXPECT_TRUE(wrapped);
  EXPECT_EQ(badDeltaT, 0);
  EXPECT_EQ(badRates, 0);
  EXPECT_NEAR(infoSets, 73 * 60, 2);
  EXPECT_EQ(rig.app->samplesFiltered(), totalMs);
  EXPECT_TRUE(rig.app->imuReady()) << "the wrap must not look like a silent IMU";
  // At rest all the while: the course filter is still level.
  EXPECT_GT(std::fabs(rig.app->tracker().getQuaternionComp().q[0]), 0.999f);
}

TEST(App, SelfTestsPrintTotalPasses) {
  struct Runner : SelfTestRunner {
    void run(ByteStream& out, uint32_t& passed, uint32_t& total) override {
      out.write("# test A ok\n", 12);
      passed = 5;
      total = 7;
    }
  } runner;
  VrduinoSettings s;
  s.test = true;
  Rig rig(s);
  rig.start(&runner);
  std::vector<std::string> lines = rig.serial.takeLines();
  EXPECT_TRUE(containsLine(lines, "# test A ok"));
  EXPECT_TRUE(containsLine(lines, "total passes: 5/7"));
  EXPECT_EQ(rig.app->selfTestPasses(), 5u);
  // By default the built-in quaternion and math cases run, each reported on a "# " line.
  Rig builtin(s);
  builtin.start();
  lines = builtin.serial.takeLines();
  const uint32_t total = builtin.app->selfTestTotal();
  EXPECT_GE(total, 10u);
  EXPECT_EQ(builtin.app->selfTestPasses(), total) << "an on-board self-test fails on the host";
  EXPECT_TRUE(containsLine(lines, "total passes: " + std::to_string(total) + "/" + std::to_string(total)));
  EXPECT_EQ(countPrefix(lines, "# self-test: PASS ") + countPrefix(lines, "# self-test: FAIL "), static_cast<int>(total));
  // Without test = true nothing runs.
  Rig off;
  off.start(&runner);
  EXPECT_FALSE(containsLine(off.serial.takeLines(), "total passes"));
}

TEST(App, QhIsTheRecommendedTrackerNotTheCourseFilter) {
  Rig rig(withMode(StreamMode::ThreeD));
  rig.imu.motion = [](double t, ImuSample& s) {
    // A 90 degree nod about x after the calibration, gravity turning with the board.
    const double theta = t < 1.5 ? 0.0 : t < 2.5 ? (t - 1.5) * 3.14159265 / 2.0 : 3.14159265 / 2.0;
    if (t >= 1.5 && t < 2.5) s.gyr[0] = 90.0f;
    s.acc[1] = static_cast<float>(9.81 * std::cos(theta));
    s.acc[2] = static_cast<float>(-9.81 * std::sin(theta));
  };
  rig.start();
  rig.runMs(4000);
  const Quaternion& qh = rig.app->headOrientation();
  const Quaternion& qc = rig.app->tracker().getQuaternionComp();
  EXPECT_NE(&qh, &qc);
  EXPECT_NEAR(std::fabs(qh.q[0]), std::cos(3.14159265f / 4.0f), 0.05f);
  EXPECT_NEAR(std::fabs(qh.q[1]), std::sin(3.14159265f / 4.0f), 0.05f);
}

namespace {
// Tilt of the head tracker's estimate, degrees (the board lies level: the tilt is the error).
double headTiltDeg(const VrduinoApp& app) {
  const Quaternion q = app.headOrientation();
  return hostmath::tiltDeg(hostmath::Quatd{q.q[0], q.q[1], q.q[2], q.q[3]});
}
}  // namespace

TEST(App, ClippedAccelerometerReadingsDoNotTiltTheHeadTracker) {
  // A knock of 9 g along x for 50 ms on a board at rest. A ±8 g accelerometer clips it to
  // 78.45 m/s², which is not far enough from gravity for the magnitude test (100 m/s²): only the
  // saturation limit, taken from the device's range, keeps these readings out of the tilt.
  const float rangeMps2 = 8.0f * 9.80665f;
  double tiltDeg[2];
  for (int ranged = 0; ranged < 2; ++ranged) {
    Rig rig;
    // Clipped either way: by the device that reports its range, or in the motion, by a device that
    // does not say what its range is.
    rig.imu.accRange = ranged ? rangeMps2 : 0.0f;
    rig.imu.motion = [&](double t, ImuSample& s) {
      if (t >= 3.0 && t < 3.05) s.acc[0] = ranged ? 9.0f * 9.80665f : rangeMps2;
    };
    rig.start();
    if (ranged) EXPECT_NEAR(rig.app->headTracker().settings().accSaturationMps2, 0.995f * 8.0f * 9.80665f, 1e-3f);
    else EXPECT_EQ(rig.app->headTracker().settings().accSaturationMps2, HeadTrackerSettings().accSaturationMps2);
    rig.runMs(2900);
    const double before = headTiltDeg(*rig.app);
    EXPECT_LT(before, 0.2);
    rig.runMs(400);
    tiltDeg[ranged] = headTiltDeg(*rig.app);
  }
  EXPECT_GT(tiltDeg[0], 1.0) << "the clipped knock pulls the tilt when the range is unknown";
  EXPECT_LT(tiltDeg[1], 0.2) << "the device's range keeps the clipped knock out";
}

TEST(App, SimulatedImuReplaysTheBuiltInRecordingAtFullRate) {
  // simulateImu = true in the sketch: the built-in recording through ImuSourceDevice.
  SimClock clock(1000);
  SimulatedImu sim(clock);
  ImuSourceDevice device = simulatedImuDevice(sim);  // as the sketch builds it
  FakeSerial serial;
  RamStorage eeprom;
  VrduinoSettings s = withMode(StreamMode::Qc);
  s.simulateImu = true;
  VrduinoApp app(device, clock, serial, eeprom, s);
  app.setup();
  std::vector<std::string> lines = serial.takeLines();
  EXPECT_TRUE(containsLine(lines, "simulated IMU (built-in recording)"));
  for (int i = 0; i < 2 * 6000; ++i) {
    clock.advanceUs(500);
    app.loop();
  }
  lines = serial.takeLines();
  EXPECT_TRUE(containsLine(lines, "# calibration done")) << "the recording starts at rest";
  EXPECT_NEAR(countPrefix(lines, "QC "), 600, 2);
  EXPECT_EQ(app.readsPerSecond(), 1000u);
  // The recording moves: the estimates are not stuck at the identity.
  EXPECT_LT(std::fabs(app.headOrientation().q[0]), 0.9999f);
  // The recording's ranges (±8 g, ±2000 °/s at 16.4 LSB per °/s) set the tracker's saturation limits.
  EXPECT_NEAR(app.headTracker().settings().accSaturationMps2, 0.995f * 8.0f * 9.80665f, 1e-3f);
  EXPECT_NEAR(app.headTracker().settings().gyrSaturationDps, 0.995f * 32768.0f / 16.4f, 1e-2f);
}

// Every line the sketch prints while in FLAT mode, whatever happens (start-up with and without a
// stored calibration, self-tests, every command, garbage, rejected and unstorable calibrations, a
// missing and a silent IMU), leaves the Arduino IDE 2 Serial Plotter with exactly the series gyr,
// acc, comp: "#" lines add none. (The real plotter parser is run in web/test/serialplotter-legend.test.js.)
TEST(App, FlatModeLinesGiveTheSerialPlotterThreeSeries) {
  std::vector<std::string> all;
  auto keep = [&all](const std::vector<std::string>& lines) { all.insert(all.end(), lines.begin(), lines.end()); };
  auto session = [&](Rig& rig, SelfTestRunner* runner) {
    rig.start(runner);
    keep(rig.serial.takeLines());
    keep(rig.runMs(1300));
    for (const char* c : {"1", "r", "b", "?", "\r\nxyz\x01\xff 9:9 q:1\n"}) {
      keep(rig.command(c));
      keep(rig.runMs(50));
    }
    keep(rig.runMs(1200));
  };
  VrduinoSettings flat = withMode(StreamMode::Flat);
  flat.test = true;
  {
    Rig rig(flat);  // blank EEPROM, built-in self-tests; a calibration under motion (rejected)
    rig.imu.motion = [](double t, ImuSample& s) {
      if (t > 1.5) shake(t, s);
    };
    session(rig, nullptr);
  }
  {
    Rig rig(flat);  // a stored calibration; the accelerometer dead (gravity rejected)
    ASSERT_TRUE(saveCalibration(rig.eeprom, storedValues()));
    rig.imu.motion = [](double, ImuSample& s) { s.acc[1] = 0.0f; };
    session(rig, nullptr);
  }
  {
    Rig rig(flat);  // an EEPROM too small to store the calibration, and a corrupted one
    rig.eeprom = RamStorage(16);
    session(rig, nullptr);
    Rig damaged(flat);
    ASSERT_TRUE(saveCalibration(damaged.eeprom, storedValues()));
    damaged.eeprom.bytes[20] ^= 0x10;
    session(damaged, nullptr);
  }
  {
    VrduinoSettings manual = flat;
    manual.measureImuBias = false;
    Rig rig(manual);
    session(rig, nullptr);
  }
  {
    Rig rig(flat);  // missing, then found; then silent, then back
    rig.imu.present = false;
    session(rig, nullptr);
    rig.imu.present = true;
    keep(rig.runMs(2500));
    rig.imu.silent = true;
    keep(rig.runMs(2500));
    rig.imu.silent = false;
    keep(rig.runMs(1500));
  }
  int messages = 0, data = 0;
  for (const std::string& line : all) {
    const std::vector<std::string> series = serialPlotterSeries(line);
    if (startsWith(line, "#") || startsWith(line, "total passes")) {
      ++messages;
      EXPECT_TRUE(series.empty()) << "'" << line << "' adds the series '" << series[0] << "'";
    } else {
      ++data;
      EXPECT_EQ(series, (std::vector<std::string>{"gyr", "acc", "comp"})) << line;
    }
  }
  // Every kind of message was seen (so the check above covered them).
  for (const char* m : {"# VRduino toolkit", "# settings: stream mode 1 FLAT", "# self-test: PASS ", "# mode: 1 FLAT",
                        "# orientation: reset", "# commands: ", "#   r: ", "# calibrating: ", "# calibration done: ",
                        "# calibration loaded from EEPROM: ", "# no stored calibration: EEPROM blank",
                        "# no stored calibration: checksum mismatch", "# no stored calibration: storage too small",
                        "# WARNING: board moved during calibration", "# WARNING: accelerometer reads ",
                        "could not be stored in EEPROM", "# measureImuBias = false: ", "# ERROR: fake IMU not found",
                        "# ERROR: IMU silent", "# IMU: ready", "total passes: "})
    EXPECT_TRUE(containsLine(all, m)) << m;
  EXPECT_GT(messages, 50);
  EXPECT_GT(data, 500);
  // The rule itself: the old message forms did add series.
  EXPECT_EQ(serialPlotterSeries("# mode 1 FLAT"), (std::vector<std::string>{"value 1", "value 2", "value 3", "value 4"}));
  EXPECT_EQ(serialPlotterSeries("#   r reset").size(), 3u);
  EXPECT_EQ(serialPlotterSeries("# t: 12:30"), std::vector<std::string>{"12"});
}

// The sketch's alphaImuFilter is per 10 ms (the course's loop): at the board's 1 kHz each sample is
// filtered with 0.9^0.1. (The time constants themselves: TrackerAlpha.* in test_orientation_tracker.cpp.)
TEST(App, AlphaImuFilterIsPer10Ms) {
  Rig rig;
  rig.start();
  rig.runMs(1500);
  EXPECT_EQ(rig.app->tracker().getAlpha(), 0.9f);
  EXPECT_EQ(rig.app->tracker().getAlphaIntervalUs(), 10000u);
  EXPECT_NEAR(rig.app->tracker().getAlphaPerSample(), std::pow(0.9f, 0.1f), 1e-6f);
}
