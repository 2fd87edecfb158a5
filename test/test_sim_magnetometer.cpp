// The simulated magnetic field (MagneticEnvironment, MagnetometerModel), the register-level
// simulated AK8963 (SimulatedAk8963 inside SimulatedMpu9250) and the sources that feed it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "MagneticEnvironment.h"
#include "MagnetometerModel.h"
#include "ModelSampleSource.h"
#include "Recording.h"
#include "RecordingFile.h"
#include "RecordingSampleSource.h"
#include "SimClock.h"
#include "HostQuaternion.h"
#include "SimulatedMpu9250.h"
#include "SyntheticMotion.h"
#include "VrduinoAk8963.h"
#include "VrduinoMpu9250.h"

namespace {

double norm3(const double v[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

const double kOrigin[3] = {0, 0, 0};

MotionState stateWith(double t, const double q[4]) {
  MotionState s;
  s.timeS = t;
  s.q = hostmath::fromArray(q);
  return s;
}

}  // namespace

TEST(MagneticEnvironment, EarthFieldHasTheNormAndDipPointingNorthAndDown) {
  MagneticEnvironment env;
  double b[3];
  env.fieldAt(0.0, kOrigin, b);
  EXPECT_NEAR(norm3(b), 50.0, 1e-12);
  EXPECT_NEAR(MagneticEnvironment::dipDeg(b), 60.0, 1e-9);
  EXPECT_NEAR(b[0], 0.0, 1e-12);
  EXPECT_LT(b[1], 0.0);  // down in the y-up world
  EXPECT_LT(b[2], 0.0);  // magnetic north along −z
  MagneticEnvironmentSettings south;
  south.fieldUt = 30.0;
  south.dipDeg = -40.0;
  MagneticEnvironment other(south);
  other.fieldAt(0.0, kOrigin, b);
  EXPECT_NEAR(norm3(b), 30.0, 1e-12);
  EXPECT_NEAR(MagneticEnvironment::dipDeg(b), -40.0, 1e-9);
}

TEST(MagnetometerModel, TheSensorSeesTheWorldFieldTurnedByTheInverseOrientation) {
  MagnetometerModel model(MagnetometerModelSettings::ideal());
  double world[3];
  model.environment().earthField(world);
  const double identity[4] = {1, 0, 0, 0};
  double m[3];
  model.measure(stateWith(0, identity), m);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(m[i], world[i], 1e-12);
  // Turned 90° left about up (y): q·v·q⁻¹ brings the reading back to the world field.
  double q[4];
  hostmath::toArray(hostmath::fromAngleAxis(90.0 * hostmath::kRadPerDeg, 0, 1, 0), q);
  model.measure(stateWith(0, q), m);
  double back[3];
  hostmath::rotate(hostmath::fromArray(q), m, back);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], world[i], 1e-9);
  EXPECT_NEAR(m[0], -world[2], 1e-9);  // turned left: north (world −z) is along the board's +x
  EXPECT_NEAR(m[1], world[1], 1e-9);  // the vertical part stays
  EXPECT_NEAR(m[2], 0.0, 1e-9);
}

TEST(MagnetometerModel, HardAndSoftIronMakeTheNormDependOnOrientationNoiseIsSeeded) {
  const SyntheticMotion motion;
  MagnetometerModel ideal(MagnetometerModelSettings::ideal());
  MagnetometerModel board{MagnetometerModelSettings()};
  double minIdeal = 1e9, maxIdeal = 0, minBoard = 1e9, maxBoard = 0;
  for (double t = 0; t < 60.0; t += 0.01) {
    const MotionState s = motion.at(t);
    double a[3], b[3];
    ideal.measure(s, a);
    board.measure(s, b);
    minIdeal = std::min(minIdeal, norm3(a));
    maxIdeal = std::max(maxIdeal, norm3(a));
    minBoard = std::min(minBoard, norm3(b));
    maxBoard = std::max(maxBoard, norm3(b));
  }
  EXPECT_NEAR(minIdeal, 50.0, 1e-6);
  EXPECT_NEAR(maxIdeal, 50.0, 1e-6);
  EXPECT_GT(maxBoard - minBoard, 10.0) << "an uncalibrated field changes with the orientation";
  // Noise: reproducible, about noiseUt per axis.
  MagnetometerModel a{MagnetometerModelSettings()}, b{MagnetometerModelSettings()};
  const double identity[4] = {1, 0, 0, 0};
  double sum2 = 0, first[3], second[3], mean[3] = {0, 0, 0};
  std::vector<double> xs;
  for (int i = 0; i < 2000; ++i) {
    a.measure(stateWith(0, identity), first);
    b.measure(stateWith(0, identity), second);
    EXPECT_EQ(first[0], second[0]);
    xs.push_back(first[0]);
    mean[0] += first[0] / 2000.0;
  }
  for (double x : xs) sum2 += (x - mean[0]) * (x - mean[0]);
  EXPECT_NEAR(std::sqrt(sum2 / 1999.0), 0.3, 0.03);
}

