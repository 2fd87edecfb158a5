// Test helper: an ImuSource that plays back a fixed list of samples, then reports "no sample".
//
//   ScriptedImu imu;
//   imu.add({{0.1f, 0.0f, 0.0f}, {0.0f, 9.81f, 0.0f}});   // gyr deg/s, acc m/s²
//   imu.addRepeated(sample, 1000);
//   imu.setRepeatLast(true);   // keep returning the last sample instead of running dry
//
// read() returns the next sample and true; once the script is used up it returns false (or the
// last sample again, with setRepeatLast). reads() counts every call, successful or not.
// Host-only (uses std::vector); include as "support/ScriptedImu.h" from a test under test/.
#ifndef VRDUINO_TEST_SUPPORT_SCRIPTED_IMU_H
#define VRDUINO_TEST_SUPPORT_SCRIPTED_IMU_H

#include <cstddef>
#include <utility>
#include <vector>

#include "VrduinoImuSource.h"

class ScriptedImu : public ImuSource {
 public:
  ScriptedImu() = default;
  explicit ScriptedImu(std::vector<ImuSample> script) : samples(std::move(script)) {}

  void add(const ImuSample& s) { samples.push_back(s); }
  void addRepeated(const ImuSample& s, std::size_t count) { samples.insert(samples.end(), count, s); }
  void setRepeatLast(bool repeat) { repeatLast = repeat; }

  bool read(ImuSample& s) override {
    ++readCount;
    if (next < samples.size()) {
      s = samples[next++];
      return true;
    }
    if (repeatLast && !samples.empty()) {
      s = samples.back();
      return true;
    }
    return false;
  }

  std::size_t reads() const { return readCount; }          // calls to read()
  std::size_t delivered() const { return next; }           // script entries handed out
  std::size_t remaining() const { return samples.size() - next; }

 private:
  std::vector<ImuSample> samples;
  std::size_t next = 0;
  std::size_t readCount = 0;
  bool repeatLast = false;
};

// A sample from six numbers: gyro (deg/s) then accelerometer (m/s²).
inline ImuSample makeImuSample(Scalar gx, Scalar gy, Scalar gz, Scalar ax, Scalar ay, Scalar az) {
  ImuSample s;
  s.gyr[0] = gx;
  s.gyr[1] = gy;
  s.gyr[2] = gz;
  s.acc[0] = ax;
  s.acc[1] = ay;
  s.acc[2] = az;
  return s;
}

#endif
