// The filter registry of the tools (host/filters): options, and the gyro and comp filters run
// sample by sample on in-memory recordings.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "BuiltinFilters.h"
#include "FilterRegistry.h"
#include "VrduinoHeadTrackerSettings.h"
#include "VrduinoOrientationMath.h"

namespace {

// v rotated by q (sensor → world).
void rotate(const Quaternion& q, const float v[3], float out[3]) {
  const Quaternion r = Quaternion(0.0f, v[0], v[1], v[2]).rotate(q);
  out[0] = r.q[1];
  out[1] = r.q[2];
  out[2] = r.q[3];
}

// n samples at 100 Hz with a constant gyro and accelerometer.
vrrec::Recording constantRecording(std::size_t n, const double gyr[3], const double acc[3]) {
  vrrec::Recording r;
  for (std::size_t i = 0; i < n; ++i) {
    vrrec::RecordingSample s;
    s.t = 0.01 * static_cast<double>(i);
    for (int k = 0; k < 3; ++k) {
      s.gyr[k] = gyr[k];
      s.acc[k] = acc[k];
    }
    r.samples.push_back(s);
  }
  return r;
}

// 5 s at 200 Hz of a level board at rest whose field's horizontal part points along sensor +x
// (the mag_*_uT values; hasMag is left false), so a 9D filter turns +x to north, world -z.
vrrec::Recording levelInFieldAlongX() {
  vrrec::Recording rec;
  for (int i = 0; i < 1000; ++i) {
    vrrec::RecordingSample s;
    s.t = 0.005 * i;
    s.acc[1] = 9.81;
    s.mag[0] = 25.0;
    s.mag[1] = -43.3;
    rec.samples.push_back(s);
  }
  return rec;
}

// True when two runs gave bit-identical estimates.
bool identical(const std::vector<Quaternion>& a, const std::vector<Quaternion>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 4; ++k)
      if (a[i].q[k] != b[i].q[k]) return false;
  return true;
}

TEST(FilterRegistry, ListsTheFiltersWithSaneOptions) {
  ASSERT_NE(vrfilters::findFilter("gyro"), nullptr);
  ASSERT_NE(vrfilters::findFilter("comp"), nullptr);
  EXPECT_EQ(vrfilters::findFilter("no-such-filter"), nullptr);
  EXPECT_NE(vrfilters::findFilter(vrfilters::defaultFilterName()), nullptr);
  std::set<std::string> names;
  const std::string help = vrfilters::describeFilters();
  for (const vrfilters::FilterInfo& f : vrfilters::filterRegistry()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_FALSE(f.description.empty()) << f.name;
    EXPECT_NE(help.find("  " + f.name + "\n"), std::string::npos) << f.name;
    std::set<std::string> options;
    for (const vrfilters::FilterOption& o : f.options) {
      EXPECT_TRUE(options.insert(o.name).second) << f.name << " --" << o.name;
      EXPECT_FALSE(o.unit.empty()) << o.name;
      EXPECT_LE(o.minValue, o.defaultValue) << o.name;
      EXPECT_GE(o.maxValue, o.defaultValue) << o.name;
      EXPECT_TRUE(vrfilters::isFilterOption(o.name));
      EXPECT_NE(help.find("--" + o.name + " VALUE"), std::string::npos) << o.name;
    }
    // Every filter runs with its defaults.
    const double gyr[3] = {1.0, 2.0, 3.0}, acc[3] = {0.0, 9.81, 0.0};
    EXPECT_EQ(vrfilters::runFilter(f, {}, constantRecording(50, gyr, acc)).size(), 50u) << f.name;
  }
  EXPECT_FALSE(vrfilters::isFilterOption("no_such_option"));
}

