// vrduino-sim: the virtual VRduino. Runs the real sketch's setup() and loop() against the host
// Arduino implementation (host/arduino), with a register-level simulated MPU-9250 on Wire that
// measures synthetic motion or replays a recording, and the USB serial port on stdio or a pty.
// See Options.cpp (--help) for the command line.
#include <Arduino.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "HostArduino.h"
#include "HostPort.h"
#include "ModelSampleSource.h"
#include "Options.h"
#include "Recording.h"
#include "RecordingFile.h"
#include "RecordingSampleSource.h"
#include "SimulatedMpu9250.h"

namespace {

// Simulated CPU time of one pass through loop() outside the I2C transactions (which are charged
// their bus time by the host Wire), µs.
const uint32_t kLoopCostUs = 5;
// A pump (serial I/O, pacing, stop checks) every this many simulated µs.
const uint32_t kPumpPeriodUs = 1000;
// A replayed recording whose values stay bit-identical this long has no sensor noise: the simulated
// chip then adds ±1 LSB dither, as a real chip's noise would. The sketch's driver reports a frozen
// IMU after 200 identical frames (0.2 s at 1 kHz); a recording with noise at 20 Hz or faster never
// comes near this threshold, so its values reach the board unchanged.
const double kNoiselessRunS = 0.05;
// Real-time mode gives up catching up when it falls further behind than this (slow machine).
const double kMaxLagS = 0.25;

volatile sig_atomic_t stopRequested = 0;
void onSignal(int) { stopRequested = 1; }

// Thrown by the pump to leave the sketch's code and end the run.
struct StopSimulation {
  int status;
  const char* reason;
};

class Simulation {
 public:
  Simulation(const SimOptions& options, HostPort& port)
      : options_(options), port_(port), wallStart_(std::chrono::steady_clock::now()) {}

  // Serial I/O, real-time pacing and the stop conditions; runs every kPumpPeriodUs of simulated time.
  void pump(uint64_t elapsedUs) {
    if (stopRequested) throw StopSimulation{0, "stopped by a signal"};
    if (port_.settling()) {
      // A program is setting the port up: board time stands still meanwhile (HostPort::settling).
      const auto pausedAt = std::chrono::steady_clock::now();
      while (port_.settling() && !stopRequested) std::this_thread::sleep_for(std::chrono::milliseconds(2));
      wallStart_ += std::chrono::steady_clock::now() - pausedAt;
    }
    drainOutput();
    std::string in;
    int64_t waitUs = 0;
    if (!options_.fast) {
      const double simS = static_cast<double>(elapsedUs) * 1e-6 / options_.speed;
      const double wallS = secondsSince(wallStart_);
      if (wallS - simS > kMaxLagS) {
        // Too slow to keep up (a loaded machine): continue from here instead of racing to catch
        // up, and say so, since board time then runs slower than the wall clock.
        wallStart_ = std::chrono::steady_clock::now() - std::chrono::microseconds(static_cast<int64_t>(simS * 1e6));
        if (++lagResets_ == 1 || lagResets_ % 100 == 0)
          std::fprintf(stderr, "%s: warning: cannot keep up with real time (%lu times %.2f s behind so far); board time runs slow\n",
                       simToolName(), static_cast<unsigned long>(lagResets_), kMaxLagS);
      }
      waitUs = static_cast<int64_t>((simS - wallS) * 1e6);
    }
    port_.receive(in, waitUs);
    if (!options_.fast) {
      // Input ended the wait early: sleep the rest, so the board never runs ahead of real time.
      const double ahead = static_cast<double>(elapsedUs) * 1e-6 / options_.speed - secondsSince(wallStart_);
      if (ahead > 0) std::this_thread::sleep_for(std::chrono::microseconds(static_cast<int64_t>(ahead * 1e6)));
    }
    if (!in.empty()) hostarduino::feedSerialInput(in);
    hostarduino::setSerialConnected(port_.connected());
    if (options_.durationS > 0 && static_cast<double>(elapsedUs) * 1e-6 >= options_.durationS) {
      drainOutput(true);
      throw StopSimulation{0, "duration reached"};
    }
  }

