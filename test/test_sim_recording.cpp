// Recordings: generation with truth, the CSV format (z-up truth in the file), reading errors, replay.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "Recording.h"
#include "RecordingSampleSource.h"
#include "SimMath.h"

namespace {

const char* const kHeader =
    "t_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2,truth_w,truth_x,truth_y,"
    "truth_z,scored";

}  // namespace

TEST(Recording, GenerateSamplesTheMotionThroughTheSensorModel) {
  const SyntheticMotionSettings motionSettings;
  const SensorModelSettings sensor;
  const std::vector<RecordedSample> r = generateRecording(motionSettings, sensor, 200.0, 10.0);
  ASSERT_EQ(r.size(), 2000u);
  const SyntheticMotion motion(motionSettings);
  SensorModel model(sensor);
  for (size_t i = 0; i < r.size(); ++i) {
    EXPECT_NEAR(r[i].t_s, i / 200.0, 1e-12);
    const MotionState m = motion.at(r[i].t_s);
    const PhysicalSample p = model.measure(m);
    for (int k = 0; k < 4; ++k) ASSERT_EQ(r[i].truth[k], m.q[k]);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(r[i].gyr_dps[k], p.gyr_dps[k]);
    EXPECT_EQ(r[i].scored, r[i].t_s >= motion.initialRestS());
  }
  EXPECT_FALSE(r.front().scored);
  EXPECT_TRUE(r.back().scored);
  EXPECT_TRUE(generateRecording(motionSettings, sensor, 0.0, 10.0).empty());
}

TEST(Recording, WorldChangeTakesYUpToZUp) {
  const double identity[4] = {1, 0, 0, 0};
  double qz[4];
  truthYupToZup(identity, qz);
  const double up[3] = {0, 1, 0};
  double v[3];
  simmath::rotate(qz, up, v);  // the y-up world's up axis is the z-up world's z
  EXPECT_NEAR(v[0], 0, 1e-12);
  EXPECT_NEAR(v[1], 0, 1e-12);
  EXPECT_NEAR(v[2], 1, 1e-12);
  const double q[4] = {0.5, 0.5, -0.5, 0.5};
  double back[4];
  truthYupToZup(q, qz);
  truthZupToYup(qz, back);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(back[k], q[k], 1e-12);
}

TEST(Recording, CsvRoundTrip) {
  const std::vector<RecordedSample> r =
      generateRecording(SyntheticMotionSettings(), SensorModelSettings(), 1000.0, 6.0);
  std::stringstream file;
  ASSERT_TRUE(writeRecordingCsv(file, r, "unit test", 1000.0));
  const std::string text = file.str();
  std::istringstream lines(text);
  std::string comment, header, row;
  std::getline(lines, comment);
  std::getline(lines, header);
  std::getline(lines, row);
  EXPECT_EQ(comment.rfind("# source: unit test; sample rate 1000 Hz;", 0), 0u) << comment;
  EXPECT_NE(comment.find("z-up"), std::string::npos);
  EXPECT_EQ(header, kHeader);
  EXPECT_EQ(row.substr(0, 9), "0.000000,");

  // The file holds the z-up truth.
  std::istringstream rowIn(row);
  std::string field;
  double values[12];
  for (double& x : values) {
    std::getline(rowIn, field, ',');
    x = std::stod(field);
  }
  double qz[4];
  truthYupToZup(r[0].truth, qz);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(values[7 + k], qz[k], 1e-7);

  std::vector<RecordedSample> back;
  std::string error;
  double rate = 0;
  file.clear();
  file.seekg(0);
  ASSERT_TRUE(readRecordingCsv(file, back, &error, &rate)) << error;
  EXPECT_DOUBLE_EQ(rate, 1000.0);
  ASSERT_EQ(back.size(), r.size());
  for (size_t i = 0; i < r.size(); ++i) {
    EXPECT_NEAR(back[i].t_s, r[i].t_s, 1e-6);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(back[i].gyr_dps[k], r[i].gyr_dps[k], 1e-5);
      EXPECT_NEAR(back[i].acc_mps2[k], r[i].acc_mps2[k], 1e-5);
    }
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(back[i].truth[k], r[i].truth[k], 2e-7);
    EXPECT_EQ(back[i].scored, r[i].scored);
  }
}