TEST(MagneticEnvironment, AMagnetApproachingGivesADipoleFieldGrowingAsItNears) {
  MagneticEnvironmentSettings s;
  MagnetApproach m;  // from 1 m at 20 s to 10 cm at 24 s, held to 30 s, gone at 34 s; 0.1 A·m²
  m.directionWorld[0] = 1;
  m.momentDirWorld[0] = 1;  // on its axis
  m.momentDirWorld[2] = 0;
  s.magnets.push_back(m);
  MagneticEnvironment env(s);
  double earth[3];
  env.earthField(earth);
  auto disturbance = [&](double t) {
    double b[3];
    env.fieldAt(t, kOrigin, b);
    const double d[3] = {b[0] - earth[0], b[1] - earth[1], b[2] - earth[2]};
    return norm3(d);
  };
  // On the axis at 10 cm: μ0/4π · 2m / r³ = 1e-7 · 0.2 / 1e-3 T = 20 µT.
  EXPECT_NEAR(disturbance(27.0), 20.0, 1e-9);
  EXPECT_LT(disturbance(10.0), 0.03);  // at 1 m: 0.02 µT
  double previous = disturbance(20.0);
  for (double t = 20.2; t <= 24.0; t += 0.2) {
    const double now = disturbance(t);
    EXPECT_GT(now, previous) << t;
    previous = now;
  }
  EXPECT_NEAR(MagneticEnvironment::magnetDistanceM(m, 22.0), 0.55, 1e-9);  // half way
  EXPECT_LT(disturbance(40.0), 0.03);  // taken away again
}

