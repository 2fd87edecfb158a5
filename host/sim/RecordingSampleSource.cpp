#include "RecordingSampleSource.h"

#include <cmath>

RecordingSampleSource::RecordingSampleSource(std::vector<RecordedSample> samples, bool loop,
                                             double temperatureC)
    : samples_(std::move(samples)), loop_(loop), temperatureC_(temperatureC) {
  if (samples_.size() >= 2) {
    const double step = samples_[1].t_s - samples_[0].t_s;
    if (step > 0) stepS_ = step;
  }
}

PhysicalSample RecordingSampleSource::sampleAt(double t_s) {
  PhysicalSample p;
  p.temperature_c = temperatureC_;
  if (samples_.empty()) return p;
  const double position = t_s > 0 ? std::floor(t_s / stepS_ + 1e-9) : 0.0;
  const double n = static_cast<double>(samples_.size());
  double index = loop_ ? std::fmod(position, n) : std::fmin(position, n - 1);
  lastIndex_ = static_cast<std::size_t>(index);
  const RecordedSample& s = samples_[lastIndex_];
  for (int k = 0; k < 3; ++k) {
    p.gyr_dps[k] = s.gyr_dps[k];
    p.acc_mps2[k] = s.acc_mps2[k];
  }
  return p;
}
