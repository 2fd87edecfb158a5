// The head tracker's low-pass filters (VrduinoLowPass.h) against their continuous-time responses.
#include <gtest/gtest.h>

#include <cmath>

#include "VrduinoLowPass.h"

using headtracker::inverseTimeConstant;
using headtracker::LowPass;
using headtracker::LowPass2;
using headtracker::lowPassGain;

namespace {

double D(Scalar v) { return static_cast<double>(v); }

TEST(LowPassGain, IsOneMinusExpOfMinusDtOverTau) {
  for (double x : {1e-4, 0.01, 0.1, 0.5, 1.0, 1.5, 2.0, 10.0}) {
    const Scalar k = lowPassGain(static_cast<Scalar>(x), 1.0f);
    const double exact = 1.0 - std::exp(-x);
    const double relative = x < 0.1 ? 1e-4 : (x <= 0.5 ? 0.007 : (x <= 1.0 ? 0.055 : 0.03));
    EXPECT_NEAR(k, exact, relative * exact) << "dt/tau = " << x;
  }
  EXPECT_EQ(lowPassGain(0.0f, 1.0f), 0.0f) << "no time, no change";
  EXPECT_EQ(lowPassGain(-1.0f, 1.0f), 0.0f);
  EXPECT_EQ(lowPassGain(NAN, 1.0f), 0.0f);
  EXPECT_EQ(lowPassGain(0.01f, inverseTimeConstant(0.0f)), 1.0f) << "tau 0: no filtering";
  EXPECT_EQ(lowPassGain(0.01f, inverseTimeConstant(-2.0f)), 1.0f);
  EXPECT_FLOAT_EQ(inverseTimeConstant(4.0f), 0.25f);
}

// Step responses after one time constant, at 100 Hz and 1 kHz: the same filter at both rates.
TEST(LowPass, StepResponsesMatchContinuousTimeAtEveryRate) {
  const Scalar tauS = 0.5f;
  for (double rateHz : {100.0, 1000.0}) {
    const Scalar dt = static_cast<Scalar>(1.0 / rateHz);
    const Scalar k = lowPassGain(dt, inverseTimeConstant(tauS));
    LowPass<2> one;
    one.fill(0.0f);
    LowPass2<2> two;
    two.fill(0.0f);
    const Scalar step[2] = {1.0f, -2.0f};
    const int n = static_cast<int>(std::lround(0.5 * rateHz));  // one tau
    for (int i = 0; i < n; ++i) {
      one.update(step, k);
      two.update(step, k);
    }
    const double e = std::exp(-1.0);
    EXPECT_NEAR(one.output()[0], 1.0 - e, 2e-3) << rateHz << " Hz";
    EXPECT_NEAR(one.output()[1], -2.0 * (1.0 - e), 4e-3) << rateHz << " Hz";
    // The discrete cascade (the second stage takes the first's new value) leads the continuous
    // 1 − (1 + t/τ)·e^(−t/τ) by about 0.18·dt/τ.
    EXPECT_NEAR(two.output()[0], 1.0 - 2.0 * e, 0.25 * D(dt / tauS)) << rateHz << " Hz";
    EXPECT_NEAR(two.first.y[0], 1.0 - e, 2e-3) << "the first stage is a first-order filter";
  }
}

TEST(LowPass, SetAndFillStartTheOutput) {
  LowPass<3> f;
  const Scalar v[3] = {1.0f, 2.0f, 3.0f};
  f.set(v);
  const Scalar same[3] = {1.0f, 2.0f, 3.0f};
  f.update(same, 0.3f);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(f.output()[i], v[i]) << "a constant input at the output stays";
  f.fill(-1.0f);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(f.output()[i], -1.0f);
  const Scalar target[3] = {5.0f, 5.0f, 5.0f};
  f.update(target, 1.0f);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(f.output()[i], 5.0f) << "gain 1: no filtering";
}

}  // namespace
