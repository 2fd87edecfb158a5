#include "Resample.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace vreval {

namespace {

std::string hz(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

vrrec::Recording withSamples(const vrrec::Recording& in, double rateHz) {
  vrrec::Recording out;
  out.path = in.path;
  out.hasMag = in.hasMag;
  out.hasMagCal = in.hasMagCal;
  out.hasTruth = in.hasTruth;
  out.hasScored = in.hasScored;
  // sampleRateHz() reads the first comment: it must name the new rate.
  out.comments.push_back("resampled by vrduino-eval; sample rate " + hz(rateHz) + " Hz; was: " +
                         (in.comments.empty() ? std::string() : in.comments[0]));
  for (std::size_t i = 1; i < in.comments.size(); ++i) out.comments.push_back(in.comments[i]);
  return out;
}

vrrec::Recording decimate(const vrrec::Recording& in, std::size_t n, double rateHz) {
  vrrec::Recording out = withSamples(in, rateHz);
  const std::size_t blocks = in.samples.size() / n;
  out.samples.reserve(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    vrrec::RecordingSample s = in.samples[b * n + n - 1];  // time, acc, mag, truth, scored of the last
    for (int a = 0; a < 3; ++a) {
      double g = 0.0;
      for (std::size_t k = 0; k < n; ++k) g += in.samples[b * n + k].gyr[a];
      s.gyr[a] = g / static_cast<double>(n);
    }
    out.samples.push_back(s);
  }
  return out;
}

vrrec::Recording upsample(const vrrec::Recording& in, double rateHz) {
  vrrec::Recording out = withSamples(in, rateHz);
  const std::vector<vrrec::RecordingSample>& s = in.samples;
  const double t0 = s.front().t, t1 = s.back().t;
  std::size_t i = 0;  // s[i].t <= t < s[i + 1].t
  for (std::size_t k = 0;; ++k) {
    const double t = t0 + static_cast<double>(k) / rateHz;
    if (t > t1 + 1e-9) break;
    while (i + 1 < s.size() && s[i + 1].t <= t) ++i;
    vrrec::RecordingSample o = s[i];
    o.t = t;
    if (t > s[i].t && i + 1 < s.size()) {
      const vrrec::RecordingSample& a = s[i];
      const vrrec::RecordingSample& b = s[i + 1];
      const double span = b.t - a.t;
      const double f = span > 0.0 ? (t - a.t) / span : 0.0;
      for (int c = 0; c < 3; ++c) {
        o.gyr[c] = b.gyr[c];  // held: the rate of the interval (a.t, b.t]
        o.acc[c] = a.acc[c] + f * (b.acc[c] - a.acc[c]);
        o.mag[c] = a.mag[c] + f * (b.mag[c] - a.mag[c]);
        o.magCal[c] = a.magCal[c] + f * (b.magCal[c] - a.magCal[c]);  // NaN if either is unknown
      }
      const double dot = a.truth[0] * b.truth[0] + a.truth[1] * b.truth[1] + a.truth[2] * b.truth[2] + a.truth[3] * b.truth[3];
      const double sign = dot < 0.0 ? -1.0 : 1.0;
      double q[4], n2 = 0.0;
      for (int c = 0; c < 4; ++c) {
        q[c] = (1.0 - f) * a.truth[c] + f * sign * b.truth[c];
        n2 += q[c] * q[c];
      }
      const double inv = 1.0 / std::sqrt(n2);  // NaN stays NaN
      for (int c = 0; c < 4; ++c) o.truth[c] = q[c] * inv;
      o.scored = a.scored && b.scored;
    }
    out.samples.push_back(o);
  }
  return out;
}

}  // namespace

vrrec::Recording resampleRecording(const vrrec::Recording& in, double rateHz) {
  const double rate0 = in.sampleRateHz();
  if (!(rate0 > 0.0) || in.samples.size() < 2)
    throw vrrec::RecordingError(in.path, 0, 0, "cannot resample: the recording's sample rate is unknown");
  if (std::fabs(rateHz - rate0) <= 0.01 * rate0) return in;
  if (rateHz < rate0) {
    const double ratio = rate0 / rateHz;
    const std::size_t n = static_cast<std::size_t>(std::lround(ratio));
    if (n < 2 || std::fabs(rate0 / static_cast<double>(n) - rateHz) > 0.05 * rateHz)
      throw vrrec::RecordingError(in.path, 0, 0,
                                  "cannot resample from " + hz(rate0) + " Hz to " + hz(rateHz) +
                                      " Hz: a lower rate must be the recording's divided by a whole number (e.g. " +
                                      hz(rate0 / 2.0) + " or " + hz(rate0 / 3.0) + " Hz)");
    vrrec::Recording out = decimate(in, n, rate0 / static_cast<double>(n));
    if (out.samples.size() < 2) throw vrrec::RecordingError(in.path, 0, 0, "too few samples left after resampling");
    return out;
  }
  return upsample(in, rateHz);
}

}  // namespace vreval
