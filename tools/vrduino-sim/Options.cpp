#include "Options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace {

bool parseDouble(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (errno != 0 || end == text.c_str() || *end != '\0' || !std::isfinite(v)) return false;
  out = v;
  return true;
}

bool parseUint32(const std::string& text, uint32_t& out) {
  if (text.empty() || text[0] == '-') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 0);
  if (errno != 0 || end == text.c_str() || *end != '\0' || v > 0xFFFFFFFFull) return false;
  out = static_cast<uint32_t>(v);
  return true;
}

// "a[,b[,c]]": 1 to max numbers separated by commas.
bool parseList(const std::string& text, std::size_t max, std::vector<double>& out) {
  out.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    double v = 0;
    if (!parseDouble(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start), v)) return false;
    out.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out.size() <= max;
}

}  // namespace

const char* simToolName() {
#ifdef VRDUINO_SIM_FLAT
  return "vrduino-sim-flat";
#else
  return "vrduino-sim";
#endif
}

std::string simUsage() {
  return std::string("Usage: ") + simToolName() + R"( [options]

The virtual VRduino: the real sketch (vrduino/vrduino.ino, vrduino/src, lib/) compiled for this
computer against a host implementation of the Arduino/Teensy API. Its MPU-9250 is simulated at
register level, measuring synthetic head motion (default) or replaying a recording; its USB serial
port is stdin/stdout or a pseudo-terminal. It speaks docs/protocol.md: send the command bytes
0-7, r, b, m, ? and read the lines.
)"
#ifdef VRDUINO_SIM_FLAT
         R"(
This is vrduino-sim-flat: the same board with the sketch as set up for the handout's Serial
Plotter check, two settings of vrduino.ino changed: it starts in FLAT (streamMode 1) instead of
INFO, and runs the self-tests at start-up (test = true: "# self-test: ..." lines, then
"total passes: N/M"). Everything else, and every option below, is vrduino-sim's.
)"
#endif
         R"(
Serial port (one of):
  --stdio            protocol over stdin/stdout: bytes read from stdin are command bytes, the
                     board's output goes to stdout (default). EOF on stdin only stops the input.
  --pty PATH         create a pseudo-terminal in raw mode and link it at PATH (e.g. /tmp/vrduino),
                     so any serial program can open PATH; output is discarded while no program has
                     it open, and programs may close and reopen it. The link is removed at exit.

IMU input:
  --motion NAME      synthetic head motion: full (60 s script: turns, nods, tilts, fast turns,
                     rests; loops), short (25 s script), rest (the board lies still). Default full.
  --replay FILE.csv  replay a recording instead (CSV: t_s,gyr_*_dps,acc_*_mps2,... as in
                     docs/evaluation.md); it loops; samples are held until the next one.
  --seed N           seed of the sensor model's noise and bias walk (default 1).
  --imu STATE        ok (default), mpu9255 (WHO_AM_I 0x73), absent (nothing answers on the bus),
                     silent (answers, never has data), stuck (bus stuck until cleared),
                     wrong-id (WHO_AM_I 0x00): to see the sketch's error handling.

