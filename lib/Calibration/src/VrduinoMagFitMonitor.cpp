#include "VrduinoMagFitMonitor.h"

#include <math.h>

#include "VrduinoFloatBits.h"

namespace {
// A bin's count is halved (with its sum, so its mean stays) when it reaches this, so it fits 16
// bits even with fading off (fadeS huge).
const uint16_t kCountCap = 30000;

uint32_t readingsIn(Scalar seconds, Scalar period, uint32_t cap) {
  const Scalar n = seconds > 0.0f ? seconds / period + 0.5f : 1.0f;
  if (!(n < static_cast<Scalar>(cap))) return cap;
  return n < 1.0f ? 1u : static_cast<uint32_t>(n);
}
// The set of window k: the top bit of k times the golden ratio's fraction of 2^32 (a Weyl
// sequence), not k's parity: every arithmetic progression of windows falls in both sets about
// equally, so a motion that repeats with any period of whole windows (a scripted one) still
// shows each of its directions to both sets.
int setOfWindow(uint32_t k) { return static_cast<int>((k * 0x9E3779B9u) >> 31); }
}  // namespace

MagFitMonitor::MagFitMonitor(const MagFitMonitorSettings& s) : settings_(s) {
  const Scalar period = s.samplePeriodS > 0.0f ? s.samplePeriodS : 0.01f;
  minCount_ = static_cast<uint16_t>(readingsIn(s.minSecondsPerBin, period, kCountCap / 2));
  windowReadings_ = readingsIn(s.windowS, period, 1000000u);
  checkReadings_ = readingsIn(1.0f, period, 1000000u);  // the comparison, once a second
  fadeReadings_ = readingsIn(s.fadeS, period, 100000000u);
  clear();
}

void MagFitMonitor::clear() {
  for (int k = 0; k < 2; ++k)
    for (int b = 0; b < kDirectionBins; ++b) {
      sum_[k][b] = 0.0f;
      count_[k][b] = 0;
    }
  readings_ = 0;
  misfit_ = false;
  high_ = low_ = 0.0f;
  binsCompared_ = 0;
}

bool MagFitMonitor::add(const Scalar m[3]) {
  if (!floatbits::allFinite3(m)) return false;
  const Scalar n2 = m[0] * m[0] + m[1] * m[1] + m[2] * m[2];
  if (!(n2 >= 1.0f) || !floatbits::isFinite(n2)) return false;
  const int set = setOfWindow(readings_ / windowReadings_);
  const int b = directionBin(m);
  if (count_[set][b] >= kCountCap) {
    sum_[set][b] *= 0.5f;
    count_[set][b] = static_cast<uint16_t>(count_[set][b] / 2);
  }
  sum_[set][b] += sqrtf(n2);
  ++count_[set][b];
  ++readings_;
  if (readings_ % fadeReadings_ == 0)
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < kDirectionBins; ++i) {
        sum_[k][i] *= 0.5f;
        count_[k][i] = static_cast<uint16_t>(count_[k][i] / 2);
        if (count_[k][i] == 0) sum_[k][i] = 0.0f;
      }
  if (misfit_ || readings_ % checkReadings_ != 0) return false;
  return check();
}

bool MagFitMonitor::check() {
  // Over the bins seen enough in both sets: the strongest direction by its weaker set and the
  // weakest by its stronger set, so the difference shows between the same directions in both.
  Scalar high = 0.0f, low = 0.0f;
  bool any = false;
  binsCompared_ = 0;
  for (int b = 0; b < kDirectionBins; ++b) {
    if (count_[0][b] < minCount_ || count_[1][b] < minCount_) continue;
    const Scalar a = sum_[0][b] / static_cast<Scalar>(count_[0][b]);
    const Scalar c = sum_[1][b] / static_cast<Scalar>(count_[1][b]);
    const Scalar weaker = a < c ? a : c, stronger = a < c ? c : a;
    if (!any || weaker > high) high = weaker;
    if (!any || stronger < low) low = stronger;
    any = true;
    ++binsCompared_;
  }
  if (!any || !(high - low > settings_.maxDifference * 0.5f * (high + low))) return false;
  misfit_ = true;
  high_ = high;
  low_ = low;
  return true;
}