  // What has left the board's USB serial by now (all of it when the run ends).
  void drainOutput(bool all = false) {
    const std::string out = all ? hostarduino::takeSerialOutput() : hostarduino::takeSentSerialOutput();
    if (!out.empty() && !port_.send(out)) throw StopSimulation{0, "the reader closed the output"};
  }

 private:
  static double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }

  const SimOptions& options_;
  HostPort& port_;
  std::chrono::steady_clock::time_point wallStart_;
  uint64_t lagResets_ = 0;
};

// The recording file as the simulated chip's input (truth is not needed to drive the board).
bool loadReplay(const std::string& path, std::vector<RecordedSample>& samples, bool& hasMag, std::string& error) {
  try {
    const vrrec::Recording rec = vrrec::readRecording(path);
    if (rec.samples.size() < 2) {
      error = path + ": a recording needs at least 2 samples";
      return false;
    }
    samples = fromRecording(rec);  // times from 0, truth back in the y-up world
    hasMag = rec.hasMag;
    if (!(samples[1].timeS > 0)) {
      error = path + ": the first two samples have the same time; the sample rate is unknown";
      return false;
    }
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
}

void setupMagState(SimulatedAk8963& mag, SimOptions::Mag state) {
  switch (state) {
    case SimOptions::Mag::kOk: break;
    case SimOptions::Mag::kAbsent: mag.setFault(SimulatedAk8963::Fault::kAbsent); break;
    case SimOptions::Mag::kSilent: mag.setFault(SimulatedAk8963::Fault::kSilent); break;
    case SimOptions::Mag::kWrongId: mag.setWhoAmI(0x00); break;
  }
}

void setupImuState(SimulatedMpu9250& mpu, SimOptions::Imu imu) {
  switch (imu) {
    case SimOptions::Imu::kOk: break;
    case SimOptions::Imu::kMpu9255: mpu.setWhoAmI(0x73); break;
    case SimOptions::Imu::kAbsent: mpu.setFault(SimulatedMpu9250::Fault::kAbsent); break;
    case SimOptions::Imu::kSilent: mpu.setFault(SimulatedMpu9250::Fault::kSilent); break;
    case SimOptions::Imu::kStuck: mpu.setFault(SimulatedMpu9250::Fault::kStuckBus); break;
    case SimOptions::Imu::kWrongId: mpu.setWhoAmI(0x00); break;
  }
}

}  // namespace

