// All of the VRduino sketch's logic, free of hardware. The sketch only creates the adapters:
//
//   VrduinoApp app(imuDevice, clock, serial, eeprom, settings);
//   void setup() { app.setup(); }
//   void loop()  { app.loop(); }    // call as often as possible: never blocks, never delay()s
//
// Each loop() handles every waiting command byte, then reads at most one IMU sample; every sample
// runs every filter (course filters in OrientationTracker, the recommended HeadTracker) and feeds a
// running calibration. Lines go out as docs/protocol.md says: RAW for every sample, INFO once a
// second of sample time, the other modes at settings.streamRateHz. What one setup() or loop() wrote
// (a line group: e.g. THREED's four lines of a sample) is flushed at its end, so it leaves the board
// at once instead of waiting for the USB serial's flush timer.
//
// Start-up: a banner; the self-tests if settings.test; with measureImuBias the last good
// calibration from EEPROM (if valid), then a fresh rest calibration that replaces it when the board
// was still (and is stored) or is rejected with a warning when it moved; without measureImuBias
// the gyrBiasSet values. A missing IMU gives "# ERROR: ..." and a retry every imuRetryUs, never a
// line of made-up data; an IMU that goes silent mid-run likewise. Commands work throughout, also
// during a calibration ('b' restarts it, 'r' resets the estimates, mode changes apply at once).
// The magnetometer calibration from EEPROM is loaded at start-up and 'm' makes a new one
// (VrduinoAppMagnetometer.cpp).
#ifndef VRDUINO_APP_H
#define VRDUINO_APP_H

#include <stddef.h>
#include <stdint.h>

#include "VrduinoByteStorage.h"
#include "VrduinoByteStream.h"
#include "VrduinoCalibrationValues.h"
#include "VrduinoClock.h"
#include "VrduinoImuDevice.h"
#include "VrduinoMagCalibration.h"
#include "VrduinoMagCalibrator.h"
#include "VrduinoMagFitMonitor.h"
#include "VrduinoOrientationSelfTestRunner.h"
#include "VrduinoOrientationTracker.h"
#include "VrduinoRestCalibration.h"
#include "VrduinoSelfTestRunner.h"
#include "VrduinoSerialProtocol.h"
#include "VrduinoSettings.h"

// The recommended tracker (lib/HeadTracker) runs beside the course's filters; QH and HEAD show it.
// (Included unconditionally: the Arduino IDE discovers libraries from failed includes, so an
// optional include would silently leave it out.)
#include "VrduinoHeadTracker.h"

class VrduinoApp {
 public:
  // selfTest: what test = true runs; nullptr (the default) runs the built-in OrientationSelfTest cases.
  VrduinoApp(ImuDevice& imu, Clock& clock, ByteStream& serial, ByteStorage& storage,
             const VrduinoSettings& settings = VrduinoSettings(), SelfTestRunner* selfTest = nullptr);

  void setup();
  void loop();

  // Observers, for tests and the virtual board.
  protocol::StreamMode streamMode() const { return mode_; }
  bool imuReady() const { return imuState_ == ImuRunning; }
  bool calibrating() const { return calibration_.running(); }
  const CalibrationValues& calibration() const { return tracker_.getCalibration(); }  // the values in use
  const OrientationTracker& tracker() const { return tracker_; }
  Quaternion headOrientation() const;                    // QH
  const HeadTracker& headTracker() const { return head_; }  // the recommended tracker itself
  uint32_t readsPerSecond() const { return readsPerSecond_; }   // the latest nReads/sec
  uint32_t samplesFiltered() const { return samplesFiltered_; } // since setup()
  uint32_t selfTestPasses() const { return testPassed_; }
  uint32_t selfTestTotal() const { return testTotal_; }
  const VrduinoSettings& settings() const { return settings_; }
  // The magnetometer (VrduinoAppMagnetometer.cpp): the guided calibration ('m'), the calibration in
  // use (hasMagCalibration(); in 9D it is put aside with a warning when it no longer fits the
  // board, MagFitMonitor), and the latest fresh reading with it applied, µT (what the 9D tracker
  // gets); magSamplesCalibrated() counts those readings.
  bool magCalibrating() const { return magSession_.running(); }
  bool hasMagCalibration() const { return haveMagCal_; }
  const MagCalibration& magCalibration() const { return magCal_; }
  const Scalar* calibratedMag() const { return magCalibrated_; }
  uint32_t magSamplesCalibrated() const { return magSamplesCalibrated_; }
  const MagFitMonitor& magFitMonitor() const { return magFit_; }

