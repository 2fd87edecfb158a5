// The virtual board in 9D: VrduinoApp with the simulated MPU-9250 and AK8963 (board hard and soft
// iron, noise), the board's magnetometer calibration in EEPROM, head motion, and a magnet brought
// to 10 cm of the board and taken away again. The recommended tracker's heading (QH/HEAD) must hold
// north through it, and a calibration that does not fit the board must be refused.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "HostQuaternion.h"
#include "MagnetometerModel.h"
#include "ModelSampleSource.h"
#include "SampleSource.h"
#include "VrduinoMagCalibrationStore.h"
#include "support/VirtualBoard.h"

namespace {

MagnetometerModelSettings boardWithMagnet() {
  MagnetometerModelSettings m;  // the default board: tens of µT hard iron, a few % soft iron, noise
  MagnetApproach magnet;        // 20 s: 4 s in from 1 m to 10 cm, 6 s there, 4 s out
  magnet.startS = 20.0;
  m.environment.magnets.push_back(magnet);
  return m;
}

// The calibration that undoes the model's board exactly: W ∝ S⁻¹ (S is symmetric) with det W = 1, as
// the fit stores it (the field's scale is kept apart), offset h.
MagCalibration exactCalibration(const MagnetometerModelSettings& m) {
  Eigen::Matrix3d s;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s(r, c) = m.softIron[r][c];
  const double scale = std::cbrt(s.inverse().determinant());
  const Eigen::Matrix3d w = s.inverse() / scale;
  MagCalibration cal;
  for (int i = 0; i < 3; ++i) cal.offsetMicroTesla[i] = static_cast<Scalar>(m.hardIronUt[i]);
  const Scalar packed[6] = {static_cast<Scalar>(w(0, 0)), static_cast<Scalar>(w(0, 1)), static_cast<Scalar>(w(0, 2)),
                            static_cast<Scalar>(w(1, 1)), static_cast<Scalar>(w(1, 2)), static_cast<Scalar>(w(2, 2))};
  for (int i = 0; i < 6; ++i) cal.softIron[i] = packed[i];
  cal.fieldMicroTesla = static_cast<Scalar>(m.environment.fieldUt / scale);
  cal.rmsRelative = 0.005f;
  cal.coverage = 1.0f;
  return cal;
}

struct MotionHolder {
  std::unique_ptr<ModelSampleSource> source;
};
// The virtual board (test/support/VirtualBoard.h) moved by the synthetic head motion.
struct Board9d : MotionHolder, VirtualBoard {
  explicit Board9d(const MagnetometerModelSettings& board)
      : MotionHolder{std::unique_ptr<ModelSampleSource>(new ModelSampleSource(
            SyntheticMotion(SyntheticMotionSettings()), SensorModel(SensorModelSettings()), MagnetometerModel(board)))},
        VirtualBoard(source.get()) {}
  // Heading error of the recommended tracker against the truth, degrees: the turn about the world
  // vertical (y) of estimate ⊗ truth⁻¹. 9D knows north, so no offset is removed.
  double headingErrorDeg() const {
    const Quaternion q = app->headOrientation();
    const hostmath::Quatd est{q.q[0], q.q[1], q.q[2], q.q[3]};
    const hostmath::Quatd e = hostmath::multiply(est, hostmath::conjugate(source->lastTruth().q));
    double h = 2.0 * std::atan2(e.y, e.w) * hostmath::kDegPerRad;
    while (h > 180.0) h -= 360.0;
    while (h < -180.0) h += 360.0;
    return h;
  }
};

// The direction of the horizontal field the board measures, against north, degrees: how far a
// tracker that believed every sample would be pulled.
double fieldDeflectionDeg(const Board9d& b) {
  double truthField[3], world[3];
  b.source->magnetometer()->trueField(b.source->lastMagneticTruth(), truthField);
  hostmath::rotate(b.source->lastMagneticTruth().q, truthField, world);
  return std::fabs(std::atan2(world[0], -world[2])) * hostmath::kDegPerRad;
}

}  // namespace