TEST(FilterRegistry, ResolveOptionsFillsDefaultsAndChecksRanges) {
  const vrfilters::FilterInfo& comp = *vrfilters::findFilter("comp");
  EXPECT_DOUBLE_EQ(vrfilters::resolveOptions(comp, {}).at("alpha"), 0.9);
  const vrfilters::OptionValues v = vrfilters::resolveOptions(comp, {{"alpha", 0.99}, {"something_else", 5.0}});
  EXPECT_DOUBLE_EQ(v.at("alpha"), 0.99);
  EXPECT_EQ(v.count("something_else"), 0u);
  EXPECT_THROW(vrfilters::resolveOptions(comp, {{"alpha", 1.5}}), std::invalid_argument);
  EXPECT_THROW(vrfilters::resolveOptions(comp, {{"alpha", std::nan("")}}), std::invalid_argument);
  try {
    vrfilters::resolveOptions(comp, {{"alpha", -1.0}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--alpha"), std::string::npos) << e.what();
  }
}

TEST(FilterRegistry, ParseOptionValueAcceptsOnlyFiniteNumbers) {
  EXPECT_DOUBLE_EQ(vrfilters::parseOptionValue("alpha", "0.9995"), 0.9995);
  EXPECT_DOUBLE_EQ(vrfilters::parseOptionValue("alpha", "-2e-3"), -0.002);
  for (const char* bad : {"", "abc", "0.5x", "inf", "nan", "1e999"}) {
    EXPECT_THROW(vrfilters::parseOptionValue("alpha", bad), std::invalid_argument) << bad;
  }
}

TEST(LevelFromAccelerometer, TakesTheMeasuredUpToWorldUp) {
  const float cases[][3] = {{0.0f, 0.0f, 9.81f}, {0.0f, 9.81f, 0.0f}, {3.0f, -4.0f, 8.0f},
                            {0.0f, -9.81f, 0.0f}, {-9.0f, 0.1f, 0.0f}, {1e-3f, -9.8f, 1e-4f}};
  for (const auto& acc : cases) {
    const Quaternion q = vrfilters::levelFromAccelerometer(acc);
    float up[3];
    rotate(q, acc, up);
    const float n = std::sqrt(acc[0] * acc[0] + acc[1] * acc[1] + acc[2] * acc[2]);
    EXPECT_NEAR(up[0] / n, 0.0f, 1e-5f);
    EXPECT_NEAR(up[1] / n, 1.0f, 1e-5f);
    EXPECT_NEAR(up[2] / n, 0.0f, 1e-5f);
  }
  const float zero[3] = {0.0f, 0.0f, 0.0f};
  const Quaternion q = vrfilters::levelFromAccelerometer(zero);
  EXPECT_FLOAT_EQ(q.q[0], 1.0f);
}

TEST(GyrFilter, StartsLevelAndIntegratesTheRawRate) {
  // Sensor lying z-up, turning about its z (up) axis at 90 °/s for 1 s.
  const double gyr[3] = {0.0, 0.0, 90.0}, acc[3] = {0.0, 0.0, 9.81};
  const vrrec::Recording rec = constantRecording(101, gyr, acc);
  const std::vector<Quaternion> q = vrfilters::runFilter(*vrfilters::findFilter("gyro"), {}, rec);
  ASSERT_EQ(q.size(), 101u);
  const float z[3] = {0.0f, 0.0f, 1.0f}, x[3] = {1.0f, 0.0f, 0.0f};
  float up[3], x0[3], x1[3];
  rotate(q.back(), z, up);
  EXPECT_NEAR(up[1], 1.0f, 1e-5f);  // still level: z stays up
  rotate(q.front(), x, x0);
  rotate(q.back(), x, x1);
  // After 1 s, sensor x has turned 90° about world up: x0 · x1 = cos 90° = 0, x0 × x1 along +y.
  EXPECT_NEAR(x0[0] * x1[0] + x0[1] * x1[1] + x0[2] * x1[2], 0.0f, 1e-4f);
  EXPECT_NEAR(x0[2] * x1[0] - x0[0] * x1[2], 1.0f, 1e-4f);
}

TEST(GyrFilter, KeepsTheBias) {
  // At rest with a 10 °/s offset on the up axis: the gyro-only filter turns 10° per second.
  const double gyr[3] = {0.0, 10.0, 0.0}, acc[3] = {0.0, 9.81, 0.0};
  const std::vector<Quaternion> q = vrfilters::runFilter(*vrfilters::findFilter("gyro"), {}, constantRecording(201, gyr, acc));
  EXPECT_NEAR(2.0f * std::acos(std::fabs(q.back().q[0])) * vrmath::kDegPerRad, 20.0f, 1e-2f);
}

TEST(ComplementaryFilter, RemovesTheMeanOfTheFirst1000SamplesAsBias) {
  // At rest, level, with a gyro offset: alpha 1 (gyro only) must not move once the bias is removed.
  const double gyr[3] = {1.5, -2.0, 0.5}, acc[3] = {0.0, 9.81, 0.0};
  vrrec::Recording rec = constantRecording(3000, gyr, acc);
  const std::vector<Quaternion> q = vrfilters::runFilter(*vrfilters::findFilter("comp"), {{"alpha", 1.0}}, rec);
  EXPECT_NEAR(q.back().q[0], 1.0f, 1e-6f);
  // Only the first 1000 samples count: an offset that starts later is not removed.
  for (std::size_t i = 1000; i < rec.samples.size(); ++i) rec.samples[i].gyr[1] += 3.0;
  const std::vector<Quaternion> later = vrfilters::runFilter(*vrfilters::findFilter("comp"), {{"alpha", 1.0}}, rec);
  EXPECT_NEAR(2.0f * std::acos(std::fabs(later.back().q[0])) * vrmath::kDegPerRad, 60.0f, 0.05f);  // 3 °/s · 20 s
}

TEST(ComplementaryFilter, IsTheFirmwaresUpdateWithPerSampleAlpha) {
  // A tilted sensor, slowly turning, with a bias: the registry filter equals updateQuaternionComp
  // called sample by sample with the calibrated bias removed, from the identity.
  vrrec::Recording rec;
  for (int i = 0; i < 1500; ++i) {
    vrrec::RecordingSample s;
    s.t = 0.004 * i;
    s.gyr[0] = 0.3 + (i > 1000 ? 20.0 : 0.0);
    s.gyr[1] = -0.2;
    s.gyr[2] = 0.1 * std::sin(0.01 * i);
    s.acc[0] = 1.0;
    s.acc[1] = 9.0;
    s.acc[2] = 3.0;
    rec.samples.push_back(s);
  }
  const std::vector<Quaternion> q = vrfilters::runFilter(*vrfilters::findFilter("comp"), {{"alpha", 0.98}}, rec);
  float bias[3] = {0.0f, 0.0f, 0.0f};
  for (int i = 0; i < 1000; ++i)
    for (int k = 0; k < 3; ++k) bias[k] += static_cast<float>(rec.samples[i].gyr[k]) / 1000.0f;
  Quaternion expected;
  for (std::size_t i = 0; i < rec.samples.size(); ++i) {
    const vrrec::RecordingSample& s = rec.samples[i];
    const float gyr[3] = {static_cast<float>(s.gyr[0]) - bias[0], static_cast<float>(s.gyr[1]) - bias[1],
                          static_cast<float>(s.gyr[2]) - bias[2]};
    const float acc[3] = {static_cast<float>(s.acc[0]), static_cast<float>(s.acc[1]), static_cast<float>(s.acc[2])};
    updateQuaternionComp(expected, gyr, acc, i == 0 ? 0.0f : static_cast<float>(s.t - rec.samples[i - 1].t), 0.98f);
    for (int k = 0; k < 4; ++k) ASSERT_NEAR(q[i].q[k], expected.q[k], 2e-5f) << "sample " << i;
  }
}

TEST(ComplementaryFilter, ConvergesToTheTiltFromTheIdentity) {
  // Sensor lying z-up: the comp filter starts at the identity (90° off) and levels itself.
  const double gyr[3] = {0.0, 0.0, 0.0}, acc[3] = {0.0, 0.0, 9.81};
  const std::vector<Quaternion> q =
      vrfilters::runFilter(*vrfilters::findFilter("comp"), {{"alpha", 0.95}}, constantRecording(1500, gyr, acc));
  const float z[3] = {0.0f, 0.0f, 1.0f};
  float up0[3], up[3];
  rotate(q.front(), z, up0);
  rotate(q.back(), z, up);
  EXPECT_LT(up0[1], 0.2f);
  EXPECT_NEAR(up[1], 1.0f, 1e-4f);
}

TEST(RecommendedFilter, EverySettingIsAnOptionAndReachesTheTracker) {
  const vrfilters::FilterInfo* f = vrfilters::findFilter("recommended");
  if (f == nullptr) GTEST_SKIP() << "lib/HeadTracker not built";
  // One option per HeadTrackerSettings field (all Scalar) plus calibration_samples: a new field
  // needs a row in RecommendedFilter.cpp. The 9D settings (MagneticHeadingSettings) are options of
  // recommended-9d only, except enabled and samplePeriodS, which that filter sets itself; it adds
  // mag_rate_hz.
  const std::size_t magFields = sizeof(MagneticHeadingSettings) / sizeof(Scalar);
  EXPECT_EQ(f->options.size(), sizeof(HeadTrackerSettings) / sizeof(Scalar) - magFields + 1);
  const vrfilters::FilterInfo* nine = vrfilters::findFilter("recommended-9d");
  ASSERT_NE(nine, nullptr);
  EXPECT_EQ(nine->options.size(), sizeof(HeadTrackerSettings) / sizeof(Scalar) - 2 + 2);
  const HeadTrackerSettings defaults;
  const vrfilters::OptionValues v = vrfilters::resolveOptions(*f, {});
  EXPECT_DOUBLE_EQ(v.at("tau_acc_s"), static_cast<double>(defaults.tauAccS));
  EXPECT_DOUBLE_EQ(v.at("tau_bias_motion_s"), static_cast<double>(defaults.tauBiasMotionS));
  // Level for 5 s, then the accelerometer says the board is tilted 30° (the gyro says nothing
  // turned): after 3 s more, a 0.2 s tilt time constant has followed it, a 50 s one has not.
  vrrec::Recording rec;
  const float tilted[3] = {4.905f, 8.496f, 0.0f};
  for (int i = 0; i < 800; ++i) {
    vrrec::RecordingSample s;
    s.t = 0.01 * i;
    s.acc[0] = i < 500 ? 0.0 : static_cast<double>(tilted[0]);
    s.acc[1] = i < 500 ? 9.81 : static_cast<double>(tilted[1]);
    rec.samples.push_back(s);
  }
  float fast[3], slow[3];
  rotate(vrfilters::runFilter(*f, {{"tau_acc_s", 0.2}, {"tau_acc_rest_s", 0.2}}, rec).back(), tilted, fast);
  rotate(vrfilters::runFilter(*f, {{"tau_acc_s", 50.0}, {"tau_acc_rest_s", 50.0}}, rec).back(), tilted, slow);
  // The measured gravity, rotated into the world, should point up (+y).
  EXPECT_GT(fast[1] / 9.81f, 0.999f);
  EXPECT_LT(slow[1] / 9.81f, 0.95f);
}

TEST(RecommendedFilter, NineDReadsTheMagnetometerColumnsAndIsThe6DTrackerWithoutThem) {
  const vrfilters::FilterInfo* six = vrfilters::findFilter("recommended");
  const vrfilters::FilterInfo* nine = vrfilters::findFilter("recommended-9d");
  if (six == nullptr || nine == nullptr) GTEST_SKIP() << "lib/HeadTracker not built";
  vrrec::Recording rec = levelInFieldAlongX();
  const std::vector<Quaternion> q6 = vrfilters::runFilter(*six, {}, rec);
  ASSERT_TRUE(identical(q6, vrfilters::runFilter(*nine, {}, rec)));  // hasMag false: the 6D tracker
  rec.hasMag = true;
  const std::vector<Quaternion> q9 = vrfilters::runFilter(*nine, {}, rec);
  const float x[3] = {1.0f, 0.0f, 0.0f};
  float w6[3], w9[3];
  rotate(q6.back(), x, w6);
  rotate(q9.back(), x, w9);
  EXPECT_NEAR(w6[0], 1.0f, 1e-3f);   // 6D: heading 0, sensor x stays world x
  EXPECT_NEAR(w9[2], -1.0f, 1e-3f);  // 9D: sensor x (the field's horizontal part) is north, world -z
  EXPECT_NEAR(w9[1], 0.0f, 1e-3f);   // level as before
}

TEST(RecommendedFilter, NineDSaysWhenItRanAs6D) {
  const vrfilters::FilterInfo* six = vrfilters::findFilter("recommended");
  const vrfilters::FilterInfo* nine = vrfilters::findFilter("recommended-9d");
  if (six == nullptr || nine == nullptr) GTEST_SKIP() << "lib/HeadTracker not built";
  vrrec::Recording rec = levelInFieldAlongX();
  rec.hasMag = true;
  const std::vector<Quaternion> q6 = vrfilters::runFilter(*six, {}, rec);
  const auto same = [&](const std::vector<Quaternion>& q) { return identical(q6, q); };
  std::string note = "x";
  // BROAD's kind: mag_*_uT calibrated by the IMU's maker; used, nothing to say.
  EXPECT_FALSE(same(vrfilters::runFilter(*nine, {}, rec, &note)));
  EXPECT_EQ(note, "");
  // A bridge recording from before the magcal columns: the raw field is not used.
  rec.comments = {"VRduino recording from /dev/ttyACM0, started 2026-12-01T10:00:00.000Z, RAW stream (1000 Hz nominal)"};
  EXPECT_TRUE(same(vrfilters::runFilter(*nine, {}, rec, &note)));
  EXPECT_NE(note.find("raw field"), std::string::npos) << note;
  // magcal columns that are nan throughout: 6D, and said so.
  rec.hasMagCal = true;
  EXPECT_TRUE(same(vrfilters::runFilter(*nine, {}, rec, &note)));
  EXPECT_NE(note.find("nan throughout"), std::string::npos) << note;
  // The 6D filter never has a note.
  vrfilters::runFilter(*six, {}, rec, &note);
  EXPECT_EQ(note, "");
}

TEST(RecommendedFilter, NineDPrefersTheBoardsCalibratedFieldAndTakesNanAsNoSample) {
  const vrfilters::FilterInfo* six = vrfilters::findFilter("recommended");
  const vrfilters::FilterInfo* nine = vrfilters::findFilter("recommended-9d");
  if (six == nullptr || nine == nullptr) GTEST_SKIP() << "lib/HeadTracker not built";
  // Level and still for 5 s at 200 Hz, as a VRduino records it: mag_*_uT the raw field, whose
  // horizontal part points along sensor +z (hard iron), magcal_*_uT the calibrated one, along +x.
  vrrec::Recording rec = levelInFieldAlongX();
  rec.hasMag = rec.hasMagCal = true;
  for (vrrec::RecordingSample& s : rec.samples) {
    for (int k = 0; k < 3; ++k) s.magCal[k] = s.mag[k];  // calibrated: along +x
    s.mag[0] = 0.0;  // raw: along +z
    s.mag[2] = 25.0;
  }
  const float x[3] = {1.0f, 0.0f, 0.0f};
  float w[3];
  rotate(vrfilters::runFilter(*nine, {}, rec).back(), x, w);
  EXPECT_NEAR(w[2], -1.0f, 1e-3f);  // the calibrated field's horizontal part (+x) is north
  // The board had no calibration in use (nan): no field at all, the 6D tracker.
  for (auto& s : rec.samples)
    for (double& v : s.magCal) v = std::nan("");
  ASSERT_TRUE(identical(vrfilters::runFilter(*six, {}, rec), vrfilters::runFilter(*nine, {}, rec)));
}

}  // namespace