TEST(MagneticEnvironment, ASteelDeskChangesNormAndDipSlowly) {
  MagneticEnvironmentSettings s;
  SteelDesk d;  // from 20 s over 20 s
  s.desks.push_back(d);
  MagneticEnvironment env(s);
  double b0[3], bEnd[3], bMid[3];
  env.fieldAt(10.0, kOrigin, b0);
  env.fieldAt(30.0, kOrigin, bMid);
  env.fieldAt(45.0, kOrigin, bEnd);
  EXPECT_NEAR(norm3(b0), 50.0, 1e-9);
  double earth[3];
  env.earthField(earth);
  const double expected[3] = {earth[0] + d.offsetUt[0], earth[1] * (1 + d.verticalGain) + d.offsetUt[1],
                              earth[2] + d.offsetUt[2]};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(bEnd[i], expected[i], 1e-9);
  EXPECT_GT(std::fabs(norm3(bEnd) - 50.0), 3.0);
  EXPECT_GT(std::fabs(MagneticEnvironment::dipDeg(bEnd) - 60.0), 2.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(bMid[i], 0.5 * (b0[i] + bEnd[i]), 1e-9);  // half way
  // Slow: never more than 1.5 µT per second.
  double last[3];
  env.fieldAt(19.0, kOrigin, last);
  for (double t = 19.1; t < 42.0; t += 0.1) {
    double now[3];
    env.fieldAt(t, kOrigin, now);
    const double step[3] = {now[0] - last[0], now[1] - last[1], now[2] - last[2]};
    EXPECT_LT(norm3(step), 0.15) << t;
    std::copy(now, now + 3, last);
  }
}

// --- the simulated chip at register level ----------------------------------------------------

namespace {

class ConstantField : public SampleSource {
 public:
  PhysicalSample sampleAt(double) override { return PhysicalSample(); }
  bool hasMagneticField() const override { return true; }
  void magneticFieldAt(double, double out[3]) override { std::copy(field, field + 3, out); }
  double field[3] = {30.0, 0.0, 0.0};
};

struct ChipOnly {
  ChipOnly() : chip(clock, &source) {
    EXPECT_TRUE(chip.writeRegister(0x68, 0x37, 0x02));  // bypass
    chip.magnetometer().setAsa(128, 128, 128);
  }
  uint8_t reg(uint8_t r) {
    uint8_t v = 0xEE;
    EXPECT_TRUE(chip.readRegister(0x0C, r, v));
    return v;
  }
  void mode(uint8_t v) {
    EXPECT_TRUE(chip.writeRegister(0x0C, 0x0A, 0x00));
    clock.advanceUs(100);
    EXPECT_TRUE(chip.writeRegister(0x0C, 0x0A, v));
  }
  SimClock clock;
  ConstantField source;
  SimulatedMpu9250 chip;
};

}  // namespace

TEST(SimulatedAk8963, DataReadyAt100HzOverrunWhenUnreadAndLockedUntilSt2) {
  ChipOnly c;
  c.mode(0x16);
  c.clock.advanceUs(9999);
  EXPECT_EQ(c.reg(0x02) & 0x01, 0);
  c.clock.advanceUs(1);
  EXPECT_EQ(c.reg(0x02), 0x01);
  EXPECT_EQ(c.reg(0x09), 0x10);  // BITM: 16-bit; reading ST2 ends the sample
  EXPECT_EQ(c.reg(0x02), 0x00);
  // Two periods unread: DOR.
  c.clock.advanceUs(20000);
  EXPECT_EQ(c.reg(0x02), 0x03);
  EXPECT_EQ(c.chip.magnetometer().lostMeasurements(), 1u);
  // Reading the data without ST2 locks the registers: the next measurements are lost.
  uint8_t data[6];
  ASSERT_TRUE(c.chip.readRegisters(0x0C, 0x03, data, 6));
  c.source.field[0] = 60.0;
  c.clock.advanceUs(10000);
  EXPECT_EQ(c.reg(0x02) & 0x01, 0) << "locked: no new data without reading ST2";
  c.reg(0x09);
  c.clock.advanceUs(10000);
  EXPECT_EQ(c.reg(0x02) & 0x01, 0x01);
  ASSERT_TRUE(c.chip.readRegisters(0x0C, 0x03, data, 6));
  EXPECT_EQ(static_cast<int16_t>(data[2] | (data[3] << 8)), 400);  // chip y = field x = 60 µT / 0.15
}

TEST(SimulatedAk8963, FuseRomOnlyInItsModeModeChangesOnlyFromPowerDown) {
  ChipOnly c;
  c.chip.magnetometer().setAsa(0xA1, 0xB2, 0xC3);
  EXPECT_EQ(c.reg(0x00), 0x48);
  EXPECT_EQ(c.reg(0x10), 0x00) << "not readable in power-down";
  c.mode(0x0F);
  EXPECT_EQ(c.reg(0x10), 0xA1);
  EXPECT_EQ(c.reg(0x11), 0xB2);
  EXPECT_EQ(c.reg(0x12), 0xC3);
  // Straight from fuse ROM to continuous without power-down: ignored.
  ASSERT_TRUE(c.chip.writeRegister(0x0C, 0x0A, 0x16));
  EXPECT_EQ(c.chip.magnetometer().mode(), 0x0F);
  EXPECT_EQ(c.chip.magnetometer().ignoredModeWrites(), 1u);
  // Power-down, but too soon (50 µs): ignored too.
  ASSERT_TRUE(c.chip.writeRegister(0x0C, 0x0A, 0x00));
  c.clock.advanceUs(50);
  ASSERT_TRUE(c.chip.writeRegister(0x0C, 0x0A, 0x16));
  EXPECT_EQ(c.chip.magnetometer().mode(), 0x00);
  c.clock.advanceUs(50);
  ASSERT_TRUE(c.chip.writeRegister(0x0C, 0x0A, 0x16));
  EXPECT_EQ(c.chip.magnetometer().mode(), 0x06);
  // Soft reset: back to power-down.
  ASSERT_TRUE(c.chip.writeRegister(0x0C, 0x0B, 0x01));
  EXPECT_EQ(c.chip.magnetometer().mode(), 0x00);
}

TEST(SimulatedAk8963, QuantisesTo015MicroTeslaSaturatesAndFlagsOverflow) {
  ChipOnly c;
  c.source.field[0] = 10.07;   // chip y: 67.13 LSB → 67
  c.source.field[1] = -4.0;    // chip x: −26.67 → −27
  c.source.field[2] = 1.0;     // chip z: −6.67 → −7
  c.mode(0x16);
  c.clock.advanceUs(10000);
  uint8_t b[8];
  ASSERT_TRUE(c.chip.readRegisters(0x0C, 0x02, b, 8));
  EXPECT_EQ(static_cast<int16_t>(b[1] | (b[2] << 8)), -27);
  EXPECT_EQ(static_cast<int16_t>(b[3] | (b[4] << 8)), 67);
  EXPECT_EQ(static_cast<int16_t>(b[5] | (b[6] << 8)), -7);
  EXPECT_EQ(b[7], 0x10);
  c.source.field[0] = 6000.0;  // beyond the range: saturated words and HOFL
  c.clock.advanceUs(10000);
  ASSERT_TRUE(c.chip.readRegisters(0x0C, 0x02, b, 8));
  EXPECT_EQ(static_cast<int16_t>(b[3] | (b[4] << 8)), 32760);
  EXPECT_EQ(b[7], 0x18);
  EXPECT_EQ(c.chip.magnetometer().overflowMeasurements(), 1u);
  // 14-bit mode: 0.6 µT per LSB.
  c.source.field[0] = 60.0;
  c.mode(0x06);
  c.clock.advanceUs(10000);
  ASSERT_TRUE(c.chip.readRegisters(0x0C, 0x02, b, 8));
  EXPECT_EQ(static_cast<int16_t>(b[3] | (b[4] << 8)), 100);
  EXPECT_EQ(b[7], 0x00);
}

TEST(SimulatedAk8963, ThroughTheDriverTheFieldFollowsTheBoardsRotation) {
  // Synthetic head motion, an ideal magnetometer: every driver sample is q⁻¹·B of the truth at
  // its measurement time, within the quantisation; the norm stays 50 µT, the dip 60°.
  SimClock clock(0);
  clock.setAutoAdvanceUs(1);
  ModelSampleSource source{SyntheticMotion(), SensorModel(), MagnetometerModel(MagnetometerModelSettings::ideal())};
  SimulatedMpu9250 chip(clock, &source);
  Mpu9250 imu(chip, clock);
  Ak8963 mag(chip, clock);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk);
  ASSERT_EQ(mag.begin(), Ak8963::kOk);
  int fresh = 0;
  double worst = 0, minNorm = 1e9, maxNorm = 0;
  for (int i = 0; i < 20000; ++i) {
    clock.advanceUs(1000);
    Scalar f[3];
    if (!mag.read(f)) continue;
    ++fresh;
    double expected[3];
    MagnetometerModel(MagnetometerModelSettings::ideal()).trueField(source.lastMagneticTruth(), expected);
    const double fd[3] = {f[0], f[1], f[2]};
    const double d[3] = {fd[0] - expected[0], fd[1] - expected[1], fd[2] - expected[2]};
    worst = std::max(worst, norm3(d));
    minNorm = std::min(minNorm, norm3(fd));
    maxNorm = std::max(maxNorm, norm3(fd));
    double world[3];
    hostmath::rotate(source.lastMagneticTruth().q, fd, world);
    EXPECT_NEAR(MagneticEnvironment::dipDeg(world), 60.0, 0.5);
  }
  EXPECT_NEAR(fresh, 2000, 3);
  EXPECT_LT(worst, 0.2);  // half an LSB × the ASA factor per axis
  EXPECT_NEAR(minNorm, 50.0, 0.2);
  EXPECT_NEAR(maxNorm, 50.0, 0.2);
}

