// `recommended`: the project's HeadTracker (lib/HeadTracker, docs/head-tracker.md). Every field of
// HeadTrackerSettings is an option; the defaults are the library's own.
// `recommended-9d`: the same tracker in its 9D mode (magnetic.enabled = 1), fed the recording's
// magnetometer columns at about mag_rate_hz (every k-th sample, k = round(rate / mag_rate_hz)).
#include <cmath>
#include <cstddef>

#include "BuiltinFilters.h"
#include "VrduinoHeadTracker.h"

namespace vrfilters {

namespace {

// One field of a settings struct as a command-line option. To add a setting, add a row.
template <typename Settings>
struct FieldOf {
  const char* name;
  const char* unit;
  const char* description;
  Scalar Settings::*field;
  double minValue, maxValue;
};
using SettingField = FieldOf<HeadTrackerSettings>;

// How the bridge's recorder (web/lib/recorder.js) begins a recording's first comment.
const char* const kVrduinoRecording = "VRduino recording from ";

const SettingField kFields[] = {
    {"tau_acc_s", "s", "tilt: time constant of the world-frame gravity low-pass in motion", &HeadTrackerSettings::tauAccS, 0.001, 1000.0},
    {"tau_acc_rest_s", "s", "tilt: the same at rest", &HeadTrackerSettings::tauAccRestS, 0.001, 1000.0},
    {"gravity_mps2", "m/s^2", "expected magnitude of gravity", &HeadTrackerSettings::gravityMps2, 1.0, 20.0},
    {"acc_magnitude_tolerance_mps2", "m/s^2", "largest | |acc| - g | of a sample used for tilt", &HeadTrackerSettings::accMagnitudeToleranceMps2, 0.0, 1000.0},
    {"acc_saturation_mps2", "m/s^2", "an accelerometer axis at or beyond this is saturated (no tilt from that sample)", &HeadTrackerSettings::accSaturationMps2, 1.0, 10000.0},
    {"gyr_saturation_dps", "deg/s", "a gyro axis at or beyond this is saturated (tilt re-learnt quickly afterwards)", &HeadTrackerSettings::gyrSaturationDps, 1.0, 100000.0},
    {"tau_acc_recovery_s", "s", "tilt time constant after a gyro saturation", &HeadTrackerSettings::tauAccRecoveryS, 0.001, 1000.0},
    {"recovery_s", "s", "how long that faster tilt correction lasts", &HeadTrackerSettings::recoveryS, 0.0, 1000.0},
    {"rest_min_s", "s", "rest: gyro and accelerometer calm for at least this long", &HeadTrackerSettings::restMinS, 0.0, 1000.0},
    {"rest_tau_s", "s", "rest: time constant of the low-pass the samples are compared with", &HeadTrackerSettings::restTauS, 0.001, 1000.0},
    {"rest_gyr_threshold_dps", "deg/s", "rest: largest RMS gyro deviation", &HeadTrackerSettings::restGyrThresholdDps, 0.0, 1000.0},
    {"rest_acc_threshold_mps2", "m/s^2", "rest: largest RMS accelerometer deviation", &HeadTrackerSettings::restAccThresholdMps2, 0.0, 1000.0},
    {"rest_acc_smoothing_s", "s", "rest: accelerometer smoothed first (0 = raw values and their spread)", &HeadTrackerSettings::restAccSmoothingS, 0.0, 10.0},
    {"rest_bias_tolerance_dps", "deg/s", "rest: once a bias is learnt, the low-pass gyro must be this near it (0: no such check)", &HeadTrackerSettings::restBiasToleranceDps, 0.0, 1000.0},
    {"rest_bias_drift_dps_per_s", "deg/s/s", "rest: that tolerance grows by this per second since the last rest", &HeadTrackerSettings::restBiasDriftDpsPerS, 0.0, 1000.0},
    {"tau_bias_rest_s", "s", "bias: memory of the running mean at rest", &HeadTrackerSettings::tauBiasRestS, 0.001, 100000.0},
    {"tau_bias_motion_s", "s", "bias: time constant in motion (0: no estimation in motion)", &HeadTrackerSettings::tauBiasMotionS, 0.0, 1e6},
    {"bias_clip_dps", "deg/s", "bias: largest bias learnt per axis beyond 0 or the calibration", &HeadTrackerSettings::biasClipDps, 0.0, 1000.0},
    {"bias_calibration_limit_dps", "deg/s", "bias: largest calibration taken (calibration_samples), per axis", &HeadTrackerSettings::biasCalibrationLimitDps, 0.0, 100000.0},
    {"tau_sensitivity_s", "s", "gyro scale: time constant of the common scale error estimation in motion (0: off)", &HeadTrackerSettings::tauSensitivityS, 0.0, 1e6},
    {"sensitivity_min_rate_dps", "deg/s", "gyro scale: below this excitation the learning step shrinks, below half of it none", &HeadTrackerSettings::sensitivityMinRateDps, 0.0, 10000.0},
    {"sensitivity_scale_clip", "1", "gyro scale: largest scale error, learnt or set (fraction)", &HeadTrackerSettings::sensitivityScaleClip, 0.0, 1.0},
    {"sensitivity_heading", "1", "gyro scale: 1 = the correction turns the orientation in full, 0 = only its tilt (horizontal) part", &HeadTrackerSettings::sensitivityHeading, 0.0, 1.0},
    {"sensitivity_cross_clip", "1", "gyro scale: largest cross-axis term of a set matrix (fraction)", &HeadTrackerSettings::sensitivityCrossClip, 0.0, 1.0},
    {"slow_period_s", "s", "period of the slow parts (rest detection, bias)", &HeadTrackerSettings::slowPeriodS, 0.0001, 10.0},
};

// The 9D settings (MagneticHeadingSettings), options of recommended-9d only.
using MagField = FieldOf<MagneticHeadingSettings>;

const MagField kMagFields[] = {
    {"tau_mag_s", "s", "9D: time constant of the heading correction from the magnetometer", &MagneticHeadingSettings::tauHeadingS, 0.01, 1e5},
    {"mag_max_rate_dps", "deg/s", "9D: fastest the magnetometer may turn the heading; larger corrections are cut to it (0: no limit)", &MagneticHeadingSettings::maxCorrectionRateDps, 0.0, 1000.0},
    {"tau_mag_gyr_bias_s", "s", "9D: time constant of the gyro bias learnt from the heading corrections (0: off)", &MagneticHeadingSettings::tauGyrBiasS, 0.0, 1e6},
    {"mag_gyr_bias_clip_dps", "deg/s", "9D: largest bias per axis learnt from the heading corrections", &MagneticHeadingSettings::gyrBiasClipDps, 0.0, 100.0},
    {"mag_norm_tolerance", "1", "9D: a sample is used only while |norm - reference| <= this fraction of the reference", &MagneticHeadingSettings::normToleranceFraction, 0.0, 10.0},
    {"mag_dip_tolerance_deg", "deg", "9D: ... and |dip - reference dip| <= this", &MagneticHeadingSettings::dipToleranceDeg, 0.0, 90.0},
    {"tau_mag_current_s", "s", "9D: low-pass of norm and dip compared with the reference", &MagneticHeadingSettings::tauCurrentS, 0.0, 100.0},
    {"tau_mag_reference_s", "s", "9D: the reference norm and dip follow a matching field with this time constant", &MagneticHeadingSettings::tauReferenceS, 0.01, 1e6},
    {"mag_min_undisturbed_s", "s", "9D: after a disturbance the field must match this long before it is used", &MagneticHeadingSettings::minUndisturbedS, 0.0, 1000.0},
    {"mag_start_steady_s", "s", "9D: the first field steady this long sets the reference and the heading (instant north)", &MagneticHeadingSettings::startSteadyS, 0.0, 1000.0},
    {"mag_new_field_s", "s", "9D: a new field is accepted after being steady in the world this long ...", &MagneticHeadingSettings::newFieldS, 0.0, 1e5},
    {"mag_new_field_turn_deg", "deg", "9D: ... while its direction in sensor axes moved at least this far", &MagneticHeadingSettings::newFieldMinTurnDeg, 0.0, 180.0},
    {"mag_new_field_direction_deg", "deg", "9D: largest change of the new field's world direction that counts as steady", &MagneticHeadingSettings::newFieldDirectionToleranceDeg, 0.0, 90.0},
};

class RecommendedFilter : public Filter {
 public:
  RecommendedFilter(const HeadTrackerSettings& settings, std::size_t calibrationSamples, double magRateHz)
      : settings_(settings), tracker_(settings), calibrationSamples_(calibrationSamples), magRateHz_(magRateHz) {}

