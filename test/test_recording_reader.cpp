// The recording CSV reader (host/recording): the format, and every class of malformed file with
// the file, line and column its message names. Files are written into the test's temp folder.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "RecordingFile.h"

namespace {

const char* const kHeader = "t_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2";

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "vrduino_rec_" + std::to_string(::getpid()) + "_" + name;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = tempPath(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Reads text from a file and expects a RecordingError at line:column whose message contains part.
void expectError(const std::string& name, const std::string& text, std::size_t line, std::size_t column,
                 const std::string& part) {
  const std::string path = writeFile(name, text);
  try {
    vrrec::readRecording(path);
    FAIL() << name << ": no error";
  } catch (const vrrec::RecordingError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(part), std::string::npos) << e.what();
    const std::string where =
        line == 0 ? path + ": " : path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(where, 0), 0u) << e.what();
  }
  std::remove(path.c_str());
}

TEST(RecordingReader, ReadsColumnsByNameInAnyOrderAndKeepsComments) {
  const std::string path = writeFile(
      "order.csv",
      "# trial X; sample rate 200 Hz\n"
      "# second comment\n"
      "scored,acc_z_mps2,acc_y_mps2,acc_x_mps2,extra,gyr_z_dps,gyr_y_dps,gyr_x_dps,t_s,truth_z,truth_y,truth_x,truth_w\n"
      "0,3,2,1,whatever,6,5,4,0.0,0,0,0,1\n"
      "1, 3.5 ,2,1,,6,5,-4e-1,0.005,nan,nan,nan,nan\r\n"
      "\n"
      "# a comment between rows\n"
      "1,3,2,1,x,6,5,4,0.005,0.5,0.5,0.5,0.5\n");
  const vrrec::Recording r = vrrec::readRecording(path);
  ASSERT_EQ(r.samples.size(), 3u);
  ASSERT_EQ(r.comments.size(), 3u);
  EXPECT_EQ(r.comments[0], "trial X; sample rate 200 Hz");
  EXPECT_EQ(r.comments[2], "a comment between rows");
  EXPECT_DOUBLE_EQ(r.sampleRateHz(), 200.0);
  EXPECT_TRUE(r.hasTruth);
  EXPECT_TRUE(r.hasScored);
  EXPECT_FALSE(r.hasMag);
  const vrrec::RecordingSample& s = r.samples[1];
  EXPECT_DOUBLE_EQ(s.t, 0.005);
  EXPECT_DOUBLE_EQ(s.gyr[0], -0.4);
  EXPECT_DOUBLE_EQ(s.gyr[1], 5.0);
  EXPECT_DOUBLE_EQ(s.gyr[2], 6.0);
  EXPECT_DOUBLE_EQ(s.acc[0], 1.0);
  EXPECT_DOUBLE_EQ(s.acc[1], 2.0);
  EXPECT_DOUBLE_EQ(s.acc[2], 3.5);
  EXPECT_TRUE(s.scored);
  EXPECT_TRUE(std::isnan(s.truth[0]));
  EXPECT_FALSE(r.samples[0].scored);
  EXPECT_DOUBLE_EQ(r.samples[0].truth[0], 1.0);
  EXPECT_DOUBLE_EQ(r.samples[2].truth[3], 0.5);
  EXPECT_NE(r.name().find("order"), std::string::npos);
  EXPECT_EQ(r.name().find(".csv"), std::string::npos);
  std::remove(path.c_str());
}

TEST(RecordingReader, OptionalColumnsMayBeAbsent) {
  const vrrec::Recording r =
      vrrec::parseRecording(std::string(kHeader) + "\n0,1,2,3,0,9.81,0\n0.01,1,2,3,0,9.81,0\n", "mem.csv");
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_FALSE(r.hasTruth);
  EXPECT_FALSE(r.hasScored);
  EXPECT_FALSE(r.hasMag);
  EXPECT_TRUE(std::isnan(r.samples[0].truth[0]));
  EXPECT_FALSE(r.samples[0].scored);
  EXPECT_NEAR(r.sampleRateHz(), 100.0, 1e-9);  // no comment: from the time steps
}