TEST(App9d, HoldsNorthWhileAMagnetComesAndGoes) {
  const MagnetometerModelSettings mag = boardWithMagnet();
  Board9d board(mag);
  ASSERT_TRUE(saveMagCalibration(board.eeprom, exactCalibration(mag),
                                 board.settings.eepromAddress + kMagCalibrationRecordOffset));
  board.start();
  ASSERT_TRUE(board.app->hasMagCalibration());
  double worstBefore = 0, worstDuring = 0, worstAfter = 0, deflection = 0;
  const MagnetApproach& m = mag.environment.magnets[0];
  board.run(60.0, [&](double t) {
    if (t < 6.0) return;  // start-up: calibration at rest, then north
    const double e = std::fabs(board.headingErrorDeg());
    if (t < m.startS) worstBefore = std::fmax(worstBefore, e);
    else if (t < m.endS()) worstDuring = std::fmax(worstDuring, e), deflection = std::fmax(deflection, fieldDeflectionDeg(board));
    else worstAfter = std::fmax(worstAfter, e);
  });
  EXPECT_GT(deflection, 10.0) << "the magnet turns the measured field by this much (the test can fail)";
  EXPECT_LT(worstBefore, 2.0);
  EXPECT_LT(worstDuring, 2.0) << "through the disturbance";
  EXPECT_LT(worstAfter, 2.0);
  // Four more minutes of turning about: the fit check compares directions, and the magnet that
  // passed is no misfit of the (right) calibration.
  board.run(240.0, [](double) {});
  EXPECT_GE(board.app->magFitMonitor().binsCompared(), 2);
  EXPECT_TRUE(board.app->hasMagCalibration()) << "the magnet passing by is no misfit of the calibration";
}

namespace {

// A board turned through every direction (three incommensurate turns, about y, x and z), as the
// user does for the calibration ('m'): the AK8963 sees the field of the magnetometer model in that
// orientation, the accelerometer sees gravity (the gyro reads nothing: the calibration does not use it).
class TumblingBoard : public SampleSource {
 public:
  explicit TumblingBoard(const MagnetometerModelSettings& m) : model_(m) {}
  static hostmath::Quatd orientation(double t) {
    const double w = 2.0 * hostmath::kPi;
    return hostmath::multiply(hostmath::multiply(hostmath::fromAngleAxis(w * t / 4.1, 0, 1, 0),
                                                 hostmath::fromAngleAxis(w * t / 6.7, 1, 0, 0)),
                              hostmath::fromAngleAxis(w * t / 9.3, 0, 0, 1));
  }
  PhysicalSample sampleAt(double timeS) override {
    PhysicalSample p;
    const double up[3] = {0.0, 9.80665, 0.0};
    hostmath::rotateInverse(orientation(timeS), up, p.accMps2);
    return p;
  }
  bool hasMagneticField() const override { return true; }
  void magneticFieldAt(double timeS, double fieldUt[3]) override {
    MotionState truth;
    truth.timeS = timeS;
    truth.q = orientation(timeS);
    model_.measure(truth, fieldUt);
  }
  MagnetometerModel& model() { return model_; }

 private:
  MagnetometerModel model_;
};

struct CalibrationRun {
  std::vector<std::string> lines;
  bool calibrated = false;
  MagCalibration stored;
  bool inEeprom = false;
};

// Starts the virtual board (tumbling), sends m after 3 s and lets the 20 s session run.
CalibrationRun calibrateOnTheVirtualBoard(const MagnetometerModelSettings& mag) {
  TumblingBoard source(mag);
  VirtualBoard board(&source);
  board.start();
  CalibrationRun r;
  board.run(3.0, [](double) {});
  board.serial.send("m");
  board.run(23.0, [](double) {});
  r.lines = board.serial.takeLines();
  r.calibrated = board.app->hasMagCalibration();
  MagCalibrationCheck why;
  r.inEeprom = loadMagCalibration(board.eeprom, r.stored, board.settings.eepromAddress + kMagCalibrationRecordOffset,
                                  &why) == CalibrationLoad::Loaded;
  return r;
}

bool hasLineStartingWith(const std::vector<std::string>& lines, const std::string& prefix) {
  for (const std::string& l : lines)
    if (l.compare(0, prefix.size(), prefix) == 0) return true;
  return false;
}

}  // namespace

