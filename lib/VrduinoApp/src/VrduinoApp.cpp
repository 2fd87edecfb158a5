#include "VrduinoApp.h"

#include <math.h>

#include "VrduinoCalibrationStore.h"
#include "VrduinoLineWriter.h"

namespace {
// Command bytes handled per loop() at most, so a flood of input cannot starve the IMU.
const int kMaxBytesPerLoop = 64;
const uint32_t kUsPerSecond = 1000000u;

// A value for a message: 3 decimals, or a bound when it is absurdly large (1e30 would print 31 digits).
void messageValue(LineWriter& w, Scalar v) {
  const Scalar kShown = 1.0e6f;
  if (v > kShown) w.text(">1000000");
  else if (v < -kShown) w.text("<-1000000");
  else w.fixed(v, 3);
}

const char kAxisNames[3] = {'x', 'y', 'z'};
}  // namespace

namespace {
// The AK8963 gives a field every 10 ms (continuous mode 2, 100 Hz): the period of everything that
// works on its readings.
const Scalar kMagSamplePeriodS = 0.01f;

// A reading this close to full scale counts as clipped (the MPU-9250's largest reading is
// 32767/32768 of its range; ±2000 °/s gives 1990 °/s, the tracker's default).
const Scalar kSaturationFraction = 0.995f;

// The recommended tracker's settings: its defaults, in 9D when the sketch asks for it (only
// calibrated readings reach the tracker), with the saturation limits of the IMU's configured
// ranges when it reports them (the MPU-9250 driver at ±8 g clips at 78.45 m/s², where the
// tracker's default is for ±16 g).
HeadTrackerSettings headTrackerSettings(const VrduinoSettings& s, const ImuDevice& imu) {
  HeadTrackerSettings h;
  h.magnetic.enabled = s.magnetometer9D ? 1.0f : 0.0f;
  h.magnetic.samplePeriodS = kMagSamplePeriodS;
  if (imu.accRangeMps2() > 0.0f) h.accSaturationMps2 = kSaturationFraction * imu.accRangeMps2();
  if (imu.gyrRangeDps() > 0.0f) h.gyrSaturationDps = kSaturationFraction * imu.gyrRangeDps();
  return h;
}

// The calibration's fit check, at the same period.
MagFitMonitorSettings magFitSettings() {
  MagFitMonitorSettings m;
  m.samplePeriodS = kMagSamplePeriodS;
  return m;
}
}  // namespace

VrduinoApp::VrduinoApp(ImuDevice& imu, Clock& clock, ByteStream& serial, ByteStorage& storage,
                       const VrduinoSettings& settings, SelfTestRunner* selfTest)
    : imu_(imu),
      clock_(clock),
      serial_(serial),
      storage_(storage),
      settings_(settings),
      selfTest_(selfTest != nullptr ? selfTest : &builtinSelfTest_),
      tee_(imu),
      tracker_(tee_, clock, settings.alphaImuFilter),
      head_(headTrackerSettings(settings, imu)),
      magFit_(magFitSettings()),
      mode_(settings.streamMode),
      outputPeriodUs_(settings.streamRateHz == 0 ? 0u : kUsPerSecond / settings.streamRateHz) {
  line_[0] = '\0';
  tracker_.setAlphaIntervalUs(settings.alphaImuFilterIntervalUs);
}

Quaternion VrduinoApp::headOrientation() const {
  return head_.orientation();
}

// ---------------------------------------------------------------------------------------------
// Output helpers

void VrduinoApp::send(size_t n) {
  if (n > 0) {
    serial_.write(line_, n);
    unflushed_ = true;
  }
}

void VrduinoApp::sendText(const char* text) {
  size_t n = 0;
  while (text[n] != '\0') ++n;
  serial_.write(text, n);
  unflushed_ = true;
}

// The lines of one setup() or loop() pass leave together and at once (see ByteStream::flush).
void VrduinoApp::flushLineGroup() {
  if (!unflushed_) return;
  serial_.flush();
  unflushed_ = false;
}

// ---------------------------------------------------------------------------------------------
// setup()

