#include "Recording.h"

#include <cmath>
#include <cstdio>

#include "HostQuaternion.h"

namespace {

const double kHalfSqrt2 = 0.70710678118654752440;  // cos 45° = sin 45°

// x rounded to a multiple of 1/scale (scale an exact power of ten): the nearest double to that
// decimal, so the writer's shortest form prints it with at most log10(scale) decimals.
double roundTo(double x, double scale) { return std::isfinite(x) ? std::round(x * scale) / scale : x; }

bool allFinite(const double q[4]) {
  return std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]) && std::isfinite(q[3]);
}

}  // namespace

std::vector<RecordedSample> generateRecording(const SyntheticMotionSettings& motionSettings,
                                              const SensorModelSettings& sensor, double rateHz,
                                              double durationS, const MagnetometerModelSettings* magnetometer) {
  std::vector<RecordedSample> out;
  if (!(rateHz > 0) || !(durationS > 0)) return out;
  const SyntheticMotion motion(motionSettings);
  SensorModel model(sensor);
  MagnetometerModel mag(magnetometer != nullptr ? *magnetometer : MagnetometerModelSettings());
  const long n = static_cast<long>(std::floor(durationS * rateHz + 1e-9));
  out.reserve(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / rateHz;
    const MotionState truth = motion.at(t);
    const PhysicalSample m = model.measure(truth);
    RecordedSample s;
    s.timeS = t;
    for (int k = 0; k < 3; ++k) {
      s.gyrDps[k] = m.gyrDps[k];
      s.accMps2[k] = m.accMps2[k];
    }
    if (magnetometer != nullptr) {
      mag.measure(truth, s.magUt);
      mag.trueField(truth, s.magCalUt);
    }
    hostmath::toArray(truth.q, s.truth);
    // Scored after the first initial rest (in a looped motion, the later rests count too).
    s.scored = t >= motion.initialRestS();
    out.push_back(s);
  }
  return out;
}

void truthYupToZup(const double qYup[4], double qZup[4]) {
  hostmath::toArray(hostmath::multiply(hostmath::Quatd{kHalfSqrt2, kHalfSqrt2, 0, 0}, hostmath::fromArray(qYup)), qZup);
}

void truthZupToYup(const double qZup[4], double qYup[4]) {
  hostmath::toArray(hostmath::multiply(hostmath::Quatd{kHalfSqrt2, -kHalfSqrt2, 0, 0}, hostmath::fromArray(qZup)), qYup);
}

vrrec::Recording toRecording(const std::vector<RecordedSample>& samples, double rateHz,
                             const std::string& source, bool withMag) {
  vrrec::Recording rec;
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", rateHz);
  rec.comments.push_back("source: " + source + "; sample rate " + rate +
                         " Hz; truth maps sensor axes to an ENU z-up world "
                         "(truth = (cos 45°, sin 45°, 0, 0) ⊗ q_yup)");
  rec.hasMag = withMag;
  // The calibrated columns only when some sample has a calibrated field (a generated recording
  // does; one read from a file without magcal columns does not).
  for (const RecordedSample& s : samples)
    if (withMag && std::isfinite(s.magCalUt[0])) {
      rec.hasMagCal = true;
      break;
    }
  rec.hasTruth = true;
  rec.hasScored = true;
  rec.samples.reserve(samples.size());
  for (const RecordedSample& s : samples) {
    vrrec::RecordingSample r;
    r.t = roundTo(s.timeS, 1e6);
    for (int k = 0; k < 3; ++k) {
      r.gyr[k] = roundTo(s.gyrDps[k], 1e5);
      r.acc[k] = roundTo(s.accMps2[k], 1e5);
      r.mag[k] = withMag ? roundTo(s.magUt[k], 1e3) : 0.0;
      if (rec.hasMagCal) r.magCal[k] = roundTo(s.magCalUt[k], 1e3);  // nan stays nan
    }
    double q[4];
    truthYupToZup(s.truth, q);
    const bool known = allFinite(q);
    for (int k = 0; k < 4; ++k) r.truth[k] = known ? roundTo(q[k], 1e7) : std::nan("");
    r.scored = s.scored;
    rec.samples.push_back(r);
  }
  return rec;
}

std::vector<RecordedSample> fromRecording(const vrrec::Recording& recording) {
  std::vector<RecordedSample> out;
  out.reserve(recording.samples.size());
  const double t0 = recording.samples.empty() ? 0.0 : recording.samples.front().t;
  for (const vrrec::RecordingSample& r : recording.samples) {
    RecordedSample s;
    s.timeS = r.t - t0;
    for (int k = 0; k < 3; ++k) {
      s.gyrDps[k] = r.gyr[k];
      s.accMps2[k] = r.acc[k];
      s.magUt[k] = recording.hasMag ? r.mag[k] : 0.0;
      s.magCalUt[k] = recording.hasMagCal ? r.magCal[k] : std::nan("");
    }
    if (recording.hasTruth && allFinite(r.truth)) {
      truthZupToYup(r.truth, s.truth);
    } else {
      for (double& q : s.truth) q = std::nan("");
    }
    s.scored = recording.hasScored ? r.scored : true;
    out.push_back(s);
  }
  return out;
}
