// Writes lib/SimulatedImu/src/VrduinoBuiltinRecording.h: the recording the sketch replays from flash when
// simulateImu is true (see VrduinoSimulatedImu.h for how the board replays it).
//
// The samples are the sensor model's measurement of the synthetic motion without its white noise
// (bias, random walk, scale, quantisation and saturation included), as raw MPU-9250 words at
// rateHz; the white-noise standard deviation of the model, in LSB, is stored beside them and the
// board adds the noise at its 1 kHz replay rate.
#ifndef VRDUINO_SIM_BUILTIN_RECORDING_WRITER_H
#define VRDUINO_SIM_BUILTIN_RECORDING_WRITER_H

#include <cstddef>
#include <iosfwd>
#include <string>

#include "SensorModel.h"
#include "SyntheticMotion.h"

// Flash budget of the built-in recording on the Teensy 3.2, bytes.
const std::size_t kBuiltinRecordingMaxBytes = 40 * 1024;

// Writes the header. regenerate: the command line to print in the header's comment. Returns false
// with a message when the recording would not fit in kBuiltinRecordingMaxBytes (or more than
// 65535 samples), the rate is not a whole number of Hz in 1 ... 1000, or the stream failed.
bool writeBuiltinRecordingHeader(std::ostream& out, const SyntheticMotionSettings& motion,
                                 const SensorModelSettings& sensor, double rateHz,
                                 double durationS, const std::string& regenerate,
                                 std::string* error);

#endif