// The user's calibration on the virtual board: turned through all directions, the fit finds the
// board's hard and soft iron (the calibrated field has the same length in every direction).
TEST(App9d, CalibrationOnTheVirtualBoardFindsTheBoardsIron) {
  MagnetometerModelSettings mag;  // default board, no magnet
  const CalibrationRun r = calibrateOnTheVirtualBoard(mag);
  ASSERT_TRUE(hasLineStartingWith(r.lines, "# magcal: accepted")) << "lines: " << r.lines.size();
  EXPECT_TRUE(r.calibrated);
  ASSERT_TRUE(r.inEeprom);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.stored.offsetMicroTesla[i], mag.hardIronUt[i], 1.0) << i;
  // |W·(S·B + h − b)| for the field in many directions: constant to better than 1 %.
  MagnetometerModel exact(MagnetometerModelSettings::ideal());
  double lo = 1e9, hi = 0;
  for (int k = 0; k < 200; ++k) {
    MotionState truth;
    truth.q = TumblingBoard::orientation(0.37 * k);
    double b[3], raw[3];
    exact.trueField(truth, b);
    for (int i = 0; i < 3; ++i) {
      raw[i] = mag.hardIronUt[i];
      for (int j = 0; j < 3; ++j) raw[i] += mag.softIron[i][j] * b[j];
    }
    const Scalar rawF[3] = {static_cast<Scalar>(raw[0]), static_cast<Scalar>(raw[1]), static_cast<Scalar>(raw[2])};
    Scalar out[3];
    r.stored.apply(rawF, out);
    const double o[3] = {out[0], out[1], out[2]};
    const double n = std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
    lo = std::fmin(lo, n);
    hi = std::fmax(hi, n);
  }
  EXPECT_LT((hi - lo) / lo, 0.01) << lo << " .. " << hi << " uT";
}

// In RAW mode, every line from the verdict on carries the field as the new calibration gives it
// (the calibrated field's norm), not zeros or a stale value until the next 100 Hz sample.
TEST(App9d, RawLinesCarryTheNewCalibrationFromTheVerdictOn) {
  MagnetometerModelSettings mag;
  TumblingBoard source(mag);
  VirtualBoard board(&source);
  board.settings.streamMode = protocol::StreamMode::Raw;
  board.start();
  // The session ends 20 s after the command, on a 1 kHz sample between two 100 Hz fields.
  board.run(3.0034, [](double) {});
  board.serial.send("m");
  board.run(21.0, [](double) {});
  const std::vector<std::string> lines = board.serial.takeLines();
  std::size_t verdict = lines.size();
  for (std::size_t i = 0; i < lines.size() && verdict == lines.size(); ++i)
    if (lines[i].compare(0, 18, "# magcal: accepted") == 0) verdict = i;
  ASSERT_LT(verdict, lines.size()) << "no accepted calibration";
  // The case this is about: the verdict between two fields, so the RAW line after it holds the
  // raw field of the line before it (fields 7-9).
  const auto rawField = [&](std::size_t from, int step) {
    for (std::size_t i = from; i < lines.size(); i += step)
      if (lines[i].compare(0, 4, "RAW ") == 0) {
        std::istringstream in(lines[i].substr(4));
        std::vector<std::string> f;
        for (std::string x; in >> x;) f.push_back(x);
        return f.size() >= 10 ? f[7] + " " + f[8] + " " + f[9] : std::string("?");
      }
    return std::string("none");
  };
  ASSERT_EQ(rawField(verdict + 1, 1), rawField(verdict - 1, -1)) << "the verdict came with a new field";
  ASSERT_TRUE(board.app->hasMagCalibration());
  const double field = board.app->magCalibration().fieldMicroTesla;
  int checked = 0;
  for (std::size_t i = verdict + 1; i < lines.size() && checked < 50; ++i) {
    if (lines[i].compare(0, 4, "RAW ") != 0) continue;
    std::istringstream in(lines[i].substr(4));
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    ASSERT_EQ(v.size(), 13u) << lines[i];
    const double n = std::sqrt(v[10] * v[10] + v[11] * v[11] + v[12] * v[12]);
    EXPECT_NEAR(n, field, 0.05 * field) << "line " << checked << " after the verdict: " << lines[i];
    ++checked;
  }
  EXPECT_EQ(checked, 50);
}