TEST(RecordingReader, MagnetometerColumnsAreRead) {
  const vrrec::Recording r = vrrec::parseRecording(
      std::string(kHeader) + ",mag_x_uT,mag_y_uT,mag_z_uT\n0,1,2,3,0,9.81,0,15.5,-20,40\n", "mag.csv");
  ASSERT_TRUE(r.hasMag);
  EXPECT_DOUBLE_EQ(r.samples[0].mag[0], 15.5);
  EXPECT_DOUBLE_EQ(r.samples[0].mag[2], 40.0);
}

TEST(RecordingReader, CalibratedMagnetometerColumnsAreReadAndMayBeNan) {
  const vrrec::Recording r = vrrec::parseRecording(std::string(kHeader) +
                                                       ",mag_x_uT,mag_y_uT,mag_z_uT,magcal_x_uT,magcal_y_uT,magcal_z_uT\n"
                                                       "0,1,2,3,0,9.81,0,15.5,-20,40,nan,nan,nan\n"
                                                       "0.001,1,2,3,0,9.81,0,15.5,-20,40,10.25,-30,35\n",
                                                   "magcal.csv");
  ASSERT_TRUE(r.hasMag && r.hasMagCal);
  EXPECT_TRUE(std::isnan(r.samples[0].magCal[0]));
  EXPECT_DOUBLE_EQ(r.samples[1].magCal[0], 10.25);
  EXPECT_DOUBLE_EQ(r.samples[1].magCal[2], 35.0);
  EXPECT_DOUBLE_EQ(r.samples[1].mag[0], 15.5);  // the raw field stays apart
  const vrrec::Recording plain = vrrec::parseRecording(std::string(kHeader) + "\n0,1,2,3,0,9.81,0\n", "plain.csv");
  EXPECT_FALSE(plain.hasMagCal);
  EXPECT_TRUE(std::isnan(plain.samples[0].magCal[1]));
}

TEST(RecordingReader, EqualTimesAreAllowed) {
  const vrrec::Recording r =
      vrrec::parseRecording(std::string(kHeader) + "\n0.5,0,0,0,0,9.81,0\n0.5,0,0,0,0,9.81,0\n", "eq.csv");
  EXPECT_EQ(r.samples.size(), 2u);
}

TEST(RecordingReaderErrors, MissingFile) {
  const std::string path = tempPath("does_not_exist.csv");
  try {
    vrrec::readRecording(path);
    FAIL() << "no error";
  } catch (const vrrec::RecordingError& e) {
    EXPECT_EQ(e.line(), 0u);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(e.message().find("cannot open"), std::string::npos) << e.what();
  }
}

TEST(RecordingReaderErrors, FolderInsteadOfFile) {
  EXPECT_THROW(vrrec::readRecording(::testing::TempDir()), vrrec::RecordingError);
}

TEST(RecordingReaderErrors, MissingRequiredColumn) {
  expectError("missing.csv", "# c\nt_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_z_mps2\n0,0,0,0,0,9.8\n", 2, 1,
              "missing required column acc_y_mps2");
  expectError("missing_t.csv", "gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2\n0,0,0,0,9.8,0\n", 1, 1,
              "missing required column t_s");
}

TEST(RecordingReaderErrors, IncompleteOptionalGroups) {
  expectError("truth3.csv", std::string(kHeader) + ",truth_w,truth_x,truth_y\n0,0,0,0,0,9.8,0,1,0,0\n", 1, 1,
              "truth");
  expectError("mag2.csv", std::string(kHeader) + ",mag_x_uT,mag_y_uT\n0,0,0,0,0,9.8,0,1,0\n", 1, 1, "magnetometer");
  expectError("magcal2.csv", std::string(kHeader) + ",magcal_x_uT,magcal_z_uT\n0,0,0,0,0,9.8,0,1,0\n", 1, 1,
              "need all of magcal_x_uT, magcal_y_uT, magcal_z_uT");
  // A row's calibrated field is all nan (no calibration in use) or all numbers; nan starts at character 19.
  expectError("magcal_part.csv",
              std::string(kHeader) + ",magcal_x_uT,magcal_y_uT,magcal_z_uT\n0,0,0,0,0,9.8,0,1,nan,2\n", 2, 19,
              "partly nan calibrated field");
}