void VrduinoApp::setup() {
  sendText("# VRduino toolkit: send ? for the list of commands\n");
  {
    LineWriter w(line_, sizeof line_);
    w.text("# settings: stream mode ").unsignedInt(static_cast<uint32_t>(mode_)).space().text(protocol::streamModeName(mode_));
    w.text(", ").unsignedInt(settings_.streamRateHz).text(" lines/s, alphaImuFilter ").fixed(settings_.alphaImuFilter, 3);
    if (settings_.alphaImuFilterIntervalUs != 0)
      w.text(" per ").unsignedInt(settings_.alphaImuFilterIntervalUs / 1000u).text(" ms");
    if (settings_.simulateImu) w.text(", simulated IMU (built-in recording)");
    send(w.finishLine());
  }

  if (settings_.test) {
    testPassed_ = testTotal_ = 0;
    selfTest_->run(serial_, testPassed_, testTotal_);
    unflushed_ = true;
    LineWriter w(line_, sizeof line_);
    w.text("total passes: ").unsignedInt(testPassed_).character('/').unsignedInt(testTotal_);
    send(w.finishLine());
  }

  if (settings_.measureImuBias) {
    CalibrationValues stored;
    CalibrationCheck why;
    const CalibrationLoad result = loadCalibration(storage_, stored, settings_.eepromAddress, &why);
    LineWriter w(line_, sizeof line_);
    if (result == CalibrationLoad::BadValues) {
      // A valid checksum over values no working IMU gives: say which one, and do not use any.
      w.text("# WARNING: stored calibration refused: ").text(calibrationFaultText(why.fault));
      if (why.fault == CalibrationCheck::GyrBias) {
        w.text(" (").character(kAxisNames[why.axis % 3]).space();
        messageValue(w, why.value);
        w.text(" deg/s, limit +-").fixed(why.limit, 0).text(")");
      }
    } else if (result == CalibrationLoad::Loaded) {
      applyCalibration(stored, false);
      w.text("# calibration loaded from EEPROM: gyro bias");
      for (int i = 0; i < 3; ++i) w.space().fixed(stored.gyrBias[i], 3);
      w.text(" deg/s");
    } else {
      w.text("# no stored calibration: ").text(calibrationLoadText(result));
    }
    send(w.finishLine());
    calibration_.start();
    startupCalibration_ = true;
    sendText("# calibrating: hold the board still (1000 samples)\n");
  } else {
    CalibrationValues manual;
    for (int i = 0; i < 3; ++i) manual.gyrBias[i] = settings_.gyrBiasSet[i];
    applyCalibration(manual, false);
    LineWriter w(line_, sizeof line_);
    w.text("# measureImuBias = false: using gyrBiasSet");
    for (int i = 0; i < 3; ++i) w.space().fixed(manual.gyrBias[i], 3);
    w.text(" deg/s");
    send(w.finishLine());
  }

  loadMagCalibration();
  startImu();
  flushLineGroup();
}

// ---------------------------------------------------------------------------------------------
// loop()

void VrduinoApp::loop() {
  loopPass();
  flushLineGroup();
}

void VrduinoApp::loopPass() {
  for (int i = 0; i < kMaxBytesPerLoop; ++i) {
    const int byte = serial_.read();
    if (byte < 0) break;
    handleByte(byte);
  }

  if (imuState_ == ImuMissing) {
    if (clock_.micros() - lastAttemptUs_ >= settings_.imuRetryUs) startImu();
    return;
  }

  if (tracker_.updateImuVariables()) {
    onSample();
    return;
  }
  if (imu_.failed()) {
    imuFailed(imu_.errorText());
    return;
  }
  const uint32_t sinceSampleUs = clock_.micros() - lastSampleUs_;
  if (sinceSampleUs >= settings_.imuSilentUs) {
    char what[64];
    LineWriter w(what, sizeof what);
    w.text("IMU silent: no sample for ").unsignedInt(sinceSampleUs / 1000u).text(" ms");
    imuFailed(what);
  }
}

void VrduinoApp::handleByte(int byte) {
  const protocol::Command c = protocol::parseCommand(byte);
  switch (c.type) {
    case protocol::Command::SetMode:
      mode_ = c.mode;
      haveOutputTime_ = false;  // the new mode's first line goes out with the next sample
      send(protocol::formatModeAck(line_, sizeof line_, mode_));
      break;
    case protocol::Command::Reset:
      resetEstimates();
      sendText("# orientation: reset\n");
      break;
    case protocol::Command::Bias:
      calibration_.start();
      sendText("# calibrating: hold the board still (1000 samples)\n");
      break;
    case protocol::Command::Help:
      sendText(protocol::kHelpText);
      break;
    case protocol::Command::MagCalibration:
      startMagCalibration();
      break;
    case protocol::Command::None:
      break;
  }
}

// ---------------------------------------------------------------------------------------------
// The IMU

void VrduinoApp::startImu() {
  lastAttemptUs_ = clock_.micros();
  if (!imu_.begin()) {
    imuFailed(imu_.errorText());
    return;
  }
  imuState_ = ImuRunning;
  lastSampleUs_ = clock_.micros();
  tracker_.resetTime();         // the gap before is not integrated
  haveOutputTime_ = false;
  haveRateWindow_ = false;
  if (calibration_.running()) calibration_.start();  // samples from before the gap do not count
  if (magSession_.running()) magSession_.start(lastSampleUs_);  // the 20 s start again
  sendText("# IMU: ready\n");
  sendNotice();
}