// The same with a magnet brought near in the middle of the session: the fit does not fit, the
// calibration is refused with a message, nothing is stored or applied.
TEST(App9d, CalibrationDisturbedByAMagnetIsRefused) {
  MagnetometerModelSettings mag;
  MagnetApproach magnet;
  magnet.startS = 10.0;  // 7 s into the session: 2 s in, 4 s at 7 cm (about 60 µT there), 2 s out
  magnet.approachS = 2.0;
  magnet.holdS = 4.0;
  magnet.leaveS = 2.0;
  magnet.nearM = 0.07;
  mag.environment.magnets.push_back(magnet);
  const CalibrationRun r = calibrateOnTheVirtualBoard(mag);
  EXPECT_TRUE(hasLineStartingWith(r.lines, "# WARNING: magcal: refused, "));
  EXPECT_FALSE(hasLineStartingWith(r.lines, "# magcal: accepted"));
  EXPECT_FALSE(r.calibrated);
  EXPECT_FALSE(r.inEeprom);
}

// A calibration that does not fit: made when the board's iron was different (another board's, or
// before a strong magnet was fixed to it: 25 µT along x and 15 µT along z more now). The app
// notices while the head turns about, says so and puts the calibration aside (the heading runs on
// the gyro); the EEPROM keeps it.
TEST(App9d, CalibrationThatNoLongerFitsTheBoardIsPutAside) {
  const MagnetometerModelSettings before;
  MagnetometerModelSettings now = before;
  now.hardIronUt[0] += 25.0;
  now.hardIronUt[2] -= 15.0;
  Board9d board(now);
  const size_t address = board.settings.eepromAddress + kMagCalibrationRecordOffset;
  ASSERT_TRUE(saveMagCalibration(board.eeprom, exactCalibration(before), address));
  board.start();
  ASSERT_TRUE(board.app->hasMagCalibration());
  double putAsideS = -1.0;
  uint32_t calibratedAtPutAside = 0;
  board.run(300.0, [&](double t) {
    if (putAsideS < 0.0 && !board.app->hasMagCalibration()) {
      putAsideS = t;
      calibratedAtPutAside = board.app->magSamplesCalibrated();
    }
  });
  const std::vector<std::string> lines = board.serial.takeLines();
  // Not at once: it needs the directions the head turns through.
  EXPECT_GT(putAsideS, 20.0) << "never noticed (-1) or too early";
  std::size_t warnings = 0;
  for (const std::string& l : lines)
    warnings += l.rfind("# WARNING: magcal: the calibration does not fit this board any more (the field reads ", 0) == 0;
  EXPECT_EQ(warnings, 1u);
  // Put aside: no calibrated reading goes to the heading any more.
  EXPECT_FALSE(board.app->hasMagCalibration());
  EXPECT_GT(calibratedAtPutAside, 1000u);
  EXPECT_EQ(board.app->magSamplesCalibrated(), calibratedAtPutAside);
  MagCalibration stored;
  EXPECT_EQ(loadMagCalibration(board.eeprom, stored, address, nullptr), CalibrationLoad::Loaded);
}

// A right calibration, and the board carried to a place where the field is much weaker (a steel
// structure: 20 µT up added in the world, |field| 50 → 34 µT) after the fit check has filled its
// bins: the 9D heading accepts the new field, the check starts again, and it is no misfit.
TEST(App9d, ANewPlaceIsNoMisfit) {
  MagnetometerModelSettings mag;
  SteelDesk desk;
  desk.startS = 200.0;
  desk.rampS = 5.0;
  desk.offsetUt[0] = 0.0;
  desk.offsetUt[1] = 20.0;
  desk.offsetUt[2] = 0.0;
  desk.verticalGain = 0.0;
  mag.environment.desks.push_back(desk);
  Board9d board(mag);
  ASSERT_TRUE(saveMagCalibration(board.eeprom, exactCalibration(mag),
                                 board.settings.eepromAddress + kMagCalibrationRecordOffset));
  board.start();
  board.run(200.0, [](double) {});
  EXPECT_GE(board.app->magFitMonitor().binsCompared(), 2) << "the bins are full before the move";
  board.run(300.0, [](double) {});
  EXPECT_GE(board.app->headTracker().magneticHeading().detector().acceptedNewFields(), 1u);
  EXPECT_TRUE(board.app->hasMagCalibration());
}
