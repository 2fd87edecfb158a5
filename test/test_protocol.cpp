// SerialProtocol: command bytes, the exact text of every line (golden lines shared with the web
// tests), and the number formatter against the C library's exact decimal conversion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "VrduinoLineWriter.h"
#include "VrduinoSerialProtocol.h"

using protocol::Command;
using protocol::StreamMode;

namespace {

std::string fixedText(float v, int decimals) {
  char buf[LineWriter::kMaxNumberChars + 1];
  const size_t n = formatFixed(buf, sizeof buf, v, decimals);
  EXPECT_EQ(n, std::strlen(buf));
  return std::string(buf);
}

std::vector<float> parseFloats(const std::string& text) {
  std::vector<float> out;
  std::istringstream in(text);
  std::string tok;
  while (in >> tok) out.push_back(std::strtof(tok.c_str(), nullptr));
  return out;
}

std::vector<uint32_t> parseFirstUnsigned(const std::string& text) {
  return {static_cast<uint32_t>(std::strtoul(text.c_str(), nullptr, 10))};
}

// Formats VALUES as KIND and returns the line without its '\n' ("" if the formatter failed).
std::string formatKind(const std::string& kind, const std::string& values) {
  char buf[protocol::kMaxLineChars];
  const std::vector<float> v = parseFloats(values);
  size_t n = 0;
  auto need = [&](size_t count) { return v.size() == count; };
  if (kind == "INFO_RATE" && need(1)) {
    n = protocol::formatReadsPerSecond(buf, sizeof buf, parseFirstUnsigned(values)[0]);
  } else if (kind == "GYR_BIAS" && need(3)) {
    n = protocol::formatGyrBias(buf, sizeof buf, v.data());
  } else if (kind == "GYR_VAR" && need(3)) {
    n = protocol::formatGyrVariance(buf, sizeof buf, v.data());
  } else if (kind == "ACC_BIAS" && need(3)) {
    n = protocol::formatAccBias(buf, sizeof buf, v.data());
  } else if (kind == "ACC_VAR" && need(3)) {
    n = protocol::formatAccVariance(buf, sizeof buf, v.data());
  } else if (kind == "FLAT" && need(3)) {
    n = protocol::formatFlat(buf, sizeof buf, v[0], v[1], v[2]);
  } else if (kind == "EA" && need(3)) {
    n = protocol::formatEulerAcc(buf, sizeof buf, v.data());
  } else if (kind == "GYR" && need(3)) {
    n = protocol::formatGyr(buf, sizeof buf, v.data());
  } else if (kind == "ACC" && need(3)) {
    n = protocol::formatAcc(buf, sizeof buf, v.data());
  } else if ((kind == "QG" || kind == "QC" || kind == "QH") && need(4)) {
    const Quaternion q(v[0], v[1], v[2], v[3]);
    n = kind == "QG"   ? protocol::formatQuaternionGyr(buf, sizeof buf, q)
        : kind == "QC" ? protocol::formatQuaternionComp(buf, sizeof buf, q)
                       : protocol::formatQuaternionHead(buf, sizeof buf, q);
  } else if (kind == "RAW" && (need(7) || need(10) || need(13))) {
    n = protocol::formatRaw(buf, sizeof buf, parseFirstUnsigned(values)[0], &v[1], &v[4],
                            v.size() >= 10 ? &v[7] : nullptr, v.size() >= 13 ? &v[10] : nullptr);
  } else if (kind == "HEAD" && need(12)) {
    const Quaternion h(v[1], v[2], v[3], v[4]);
    const Quaternion c(v[5], v[6], v[7], v[8]);
    n = protocol::formatHead(buf, sizeof buf, parseFirstUnsigned(values)[0], h, c, &v[9]);
  } else {
    ADD_FAILURE() << "unknown kind or wrong value count: " << kind << "|" << values;
    return "";
  }
  EXPECT_GT(n, 0u);
  EXPECT_EQ(n, std::strlen(buf));
  if (n == 0 || buf[n - 1] != '\n') {
    ADD_FAILURE() << "line does not end in \\n: " << buf;
    return "";
  }
  return std::string(buf, n - 1);
}

}  // namespace