TEST(RecordingReaderErrors, DuplicateColumn) {
  // The duplicate name starts right after the standard header and its comma.
  const std::string header = std::string(kHeader) + ",gyr_y_dps";
  expectError("dup.csv", header + "\n0,0,0,0,0,9.8,0,0\n", 1, std::string(kHeader).size() + 2, "duplicate column gyr_y_dps");
}

TEST(RecordingReaderErrors, NonNumericField) {
  // Line 4 (comment, header, one good row); "0.01,0,abc": abc starts at character 8.
  expectError("word.csv", std::string("# c\n") + kHeader + "\n0,0,0,0,0,9.81,0\n0.01,0,abc,0,0,9.81,0\n", 4, 8,
              "non-numeric value 'abc' in column gyr_y_dps");
  expectError("empty_field.csv", std::string(kHeader) + "\n0,0,0,0,,9.81,0\n", 2, 9, "column acc_x_mps2");
  expectError("trailing.csv", std::string(kHeader) + "\n0,0,0,0,0,9.81x,0\n", 2, 11, "'9.81x'");
}

TEST(RecordingReaderErrors, NonFiniteValueOutsideTruth) {
  expectError("nan_gyr.csv", std::string(kHeader) + "\n0,nan,0,0,0,9.81,0\n", 2, 3, "non-finite value 'nan' in column gyr_x_dps");
  expectError("inf_acc.csv", std::string(kHeader) + "\n0,0,0,0,0,9.81,inf\n", 2, 16, "column acc_z_mps2");
  expectError("huge_t.csv", std::string(kHeader) + "\n1e999,0,0,0,0,9.81,0\n", 2, 1, "non-finite value '1e999' in column t_s");
  // Truth may be nan, but not infinite.
  expectError("inf_truth.csv", std::string(kHeader) + ",truth_w,truth_x,truth_y,truth_z\n0,0,0,0,0,9.81,0,inf,0,0,0\n", 2, 18,
              "column truth_w");
}

TEST(RecordingReaderErrors, WrongFieldCount) {
  expectError("few.csv", std::string(kHeader) + "\n0,0,0,0,0,9.81,0\n0.01,0,0,0,0,9.81\n", 3, 18,
              "expected 7 fields (as in the header), found 6");
  expectError("many.csv", std::string(kHeader) + "\n0,0,0,0,0,9.81,0,7\n", 2, 18, "found 8");
}

TEST(RecordingReaderErrors, TimeGoingBackwards) {
  expectError("back.csv", std::string(kHeader) + "\n0.00,0,0,0,0,9.81,0\n0.02,0,0,0,0,9.81,0\n0.01,0,0,0,0,9.81,0\n", 4, 1,
              "time goes backwards in column t_s");
}

TEST(RecordingReaderErrors, ScoredMustBeZeroOrOne) {
  expectError("scored.csv", std::string(kHeader) + ",scored\n0,0,0,0,0,9.81,0,2\n", 2, 18, "scored must be 0 or 1");
}

// issue 10: files as editors, spreadsheets and accidents make them.
TEST(RecordingReader, Utf8ByteOrderMarkIsSkipped) {
  const std::string path =
      writeFile("bom.csv", std::string("\xEF\xBB\xBF") + kHeader + "\n0,0.5,0,0,0,9.81,0\n0.01,0,0,0,0,9.81,0\n");
  const vrrec::Recording r = vrrec::readRecording(path);
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_EQ(r.samples[0].gyr[0], 0.5);
  std::remove(path.c_str());
  // Columns count after the mark (it is invisible in an editor); a BOM before a comment line too.
  expectError("bom_bad.csv", std::string("\xEF\xBB\xBF") + kHeader + "\n0,0,abc,0,0,9.81,0\n", 2, 5, "'abc'");
  expectError("bom_comment.csv", std::string("\xEF\xBB\xBF# c\n") + kHeader + "\n0,0,0,x,0,9.81,0\n", 3, 7, "'x'");
}