int main(int argc, char** argv) {
  SimOptions options;
  std::string error;
  if (!parseSimOptions(argc, argv, options, error)) {
    std::fprintf(stderr, "%s: %s\n(see %s --help)\n", simToolName(), error.c_str(), simToolName());
    return 2;
  }
  if (options.help) {
    std::fputs(simUsage().c_str(), stdout);
    return 0;
  }
  auto status = [&](const std::string& text) {
    if (!options.quiet) std::fprintf(stderr, "%s: %s\n", simToolName(), text.c_str());
  };

  // The IMU's input.
  std::unique_ptr<SampleSource> source;
  bool dither = false;
  if (!options.replayPath.empty()) {
    std::vector<RecordedSample> samples;
    bool hasMag = false;
    if (!loadReplay(options.replayPath, samples, hasMag, error)) {
      std::fprintf(stderr, "%s: %s\n", simToolName(), error.c_str());
      return 1;  // a file that cannot be used, as in vrduino-eval and vrduino-replay
    }
    status("replaying " + options.replayPath + " (" + std::to_string(samples.size()) + " samples, looped)");
    const double unchangedS = longestUnchangedRunS(samples);
    if (unchangedS >= kNoiselessRunS) {
      dither = true;
      char text[200];
      std::snprintf(text, sizeof text,
                    "the recording has no sensor noise (values unchanged for %.3f s); the simulated IMU adds "
                    "+-1 LSB dither, as a real chip's noise would, so the board does not report it as frozen",
                    unchangedS);
      status(text);
    }
    if (!hasMag) status("the recording has no mag_*_uT columns: the simulated board has no magnetometer");
    source.reset(new RecordingSampleSource(std::move(samples), true, 30.0, hasMag));
  } else {
    SyntheticMotionSettings motion;
    motion.script = options.motion == SimOptions::Motion::kShort ? MotionScript::kShort : MotionScript::kFull;
    if (options.motion == SimOptions::Motion::kRest) {
      motion.amplitudeScale = 0.0;
      motion.translationScale = 0.0;
    }
    SensorModelSettings sensor;
    sensor.seed = options.seed;
    MagnetometerModelSettings mag = options.magIdeal ? MagnetometerModelSettings::ideal() : MagnetometerModelSettings();
    mag.seed = options.seed + 1000u;
    mag.environment.magnets = options.magnets;
    mag.environment.desks = options.desks;
    source.reset(new ModelSampleSource(SyntheticMotion(motion), SensorModel(sensor), MagnetometerModel(mag)));
  }

  if (!options.eepromPath.empty() && !hostarduino::openEepromFile(options.eepromPath, &error)) {
    std::fprintf(stderr, "%s: %s\n", simToolName(), error.c_str());
    return 1;
  }

  std::unique_ptr<HostPort> port;
  if (options.port == SimOptions::Port::kPty) {
    port = makePtyPort(options.ptyPath, error);
    if (!port) {
      std::fprintf(stderr, "%s: %s\n", simToolName(), error.c_str());
      return 1;
    }
    char target[256];
    const ssize_t n = readlink(options.ptyPath.c_str(), target, sizeof(target) - 1);
    status("serial port at " + options.ptyPath + (n > 0 ? " -> " + std::string(target, static_cast<size_t>(n)) : ""));
  } else {
    port = makeStdioPort();
  }

  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);  // a closed stdout shows up as EPIPE instead

  hostarduino::resetClock(options.startUs);
  hostarduino::setMicrosCallCostUs(1);
  hostarduino::setSerialFlushTimeoutUs(options.usbFlushUs);
  SimulatedMpu9250 mpu(hostarduino::boardClock(), source.get());
  setupImuState(mpu, options.imu);
  setupMagState(mpu.magnetometer(), options.mag);
  mpu.setDither(dither, options.seed);
  hostarduino::attachI2cDevice(0x68, &mpu, [&mpu]() { return mpu.fault() == SimulatedMpu9250::Fault::kStuckBus; });
  hostarduino::attachI2cDevice(0x0C, &mpu);  // the AK8963, answering while the MPU's bypass is on

  Simulation sim(options, *port);
  hostarduino::setPumpHook([&sim](uint64_t elapsed) { sim.pump(elapsed); }, kPumpPeriodUs);
  hostarduino::setSerialFlushHook([&sim]() { sim.drainOutput(); });
  hostarduino::setSerialConnected(port->connected());

  int exitStatus = 0;
  try {
    setup();
    for (;;) {
      loop();
      hostarduino::advanceUs(kLoopCostUs);
      yield();
    }
  } catch (const StopSimulation& stop) {
    exitStatus = stop.status;
    status(std::string(stop.reason) + " after " + std::to_string(hostarduino::elapsedUs() / 1000000.0) +
           " simulated s; I2C transactions " + std::to_string(hostarduino::wireTransactionCount()) + " (" +
           std::to_string(hostarduino::wireNackCount()) + " not acknowledged); IMU samples " +
           std::to_string(mpu.samplesTaken()) + " (" +
           std::to_string(mpu.samplesMissed()) + " not read), magnetometer samples " +
           std::to_string(mpu.magnetometer().measurements()) + " (" + std::to_string(mpu.magnetometer().lostMeasurements()) +
           " not read), serial bytes dropped " +
           std::to_string(port->droppedBytes()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: failed: %s\n", simToolName(), e.what());
    exitStatus = 1;
  }
  hostarduino::setPumpHook(nullptr);
  hostarduino::setSerialFlushHook(nullptr);
  hostarduino::attachI2cDevice(0x68, nullptr);
  hostarduino::attachI2cDevice(0x0C, nullptr);
  hostarduino::closeEepromFile();
  port.reset();  // removes the pty link
  return exitStatus;
}