TEST(ProtocolGolden, EveryGoldenLineIsFormattedExactly) {
  std::ifstream in(VRDUINO_TEST_DATA_DIR "/protocol-golden.txt");
  ASSERT_TRUE(in.good()) << "missing test/data/protocol-golden.txt";
  std::string line;
  int cases = 0;
  std::vector<std::string> kinds;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t a = line.find('|');
    const size_t b = line.find('|', a + 1);
    ASSERT_NE(a, std::string::npos) << line;
    ASSERT_NE(b, std::string::npos) << line;
    const std::string kind = line.substr(0, a);
    const std::string values = line.substr(a + 1, b - a - 1);
    const std::string expected = line.substr(b + 1);
    EXPECT_EQ(formatKind(kind, values), expected) << "golden: " << line;
    if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) kinds.push_back(kind);
    ++cases;
  }
  // Every line kind of docs/protocol.md is covered, each by several cases.
  EXPECT_EQ(kinds.size(), 14u);
  EXPECT_GE(cases, 3 * 14);
}

TEST(ProtocolCommands, EveryByteHasTheDocumentedMeaning) {
  for (int byte = -1; byte < 256; ++byte) {
    const Command c = protocol::parseCommand(byte);
    if (byte >= '0' && byte <= '7') {
      EXPECT_EQ(c.type, Command::SetMode) << byte;
      EXPECT_EQ(static_cast<int>(c.mode), byte - '0');
    } else if (byte == 'r') {
      EXPECT_EQ(c.type, Command::Reset);
    } else if (byte == 'b') {
      EXPECT_EQ(c.type, Command::Bias);
    } else if (byte == 'm') {
      EXPECT_EQ(c.type, Command::MagCalibration);
    } else if (byte == '?') {
      EXPECT_EQ(c.type, Command::Help);
    } else {
      EXPECT_EQ(c.type, Command::None) << "byte " << byte << " must be ignored";
    }
  }
}

TEST(ProtocolCommands, ModeNamesAndAcknowledgement) {
  const char* names[] = {"INFO", "FLAT", "THREED", "GYR", "ACC", "QC", "RAW", "HEAD"};
  for (int m = 0; m < protocol::kStreamModeCount; ++m) {
    const StreamMode mode = static_cast<StreamMode>(m);
    EXPECT_STREQ(protocol::streamModeName(mode), names[m]);
    char buf[64];
    ASSERT_GT(protocol::formatModeAck(buf, sizeof buf, mode), 0u);
    EXPECT_EQ(std::string(buf), "# mode: " + std::to_string(m) + " " + names[m] + "\n");
  }
}

TEST(ProtocolCommands, HelpIsCommentLinesNamingEveryCommand) {
  const std::string help = protocol::kHelpText;
  ASSERT_FALSE(help.empty());
  EXPECT_EQ(help.back(), '\n');
  std::istringstream in(help);
  std::string line;
  while (std::getline(in, line)) EXPECT_EQ(line.rfind("# ", 0), 0u) << line;
  for (const char* word : {"0 INFO", "1 FLAT", "2 THREED", "3 GYR", "4 ACC", "5 QC", "6 RAW", "7 HEAD", "r: ", "b: ", "?: "})
    EXPECT_NE(help.find(word), std::string::npos) << word;
}

TEST(NumberFormat, SpecialValuesAndSignOfZero) {
  EXPECT_EQ(fixedText(0.0f, 3), "0.000");
  EXPECT_EQ(fixedText(-0.0f, 3), "0.000");
  EXPECT_EQ(fixedText(-0.0004f, 3), "0.000");
  EXPECT_EQ(fixedText(-0.0006f, 3), "-0.001");
  EXPECT_EQ(fixedText(NAN, 3), "nan");
  EXPECT_EQ(fixedText(-NAN, 3), "nan");
  EXPECT_EQ(fixedText(INFINITY, 3), "inf");
  EXPECT_EQ(fixedText(-INFINITY, 3), "-inf");
  EXPECT_EQ(fixedText(2.5f, 0), "3");
  EXPECT_EQ(fixedText(-2.5f, 0), "-3");
  EXPECT_EQ(fixedText(0.4f, 0), "0");
  EXPECT_EQ(fixedText(1.0f, 9), "1.000000000");
  EXPECT_EQ(fixedText(1e-45f, 9), "0.000000000");  // smallest subnormal
  EXPECT_EQ(fixedText(16777216.0f, 2), "16777216.00");
  EXPECT_EQ(fixedText(1.5f, 12), "1.500000000");  // more than kMaxDecimals → kMaxDecimals
  EXPECT_EQ(fixedText(1.5f, -1), "2");             // fewer than 0 → 0
}