  void start(const vrrec::Recording& recording) override {
    // Without magnetometer columns the 9D tracker gets no field samples and is the 6D tracker, as
    // on a board whose magnetometer is missing (ImuSample::magFresh never true).
    // The board's calibrated field when the recording has it (a VRduino recording: mag_*_uT is the
    // raw field, magcal_*_uT the calibrated one, NaN while the board had no calibration in use).
    useMagCal_ = recording.hasMagCal;
    note_.clear();
    bool field = recording.hasMag || recording.hasMagCal;
    if (magRateHz_ > 0.0 && field) {
      if (useMagCal_) {
        bool any = false;
        for (const vrrec::RecordingSample& s : recording.samples) any = any || std::isfinite(s.magCal[0]);
        if (!any) note_ = "its magcal_*_uT columns are nan throughout (the board had no magnetometer calibration in "
                          "use): no field reached the tracker, which ran as the 6D one";
      } else if (!recording.comments.empty() && recording.comments.front().rfind(kVrduinoRecording, 0) == 0) {
        // A VRduino recording from before the magcal columns: mag_*_uT is the board's raw field,
        // which would turn the heading by the board's iron; 6D instead.
        field = false;
        note_ = "a VRduino recording without magcal_*_uT columns: its mag_*_uT columns are the raw field (no "
                "hard/soft-iron correction), so the tracker ran as the 6D one; record again for the calibrated field";
      }
    }
    if (magRateHz_ > 0.0 && field) {
      // Every k-th sample's field, k from the recording's mean step; the tracker's magnetometer
      // period is k steps.
      const std::size_t n = recording.samples.size();
      const double step = n >= 2 ? (recording.samples[n - 1].t - recording.samples[0].t) / static_cast<double>(n - 1) : 0.0;
      const double rate = step > 0.0 ? 1.0 / step : magRateHz_;
      magEvery_ = static_cast<std::size_t>(std::lround(rate / magRateHz_));
      if (magEvery_ < 1) magEvery_ = 1;
      HeadTrackerSettings s = settings_;
      s.magnetic.enabled = 1.0f;
      s.magnetic.samplePeriodS = static_cast<Scalar>(static_cast<double>(magEvery_) / rate);
      tracker_ = HeadTracker(s);
    }
    if (calibrationSamples_ == 0 || recording.samples.empty()) return;
    // Like the board's calibration at rest before tracking (VrduinoApp gives HeadTracker its gyro bias).
    tracker_.setGyrBiasMeasuredAtRest(restCalibration(recording, calibrationSamples_).gyrBias);
  }

