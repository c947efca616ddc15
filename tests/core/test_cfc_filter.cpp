// The CFC 60 filter against the channel frequency response the standard asks of it (SAE J211/1
// 1995; ISO 6487): flat within +0.5 / -1 dB up to the class frequency (60 Hz), 3 dB down at
// its cut-off 100 Hz, and at least 30 dB down in the stop band (1 kHz). The response is
// measured, not computed from the formula: a sine is filtered and its steady amplitude read.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "macrocrash/core/cfc_filter.hpp"

namespace macrocrash {
namespace {

// Gain in dB of the CFC 60 filter at frequency f, sampled at 10 kHz: the amplitude of the
// filtered sine over the middle half of a 4-second record (away from both ends' transients).
double gain_db(double f) {
  const double interval = 1e-4;
  const std::size_t n = 40000;
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = std::sin(2 * std::numbers::pi * f * double(i) * interval);
  const std::vector<double> y = cfc_filter(x, interval, 60);
  double amplitude = 0;
  for (std::size_t i = n / 4; i < 3 * n / 4; ++i) amplitude = std::max(amplitude, std::abs(y[i]));
  return 20 * std::log10(amplitude);
}

TEST(CfcFilter, Cfc60IsFlatToSixtyHertz) {
  for (double f : {0.5, 1.0, 10.0, 30.0, 60.0}) {
    const double g = gain_db(f);
    EXPECT_LE(g, 0.5) << f << " Hz";
    EXPECT_GE(g, -1.0) << f << " Hz";
  }
}

TEST(CfcFilter, Cfc60IsThreeDecibelsDownAtOneHundredHertz) {
  EXPECT_NEAR(gain_db(100), -3.0, 0.5);
}

TEST(CfcFilter, Cfc60StopsTheBandAboveItsCutOff) {
  EXPECT_LE(gain_db(1000), -30.0);
  // Falling all the way: each octave above the cut-off lower than the last.
  EXPECT_LT(gain_db(400), gain_db(200));
  EXPECT_LT(gain_db(200), gain_db(100));
}

TEST(CfcFilter, IsPhaselessAndKeepsAConstant) {
  // Forward and backward passes cancel each other's phase: a symmetric pulse keeps its peak
  // where it was. A constant record comes out unchanged (unit gain at 0 Hz).
  const double interval = 1e-4;
  std::vector<double> pulse(2001, 0.0), constant(500, 7.0);
  for (std::size_t i = 0; i < pulse.size(); ++i) {
    const double t = (double(i) - 1000) * interval;
    pulse[i] = std::exp(-t * t / (2 * 0.005 * 0.005));  // 5 ms standard deviation
  }
  const std::vector<double> y = cfc_filter(pulse, interval, 60);
  std::size_t peak = 0;
  for (std::size_t i = 0; i < y.size(); ++i)
    if (y[i] > y[peak]) peak = i;
  EXPECT_EQ(peak, 1000u);
  for (double v : cfc_filter(constant, interval, 60)) EXPECT_NEAR(v, 7.0, 1e-12);
}

TEST(CfcFilter, RowsTooSparseOrTooShortAreLeftOut) {
  // The standard's rate, ten times the class (600 rows a second for CFC 60), and a record at
  // least a quarter period of the 3 dB frequency long (2.5 ms at 100 Hz): a 0.3 ms record is the
  // filter's held ends (its 3 g came out at 0.025 g).
  auto rows = [](double spacing_ms, int count) {
    std::vector<double> t(std::size_t(count) + 1);
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = spacing_ms * double(i);
    return t;
  };
  const std::vector<double> ramp = [] {
    std::vector<double> r(31);
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = double(i);
    return r;
  }();
  EXPECT_TRUE(cfc_filter_rows(rows(0.01, 30), ramp, 60).empty());   // 0.3 ms
  EXPECT_TRUE(cfc_filter_rows(rows(0.08, 30), ramp, 60).empty());   // 2.4 ms
  EXPECT_FALSE(cfc_filter_rows(rows(0.09, 30), ramp, 60).empty());  // 2.7 ms
  EXPECT_TRUE(cfc_filter_rows(rows(1.7, 30), ramp, 60).empty());    // 588 rows a second
  EXPECT_FALSE(cfc_filter_rows(rows(1.6, 30), ramp, 60).empty());   // 625 rows a second
}

}  // namespace
}  // namespace macrocrash