// The exact decimal expansion of a float, as glibc's printf gives it for its double value, is the
// reference; only exact ties (printf rounds them to even) and the sign of zero may differ.
TEST(NumberFormat, MatchesExactDecimalConversionOnMillionsOfFloats) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<uint32_t> bits;
  int checked = 0;
  for (int i = 0; i < 400000; ++i) {
    uint32_t b = bits(rng);
    if (i % 4 == 1) b = (b & 0x807FFFFFu) | ((100u + (b % 60u)) << 23);  // |v| in 2^-27 .. 2^32
    float v;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) continue;
    const int d = static_cast<int>(b % 10u);
    char ref[400];
    std::snprintf(ref, sizeof ref, "%.*f", d, static_cast<double>(v));
    std::string expected = ref;
    if (expected[0] == '-' && expected.find_first_not_of("-0.") == std::string::npos) expected.erase(0, 1);
    const std::string got = fixedText(v, d);
    if (got != expected) {
      // Allowed only for an exact tie: v·10^d has fractional part exactly 1/2.
      const long double scaled = std::fabs(static_cast<long double>(v)) * std::pow(10.0L, d);
      ASSERT_EQ(scaled - std::floor(scaled), 0.5L) << "v=" << v << " d=" << d << " got " << got << " printf " << ref;
    }
    ++checked;
  }
  EXPECT_GT(checked, 300000);
}

TEST(NumberFormat, LargestFloatsPrintInFull) {
  char ref[400];
  std::snprintf(ref, sizeof ref, "%.3f", static_cast<double>(3.4028235e38f));
  EXPECT_EQ(fixedText(3.4028235e38f, 3), ref);
  EXPECT_EQ(fixedText(-3.4028235e38f, 9), "-" + std::string(ref).substr(0, std::strlen(ref) - 3) + "000000000");
  EXPECT_EQ(fixedText(-3.4028235e38f, 9).size(), LineWriter::kMaxNumberChars);
  EXPECT_EQ(fixedText(18446744073709551616.0f, 0), "18446744073709551616");  // 2^64
  EXPECT_EQ(fixedText(4294967296.0f, 1), "4294967296.0");                    // 2^32
}

TEST(LineWriter, OverflowGivesAnEmptyLineNeverATruncatedOne) {
  char buf[8];
  LineWriter w(buf, sizeof buf);
  w.text("GYR:").space().fixed(12.5f, 3);
  EXPECT_TRUE(w.overflowed());
  EXPECT_EQ(w.finishLine(), 0u);
  EXPECT_STREQ(buf, "");
  const Scalar v[3] = {1.0f, 2.0f, 3.0f};
  EXPECT_EQ(protocol::formatGyr(buf, sizeof buf, v), 0u);
  EXPECT_STREQ(buf, "");
  char exact[sizeof "GYR: 1.000 2.000 3.000\n"];
  EXPECT_EQ(protocol::formatGyr(exact, sizeof exact, v), sizeof exact - 1);
  EXPECT_EQ(protocol::formatGyr(exact, sizeof exact - 1, v), 0u);
  // formatFixed alike: "12.500" needs 7 chars with its NUL; in 6 it gives 0 and an empty string.
  char number[7];
  EXPECT_EQ(formatFixed(number, sizeof number, 12.5f, 3), 6u);
  EXPECT_STREQ(number, "12.500");
  EXPECT_EQ(formatFixed(number, sizeof number - 1, 12.5f, 3), 0u);
  EXPECT_STREQ(number, "");
}

// "The text is always NUL-terminated (capacity ≥ 1)": also before anything is written, in a buffer
// of one char (room for the NUL only) as in a larger one.
TEST(LineWriter, AWriterHoldsAnEmptyStringBeforeAnythingIsWritten) {
  for (const size_t capacity : {size_t{1}, size_t{2}, size_t{16}}) {
    char buf[16];
    std::memset(buf, 'x', sizeof buf);
    const LineWriter w(buf, capacity);
    EXPECT_STREQ(w.c_str(), "") << capacity;
    EXPECT_EQ(w.length(), 0u);
    EXPECT_EQ(buf[1], 'x') << capacity << ": wrote beyond the NUL";
  }
}

TEST(LineWriter, IntegersAndHex) {
  char buf[64];
  LineWriter w(buf, sizeof buf);
  w.text("t=").unsignedInt(0).space().unsignedInt(4294967295u).text(" 0x").hexByte(0x0A).space().hexByte(0xF3);
  EXPECT_EQ(w.finishLine(), std::strlen("t=0 4294967295 0x0A F3\n"));
  EXPECT_STREQ(buf, "t=0 4294967295 0x0A F3\n");
}

