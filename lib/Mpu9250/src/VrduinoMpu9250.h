// The VRduino's IMU: an InvenSense MPU-9250 (or MPU-9255) on I2C, read as an ImuSource.
//
//   Mpu9250 imu(bus, clock);                  // bus: an I2cBus (Wire at 400 kHz on the Teensy)
//   while (imu.begin() != Mpu9250::kOk) {     // checks WHO_AM_I, resets, configures
//     Serial.printf("# ERROR: %s\n", imu.lastError());
//     ... wait a second, then retry
//   }
//   loop: if (imu.read(sample)) { ... }       // true once per new sample (1 kHz)
//         else if (imu.failed()) { print imu.lastError(), call begin() again }
//
// Default configuration, chosen for head motion (Mpu9250Settings):
// - Gyro ±2000 °/s (16.4 LSB per °/s). Fast head turns reach 500–1000 °/s; a saturated gyro
//   corrupts the orientation for good, while the coarser step (0.061 °/s) is still well below the
//   noise in the 184 Hz band (0.01 °/s/√Hz · √184 Hz ≈ 0.14 °/s rms), so the widest range costs
//   nothing. (±1000 °/s would leave little margin over the peaks.)
// - Accelerometer ±8 g (4096 LSB per g, 0.24 mg steps, far below the ≈3 mg rms noise at 99 Hz).
//   Head accelerations stay within a few g; the accelerometer only supplies the gravity direction,
//   so the finer steps of ±8 g over the course's ±16 g help a little; readings clipped by a
//   shock above 8 g are recognised as saturated and left out of the tilt (the app gives the head
//   tracker this range, Mpu9250Device::accRangeMps2).
// - Gyro DLPF 184 Hz (group delay 2.9 ms) at a 1 kHz output rate (SMPLRT_DIV = 0): the shortest
//   delay of the 1 kHz settings, which matters for motion-to-photon latency; 92 Hz would add 1 ms
//   of delay for √2 less noise, which the integration averages out anyway.
// - Accelerometer DLPF 99 Hz (group delay 2.88 ms): about the same delay as the gyro, so both
//   describe the same instant, with half the noise of the 218 Hz setting; head motion has
//   almost no content above 20 Hz.
//
// Failure handling, never a hang (every wait is bounded by the Clock) and never a stream of zeros:
// - A bus error (no acknowledge) makes the driver call I2cBus::recover() and retry once; in begin()
//   a persistent error means the IMU is missing (kBusError, "no answer at 0x68 ...").
// - A wrong WHO_AM_I gives kWrongId with the value read.
// - After begin(), read() returns false while no new sample is ready. No data-ready for
//   silentTimeoutUs, or all-zero frames for as long, or more than frozenFrameLimit identical frames
//   in a row, puts the driver in the failed state (kSilent / kFrozen): read() then returns false
//   until begin() succeeds again.
// - A failed read transaction is retried on the next call; maxBusErrors of them in a row give kBusError.
#ifndef VRDUINO_MPU9250_H
#define VRDUINO_MPU9250_H

#include <stdint.h>

#include "VrduinoClock.h"
#include "VrduinoI2cBus.h"
#include "VrduinoImuSource.h"
#include "VrduinoMpu9250Registers.h"
#include "VrduinoScalar.h"

struct Mpu9250Settings {
  uint8_t address = mpu9250::kAddress;                      // 0x68, or 0x69 with AD0 high
  mpu9250::GyrRange gyrRange = mpu9250::kGyr2000Dps;     // ±2000 °/s
  mpu9250::AccelRange accelRange = mpu9250::kAccel8G;       // ±8 g
  mpu9250::GyrDlpf gyrDlpf = mpu9250::kGyrDlpf184Hz;     // 184 Hz, 2.9 ms delay
  mpu9250::AccelDlpf accelDlpf = mpu9250::kAccelDlpf99Hz;   // 99 Hz, 2.88 ms delay
  uint8_t sampleRateDivider = 0;                            // output rate 1 kHz / (1 + value)
  uint32_t resetWaitUs = 100000;     // wait after the reset command before talking to the chip, µs
  uint32_t clockWaitUs = 10000;      // wait after selecting the PLL clock, µs
  uint32_t silentTimeoutUs = 50000;  // no new sample for this long means the IMU is silent, µs
  uint16_t frozenFrameLimit = 200;   // this many identical frames in a row means frozen; 0 = off
  uint8_t maxBusErrors = 5;          // failed read transactions in a row before giving up
};