TEST(SimulatedAk8963, ARecordingWithMagColumnsFeedsTheMagnetometerAtItsOwn100Hz) {
  std::vector<RecordedSample> rows(1000);  // 1 kHz, 1 s, a field ramp of 1 µT per ms on x
  for (size_t i = 0; i < rows.size(); ++i) {
    rows[i].timeS = static_cast<double>(i) * 0.001;
    rows[i].accMps2[1] = 9.81 + 0.01 * static_cast<double>(i % 7);
    rows[i].magUt[0] = static_cast<double>(i) * 0.1;
    rows[i].magUt[1] = -20.0;
    rows[i].magUt[2] = 35.0;
  }
  RecordingSampleSource without(rows, false);
  EXPECT_FALSE(without.hasMagneticField());
  RecordingSampleSource source(rows, false, 30.0, true);
  ASSERT_TRUE(source.hasMagneticField());
  SimClock clock(0);
  clock.setAutoAdvanceUs(1);
  SimulatedMpu9250 chip(clock, &source);
  Mpu9250 imu(chip, clock);
  Ak8963 mag(chip, clock);
  chip.magnetometer().setAsa(128, 128, 128);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk);
  ASSERT_EQ(mag.begin(), Ak8963::kOk);
  int fresh = 0;
  for (int i = 0; i < 800; ++i) {
    clock.advanceUs(1000);
    Scalar f[3];
    if (!mag.read(f)) continue;
    ++fresh;
    // The held row at the chip's measurement time (the chip's clock = the MPU's simulated time).
    const double t = chip.magnetometer().timeS();
    EXPECT_NEAR(f[1], -20.0, 0.08);
    EXPECT_NEAR(f[2], 35.0, 0.08);
    EXPECT_LE(f[0], t * 100.0 + 0.08);
    EXPECT_GE(f[0], (t - 0.0025) * 100.0 - 0.08);
  }
  EXPECT_NEAR(fresh, 80, 2);
}