TEST(ProtocolLines, TheWorstCaseLineFitsTheDocumentedBufferSize) {
  char buf[protocol::kMaxLineChars];
  const Quaternion big(-3.4028235e38f, -3.4028235e38f, -3.4028235e38f, -3.4028235e38f);
  const Scalar r[3] = {-3.4028235e38f, -3.4028235e38f, -3.4028235e38f};
  const size_t n = protocol::formatHead(buf, sizeof buf, 4294967295u, big, big, r);
  EXPECT_EQ(n + 1, sizeof buf);  // exactly the worst case: fits, with no byte to spare
  EXPECT_GT(protocol::formatRaw(buf, sizeof buf, 4294967295u, r, r), 0u);
  const Scalar g[3] = {-3.4028235e38f, -3.4028235e38f, -3.4028235e38f};
  EXPECT_GT(protocol::formatGyrVariance(buf, sizeof buf, g), 0u);
}

TEST(ProtocolLines, RawWithTheMagnetometerAndItsCalibrationStaysShorterThanHead) {
  char buf[protocol::kMaxLineChars];
  const Scalar r[3] = {-3.4028235e38f, -3.4028235e38f, -3.4028235e38f};
  const size_t n = protocol::formatRaw(buf, sizeof buf, 4294967295u, r, r, r, r);
  ASSERT_GT(n, 0u);
  // The magnetometer fields are clamped to ±99999.99 µT (the AK8963 measures ±4912 µT).
  EXPECT_NE(std::string(buf).find(" -99999.99 -99999.99 -99999.99 -99999.99 -99999.99 -99999.99\n"), std::string::npos) << buf;
  EXPECT_LT(n, sizeof buf - 100);
  const Scalar g[3] = {0.5f, 0, 0}, a[3] = {0, 9.81f, 0}, m[3] = {19.25f, -70.36f, 1e30f};
  const Scalar c[3] = {-21.4f, 43.3f, -4912.125f};
  ASSERT_GT(protocol::formatRaw(buf, sizeof buf, 1000, g, a, m), 0u);
  EXPECT_STREQ(buf, "RAW 1000 0.500 0.000 0.000 0.0000 9.8100 0.0000 19.25 -70.36 99999.99\n");
  ASSERT_GT(protocol::formatRaw(buf, sizeof buf, 1000, g, a, m, c), 0u);
  EXPECT_STREQ(buf, "RAW 1000 0.500 0.000 0.000 0.0000 9.8100 0.0000 19.25 -70.36 99999.99 -21.40 43.30 -4912.13\n");
  ASSERT_GT(protocol::formatRaw(buf, sizeof buf, 1000, g, a, nullptr, c), 0u);
  EXPECT_STREQ(buf, "RAW 1000 0.500 0.000 0.000 0.0000 9.8100 0.0000\n") << "calibrated only with raw";
}

TEST(ProtocolLines, MagInfoLine) {
  char buf[protocol::kMaxLineChars];
  ASSERT_GT(protocol::formatMagInfo(buf, sizeof buf, protocol::MagState::None, 1.0f, 2.0f), 0u);
  EXPECT_STREQ(buf, "MAG: none\n");
  ASSERT_GT(protocol::formatMagInfo(buf, sizeof buf, protocol::MagState::Uncalibrated, 74.456f, 70.694f), 0u);
  EXPECT_STREQ(buf, "MAG: uncalibrated 74.46 70.69\n");
  ASSERT_GT(protocol::formatMagInfo(buf, sizeof buf, protocol::MagState::Calibrated, 49.98f, -61.375f), 0u);
  EXPECT_STREQ(buf, "MAG: calibrated 49.98 -61.38\n");
  ASSERT_GT(protocol::formatMagInfo(buf, sizeof buf, protocol::MagState::Unused, 49.98f, 61.375f), 0u);
  EXPECT_STREQ(buf, "MAG: unused 49.98 61.38\n") << "a 6D build";
  const Scalar nan = std::nanf("");
  ASSERT_GT(protocol::formatMagInfo(buf, sizeof buf, protocol::MagState::Calibrated, nan, 3e38f), 0u);
  EXPECT_STREQ(buf, "MAG: calibrated nan 99999.99\n");
}