  void update(const vrrec::RecordingSample& s, Scalar deltaT) override {
    const Scalar gyr[3] = {static_cast<Scalar>(s.gyr[0]), static_cast<Scalar>(s.gyr[1]), static_cast<Scalar>(s.gyr[2])};
    const Scalar acc[3] = {static_cast<Scalar>(s.acc[0]), static_cast<Scalar>(s.acc[1]), static_cast<Scalar>(s.acc[2])};
    tracker_.update(gyr, acc, deltaT);
    if (magEvery_ > 0 && ++sinceMag_ >= magEvery_) {
      sinceMag_ = 0;
      const double* field = useMagCal_ ? s.magCal : s.mag;
      // No calibrated field at this sample: no magnetometer sample, as on the board.
      if (useMagCal_ && !(std::isfinite(field[0]) && std::isfinite(field[1]) && std::isfinite(field[2]))) return;
      const Scalar mag[3] = {static_cast<Scalar>(field[0]), static_cast<Scalar>(field[1]), static_cast<Scalar>(field[2])};
      tracker_.updateMagnetometer(mag);
    }
  }

  Quaternion orientation() const override { return tracker_.orientation(); }
  std::string note() const override { return note_; }

 private:
  HeadTrackerSettings settings_;
  HeadTracker tracker_;
  std::size_t calibrationSamples_;
  double magRateHz_;            // 0: 6D
  std::size_t magEvery_ = 0;    // 9D: the field of every magEvery_-th sample is used
  std::size_t sinceMag_ = 0;
  bool useMagCal_ = false;      // the field comes from the magcal_*_uT columns
  std::string note_;
};

FilterInfo makeInfo(bool nineD) {
  FilterInfo info;
  info.name = nineD ? "recommended-9d" : "recommended";
  info.description =
      nineD ? "the recommended HeadTracker in its 9D mode (docs/head-tracker.md, \"9D\"): the same tilt, the heading "
              "held by the magnetometer's horizontal field, magnetic disturbances (norm or dip off the learnt "
              "reference) ignored; reads the magcal_*_uT columns (the board's calibrated field; nan: no sample) "
              "when the recording has them, otherwise mag_*_uT, which must then be a calibrated field (BROAD's "
              "are; a VRduino's are raw); without either it is the 6D tracker"
            : "the project's HeadTracker (lib/HeadTracker, docs/head-tracker.md): level start, tilt from low-pass-filtered "
              "gravity, gyro bias estimated at rest (in motion too with tau_bias_motion_s > 0); gains are time constants in seconds";
  const HeadTrackerSettings defaults;
  for (const SettingField& f : kFields) {
    info.options.push_back(FilterOption{f.name, f.unit, f.description, static_cast<double>(defaults.*(f.field)),
                                        f.minValue, f.maxValue});
  }
  info.options.push_back(FilterOption{"calibration_samples", "samples",
                                      "if > 0: start with the mean gyro of the first N samples as bias (HeadTracker::setGyrBiasMeasuredAtRest), "
                                      "as a board calibrated at rest would",
                                      0.0, 0.0, 100000.0});
  if (nineD) {
    for (const MagField& f : kMagFields) {
      info.options.push_back(FilterOption{f.name, f.unit, f.description,
                                          static_cast<double>(defaults.magnetic.*(f.field)), f.minValue, f.maxValue});
    }
    info.options.push_back(FilterOption{"mag_rate_hz", "Hz",
                                        "9D: magnetometer rate fed to the tracker: every k-th sample's field, k = "
                                        "round(recording rate / this), at least 1 (the board's AK8963: 100 Hz)",
                                        100.0, 1.0, 100000.0});
  }
  info.create = [nineD](const OptionValues& v) {
    HeadTrackerSettings settings;
    for (const SettingField& f : kFields) settings.*(f.field) = static_cast<Scalar>(v.at(f.name));
    if (nineD)
      for (const MagField& f : kMagFields) settings.magnetic.*(f.field) = static_cast<Scalar>(v.at(f.name));
    return std::unique_ptr<Filter>(new RecommendedFilter(
        settings, static_cast<std::size_t>(v.at("calibration_samples")), nineD ? v.at("mag_rate_hz") : 0.0));
  };
  return info;
}

}  // namespace

FilterInfo recommendedFilterInfo() { return makeInfo(false); }

FilterInfo recommended9dFilterInfo() { return makeInfo(true); }

}  // namespace vrfilters
