// libFuzzer target: the EEPROM calibration record parser (lib/Calibration) on any bytes. The first
// input byte chooses whether the record's CRC is repaired first (so the fuzzer gets past the
// checksum to the values) and where in the EEPROM the record sits. A loaded record must hold
// plausible values (checkCalibration), saving them must give back the same record, and a record
// that is not loaded must leave the output untouched.
#include <cstdint>
#include <cstring>
#include <vector>

#include "VrduinoCalibrationCheck.h"
#include "VrduinoCalibrationStore.h"
#include "VrduinoCrc16.h"
#include "FuzzCheck.h"
#include "support/RamStorage.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const uint8_t control = data[0];
  ++data;
  --size;
  const size_t base = control & 0x0F;  // 0..15
  RamStorage eeprom((control & 0x40) ? size : base + kCalibrationRecordBytes + 8);  // sometimes too small
  for (size_t i = 0; i < size && base + i < eeprom.bytes.size(); ++i) eeprom.bytes[base + i] = data[i];
  if ((control & 0x80) && base + kCalibrationRecordBytes <= eeprom.bytes.size()) {
    const uint16_t crc = crc16(&eeprom.bytes[base], kCalibrationRecordBytes - 2);
    eeprom.bytes[base + kCalibrationRecordBytes - 2] = static_cast<uint8_t>(crc >> 8);
    eeprom.bytes[base + kCalibrationRecordBytes - 1] = static_cast<uint8_t>(crc & 0xFF);
  }
  CalibrationValues out;
  for (int i = 0; i < 3; ++i) out.gyrBias[i] = 12345.0f;  // a marker: unchanged unless loaded
  CalibrationCheck why;
  const CalibrationLoad result = loadCalibration(eeprom, out, base, &why);
  FUZZ_CHECK(calibrationLoadText(result)[0] != '?', "unknown result %d", static_cast<int>(result));
  if (result != CalibrationLoad::Loaded) {
    FUZZ_CHECK(out.gyrBias[0] == 12345.0f && out.gyrBias[1] == 12345.0f && out.gyrBias[2] == 12345.0f,
               "output changed by a refused record (%s)", calibrationLoadText(result));
    if (result == CalibrationLoad::BadValues) FUZZ_CHECK(!why.plausible(), "BadValues without a reason");
    return 0;
  }
  const CalibrationCheck check = checkCalibration(out);
  FUZZ_CHECK(check.plausible(), "loaded implausible values: %s", calibrationFaultText(check.fault));
  for (int i = 0; i < 3; ++i)
    FUZZ_CHECK(std::fabs(out.gyrBias[i]) <= 50.0f, "gyro bias %g was loaded", out.gyrBias[i]);
  const std::vector<uint8_t> before = eeprom.bytes;
  FUZZ_CHECK(saveCalibration(eeprom, out, base), "saving loaded values failed");
  FUZZ_CHECK(eeprom.bytes == before, "saving the loaded values changed the record");
  return 0;
}
