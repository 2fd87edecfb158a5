// The VRduino head-tracking sketch: Teensy 3.2 (or 4.0) with an MPU-9250, for the Arduino IDE with
// Teensyduino. Before the first build make the toolkit's libraries visible to the IDE:
//   scripts/arduino-ide-setup.sh        (links every lib/* folder into the sketchbook's libraries/)
// Open the Serial Monitor at 115200 baud, any line ending, and send ? for the list of commands.
//
// This file only holds the settings and connects the hardware; everything else (IMU start-up and
// retries, calibration and its EEPROM copy, the filters, commands and streaming) is in
// lib/VrduinoApp, which the host tests run with simulated hardware. Serial protocol: docs/protocol.md.
#include <Arduino.h>
#include <EEPROM.h>
#include <Wire.h>

#include "VrduinoAk8963.h"
#include "VrduinoMpu9250.h"
#include "VrduinoMpu9250Device.h"
#include "VrduinoSimulatedImu.h"
#include "VrduinoApp.h"
#include "src/ArduinoClock.h"
#include "src/EepromStorage.h"
#include "src/SerialByteStream.h"
#include "src/TeensyWireBus.h"

// ------------------------------------------------------------------------------------------------
// Settings

// Complementary filter weight of the gyro (0..1), for FLAT comp and QC: 0.9 as in the course; 0
// follows the accelerometer only, 1 the gyro only. It is the weight per 10 ms, as in the course,
// whose loop ran at about 100 Hz (delay(10)): the sketch samples at 1 kHz and filters each sample
// with alpha_sample = alphaImuFilter^(dt / 0.01 s) (0.9 -> 0.98952 per 1 ms sample), so the filters
// have the course's time constant, about 0.095 s for 0.9 (-0.01 s / ln(alpha)), at any rate.
// computeFlatlandRollComp/updateQuaternionComp stay per sample, as the course defines them.
// (The recommended tracker, QH/HEAD, is tuned by time constants instead and does not use it.)
const float alphaImuFilter = 0.9f;

// true: replay the built-in recording of synthetic head motion instead of reading the IMU.
const bool simulateImu = false;

// true: at start-up load the last good calibration from EEPROM, then measure bias and variance
// again from 1000 samples (keep the board still for 1 s after reset); a measurement disturbed by
// motion is rejected and the stored one kept. false: use gyrBiasSet below (deg/s, x y z).
const bool measureImuBias = true;
const float gyrBiasSet[3] = {0.0f, 0.0f, 0.0f};

// true: run the quaternion and math self-tests at start-up (the cases of lib/OrientationSelfTest,
// which the host suite runs too), one "# self-test: PASS name" / "# self-test: FAIL name: ..." line each, then
// "total passes: N/M"; the sketch then carries on as usual.
const bool test = false;

// true: the recommended tracker (QH, HEAD) takes its heading from the magnetometer (9D) once the
// magnetometer is calibrated: send m and turn the board slowly through all orientations for 20 s
// (README, "Magnetometer calibration"); the calibration is kept in EEPROM. false: 6D, heading from
// the gyro alone (it drifts a few degrees per minute).
const bool magnetometer9D = true;

// Stream mode at start-up; send 0..7 to change it: 0 INFO, 1 FLAT, 2 THREED, 3 GYR, 4 ACC, 5 QC,
// 6 RAW (every sample, for recording), 7 HEAD (for the render page).
const protocol::StreamMode streamMode = protocol::StreamMode::Info;

// Lines per second of the FLAT, THREED, GYR, ACC, QC and HEAD modes; the filters still run at the
// IMU's 1 kHz. INFO comes once a second, RAW with every sample.
const uint32_t streamRateHz = 100;

// Serial Monitor speed (the Teensy's USB serial ignores it).
const uint32_t baud = 115200;

// ------------------------------------------------------------------------------------------------
// Hardware

VrduinoSettings makeSettings() {
  VrduinoSettings s;
  s.alphaImuFilter = alphaImuFilter;
  s.simulateImu = simulateImu;
  s.measureImuBias = measureImuBias;
  for (int i = 0; i < 3; ++i) s.gyrBiasSet[i] = gyrBiasSet[i];
  s.test = test;
  s.magnetometer9D = magnetometer9D;
  s.streamMode = streamMode;
  s.streamRateHz = streamRateHz;
  s.baud = baud;
  return s;
}

ArduinoClock sampleClock;
TeensyWireBus wireBus(400000);
Mpu9250 imuDriver(wireBus, sampleClock);
Ak8963 magnetometerDriver(wireBus, sampleClock);  // the MPU-9250's AK8963, through its I2C bypass
Mpu9250Device realImu(imuDriver, &magnetometerDriver);
SimulatedImu simulatedSource(sampleClock);
ImuSourceDevice simulatedImu = simulatedImuDevice(simulatedSource);
SerialByteStream serialStream(Serial);
EepromStorage eepromStorage;

ImuDevice& chosenImu() {
  if (simulateImu) return simulatedImu;
  return realImu;
}

VrduinoApp app(chosenImu(), sampleClock, serialStream, eepromStorage, makeSettings());

void setup() {
  Serial.begin(baud);
  // Give the computer up to 2 s to open the USB port, so the start-up messages are not lost.
  const uint32_t startMs = millis();
  while (!Serial && millis() - startMs < 2000u) {
  }
  if (!simulateImu) wireBus.begin();
  app.setup();
}

void loop() { app.loop(); }