TEST(SimulatedRecording, GeneratedRecordingsCanCarryTheMagnetometerColumns) {
  const MagnetometerModelSettings board;  // hard/soft iron, noise
  SyntheticMotionSettings motion;
  const std::vector<RecordedSample> r = generateRecording(motion, SensorModelSettings(), 100.0, 20.0, &board);
  ASSERT_EQ(r.size(), 2000u);
  // The same field the model measures for the same truth (same seed: same noise).
  MagnetometerModel model(board);
  const SyntheticMotion m(motion);
  for (size_t i = 0; i < r.size(); ++i) {
    double expected[3];
    model.measure(m.at(r[i].timeS), expected);
    for (int k = 0; k < 3; ++k) ASSERT_DOUBLE_EQ(r[i].magUt[k], expected[k]) << i;
    // Beside it the field a perfect calibration gives: the environment's, without the board's iron.
    model.trueField(m.at(r[i].timeS), expected);
    for (int k = 0; k < 3; ++k) ASSERT_DOUBLE_EQ(r[i].magCalUt[k], expected[k]) << i;
    const double n = std::sqrt(r[i].magCalUt[0] * r[i].magCalUt[0] + r[i].magCalUt[1] * r[i].magCalUt[1] +
                               r[i].magCalUt[2] * r[i].magCalUt[2]);
    ASSERT_NEAR(n, board.environment.fieldUt, 1e-6) << i;
  }
  // Without a magnetometer: zeros, and no columns in the file.
  EXPECT_EQ(generateRecording(motion, SensorModelSettings(), 100.0, 1.0)[50].magUt[0], 0.0);
  std::ostringstream with, without;
  vrrec::writeRecording(with, toRecording(r, 100.0, "mag test", true));
  vrrec::writeRecording(without, toRecording(r, 100.0, "no mag"));
  EXPECT_NE(with.str().find("mag_x_uT,mag_y_uT,mag_z_uT,magcal_x_uT,magcal_y_uT,magcal_z_uT"), std::string::npos);
  EXPECT_EQ(without.str().find("mag_x_uT"), std::string::npos);
  const vrrec::Recording back = vrrec::parseRecording(with.str(), "mag.csv");
  ASSERT_TRUE(back.hasMag && back.hasMagCal);
  const std::vector<RecordedSample> again = fromRecording(back);
  ASSERT_EQ(again.size(), r.size());
  for (size_t i = 0; i < r.size(); i += 97) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(again[i].magUt[k], r[i].magUt[k], 0.0005) << i;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(again[i].magCalUt[k], r[i].magCalUt[k], 0.0005) << i;
  }
  EXPECT_EQ(fromRecording(vrrec::parseRecording(without.str(), "no.csv"))[5].magUt[1], 0.0);
  // A recording with the raw field only (BROAD's kind, an older VRduino one): read and written
  // again, it gets no calibrated columns (no made-up zeros that a 9D filter would take for a field).
  vrrec::Recording rawOnly = back;
  rawOnly.hasMagCal = false;
  std::ostringstream rawText;
  vrrec::writeRecording(rawText, rawOnly);
  const std::vector<RecordedSample> read = fromRecording(vrrec::parseRecording(rawText.str(), "raw.csv"));
  EXPECT_TRUE(std::isnan(read[7].magCalUt[0]));
  const vrrec::Recording rewritten = toRecording(read, 100.0, "rewritten", true);
  EXPECT_TRUE(rewritten.hasMag);
  EXPECT_FALSE(rewritten.hasMagCal);
}

