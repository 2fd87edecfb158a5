// A calibration kept in EEPROM so that the board need not be recalibrated at every power-up.
//
// Record layout at a base address (54 bytes; floats as IEEE-754 single, little-endian):
//   0..1  magic 'V' 'C'
//   2     format version (kCalibrationRecordVersion)
//   3     payload length in bytes (48)
//   4..51 gyrBias[3], gyrVariance[3], accBias[3], accVariance[3]
//   52..53 CRC-16/CCITT-FALSE of bytes 0..51, high byte first
// A record is used only when all of it checks out, its values included (VrduinoCalibrationCheck.h: a
// valid checksum with a gyro bias of 1e30 °/s is refused); otherwise loading says why and changes
// nothing.
#ifndef VRDUINO_CALIBRATION_STORE_H
#define VRDUINO_CALIBRATION_STORE_H

#include <stddef.h>
#include <stdint.h>

#include "VrduinoByteStorage.h"
#include "VrduinoCalibrationCheck.h"
#include "VrduinoCalibrationValues.h"

const uint8_t kCalibrationRecordVersion = 1;
const size_t kCalibrationPayloadBytes = 12 * 4;
const size_t kCalibrationRecordBytes = 4 + kCalibrationPayloadBytes + 2;

enum class CalibrationLoad : uint8_t {
  Loaded,        // the record was valid and is in the output
  Blank,         // erased EEPROM (0xFF): nothing was ever stored
  NoRecord,      // something else is stored there (wrong magic)
  WrongVersion,  // written by another format version
  WrongLength,
  BadChecksum,   // damaged record
  BadValues,     // checksum right but the values are implausible (checkCalibration)
  TooSmall,      // the storage cannot hold a record at that address
};

// A short phrase for people, e.g. "checksum mismatch".
const char* calibrationLoadText(CalibrationLoad result);

// Reads the record at baseAddress into out (unchanged unless Loaded). For BadValues, *why (when
// given) says which value is implausible; limits are those of an accepted rest calibration.
CalibrationLoad loadCalibration(const ByteStorage& storage, CalibrationValues& out, size_t baseAddress = 0,
                                CalibrationCheck* why = nullptr,
                                const RestCalibrationSettings& limits = RestCalibrationSettings());

// Writes the record at baseAddress, touching only the bytes that change, and reads it back.
// Returns false when the storage is too small or the read-back does not match.
bool saveCalibration(ByteStorage& storage, const CalibrationValues& values, size_t baseAddress = 0);

#endif
