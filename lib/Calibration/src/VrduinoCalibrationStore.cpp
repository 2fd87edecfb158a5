#include "VrduinoCalibrationStore.h"

#include <string.h>

#include "VrduinoCrc16.h"

namespace {

const uint8_t kMagic0 = 'V';
const uint8_t kMagic1 = 'C';

void encode(const CalibrationValues& v, uint8_t record[kCalibrationRecordBytes]) {
  record[0] = kMagic0;
  record[1] = kMagic1;
  record[2] = kCalibrationRecordVersion;
  record[3] = static_cast<uint8_t>(kCalibrationPayloadBytes);
  const Scalar* groups[4] = {v.gyrBias, v.gyrVariance, v.accBias, v.accVariance};
  size_t at = 4;
  for (int g = 0; g < 4; ++g) {
    for (int i = 0; i < 3; ++i) {
      uint32_t bits;
      memcpy(&bits, &groups[g][i], sizeof bits);
      for (int b = 0; b < 4; ++b) record[at++] = static_cast<uint8_t>(bits >> (8 * b));
    }
  }
  const uint16_t crc = crc16(record, at);
  record[at++] = static_cast<uint8_t>(crc >> 8);
  record[at] = static_cast<uint8_t>(crc & 0xFFu);
}

void decode(const uint8_t record[kCalibrationRecordBytes], CalibrationValues& v) {
  Scalar* groups[4] = {v.gyrBias, v.gyrVariance, v.accBias, v.accVariance};
  size_t at = 4;
  for (int g = 0; g < 4; ++g) {
    for (int i = 0; i < 3; ++i) {
      uint32_t bits = 0;
      for (int b = 0; b < 4; ++b) bits |= static_cast<uint32_t>(record[at++]) << (8 * b);
      memcpy(&groups[g][i], &bits, sizeof bits);
    }
  }
}

bool fits(const ByteStorage& storage, size_t base) {
  return storage.size() >= kCalibrationRecordBytes && base <= storage.size() - kCalibrationRecordBytes;
}

}  // namespace

const char* calibrationLoadText(CalibrationLoad result) {
  switch (result) {
    case CalibrationLoad::Loaded: return "loaded";
    case CalibrationLoad::Blank: return "EEPROM blank";
    case CalibrationLoad::NoRecord: return "no calibration record";
    case CalibrationLoad::WrongVersion: return "record of another format version";
    case CalibrationLoad::WrongLength: return "record of the wrong length";
    case CalibrationLoad::BadChecksum: return "checksum mismatch";
    case CalibrationLoad::BadValues: return "implausible values";
    case CalibrationLoad::TooSmall: return "storage too small";
  }
  return "?";
}

CalibrationLoad loadCalibration(const ByteStorage& storage, CalibrationValues& out, size_t base,
                                CalibrationCheck* why, const RestCalibrationSettings& limits) {
  if (!fits(storage, base)) return CalibrationLoad::TooSmall;
  uint8_t record[kCalibrationRecordBytes];
  bool blank = true;
  for (size_t i = 0; i < kCalibrationRecordBytes; ++i) {
    record[i] = storage.read(base + i);
    if (record[i] != 0xFFu) blank = false;
  }
  if (blank) return CalibrationLoad::Blank;
  if (record[0] != kMagic0 || record[1] != kMagic1) return CalibrationLoad::NoRecord;
  if (record[2] != kCalibrationRecordVersion) return CalibrationLoad::WrongVersion;
  if (record[3] != kCalibrationPayloadBytes) return CalibrationLoad::WrongLength;
  const size_t crcAt = 4 + kCalibrationPayloadBytes;
  const uint16_t stored = static_cast<uint16_t>((record[crcAt] << 8) | record[crcAt + 1]);
  if (crc16(record, crcAt) != stored) return CalibrationLoad::BadChecksum;
  CalibrationValues v;
  decode(record, v);
  const CalibrationCheck check = checkCalibration(v, limits);
  if (why != nullptr) *why = check;
  if (!check.plausible()) return CalibrationLoad::BadValues;
  out = v;
  return CalibrationLoad::Loaded;
}

bool saveCalibration(ByteStorage& storage, const CalibrationValues& values, size_t base) {
  if (!fits(storage, base)) return false;
  uint8_t record[kCalibrationRecordBytes];
  encode(values, record);
  for (size_t i = 0; i < kCalibrationRecordBytes; ++i)
    if (storage.read(base + i) != record[i]) storage.write(base + i, record[i]);
  for (size_t i = 0; i < kCalibrationRecordBytes; ++i)
    if (storage.read(base + i) != record[i]) return false;
  return true;
}
