// Command line of vrduino-sim.
#ifndef VRDUINO_SIM_TOOL_OPTIONS_H
#define VRDUINO_SIM_TOOL_OPTIONS_H

#include <stdint.h>

#include <string>
#include <vector>

#include "MagneticEnvironment.h"

struct SimOptions {
  enum class Port { kStdio, kPty };
  enum class Imu { kOk, kMpu9255, kAbsent, kSilent, kStuck, kWrongId };
  enum class Motion { kFull, kShort, kRest };
  enum class Mag { kOk, kAbsent, kSilent, kWrongId };

  Port port = Port::kStdio;
  std::string ptyPath;
  std::string replayPath;     // empty: the synthetic motion
  Motion motion = Motion::kFull;
  double speed = 1.0;         // simulated seconds per wall-clock second
  bool fast = false;          // as fast as possible
  uint32_t usbFlushUs = 5000; // a partly filled USB packet waits this long unless flushed (Teensy 3.x: 5 ms)
  double durationS = 0.0;     // stop after this much simulated time; 0 = run until stopped
  std::string eepromPath;     // empty: EEPROM in memory only
  uint32_t seed = 1;
  uint32_t startUs = 0;       // first micros() value
  Imu imu = Imu::kOk;
  Mag mag = Mag::kOk;                    // the AK8963's state
  bool magIdeal = false;                 // no hard/soft iron and no noise on the board
  std::vector<MagnetApproach> magnets;   // --magnet
  std::vector<SteelDesk> desks;          // --steel-desk
  bool quiet = false;         // no status messages on stderr
  bool help = false;
};

// Parses argv. Returns false with a message for people on bad input.
bool parseSimOptions(int argc, char** argv, SimOptions& options, std::string& error);

// The program's name: vrduino-sim, or vrduino-sim-flat (built with VRDUINO_SIM_FLAT=1).
const char* simToolName();

// The --help text.
std::string simUsage();

#endif
