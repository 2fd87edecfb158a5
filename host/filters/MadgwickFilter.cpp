// `madgwick`: Madgwick's IMU filter (bench/reference/MadgwickImu, written from his 2010 report) on
// the raw rates, starting at his identity (sensor z up). Built when the BenchReference library is.
#include "BuiltinFilters.h"
#include "MadgwickImu.h"

namespace vrfilters {

namespace {

class MadgwickFilter : public Filter {
 public:
  explicit MadgwickFilter(Scalar beta) : filter_(beta) {}

  void update(const vrrec::RecordingSample& s, Scalar deltaT) override {
    const Scalar gyr[3] = {static_cast<Scalar>(s.gyr[0]), static_cast<Scalar>(s.gyr[1]), static_cast<Scalar>(s.gyr[2])};
    const Scalar acc[3] = {static_cast<Scalar>(s.acc[0]), static_cast<Scalar>(s.acc[1]), static_cast<Scalar>(s.acc[2])};
    filter_.update(gyr, acc, deltaT);
  }

  Quaternion orientation() const override { return filter_.orientation(); }

 private:
  MadgwickImu filter_;
};

}  // namespace

FilterInfo madgwickFilterInfo() {
  FilterInfo info;
  info.name = "madgwick";
  info.description =
      "Madgwick's IMU gradient-descent filter (bench/reference), raw rates, from the identity (sensor z up); "
      "default beta is the tuned value of the published BROAD figures";
  info.options.push_back(FilterOption{"beta", "rad/s", "gain of the gradient step toward gravity (Madgwick suggests 0.1)",
                                      0.033, 0.0, 10.0});
  info.create = [](const OptionValues& v) {
    return std::unique_ptr<Filter>(new MadgwickFilter(static_cast<Scalar>(v.at("beta"))));
  };
  return info;
}

}  // namespace vrfilters