void VrduinoApp::sendNotice() {
  const char* notice = imu_.notice();
  if (notice == nullptr) return;
  LineWriter w(line_, sizeof line_);
  w.text("# ").text(notice);
  send(w.finishLine());
}

void VrduinoApp::imuFailed(const char* what) {
  imuState_ = ImuMissing;
  lastAttemptUs_ = clock_.micros();
  readsPerSecond_ = 0;
  LineWriter w(line_, sizeof line_);
  w.text("# ERROR: ").text(what).text("; retrying every ").unsignedInt(settings_.imuRetryUs / 1000u).text(" ms");
  send(w.finishLine());
}

// ---------------------------------------------------------------------------------------------
// One sample

void VrduinoApp::onSample() {
  const ImuSample& raw = tee_.last;
  const uint32_t t = tracker_.getPreviousTimeImu();
  lastSampleUs_ = t;

  tracker_.updateOrientation();
  head_.update(raw.gyr, raw.acc, tracker_.getDeltaT());
  magnetometerSample(raw, t);
  ++samplesFiltered_;

  if (calibration_.running() && calibration_.add(raw)) finishCalibration();
  sendNotice();

  // nReads/sec: samples filtered per second of sample time.
  bool secondDone = false;
  if (!haveRateWindow_) {
    haveRateWindow_ = true;
    rateWindowStartUs_ = t;
    rateCount_ = 0;
  }
  const uint32_t inWindowUs = t - rateWindowStartUs_;
  if (inWindowUs >= kUsPerSecond) {
    readsPerSecond_ = rateCount_;
    rateCount_ = 0;
    // Keep the phase; after a long gap start afresh.
    rateWindowStartUs_ = inWindowUs < 2u * kUsPerSecond ? rateWindowStartUs_ + kUsPerSecond : t;
    secondDone = true;
  }
  ++rateCount_;

  if (mode_ == protocol::StreamMode::Raw) {
    // The field as measured, then (with a magnetometer calibration) as calibrated.
    const bool mag = imu_.magnetometerRunning();
    send(protocol::formatRaw(line_, sizeof line_, t, raw.gyr, raw.acc, mag ? raw.mag : nullptr,
                             mag && haveMagCal_ ? magCalibrated_ : nullptr));
    return;
  }
  if (mode_ == protocol::StreamMode::Info) {
    if (secondDone) streamInfo();
    return;
  }
  if (!haveOutputTime_) {
    haveOutputTime_ = true;
    nextOutputUs_ = t;
  }
  if (static_cast<int32_t>(t - nextOutputUs_) < 0) return;
  nextOutputUs_ += outputPeriodUs_;
  if (static_cast<int32_t>(t - nextOutputUs_) >= 0) nextOutputUs_ = t + outputPeriodUs_;  // fell behind
  streamLines();
}