 private:
  // Reads the device and keeps a copy of the raw sample (before bias removal) for RAW lines and
  // the calibration, while OrientationTracker reads through it.
  class TeeImu : public ImuSource {
   public:
    explicit TeeImu(ImuDevice& device) : device_(device) {}
    bool read(ImuSample& s) override {
      if (!device_.read(s)) return false;
      last = s;
      return true;
    }
    ImuSample last{};

   private:
    ImuDevice& device_;
  };

  enum ImuState : uint8_t { ImuMissing, ImuRunning };

  void handleByte(int byte);
  void startImu();
  void imuFailed(const char* what);
  void onSample();
  void finishCalibration();
  // The one place a calibration is taken into use: OrientationTracker keeps it (all four values;
  // INFO reports them from there), HeadTracker starts its bias estimate from the gyro bias (the
  // only calibration value it uses).
  // measuredNow: just measured at rest (RestCalibration accepted it); else stored or set by hand.
  void applyCalibration(const CalibrationValues& values, bool measuredNow);
  void resetEstimates();
  void streamLines();
  void streamInfo();
  void sendNotice();  // the device's notice(), if any, as a "# " line
  void loadMagCalibration();
  void startMagCalibration();
  void magnetometerSample(const ImuSample& raw, uint32_t t);
  void finishMagCalibration(const ImuSample& raw);

  void send(size_t n);  // writes line_[0..n) when n > 0
  void sendText(const char* text);
  void loopPass();
  void flushLineGroup();  // serial_.flush() when something was written since the last one

  ImuDevice& imu_;
  Clock& clock_;
  ByteStream& serial_;
  ByteStorage& storage_;
  VrduinoSettings settings_;
  OrientationSelfTestRunner builtinSelfTest_;
  SelfTestRunner* selfTest_;

  TeeImu tee_;
  OrientationTracker tracker_;
  HeadTracker head_;
  RestCalibration calibration_;
  bool startupCalibration_ = false;
  MagCalibrator magSession_;
  MagCalibration magCal_;
  bool haveMagCal_ = false;
  MagFitMonitor magFit_;  // whether magCal_ still fits the board (9D only)
  unsigned magFieldsAccepted_ = 0;  // new fields the 9D heading had accepted at the last reading
  Scalar magCalibrated_[3] = {0.0f, 0.0f, 0.0f};
  uint32_t magSamplesCalibrated_ = 0;

  protocol::StreamMode mode_;
  ImuState imuState_ = ImuMissing;
  uint32_t lastAttemptUs_ = 0;    // clock time of the latest begin()
  uint32_t lastSampleUs_ = 0;     // clock time of the latest sample

  uint32_t outputPeriodUs_;
  bool haveOutputTime_ = false;
  uint32_t nextOutputUs_ = 0;     // sample time of the next paced line
  bool haveRateWindow_ = false;
  uint32_t rateWindowStartUs_ = 0;
  uint32_t rateCount_ = 0;
  uint32_t readsPerSecond_ = 0;
  uint32_t samplesFiltered_ = 0;
  uint32_t testPassed_ = 0, testTotal_ = 0;

  char line_[protocol::kMaxLineChars];
  bool unflushed_ = false;
};

#endif
