// MagFitMonitor (lib/Calibration): whether the magnetometer calibration in use still fits the board.
// Calibrated readings are made here: the field (50 µT) in random directions of the board, with
// noise, plus whatever the calibration did not remove.
#include <gtest/gtest.h>

#include <cmath>

#include "VrduinoMagFitMonitor.h"
#include "support/SeededRandom.h"

namespace {

struct Readings {
  double fieldUt = 50.0;
  double leftOverOffsetUt[3] = {0.0, 0.0, 0.0};  // what the calibration did not remove
  double noiseUt = 0.3;
  SeededRandom rng{11};
  // The board turns slowly: a new direction every 50 readings (0.5 s at 100 Hz).
  double direction[3] = {1.0, 0.0, 0.0};
  int n = 0;
  void next(Scalar out[3]) {
    if (n++ % 50 == 0) rng.unitVector3(direction);
    for (int i = 0; i < 3; ++i)
      out[i] = static_cast<Scalar>(fieldUt * direction[i] + leftOverOffsetUt[i] + rng.uniform(-noiseUt, noiseUt));
  }
};

// Readings until the monitor reports a misfit (its index), or -1 after `count`.
int firstMisfit(MagFitMonitor& m, Readings& r, int count) {
  for (int i = 0; i < count; ++i) {
    Scalar v[3];
    r.next(v);
    if (m.add(v)) return i;
  }
  return -1;
}

}  // namespace

TEST(MagFitMonitor, AFittingCalibrationIsNeverAMisfit) {
  MagFitMonitor m;
  Readings r;
  EXPECT_EQ(firstMisfit(m, r, 60000), -1);  // 10 minutes at 100 Hz, every direction many times
  EXPECT_FALSE(m.misfit());
  // A place where the field is weaker (another room): the same in every direction, still a fit.
  r.fieldUt = 35.0;
  EXPECT_EQ(firstMisfit(m, r, 30000), -1);
  // An offset left over below the limit: 4 µT is at most 16 % between opposite directions (limit 20 %).
  r.fieldUt = 50.0;
  r.leftOverOffsetUt[2] = 4.0;
  MagFitMonitor fresh;
  EXPECT_EQ(firstMisfit(fresh, r, 60000), -1);
}

TEST(MagFitMonitor, AnOffsetTheCalibrationDoesNotRemoveIsFound) {
  // A speaker magnet fixed to the board after its calibration: 8 µT along y. Facing along +y the
  // field reads about 58 µT, facing −y about 42 µT (32 %); the bins in between less apart.
  MagFitMonitor m;
  Readings r;
  r.leftOverOffsetUt[1] = 8.0;
  const int at = firstMisfit(m, r, 60000);
  ASSERT_GE(at, 0);
  EXPECT_TRUE(m.misfit());
  // Not before the second set (from 10 s on) had 2 s of readings in two bins that differ.
  EXPECT_GE(at, 1000 + 2 * 200);
  EXPECT_LT(at, 18000);  // within three minutes of turning every way (here: 86 s)
  const double high = static_cast<double>(m.highMicroTesla()), low = static_cast<double>(m.lowMicroTesla());
  EXPECT_GT((high - low) / (0.5 * (high + low)), static_cast<double>(m.settings().maxDifference));
  EXPECT_LT(high, 60.0);
  EXPECT_GT(low, 40.0);
  // Reported once; clear() (a new calibration) starts again.
  EXPECT_EQ(firstMisfit(m, r, 1000), -1);
  EXPECT_TRUE(m.misfit());
  m.clear();
  EXPECT_FALSE(m.misfit());
  EXPECT_EQ(m.highMicroTesla(), 0.0f);
}

TEST(MagFitMonitor, AMagnetNearForAWhileIsNotAMisfit) {
  // The right calibration; for 8 s a magnet adds 20 µT (40 %) to whatever the board reads, once
  // early and once late: each time inside one of the 10 s windows, so in one set only.
  for (int startS : {12, 151}) {
    SCOPED_TRACE(startS);
    MagFitMonitor m;
    Readings r;
    for (int i = 0; i < 30000; ++i) {
      Scalar v[3];
      r.next(v);
      if (i >= startS * 100 && i < (startS + 8) * 100)
        for (Scalar& c : v) c *= static_cast<Scalar>(1.0 + 20.0 / 50.0);
      ASSERT_FALSE(m.add(v)) << i;
    }
  }
  // The construction can fail: the same magnet for a whole minute is in both sets.
  MagFitMonitor m;
  Readings r;
  bool found = false;
  for (int i = 0; i < 30000 && !found; ++i) {
    Scalar v[3];
    r.next(v);
    if (i >= 1200 && i < 7200 && v[1] > 0.0f)  // the magnet pulls when the board faces +y
      for (Scalar& c : v) c *= static_cast<Scalar>(1.0 + 20.0 / 50.0);
    found = m.add(v);
  }
  EXPECT_TRUE(found);
}

TEST(MagFitMonitor, IgnoresReadingsThatAreNoField) {
  MagFitMonitor m;
  const Scalar nan = std::nanf(""), inf = INFINITY;
  const Scalar bad[][3] = {{nan, 0, 0}, {inf, 0, 0}, {0, 0, 0}, {0.1f, 0.1f, 0.1f}, {3e38f, 3e38f, 3e38f}};
  for (int k = 0; k < 1000; ++k)
    for (const auto& v : bad) EXPECT_FALSE(m.add(v));
  EXPECT_FALSE(m.misfit());
  // Afterwards good readings still count as usual.
  Readings r;
  r.leftOverOffsetUt[0] = 10.0;
  EXPECT_GE(firstMisfit(m, r, 60000), 0);
}