class Mpu9250 : public ImuSource {
 public:
  enum Error : uint8_t {
    kOk = 0,
    kNotStarted,      // begin() not called yet
    kBusError,        // the device does not answer on the bus (missing, wiring, stuck bus)
    kWrongId,         // WHO_AM_I is not 0x71 (MPU-9250) or 0x73 (MPU-9255)
    kConfigMismatch,  // the configuration registers did not read back as written
    kSilent,          // the IMU answers but gives no new samples (data-ready never set)
    kFrozen,          // the IMU gives all-zero or identical frames
  };

  Mpu9250(I2cBus& bus, Clock& clock, const Mpu9250Settings& settings = Mpu9250Settings());

  // Checks WHO_AM_I, resets the chip, selects the PLL clock, writes the configuration, reads it
  // back and waits (at most silentTimeoutUs) for the first sample. Returns kOk, or the error
  // (also in error() and, as a sentence for people, lastError()). May be called again to retry.
  // Takes about resetWaitUs + clockWaitUs (110 ms by default), busy-waiting on the Clock.
  Error begin();

  // ImuSource: if the chip has a new sample (INT_STATUS data-ready), burst-reads the 14 data bytes,
  // converts them (deg/s, m/s², bias not removed) into s and returns true. Otherwise returns false
  // and leaves s unchanged: no new sample yet, or failed() (see the failure handling above).
  // Never waits.
  bool read(ImuSample& s) override;

  // kOk while working; the latest error otherwise.
  Error error() const { return error_; }
  // True after begin() failed or read() detected a missing, silent or frozen IMU; call begin().
  bool failed() const { return error_ != kOk; }
  // The latest error as one sentence without a trailing newline ("" while kOk), e.g.
  // "MPU-9250 WHO_AM_I is 0x00, expected 0x71 (MPU-9250) or 0x73 (MPU-9255)".
  const char* lastError() const { return message_; }

  // The WHO_AM_I value read by the latest begin() (0 when it could not be read).
  uint8_t whoAmI() const { return whoAmI_; }
  // Die temperature of the latest sample, °C.
  Scalar temperatureC() const { return temperatureC_; }
  // Counters since construction: failed transactions, recover() calls, samples delivered.
  uint32_t busErrorCount() const { return busErrors_; }
  uint32_t recoverCount() const { return recoveries_; }
  uint32_t sampleCount() const { return samples_; }

  const Mpu9250Settings& settings() const { return settings_; }

  // Converts the 14 data bytes read from ACCEL_XOUT_H (big-endian accel x y z, temperature,
  // gyro x y z) with the given sensitivities into s (deg/s, m/s²) and the temperature (°C).
  static void convert(const uint8_t data[14], Scalar gyrLsbPerDps, Scalar accLsbPerG, ImuSample& s,
                      Scalar& temperatureC);

 private:
  bool writeChecked(uint8_t reg, uint8_t value);
  bool readChecked(uint8_t reg, uint8_t* data, uint8_t count);
  void waitUs(uint32_t us);
  Error fail(Error e, const char* text);
  Error failHex(Error e, const char* before, uint8_t value, const char* after);
  void checkSilence();
  bool busFailure();

  I2cBus& bus_;
  Clock& clock_;
  Mpu9250Settings settings_;
  Error error_ = kNotStarted;
  char message_[112];
  uint8_t whoAmI_ = 0;
  uint8_t previous_[14];
  uint16_t identicalFrames_ = 0;
  bool lastFrameZero_ = false;
  uint8_t consecutiveBusErrors_ = 0;
  uint32_t lastSampleUs_ = 0;
  Scalar gyrLsbPerDps_ = 16.4f;
  Scalar accLsbPerG_ = 4096.0f;
  Scalar temperatureC_ = 0.0f;
  uint32_t busErrors_ = 0;
  uint32_t recoveries_ = 0;
  uint32_t samples_ = 0;
};

#endif