Magnetometer (the AK8963 behind the MPU-9250's bypass, 100 Hz; synthetic motion: a 50 uT field
with 60 deg dip, magnetic north along world -z, the board's hard and soft iron and 0.3 uT noise;
--replay: the recording's mag_*_uT columns, none without them):
  --mag STATE        ok (default), absent (nothing answers at 0x0C: the board runs 6D), silent
                     (answers, never has data), wrong-id (WIA 0x00).
  --mag-ideal        no hard/soft iron and no noise on the board (the field as it is).
  --magnet START[,NEAR_CM[,MOMENT]]
                     a magnet approaches: from 1 m at START s it comes to NEAR_CM cm (default 10)
                     in 4 s, stays 6 s and leaves in 4 s; dipole moment MOMENT A*m^2 (default 0.1:
                     20 uT at 10 cm). Repeat the option for several.
  --steel-desk START[,RAMP_S[,OFFSET_UT]]
                     the board comes over a steel desk: from START s over RAMP_S s (default 20)
                     the field gains an offset of OFFSET_UT uT (default 12, world direction
                     (0.67, -0.5, 0.5)) and its vertical part grows by 10 %. Repeatable.

Time:
  --speed X          run X times real time (default 1: samples at the IMU's real rate).
  --fast             as fast as possible (tests).
  --duration S       stop after S simulated seconds, S > 0 (default: run until interrupted).
  --start-us N       first value of micros() (default 0; 4290000000 makes the 32-bit counter
                     wrap after about 5 s, as a Teensy's does after 71.6 min).

Board:
  --usb-flush-us N   how long the USB serial holds a partly filled 64-byte packet when the sketch
                     does not flush: 5000 (default, Teensy 3.x TRANSMIT_FLUSH_TIMEOUT), 75 (Teensy 4),
                     0 (every write leaves at once). Full packets always leave at once.
  --eeprom FILE      keep the board's 2048-byte EEPROM in FILE (created when missing), so a
                     calibration stored by the sketch is there at the next start. Default: in
                     memory, erased at every start.
  --quiet            no status messages on stderr.
  --help             this text.

Exit status: 0 after --duration or on SIGINT/SIGTERM; 1 when a file cannot be used (a --replay
recording that cannot be read or is malformed, the --eeprom file, the --pty path) or on a runtime
failure; 2 on bad options.
)";
}

bool parseSimOptions(int argc, char** argv, SimOptions& o, std::string& error) {
  bool havePort = false;
  bool haveMotion = false, haveSpeed = false, haveMagField = false;  // for the options that exclude others
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc) {
        error = "option " + arg + " needs a value";
        return false;
      }
      out = argv[++i];
      return true;
    };
    std::string v;
    if (arg == "--help" || arg == "-h") {
      o.help = true;
    } else if (arg == "--stdio") {
      if (havePort && o.port != SimOptions::Port::kStdio) {
        error = "--stdio and --pty exclude each other";
        return false;
      }
      o.port = SimOptions::Port::kStdio;
      havePort = true;
    } else if (arg == "--pty") {
      if (!value(v)) return false;
      if (havePort && o.port != SimOptions::Port::kPty) {
        error = "--stdio and --pty exclude each other";
        return false;
      }
      if (v.empty()) {
        error = "--pty needs a path";
        return false;
      }
      o.port = SimOptions::Port::kPty;
      o.ptyPath = v;
      havePort = true;
    } else if (arg == "--replay") {
      if (!value(v)) return false;
      o.replayPath = v;
    } else if (arg == "--motion") {
      if (!value(v)) return false;
      haveMotion = true;
      if (v == "full") o.motion = SimOptions::Motion::kFull;
      else if (v == "short") o.motion = SimOptions::Motion::kShort;
      else if (v == "rest") o.motion = SimOptions::Motion::kRest;
      else {
        error = "--motion must be full, short or rest, not '" + v + "'";
        return false;
      }
    } else if (arg == "--speed") {
      if (!value(v)) return false;
      haveSpeed = true;
      if (!parseDouble(v, o.speed) || o.speed <= 0.0 || o.speed > 1e6) {
        error = "--speed needs a number > 0 (times real time), not '" + v + "'";
        return false;
      }
    } else if (arg == "--fast") {
      o.fast = true;
    } else if (arg == "--usb-flush-us") {
      if (!value(v)) return false;
      double us = 0.0;
      if (!parseDouble(v, us) || us < 0.0 || us > 1e6 || us != static_cast<double>(static_cast<uint32_t>(us))) {
        error = "--usb-flush-us needs whole microseconds from 0 to 1000000, not '" + v + "'";
        return false;
      }
      o.usbFlushUs = static_cast<uint32_t>(us);
    } else if (arg == "--duration") {
      if (!value(v)) return false;
      if (!parseDouble(v, o.durationS) || o.durationS <= 0.0 || o.durationS > 1e9) {
        error = "--duration needs simulated seconds > 0 (leave it out to run until interrupted), not '" + v + "'";
        return false;
      }
    } else if (arg == "--eeprom") {
      if (!value(v)) return false;
      if (v.empty()) {
        error = "--eeprom needs a file name";
        return false;
      }
      o.eepromPath = v;
    } else if (arg == "--seed") {
      if (!value(v)) return false;
      if (!parseUint32(v, o.seed)) {
        error = "--seed needs an integer 0..4294967295, not '" + v + "'";
        return false;
      }
    } else if (arg == "--start-us") {
      if (!value(v)) return false;
      if (!parseUint32(v, o.startUs)) {
        error = "--start-us needs an integer 0..4294967295, not '" + v + "'";
        return false;
      }
    } else if (arg == "--imu") {
      if (!value(v)) return false;
      if (v == "ok") o.imu = SimOptions::Imu::kOk;
      else if (v == "mpu9255") o.imu = SimOptions::Imu::kMpu9255;
      else if (v == "absent") o.imu = SimOptions::Imu::kAbsent;
      else if (v == "silent") o.imu = SimOptions::Imu::kSilent;
      else if (v == "stuck") o.imu = SimOptions::Imu::kStuck;
      else if (v == "wrong-id") o.imu = SimOptions::Imu::kWrongId;
      else {
        error = "--imu must be ok, mpu9255, absent, silent, stuck or wrong-id, not '" + v + "'";
        return false;
      }
    } else if (arg == "--mag") {
      if (!value(v)) return false;
      if (v == "ok") o.mag = SimOptions::Mag::kOk;
      else if (v == "absent") o.mag = SimOptions::Mag::kAbsent;
      else if (v == "silent") o.mag = SimOptions::Mag::kSilent;
      else if (v == "wrong-id") o.mag = SimOptions::Mag::kWrongId;
      else {
        error = "--mag must be ok, absent, silent or wrong-id, not '" + v + "'";
        return false;
      }
    } else if (arg == "--mag-ideal") {
      o.magIdeal = true;
    } else if (arg == "--magnet") {
      if (!value(v)) return false;
      std::vector<double> n;
      if (!parseList(v, 3, n) || n[0] < 0 || (n.size() > 1 && !(n[1] >= 1 && n[1] <= 100)) ||
          (n.size() > 2 && !(n[2] > 0 && n[2] <= 100))) {
        error = "--magnet needs START_S[,NEAR_CM[,MOMENT_Am2]] with START >= 0, NEAR 1..100 cm, MOMENT in (0, 100], not '" + v + "'";
        return false;
      }
      MagnetApproach m;
      m.startS = n[0];
      if (n.size() > 1) m.nearM = n[1] / 100.0;
      if (n.size() > 2) m.momentAm2 = n[2];
      o.magnets.push_back(m);
    } else if (arg == "--steel-desk") {
      if (!value(v)) return false;
      std::vector<double> n;
      if (!parseList(v, 3, n) || n[0] < 0 || (n.size() > 1 && !(n[1] >= 0 && n[1] <= 1e6)) ||
          (n.size() > 2 && !(n[2] >= 0 && n[2] <= 1000))) {
        error = "--steel-desk needs START_S[,RAMP_S[,OFFSET_UT]] with START >= 0, RAMP >= 0 s, OFFSET 0..1000 uT, not '" + v + "'";
        return false;
      }
      SteelDesk d;
      d.startS = n[0];
      if (n.size() > 1) d.rampS = n[1];
      const double offset = n.size() > 2 ? n[2] : 12.0;
      const double dir[3] = {0.6667, -0.5, 0.5};  // roughly unit: (0.667² + 0.5² + 0.5²)^½ = 1.0
      for (int k = 0; k < 3; ++k) d.offsetUt[k] = offset * dir[k];
      o.desks.push_back(d);
    } else if (arg == "--quiet") {
      o.quiet = true;
    } else {
      error = "unknown option '" + arg + "'";
      return false;
    }
    if (arg == "--magnet" || arg == "--steel-desk" || arg == "--mag-ideal") haveMagField = true;
  }
  // Options that would be ignored together are refused, not dropped without a word.
  if (o.fast && haveSpeed) {
    error = "--fast and --speed exclude each other (--fast: as fast as possible)";
    return false;
  }
  if (!o.replayPath.empty() && haveMotion) {
    error = "--motion and --replay exclude each other (a replay brings its own motion)";
    return false;
  }
  if (!o.replayPath.empty() && haveMagField) {
    error = "--magnet, --steel-desk and --mag-ideal shape the synthetic motion's field; a --replay plays its own "
            "mag_*_uT columns";
    return false;
  }
  return true;
}
