// Small fakes for the VrduinoApp tests: a serial link and an IMU device paced by a SimClock (the
// clock of host/sim; EEPROM in RAM is support/RamStorage.h). Host-only.
#ifndef VRDUINO_TEST_APP_FAKES_H
#define VRDUINO_TEST_APP_FAKES_H

#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "VrduinoByteStorage.h"
#include "VrduinoByteStream.h"
#include "VrduinoClock.h"
#include "SimClock.h"
#include "VrduinoImuDevice.h"
#include "support/RamStorage.h"

class FakeSerial : public ByteStream {
 public:
  int read() override {
    if (in.empty()) return -1;
    const int b = in.front();
    in.pop_front();
    return b;
  }
  void write(const char* data, size_t n) override {
    out.append(data, n);
    written += n;
  }
  // Counts flushes and remembers how much had been written at the last one.
  void flush() override {
    ++flushes;
    writtenAtFlush = written;
  }
  void send(const std::string& s) {
    for (unsigned char c : s) in.push_back(c);
  }
  // Complete lines written so far (without '\n'), and clears them from out.
  std::vector<std::string> takeLines() {
    std::vector<std::string> lines;
    size_t start = 0;
    for (size_t nl; (nl = out.find('\n', start)) != std::string::npos; start = nl + 1)
      lines.push_back(out.substr(start, nl - start));
    out.erase(0, start);
    return lines;
  }
  std::deque<int> in;
  std::string out;
  size_t written = 0;
  size_t writtenAtFlush = 0;
  int flushes = 0;
};

// An IMU that delivers a sample whenever periodUs has passed on the clock, like data-ready.
// motion(tSeconds, sample) fills the physical values; the device adds its gyro bias and a small
// deterministic noise.
class FakeImuDevice : public ImuDevice {
 public:
  explicit FakeImuDevice(SimClock& c, uint32_t period = 1000) : clock(c), periodUs(period) {}

  bool begin() override {
    ++begins;
    if (!present) return false;
    started = true;
    haveLast = false;
    return true;
  }
  bool failed() const override { return false; }
  const char* errorText() const override { return "fake IMU not found"; }
  Scalar accRangeMps2() const override { return accRange; }
  Scalar gyrRangeDps() const override { return gyrRange; }

  bool read(ImuSample& s) override {
    if (!started || !present || silent) return false;
    const uint32_t now = clock.micros();
    if (!haveLast) {
      haveLast = true;
      lastUs = now;
    } else if (now - lastUs >= periodUs) {
      lastUs += periodUs;
    } else {
      return false;
    }
    const double t = elapsedS;
    elapsedS += periodUs * 1e-6;
    for (int i = 0; i < 3; ++i) {
      s.gyr[i] = 0.0f;
      s.acc[i] = 0.0f;
    }
    s.acc[1] = 9.81f;
    s.magFresh = false;  // motion may fill s.mag and set it (no magnetometer otherwise)
    if (motion) motion(t, s);
    for (int i = 0; i < 3; ++i) {
      s.gyr[i] += bias[i] + noiseAmp * nextNoise();
      s.acc[i] += 0.2f * noiseAmp * nextNoise();
      if (accRange > 0.0f) s.acc[i] = std::fmax(-accRange, std::fmin(accRange, s.acc[i]));
      if (gyrRange > 0.0f) s.gyr[i] = std::fmax(-gyrRange, std::fmin(gyrRange, s.gyr[i]));
    }
    last = s;
    ++delivered;
    return true;
  }

  float nextNoise() {  // uniform in [-1, 1)
    rng = rng * 1664525u + 1013904223u;
    return static_cast<float>(rng >> 8) / 8388608.0f - 1.0f;
  }

  SimClock& clock;
  uint32_t periodUs;
  bool present = true;
  bool silent = false;
  bool started = false;
  bool haveLast = false;
  uint32_t lastUs = 0;
  double elapsedS = 0.0;
  float bias[3] = {1.5f, -2.25f, 0.75f};
  float noiseAmp = 0.2f;
  // The ranges the device reports (0: unknown); readings are clipped to them when > 0.
  float accRange = 0.0f;
  float gyrRange = 0.0f;
  std::function<void(double, ImuSample&)> motion;
  ImuSample last{};
  uint32_t rng = 12345;
  int begins = 0;
  uint64_t delivered = 0;
};

inline bool startsWith(const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; }

inline int countPrefix(const std::vector<std::string>& lines, const std::string& p) {
  int n = 0;
  for (const auto& l : lines) n += startsWith(l, p) ? 1 : 0;
  return n;
}

inline bool containsLine(const std::vector<std::string>& lines, const std::string& part) {
  for (const auto& l : lines)
    if (l.find(part) != std::string::npos) return true;
  return false;
}

#endif