TEST(RecordingReaderErrors, NulByteIsReportedWhereItIs) {
  std::string text = std::string(kHeader) + "\n0,0,0,0,0,9.81,0\n0.01,0.2";
  text += '\0';
  text += "5,0,0,0,9.81,0\n";
  expectError("nul.csv", text, 3, 9, "NUL byte");
  // UTF-16 text: NUL after the first character.
  std::string utf16 = "\xFF\xFE";
  for (char c : std::string(kHeader) + "\n") {
    utf16 += c;
    utf16 += '\0';
  }
  expectError("utf16.csv", utf16, 1, 4, "UTF-16");
}

TEST(RecordingReaderErrors, OverlongLineIsRefusedWithoutReadingOn) {
  // One line of 10 MB digits: refused at the limit, in the file reader and the in-memory parser.
  const std::string text = std::string(kHeader) + "\n" + std::string(10u << 20, '7') + "\n0,0,0,0,0,9.81,0\n";
  expectError("long.csv", text, 2, vrrec::kMaxRecordingLineChars + 1, "line longer than 65536 characters");
  // Just at the limit: an ordinary (here non-numeric) field error instead.
  std::string field(vrrec::kMaxRecordingLineChars - std::string(",0,0,0,0,9.81,0").size(), '1');
  field[0] = 'x';
  expectError("limit.csv", std::string(kHeader) + "\n" + field + ",0,0,0,0,9.81,0\n", 2, 1, "non-numeric");
  try {
    vrrec::parseRecording(text, "mem.csv");
    FAIL();
  } catch (const vrrec::RecordingError& e) {
    EXPECT_NE(e.message().find("line longer"), std::string::npos) << e.what();
  }
}

TEST(RecordingReaderErrors, ValuesBeyondFloatRange) {
  expectError("1e39.csv", std::string(kHeader) + "\n0,0,1e39,0,0,9.81,0\n", 2, 5,
              "value '1e39' in column gyr_y_dps is beyond the float range");
  expectError("m1e39.csv", std::string(kHeader) + "\n0,0,0,0,0,9.81,-3.5e38\n", 2, 16, "column acc_z_mps2");
  expectError("t1e39.csv", std::string(kHeader) + "\n1e39,0,0,0,0,9.81,0\n", 2, 1, "column t_s");
  // The largest float is still a number.
  const std::string path = writeFile("3e38.csv", std::string(kHeader) + "\n0,3.4e38,0,0,0,9.81,0\n");
  EXPECT_EQ(vrrec::readRecording(path).samples[0].gyr[0], 3.4e38);
  std::remove(path.c_str());
}

TEST(RecordingReaderErrors, TruthMustBeAUnitQuaternionOrNan) {
  const std::string h = std::string(kHeader) + ",truth_w,truth_x,truth_y,truth_z\n";
  expectError("zero_truth.csv", h + "0,0,0,0,0,9.81,0,1,0,0,0\n0.01,0,0,0,0,9.81,0,0,0,0,0\n", 3, 21,
              "truth quaternion of length 0 ");
  expectError("tiny_truth.csv", h + "0,0,0,0,0,9.81,0,1e-9,0,0,1e-9\n", 2, 18, "must be a unit quaternion");
  expectError("long_truth.csv", h + "0,0,0,0,0,9.81,0,2,0,0,0\n", 2, 18, "length 2 ");
  // nan (a dropout, any component) and slightly unnormalised truth are accepted.
  const std::string path = writeFile("ok_truth.csv", h + "0,0,0,0,0,9.81,0,nan,nan,nan,nan\n0.01,0,0,0,0,9.81,0,0,0,0,nan\n"
                                                         "0.02,0,0,0,0,9.81,0,0.70711,0.7071,0,0\n");
  const vrrec::Recording r = vrrec::readRecording(path);
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_TRUE(std::isnan(r.samples[0].truth[0]) && std::isnan(r.samples[1].truth[1]));
  EXPECT_EQ(r.samples[2].truth[0], 0.70711);
  std::remove(path.c_str());
}

