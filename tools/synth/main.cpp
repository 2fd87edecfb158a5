// vrduino-synth: writes synthetic head-motion recordings (SyntheticMotion measured through the
// MPU-9250 SensorModel) with their truth as CSV, and the sketch's built-in recording as a header.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "BuiltinRecordingWriter.h"
#include "Recording.h"
#include "RecordingFile.h"
#include "SensorModel.h"
#include "SyntheticMotion.h"

namespace {

const char* const kUsage =
    "usage: vrduino-synth [options] --out FILE.csv | --header FILE.h\n"
    "\n"
    "Synthetic head motion (rest, looks left/right, nods, tilts, fast turns, a little\n"
    "translation) measured through a model of the MPU-9250 (noise density, bias with random\n"
    "walk, scale error, quantisation, range), reproducible from a seed.\n"
    "\n"
    "  --out FILE.csv     write a recording with truth (columns t_s, gyr_*_dps, acc_*_mps2,\n"
    "                     truth_w..truth_z, scored). The truth maps sensor axes to an ENU z-up\n"
    "                     world like the BROAD files: truth = (cos45, sin45, 0, 0) * q_yup.\n"
    "  --header FILE.h    write the sketch's built-in recording (lib/SimulatedImu/src/\n"
    "                     VrduinoBuiltinRecording.h): raw words without white noise, at most 40 KB.\n"
    "  --duration S       seconds to generate (default: one pass of the script, 60 s for\n"
    "                     'full', 25 s for 'short'); the motion loops for longer durations.\n"
    "                     An --out recording has 2 to 3.6e6 samples (an hour at 1 kHz; it is made in\n"
    "                     memory, about 1 GB at most)\n"
    "  --rate HZ          sample rate (default 1000 for --out, 100 for --header)\n"
    "  --seed N           sensor-model seed (default 1)\n"
    "  --script NAME      'full' (default for --out) or 'short' (default for --header)\n"
    "  --speed X          play the moves X times faster (default 1)\n"
    "  --ideal            a perfect sensor: no noise, bias, scale error, quantisation or range\n"
    "  --mag              add the magnetometer columns mag_*_uT (--out only): a 50 uT field with\n"
    "                     60 deg dip, magnetic north along ENU +y, through the simulated board's\n"
    "                     hard and soft iron with 0.3 uT noise (host/sim/MagnetometerModel.h);\n"
    "                     with --ideal without hard/soft iron and noise; and magcal_*_uT, the\n"
    "                     field a perfect calibration of the board gives (no iron, no noise)\n"    "\n"
    "Stress conditions (for docs/head-tracker.md's stress table; scripts/stress-table.sh):\n"
    "  --gyro-bias-walk X     gyro bias random walk, deg/s per sqrt(s) (default 0.002)\n"
    "  --gyro-bias-ramp X     temperature-like bias ramp, deg/s per s (+X, -X, +X on x, y, z)\n"
    "  --gyro-scale-error F   per-axis gyro scale error, fraction (+F, -F, +F; e.g. 0.03)\n"
    "  --misalignment-deg X   gyro axes turned by X deg about each axis against the accelerometer\n"
    "  --acc-bias X           accelerometer bias, m/s^2 (+X, -X, +X)\n"
    "  --vibration-mps2 A     sinusoidal vibration of the specific force, m/s^2 amplitude\n"
    "  --vibration-hz F       its frequency (default 40 Hz)\n"
    "  --wobble-deg A         never at rest after the initial rest: a slow wobble of A deg (yaw)\n"
    "                         on top of the script\n"
    "  --help             show this text\n";

bool parseDouble(const char* text, double& value) {
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text, &end);
  return errno == 0 && end != text && *end == '\0' && std::isfinite(value);
}

bool parseUnsigned(const char* text, unsigned long& value) {
  if (text[0] == '-' || text[0] == '+') return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtoul(text, &end, 10);
  return errno == 0 && end != text && *end == '\0' && value <= 0xFFFFFFFFul;
}

