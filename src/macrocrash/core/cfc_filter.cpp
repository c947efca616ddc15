// SAE J211/1 Appendix C CFC filter; see cfc_filter.hpp and docs/derivations.md §13.
#include "macrocrash/core/cfc_filter.hpp"

#include <cmath>
#include <numbers>

namespace macrocrash {

// The two passes fall by 3 dB at this multiple of the class (J211/1 Appendix C).
constexpr double kCfcThreeDecibel = 1.667;

bool cfc_sampling_is_enough(double interval_s, double cfc) {
  return interval_s > 0 && 1 / interval_s >= 10 * cfc;
}

std::vector<double> cfc_filter(const std::vector<double>& record, double interval_s, double cfc) {
  if (record.size() < 3) return record;
  // J211/1 Appendix C: the design frequency 2.0775 CFC makes the two passes together fall by
  // 3 dB at 1.667 CFC (100 Hz for CFC 60); tan() pre-warps it for the bilinear transform.
  const double wd = 2 * std::numbers::pi * cfc * 2.0775;
  const double wa = std::tan(wd * interval_s / 2);
  const double d = 1 + std::numbers::sqrt2 * wa + wa * wa;
  const double a0 = wa * wa / d, a1 = 2 * a0, a2 = a0;
  const double b1 = -2 * (wa * wa - 1) / d;
  const double b2 = (-1 + std::numbers::sqrt2 * wa - wa * wa) / d;
  auto pass = [&](std::vector<double>& y, const std::vector<double>& x, bool backward) {
    const std::size_t n = x.size();
    auto at = [&](std::size_t i) { return backward ? n - 1 - i : i; };
    // Held end value: the recursion's steady state for a constant input is the input itself.
    double x1 = x[at(0)], x2 = x1, y1 = x1, y2 = x1;
    for (std::size_t i = 0; i < n; ++i) {
      const double xi = x[at(i)];
      const double yi = a0 * xi + a1 * x1 + a2 * x2 + b1 * y1 + b2 * y2;
      y[at(i)] = yi;
      x2 = x1;
      x1 = xi;
      y2 = y1;
      y1 = yi;
    }
  };
  std::vector<double> forward(record.size()), out(record.size());
  pass(forward, record, false);
  pass(out, forward, true);
  return out;
}

std::vector<double> interval_rates(const std::vector<double>& time,
                                   const std::vector<double>& cumulative) {
  std::vector<double> rate(time.size(), 0.0);
  for (std::size_t i = 1; i < time.size(); ++i) {
    const double dt = time[i] - time[i - 1];
    rate[i] = dt > 0 ? (cumulative[i] - cumulative[i - 1]) / dt : 0.0;
  }
  return rate;
}

std::vector<double> cfc_filter_rows(const std::vector<double>& time_ms,
                                    const std::vector<double>& record, double cfc) {
  const std::size_t n = time_ms.size();
  if (n < 3) return {};
  // The rows fall on steps, so their spacing varies by up to a step: the filter runs at the
  // mean spacing, the interval rates are each interval's own.
  const double interval_s = (time_ms.back() - time_ms.front()) / double(n - 1) * 1e-3;
  if (!cfc_sampling_is_enough(interval_s, cfc)) return {};
  // A record shorter than a quarter period of the filter's 3 dB frequency (1.667 CFC: 2.5 ms
  // for CFC 60) is mostly the filter's held ends: a 0.3 ms record whose raw value rose to 3 g
  // came out at 0.025 g.
  if ((time_ms.back() - time_ms.front()) * 1e-3 < 0.25 / (kCfcThreeDecibel * cfc)) return {};
  return cfc_filter(record, interval_s, cfc);
}

}  // namespace macrocrash