TEST(RecordingReaderErrors, NoHeaderOrNoSamples) {
  expectError("empty.csv", "", 0, 0, "no header");
  try {
    vrrec::parseRecording("# only a comment\n", "c.csv");
    FAIL();
  } catch (const vrrec::RecordingError& e) {
    EXPECT_NE(e.message().find("no header"), std::string::npos);
  }
  expectError("header_only.csv", std::string("# c\n") + kHeader + "\n", 2, 1, "no samples");
}

TEST(RecordingWriter, RoundTripsEveryColumn) {
  vrrec::Recording r;
  r.comments = {"source: test; sample rate 285.714286 Hz", "second"};
  r.hasMag = r.hasMagCal = r.hasTruth = r.hasScored = true;
  for (int i = 0; i < 5; ++i) {
    vrrec::RecordingSample s;
    s.t = 0.0035 * i;
    for (int k = 0; k < 3; ++k) {
      s.gyr[k] = -0.0611 * (i + 1) + k;
      s.acc[k] = 9.80665 / (k + 1.7);
      s.mag[k] = 15.8218 * k - i;
      s.magCal[k] = i == 0 ? std::nan("") : -7.125 * k + i;
    }
    for (int k = 0; k < 4; ++k) s.truth[k] = i == 2 ? std::nan("") : 0.5 + 0.01 * k - 1e-7 * i;  // about unit length
    s.scored = i % 2 == 1;
    r.samples.push_back(s);
  }
  std::ostringstream out;
  vrrec::writeRecording(out, r);
  const vrrec::Recording back = vrrec::parseRecording(out.str(), "back.csv");
  EXPECT_EQ(back.comments, r.comments);
  EXPECT_TRUE(back.hasMag && back.hasMagCal && back.hasTruth && back.hasScored);
  ASSERT_EQ(back.samples.size(), r.samples.size());
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const vrrec::RecordingSample &a = r.samples[i], &b = back.samples[i];
    EXPECT_EQ(a.t, b.t);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(a.gyr[k], b.gyr[k]);
      EXPECT_EQ(a.acc[k], b.acc[k]);
      EXPECT_EQ(a.mag[k], b.mag[k]);
      if (std::isnan(a.magCal[k])) {
        EXPECT_TRUE(std::isnan(b.magCal[k]));
      } else {
        EXPECT_EQ(a.magCal[k], b.magCal[k]);
      }
    }
    for (int k = 0; k < 4; ++k) {
      if (std::isnan(a.truth[k])) {
        EXPECT_TRUE(std::isnan(b.truth[k]));
      } else {
        EXPECT_EQ(a.truth[k], b.truth[k]);
      }
    }
    EXPECT_EQ(a.scored, b.scored);
  }
  EXPECT_NE(out.str().find("\n0.0035,"), std::string::npos) << "shortest exact form expected";
}

TEST(RecordingWriter, WritesOnlyTheColumnsItHasAndFileErrorsThrow) {
  vrrec::Recording r;
  r.samples.resize(2);
  r.samples[1].t = 0.01;
  std::ostringstream out;
  vrrec::writeRecording(out, r);
  EXPECT_EQ(out.str(), std::string(kHeader) + "\n0,0,0,0,0,0,0\n0.01,0,0,0,0,0,0\n");
  EXPECT_THROW(vrrec::writeRecordingFile(tempPath("no_such_dir/x.csv"), r), vrrec::RecordingError);
  const std::string path = tempPath("written.csv");
  vrrec::writeRecordingFile(path, r);
  EXPECT_EQ(vrrec::readRecording(path).samples.size(), 2u);
  std::remove(path.c_str());
}

}  // namespace
