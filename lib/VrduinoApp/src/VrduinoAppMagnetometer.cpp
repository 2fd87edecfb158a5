// VrduinoApp's magnetometer part: its calibration in EEPROM, the guided calibration ('m') and the
// calibrated readings for the 9D tracker.
#include "VrduinoApp.h"
#include "VrduinoMagCalibrationLines.h"
#include "VrduinoMagCalibrationStore.h"

namespace {
size_t magRecordAddress(const VrduinoSettings& s) { return s.eepromAddress + kMagCalibrationRecordOffset; }
}  // namespace

void VrduinoApp::loadMagCalibration() {
  MagCalibration stored;
  MagCalibrationCheck why;
  const CalibrationLoad result = ::loadMagCalibration(storage_, stored, magRecordAddress(settings_), &why);
  if (result == CalibrationLoad::Loaded) {
    magCal_ = stored;
    haveMagCal_ = true;
    magFit_.clear();
  }
  if (!settings_.magnetometer9D) return;  // 6D: the magnetometer is nobody's business
  if (result == CalibrationLoad::Loaded) send(magcal::formatLoaded(line_, sizeof line_, stored));
  else if (result == CalibrationLoad::BadValues) send(magcal::formatRefusedRecord(line_, sizeof line_, why));
  else send(magcal::formatNotLoaded(line_, sizeof line_, calibrationLoadText(result)));
}

void VrduinoApp::startMagCalibration() {
  magSession_.start(clock_.micros());
  send(magcal::formatStart(line_, sizeof line_, magSession_.settings().durationS));
}

void VrduinoApp::magnetometerSample(const ImuSample& raw, uint32_t t) {
  if (magSession_.running()) {
    switch (magSession_.add(raw, t)) {
      case MagCalibrator::Progress:
        send(magcal::formatProgress(line_, sizeof line_, magSession_.secondsLeft(), magSession_.binsSeen(),
                                    kDirectionBins, magSession_.centreKnown()));
        break;
      case MagCalibrator::Finished: finishMagCalibration(raw); break;
      case MagCalibrator::NoEvent: break;
    }
  }
  if (!raw.magFresh || !haveMagCal_) return;
  magCal_.apply(raw.mag, magCalibrated_);
  // A calibration that no longer fits the board (a magnet or speaker fixed to it since) would
  // pull the heading by tens of degrees: put aside, the heading runs on the gyro. Not while a new
  // calibration is being made (that one replaces it).
  if (settings_.magnetometer9D && !magSession_.running() && magFit_.add(magCalibrated_)) {
    haveMagCal_ = false;
    send(magcal::formatMisfit(line_, sizeof line_, magFit_));
    return;
  }
  ++magSamplesCalibrated_;
  // The 9D heading (lib/HeadTracker, docs/head-tracker.md "9D"): the calibrated reading, right
  // after head_.update() of the same sample (a no-op when settings_.magnetometer9D is false).
  head_.updateMagnetometer(magCalibrated_);
  // A new field accepted by the 9D heading (the board carried elsewhere): the fit check starts
  // again there, so the old place's field in the bins is not taken for a misfit.
  const unsigned accepted = head_.magneticHeading().detector().acceptedNewFields();
  if (accepted != magFieldsAccepted_) {
    magFieldsAccepted_ = accepted;
    magFit_.clear();
  }
}

void VrduinoApp::finishMagCalibration(const ImuSample& raw) {
  bool stored = false;
  if (magSession_.state() == MagCalibrator::Accepted) {
    magCal_ = magSession_.result();
    haveMagCal_ = true;
    magFit_.clear();
    // The latest field calibrated at once: RAW and INFO show it from this sample on (the next
    // fresh one may be up to 10 ms away; until then the previous calibration's or none would show).
    if (imu_.magnetometerRunning()) magCal_.apply(raw.mag, magCalibrated_);
    stored = saveMagCalibration(storage_, magCal_, magRecordAddress(settings_));
  }
  send(magcal::formatResult(line_, sizeof line_, magSession_, stored));
}