int usageError(const std::string& message) {
  std::fprintf(stderr, "vrduino-synth: %s\n(try --help)\n", message.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string outPath, headerPath, script;
  double duration = -1, rate = -1, speed = 1;
  unsigned long seed = 1;
  bool ideal = false;
  bool withMag = false;  // --mag: the magnetometer columns
  // Stress options: NaN = not given.
  const double unset = std::nan("");
  double biasWalk = unset, biasRamp = unset, scaleError = unset, misalign = unset, accBias = unset,
         vibration = unset, vibrationHz = unset, wobble = unset;
  std::string regenerate = "build/vrduino-synth";

  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char*& v) {
      if (i + 1 >= argc) return false;
      v = argv[++i];
      return true;
    };
    const char* v = nullptr;
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (arg == "--ideal") {
      ideal = true;
    } else if (arg == "--mag") {
      withMag = true;
    } else if (arg == "--out" || arg == "--header" || arg == "--duration" || arg == "--rate" ||
               arg == "--seed" || arg == "--script" || arg == "--speed") {
      if (!value(v)) return usageError(arg + " needs a value");
      if (arg == "--out") {
        outPath = v;
      } else if (arg == "--header") {
        headerPath = v;
      } else if (arg == "--duration") {
        if (!parseDouble(v, duration) || duration <= 0 || duration > 24 * 3600.0)
          return usageError("--duration must be a number of seconds > 0 (at most a day)");
      } else if (arg == "--rate") {
        if (!parseDouble(v, rate) || rate <= 0 || rate > 100000)
          return usageError("--rate must be a number of Hz > 0 (at most 100000)");
      } else if (arg == "--seed") {
        if (!parseUnsigned(v, seed)) return usageError("--seed must be an integer 0 ... 4294967295");
      } else if (arg == "--script") {
        script = v;
        if (script != "full" && script != "short")
          return usageError("--script must be 'full' or 'short'");
      } else if (arg == "--speed") {
        if (!parseDouble(v, speed) || speed <= 0 || speed > 100)
          return usageError("--speed must be a number > 0 (at most 100)");
      }
      if (arg != "--header" && arg != "--out") regenerate += " " + arg + " " + v;
    } else if (arg == "--gyro-bias-walk" || arg == "--gyro-bias-ramp" || arg == "--gyro-scale-error" ||
               arg == "--misalignment-deg" || arg == "--acc-bias" || arg == "--vibration-mps2" ||
               arg == "--vibration-hz" || arg == "--wobble-deg") {
      if (!value(v)) return usageError(arg + " needs a value");
      double x = 0;
      if (!parseDouble(v, x) || std::fabs(x) > 1000.0) return usageError(arg + " must be a number (|x| <= 1000)");
      if ((arg == "--gyro-bias-walk" || arg == "--vibration-mps2" || arg == "--wobble-deg") && x < 0)
        return usageError(arg + " is a size: it must be >= 0");
      if (arg == "--gyro-bias-walk") biasWalk = x;
      if (arg == "--gyro-bias-ramp") biasRamp = x;
      if (arg == "--gyro-scale-error") {
        if (std::fabs(x) >= 0.5) return usageError("--gyro-scale-error is a fraction below 0.5");
        scaleError = x;
      }
      if (arg == "--misalignment-deg") misalign = x;
      if (arg == "--acc-bias") accBias = x;
      if (arg == "--vibration-mps2") vibration = x;
      if (arg == "--vibration-hz") {
        if (!(x > 0)) return usageError("--vibration-hz must be > 0");
        vibrationHz = x;
      }
      if (arg == "--wobble-deg") wobble = x;
      regenerate += " " + arg + " " + v;
    } else {
      return usageError("unknown argument '" + arg + "'");
    }
  }
  if (outPath.empty() && headerPath.empty()) return usageError("nothing to do: give --out and/or --header");
  if (withMag && outPath.empty())
    return usageError("--mag adds columns to the --out recording; the --header recording has no magnetometer");

  SensorModelSettings sensor = ideal ? SensorModelSettings::ideal() : SensorModelSettings();
  sensor.seed = static_cast<uint32_t>(seed);
  const double sign[3] = {1.0, -1.0, 1.0};
  if (!std::isnan(biasWalk)) sensor.gyrBiasRandomWalkDpsPerSqrtS = biasWalk;
  for (int i = 0; i < 3; ++i) {
    if (!std::isnan(biasRamp)) sensor.gyrBiasRampDpsPerS[i] = sign[i] * biasRamp;
    if (!std::isnan(scaleError)) sensor.gyrScale[i] = 1.0 + sign[i] * scaleError;
    if (!std::isnan(misalign)) sensor.gyrMisalignmentDeg[i] = misalign;
    if (!std::isnan(accBias)) sensor.accelBiasMps2[i] = sign[i] * accBias;
  }
  if (!std::isnan(vibration)) sensor.vibrationMps2 = vibration;
  if (!std::isnan(vibrationHz)) sensor.vibrationHz = vibrationHz;

  auto motionFor = [&](MotionScript defaultScript) {
    SyntheticMotionSettings m;
    m.script = script.empty() ? defaultScript : (script == "short" ? MotionScript::kShort
                                                                   : MotionScript::kFull);
    m.speedScale = speed;
    if (!std::isnan(wobble)) m.wobbleDeg = wobble;
    return m;
  };

  // The --out recording is made in memory (about 290 B per sample with its copy for writing): cap
  // it at an hour at 1 kHz, about 1 GB, and ask for at least two samples. (--header has its own,
  // far smaller limit, the sketch's flash, which writeBuiltinRecordingHeader checks.)
  const double kMaxSamples = 3.6e6;
  const SyntheticMotionSettings outMotion = motionFor(MotionScript::kFull);
  const double outRate = rate > 0 ? rate : 1000.0;
  const double outDuration = duration > 0 ? duration : SyntheticMotion(outMotion).periodS();
  if (!outPath.empty()) {
    const double r = outRate, d = outDuration;
    const double n = std::floor(d * r + 1e-9);
    char text[240];
    if (n > kMaxSamples) {
      std::snprintf(text, sizeof text,
                    "--out: %g s at %g Hz is %.0f samples, more than the %.0f (an hour at 1 kHz, about 1 GB of "
                    "memory) one recording may have; generate shorter ones",
                    d, r, n, kMaxSamples);
      return usageError(text);
    }
    if (n < 2) {
      std::snprintf(text, sizeof text, "--out: %g s at %g Hz is %.0f samples; a recording needs at least 2", d, r, n);
      return usageError(text);
    }
  }

  // The built-in recording is made first (in memory, 40 KB at most): one it cannot make is refused
  // before the --out recording is written.
  std::ostringstream headerText;
  double headerRate = 0, headerDuration = 0;
  if (!headerPath.empty()) {
    const SyntheticMotionSettings motion = motionFor(MotionScript::kShort);
    headerRate = rate > 0 ? rate : 100.0;
    headerDuration = duration > 0 ? duration : SyntheticMotion(motion).periodS();
    std::string error;
    if (!writeBuiltinRecordingHeader(headerText, motion, sensor, headerRate, headerDuration,
                                     regenerate + " --header " + headerPath, &error)) {
      std::fprintf(stderr, "vrduino-synth: %s\n", error.c_str());
      return 1;
    }
  }

  if (!outPath.empty()) {
    const SyntheticMotionSettings& motion = outMotion;
    const double r = outRate, d = outDuration;
    MagnetometerModelSettings mag = ideal ? MagnetometerModelSettings::ideal() : MagnetometerModelSettings();
    mag.seed = static_cast<uint32_t>(seed) + 1000u;
    const std::vector<RecordedSample> samples = generateRecording(motion, sensor, r, d, withMag ? &mag : nullptr);
    char description[200];
    std::snprintf(description, sizeof description,
                  "vrduino-synth synthetic head motion, script %s, speed %g, sensor model seed "
                  "%lu%s",
                  motion.script == MotionScript::kShort ? "short" : "full", speed, seed,
                  ideal ? " (ideal sensor)" : "");
    try {
      vrrec::writeRecordingFile(outPath, toRecording(samples, r, description, withMag));
    } catch (const vrrec::RecordingError& e) {
      std::fprintf(stderr, "vrduino-synth: %s\n", e.what());
      return 1;
    }
    std::printf("wrote %zu samples (%.3f s at %g Hz) to %s\n", samples.size(),
                static_cast<double>(samples.size()) / r, r, outPath.c_str());
  }

  if (!headerPath.empty()) {
    std::ofstream out(headerPath);
    if (!out) {
      std::fprintf(stderr, "vrduino-synth: cannot open %s for writing\n", headerPath.c_str());
      return 1;
    }
    out << headerText.str();
    out.close();
    if (!out) {
      std::fprintf(stderr, "vrduino-synth: writing %s failed\n", headerPath.c_str());
      return 1;
    }
    std::printf("wrote the built-in recording (%.0f samples at %g Hz) to %s\n",
                std::floor(headerDuration * headerRate + 1e-9), headerRate, headerPath.c_str());
  }
  return 0;
}