TEST(Recording, ReadsBroadStyleFilesWithExtraColumnsAndMissingTruth) {
  std::istringstream in(
      "# source: a trial; sample rate 285.714286 Hz\n"
      "t_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2,mag_x_uT,mag_y_uT,"
      "mag_z_uT,truth_w,truth_x,truth_y,truth_z,scored\n"
      "0.000000,0.1,0.2,0.3,0.4,0.5,9.8,1,2,3,0.7071068,0.7071068,0,0,0\n"
      "0.003500,0.1,0.2,0.3,0.4,0.5,9.8,1,2,3,nan,nan,nan,nan,1\n");
  std::vector<RecordedSample> r;
  std::string error;
  double rate = 0;
  ASSERT_TRUE(readRecordingCsv(in, r, &error, &rate)) << error;
  EXPECT_NEAR(rate, 285.714286, 1e-6);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r[0].acc_mps2[2], 9.8);
  // (cos45, sin45, 0, 0) in z-up is the identity in y-up.
  EXPECT_NEAR(r[0].truth[0], 1.0, 1e-7);
  EXPECT_NEAR(r[0].truth[1], 0.0, 1e-7);
  EXPECT_FALSE(r[0].scored);
  EXPECT_TRUE(std::isnan(r[1].truth[0]));
  EXPECT_TRUE(r[1].scored);
}

TEST(Recording, RateFromTheMedianStepWithoutAComment) {
  std::istringstream in(
      "t_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2\n"
      "0,0,0,0,0,0,9.8\n0.01,0,0,0,0,0,9.8\n0.02,0,0,0,0,0,9.8\n0.05,0,0,0,0,0,9.8\n");
  std::vector<RecordedSample> r;
  double rate = 0;
  ASSERT_TRUE(readRecordingCsv(in, r, nullptr, &rate));
  EXPECT_NEAR(rate, 100.0, 1e-9);
  EXPECT_TRUE(r[0].scored);  // no scored column: everything counts
}

TEST(Recording, MalformedInputIsRejectedWithTheLine) {
  struct Case {
    const char* text;
    const char* message;
  } cases[] = {
      {"", "no header"},
      {"t_s,gyr_x_dps\n0,1\n", "no column gyr_y_dps"},
      {"t_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2\n0,0,0,0,0,0\n",
       "line 2: expected 7 fields, found 6"},
      {"# x\nt_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2\n0,0,0,abc,0,0,0\n",
       "line 3: 'abc' in column gyr_z_dps is not a number"},
      {"t_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2\n0,0,nan,0,0,0,0\n",
       "non-finite value in column gyr_y_dps"},
  };
  for (const Case& c : cases) {
    std::istringstream in(c.text);
    std::vector<RecordedSample> r;
    std::string error;
    EXPECT_FALSE(readRecordingCsv(in, r, &error));
    EXPECT_NE(error.find(c.message), std::string::npos) << error;
    EXPECT_TRUE(r.empty());
  }
  std::vector<RecordedSample> r;
  std::string error;
  EXPECT_FALSE(readRecordingCsvFile("/nonexistent/recording.csv", r, &error));
  EXPECT_NE(error.find("cannot open"), std::string::npos);
}

TEST(RecordingSampleSource, HoldsTheLatestSampleAndLoops) {
  std::vector<RecordedSample> r(4);
  for (size_t i = 0; i < r.size(); ++i) {
    r[i].t_s = 0.01 * static_cast<double>(i);
    r[i].gyr_dps[0] = static_cast<double>(i);
    r[i].acc_mps2[1] = 10.0 + static_cast<double>(i);
  }
  RecordingSampleSource looped(r, true), once(r, false);
  EXPECT_EQ(looped.sampleAt(0.0).gyr_dps[0], 0);
  EXPECT_EQ(looped.sampleAt(0.0099).gyr_dps[0], 0);
  EXPECT_EQ(looped.sampleAt(0.01).gyr_dps[0], 1);
  EXPECT_EQ(looped.sampleAt(0.035).acc_mps2[1], 13);
  EXPECT_EQ(looped.sampleAt(0.041).gyr_dps[0], 0);  // the loop
  EXPECT_EQ(looped.lastIndex(), 0u);
  EXPECT_EQ(looped.sampleAt(0.125).gyr_dps[0], 0);
  EXPECT_EQ(looped.sampleAt(0.135).gyr_dps[0], 1);
  EXPECT_EQ(once.sampleAt(1.0).gyr_dps[0], 3);  // holds the last sample
}