TEST(SimulatedAk8963, ScriptedDisturbancesReachTheDriverWhileTheBoardMoves) {
  // The full script of head motion; a magnet comes to 10 cm at 20–24 s and leaves at 30–34 s; a
  // steel desk creeps in from 40 s over 15 s. The field the driver reads, turned back into the world
  // with the true orientation: the Earth's field before and after the magnet, off by the dipole's
  // 10 µT beside it (perpendicular to its moment), and a slowly changing norm over the desk.
  MagnetometerModelSettings board = MagnetometerModelSettings::ideal();
  MagnetApproach magnet;
  board.environment.magnets.push_back(magnet);
  SteelDesk desk;
  desk.startS = 40.0;
  desk.rampS = 15.0;
  board.environment.desks.push_back(desk);
  SimClock clock(0);
  clock.setAutoAdvanceUs(1);
  SyntheticMotionSettings turnsOnly;
  turnsOnly.translationScale = 0.0;  // the board stays where it is: the distances are the script's
  ModelSampleSource source{SyntheticMotion(turnsOnly), SensorModel(), MagnetometerModel(board)};
  SimulatedMpu9250 chip(clock, &source);
  Mpu9250 imu(chip, clock);
  Ak8963 mag(chip, clock);
  ASSERT_EQ(imu.begin(), Mpu9250::kOk);
  ASSERT_EQ(mag.begin(), Ak8963::kOk);
  double earth[3];
  MagneticEnvironment(board.environment).earthField(earth);
  double worstQuiet = 0, largestNearMagnet = 0, lastDeskNorm = 0, largestDeskStep = 0;
  bool haveDesk = false;
  while (chip.timeS() < 58.0) {
    clock.advanceUs(1000);
    Scalar f[3];
    if (!mag.read(f)) continue;
    const double t = chip.magnetometer().timeS();
    const double fd[3] = {f[0], f[1], f[2]};
    const double n = norm3(fd);
    double world[3];
    hostmath::rotate(source.lastMagneticTruth().q, fd, world);  // the truth at the measurement
    const double off[3] = {world[0] - earth[0], world[1] - earth[1], world[2] - earth[2]};
    if (t < 19.0 || (t > 36.0 && t < 39.0)) worstQuiet = std::max(worstQuiet, norm3(off));
    if (t > 24.0 && t < 30.0) largestNearMagnet = std::max(largestNearMagnet, norm3(off));
    if (t > 40.0) {
      if (haveDesk) largestDeskStep = std::max(largestDeskStep, std::fabs(n - lastDeskNorm));
      lastDeskNorm = n;
      haveDesk = true;
    }
  }
  EXPECT_LT(worstQuiet, 0.3);           // quantisation only (and the magnet's 0.02 µT at 1 m)
  EXPECT_NEAR(largestNearMagnet, 10.0, 0.5);  // beside a 0.1 A·m² dipole at 10 cm: 10 µT
  EXPECT_GT(std::fabs(lastDeskNorm - 50.0), 3.0) << "over the desk the norm is off";
  EXPECT_LT(largestDeskStep, 0.3) << "but it changes slowly (10 ms steps)";
}