void VrduinoApp::streamInfo() {
  send(protocol::formatReadsPerSecond(line_, sizeof line_, readsPerSecond_));
  const CalibrationValues& c = tracker_.getCalibration();
  send(protocol::formatGyrBias(line_, sizeof line_, c.gyrBias));
  send(protocol::formatGyrVariance(line_, sizeof line_, c.gyrVariance));
  send(protocol::formatAccBias(line_, sizeof line_, c.accBias));
  send(protocol::formatAccVariance(line_, sizeof line_, c.accVariance));
  if (!imu_.magnetometerRunning()) {
    send(protocol::formatMagInfo(line_, sizeof line_, protocol::MagState::None, 0.0f, 0.0f));
    return;
  }
  // The latest field (calibrated once a magnetometer calibration exists) in the world of the
  // head tracker's orientation (its tilt is the 6D tilt): norm and dip below the horizontal.
  const Scalar* m = haveMagCal_ ? magCalibrated_ : tee_.last.mag;
  const Quaternion world = Quaternion(0.0f, m[0], m[1], m[2]).rotate(head_.orientation());
  const Scalar horizontal = sqrtf(world.q[1] * world.q[1] + world.q[3] * world.q[3]);
  const Scalar norm = sqrtf(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  const Scalar dipDeg = atan2f(-world.q[2], horizontal) * vrmath::kDegPerRad;
  // A 6D build (magnetometer9D false) says so: its heading never uses the field, so "calibrated"
  // or "uncalibrated" would suggest a magnetic heading, or a calibration it needs.
  const protocol::MagState state = !settings_.magnetometer9D ? protocol::MagState::Unused
                                   : haveMagCal_             ? protocol::MagState::Calibrated
                                                             : protocol::MagState::Uncalibrated;
  send(protocol::formatMagInfo(line_, sizeof line_, state, norm, dipDeg));
}

void VrduinoApp::streamLines() {
  switch (mode_) {
    case protocol::StreamMode::Flat:
      send(protocol::formatFlat(line_, sizeof line_, tracker_.getFlatlandRollGyr(), tracker_.getFlatlandRollAcc(),
                                tracker_.getFlatlandRollComp()));
      break;
    case protocol::StreamMode::ThreeD:
      send(protocol::formatQuaternionGyr(line_, sizeof line_, tracker_.getQuaternionGyr()));
      send(protocol::formatEulerAcc(line_, sizeof line_, tracker_.getEulerAcc()));
      send(protocol::formatQuaternionComp(line_, sizeof line_, tracker_.getQuaternionComp()));
      send(protocol::formatQuaternionHead(line_, sizeof line_, headOrientation()));
      break;
    case protocol::StreamMode::Gyr:
      send(protocol::formatGyr(line_, sizeof line_, tracker_.getGyr()));
      break;
    case protocol::StreamMode::Acc:
      send(protocol::formatAcc(line_, sizeof line_, tracker_.getAcc()));
      break;
    case protocol::StreamMode::Qc:
      send(protocol::formatQuaternionComp(line_, sizeof line_, tracker_.getQuaternionComp()));
      break;
    case protocol::StreamMode::Head: {
      // The rate with the head tracker's own bias estimate removed, consistent with QH for prediction.
      Scalar rate[3], bias[3];
      head_.gyrBias(bias);
      for (int i = 0; i < 3; ++i) rate[i] = tee_.last.gyr[i] - bias[i];
      send(protocol::formatHead(line_, sizeof line_, tracker_.getPreviousTimeImu(), headOrientation(),
                                tracker_.getQuaternionComp(), rate));
      break;
    }
    case protocol::StreamMode::Info:
    case protocol::StreamMode::Raw:
      break;
  }
}

// ---------------------------------------------------------------------------------------------
// Calibration

void VrduinoApp::applyCalibration(const CalibrationValues& values, bool measuredNow) {
  if (!tracker_.setImuBiasVariance(values)) return;  // non-finite: keep what is in use
  // Measured now, at rest, it is also the head tracker's reference for its next rest; a stored or
  // hand-set one may be stale and is replaced by that rest.
  if (measuredNow) head_.setGyrBiasMeasuredAtRest(values.gyrBias);
  else head_.setGyrBias(values.gyrBias);
}

void VrduinoApp::resetEstimates() {
  tracker_.resetOrientation();
  head_.reset();
}

void VrduinoApp::finishCalibration() {
  const RestCalibrationSettings& limits = calibration_.settings();
  LineWriter w(line_, sizeof line_);
  switch (calibration_.state()) {
    case RestCalibration::Accepted: {
      const CalibrationValues& v = calibration_.values();
      applyCalibration(v, true);
      const bool stored = saveCalibration(storage_, v, settings_.eepromAddress);
      w.text(stored ? "# calibration done: gyro bias" : "# WARNING: calibration done: gyro bias");
      for (int i = 0; i < 3; ++i) w.space().fixed(v.gyrBias[i], 3);
      w.text(stored ? " deg/s; stored in EEPROM" : " deg/s; could not be stored in EEPROM");
      if (startupCalibration_) resetEstimates();  // start from the identity with the right bias
      break;
    }
    case RestCalibration::RejectedGyrMotion:
      w.text("# WARNING: board moved during calibration (gyro std ").fixed(calibration_.gyrStdMax(), 3);
      w.text(" deg/s, limit ").fixed(limits.maxGyrStdDps, 3).text(")");
      break;
    case RestCalibration::RejectedAccMotion:
      w.text("# WARNING: board moved during calibration (accelerometer std ").fixed(calibration_.accStdMax(), 3);
      w.text(" m/s^2, limit ").fixed(limits.maxAccStdMps2, 3).text(")");
      break;
    case RestCalibration::RejectedGravity:
      w.text("# WARNING: accelerometer reads ").fixed(calibration_.gravity(), 3);
      w.text(" m/s^2 at rest, expected about 9.8");
      break;
    case RestCalibration::RejectedGyrBias:
      w.text("# WARNING: gyro ").character(kAxisNames[calibration_.gyrBiasAxis() % 3]).text(" reads ");
      messageValue(w, calibration_.values().gyrBias[calibration_.gyrBiasAxis() % 3]);
      w.text(" deg/s at rest, beyond the MPU-9250's offset range (limit +-").fixed(limits.maxGyrBiasDps, 0);
      w.text("): a stuck axis or a steady turn");
      break;
    case RestCalibration::RejectedValues:
      w.text("# WARNING: calibration gave non-finite values (the IMU reads absurd values)");
      break;
    case RestCalibration::Idle:
    case RestCalibration::Running:
      return;
  }
  if (!calibration_.accepted()) w.text("; keeping the previous calibration; send b to try again");
  startupCalibration_ = false;
  send(w.finishLine());
}
