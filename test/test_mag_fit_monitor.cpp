// MagFitMonitor (lib/Calibration): whether the magnetometer calibration in use still fits the board.
// Calibrated readings are made here: the field (50 µT) in random directions of the board, with
// noise, plus whatever the calibration did not remove.
#include <gtest/gtest.h>

#include <cmath>

#include "VrduinoDirectionBins.h"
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

// The board faces +y and −y in turn (2.5 s each, the field 50 µT), and a disturbance that depends
// on the way it faces, like a misfit (+40 % while it faces +y: a magnet near it on that side), lasts
// until untilS. Returns the reading that shows a misfit, or -1 after 60 s.
int firstMisfitWithDisturbanceUntil(double untilS) {
  MagFitMonitor m;
  SeededRandom rng(5);
  for (int i = 0; i < 6000; ++i) {
    const bool facingPlusY = (i / 250) % 2 == 0;
    const double t = i * 0.01;
    const double norm = 50.0 * (facingPlusY && t < untilS ? 1.4 : 1.0);
    // Along ±(0.1, 1, 0.1): each way stays inside one direction bin.
    const double sign = facingPlusY ? 1.0 : -1.0, k = norm / std::sqrt(1.02);
    const Scalar v[3] = {static_cast<Scalar>(sign * 0.1 * k + rng.uniform(-0.3, 0.3)),
                         static_cast<Scalar>(sign * k + rng.uniform(-0.3, 0.3)),
                         static_cast<Scalar>(sign * 0.1 * k + rng.uniform(-0.3, 0.3))};
    if (m.add(v)) return i;
  }
  return -1;
}

TEST(MagFitMonitor, ADisturbanceSeenByOneSetIsNotAMisfitSeenByBothItIs) {
  // 0..10 s is the first window (one set), 10..20 s the second (the other set).
  EXPECT_EQ(firstMisfitWithDisturbanceUntil(10.0), -1);
  // The same disturbance 10 s longer reaches the other set: a misfit as soon as that set has 2 s
  // of readings facing each way.
  const int at = firstMisfitWithDisturbanceUntil(20.0);
  EXPECT_GE(at, 1000);
  EXPECT_LT(at, 2000);
}

TEST(MagFitMonitor, IgnoresReadingsThatAreNoField) {
  // Bad readings between the good ones change nothing: the misfit comes at the same good reading
  // as without them.
  const Scalar nan = std::nanf(""), inf = INFINITY;
  const Scalar bad[][3] = {{nan, 0, 0}, {inf, 0, 0}, {0, 0, 0}, {0.1f, 0.1f, 0.1f}, {3e38f, 3e38f, 3e38f}};
  MagFitMonitor clean, mixed;
  Readings a, b;
  a.leftOverOffsetUt[0] = b.leftOverOffsetUt[0] = 10.0;
  int cleanAt = -1, mixedAt = -1;
  for (int i = 0; i < 60000 && (cleanAt < 0 || mixedAt < 0); ++i) {
    Scalar v[3];
    a.next(v);
    if (clean.add(v) && cleanAt < 0) cleanAt = i;
    for (const auto& x : bad) EXPECT_FALSE(mixed.add(x));
    b.next(v);
    if (mixed.add(v) && mixedAt < 0) mixedAt = i;
  }
  ASSERT_GE(cleanAt, 0);
  EXPECT_EQ(mixedAt, cleanAt);
  EXPECT_EQ(mixed.highMicroTesla(), clean.highMicroTesla());
}

// The board faces three fixed directions in turn (2.5 s each, no noise; one may be given twice),
// each inside one direction bin, with the given |field| per direction; by default 30 s of readings
// (both sets have seen every direction for more than 2 s by 20 s). The monitor after them.
namespace {
MagFitMonitor threeDirections(const double normUt[3], const double dirs[3][3], int readings = 3000,
                              const MagFitMonitorSettings& settings = MagFitMonitorSettings()) {
  MagFitMonitor m(settings);
  for (int i = 0; i < readings; ++i) {
    const int d = (i / 250) % 3;
    const double len = std::sqrt(dirs[d][0] * dirs[d][0] + dirs[d][1] * dirs[d][1] + dirs[d][2] * dirs[d][2]);
    Scalar v[3];
    for (int k = 0; k < 3; ++k) v[k] = static_cast<Scalar>(normUt[d] * dirs[d][k] / len);
    m.add(v);
  }
  return m;
}
}  // namespace

TEST(MagFitMonitor, ComparesEveryDirectionSeenInBothSetsWhicheverBinItIs) {
  const double dirs[3][3] = {{1.0, 0.1, 0.1}, {0.1, 1.0, 0.1}, {0.1, 0.1, 1.0}};
  int bins[3], last = 0;
  for (int d = 0; d < 3; ++d) {
    const Scalar v[3] = {static_cast<Scalar>(dirs[d][0]), static_cast<Scalar>(dirs[d][1]), static_cast<Scalar>(dirs[d][2])};
    bins[d] = directionBin(v);
    if (bins[d] > bins[last]) last = d;
  }
  ASSERT_NE(bins[0], bins[1]);
  ASSERT_NE(bins[1], bins[2]);
  ASSERT_NE(bins[0], bins[2]);
  // The same field every way: a fit, and the three bins were compared.
  const double same[3] = {50.0, 50.0, 50.0};
  const MagFitMonitor fit = threeDirections(same, dirs);
  EXPECT_FALSE(fit.misfit());
  EXPECT_EQ(fit.binsCompared(), 3);
  // 65 µT in the direction whose bin comes last, 50 µT in the others: 26 % apart (limit 20 %). The
  // strongest direction is found wherever it is in the bins' order, and reported with the weakest.
  double norms[3] = {50.0, 50.0, 50.0};
  norms[last] = 65.0;
  const MagFitMonitor misfit = threeDirections(norms, dirs);
  EXPECT_TRUE(misfit.misfit());
  EXPECT_NEAR(misfit.highMicroTesla(), 65.0f, 1e-3f);
  EXPECT_NEAR(misfit.lowMicroTesla(), 50.0f, 1e-3f);
}

// With fading off (fadeS far beyond the session), a bin's count reaches its cap of 30000 readings
// and is halved with its sum, so its mean stays. The board faces +x twice as long as +y (a third of
// the readings in each set for +x: its bins reach the cap after some 15 minutes, +y's after 30): 20
// minutes of the same field both ways are still a fit, between bins past the cap and bins below it.
TEST(MagFitMonitor, BinsKeepTheirMeanPastTheCountCap) {
  MagFitMonitorSettings noFade;
  noFade.fadeS = 1.0e9f;
  const double dirs[3][3] = {{1.0, 0.1, 0.1}, {0.1, 1.0, 0.1}, {1.0, 0.1, 0.1}};
  const double same[3] = {50.0, 50.0, 50.0};
  const MagFitMonitor fit = threeDirections(same, dirs, 120000, noFade);
  EXPECT_FALSE(fit.misfit());
  EXPECT_EQ(fit.binsCompared(), 2);
}
