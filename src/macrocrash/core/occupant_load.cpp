// The Occupant Load Criterion; see occupant_load.hpp and docs/derivations.md §17. The
// construction follows Euro NCAP TB 027 as the Oasys THIS manual ("Occupant Load Criterion
// (OLC)") spells it out: t1 from v0 t1 - s(t1) = 65 mm, then t2 from the trapezoid of the
// occupant's velocity, 0.5 (v0 + v(t2)) (t2 - t1) - (s(t2) - s(t1)) = 235 mm, and
// OLC = (v0 - v(t2)) / (t2 - t1).
#include "macrocrash/core/occupant_load.hpp"

#include <cstddef>
#include <functional>

namespace macrocrash {
namespace {

constexpr double kFreeFlight = 65;  // mm
constexpr double kRestraint = 235;  // mm, after the free flight
constexpr int kBisections = 100;    // halvings of a bracket: far below round-off

// The record with its displacement: v linear within each interval, s its exact integral.
struct Pulse {
  const std::vector<double>& t;
  const std::vector<double>& v;
  std::vector<double> s;  // mm, from t[0]

  Pulse(const std::vector<double>& time, const std::vector<double>& velocity)
      : t(time), v(velocity), s(time.size(), 0.0) {
    for (std::size_t i = 1; i < t.size(); ++i)
      s[i] = s[i - 1] + 0.5 * (v[i - 1] + v[i]) * (t[i] - t[i - 1]);
  }
  // Velocity and displacement at time x within interval [t[i], t[i + 1]].
  double velocity(std::size_t i, double x) const {
    const double h = t[i + 1] - t[i];
    return h > 0 ? v[i] + (v[i + 1] - v[i]) * (x - t[i]) / h : v[i + 1];
  }
  double displacement(std::size_t i, double x) const {
    const double tau = x - t[i];
    return s[i] + 0.5 * (v[i] + velocity(i, x)) * tau;
  }
};

// The first time from `from` (within interval `first`) on at which f, negative there, turns
// non-negative: the sample at which it first does, then bisection within that interval.
// Sets `interval` to where it lies; empty when f stays negative to the end.
std::optional<double> first_root(const Pulse& p, std::size_t first, double from,
                                 const std::function<double(std::size_t, double)>& f,
                                 std::size_t& interval) {
  double lo = from;
  for (std::size_t i = first; i + 1 < p.t.size(); ++i) {
    const double hi = p.t[i + 1];
    if (f(i, hi) < 0) {
      lo = hi;
      continue;
    }
    double a = lo, b = hi;
    for (int k = 0; k < kBisections && b - a > 0; ++k) {
      const double m = 0.5 * (a + b);
      (f(i, m) < 0 ? a : b) = m;
    }
    interval = i;
    return b;
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> occupant_load_criterion(const std::vector<double>& time,
                                              const std::vector<double>& velocity) {
  if (time.size() < 2 || velocity.size() != time.size() || !(velocity[0] > 0)) return std::nullopt;
  const Pulse p(time, velocity);
  const double v0 = velocity[0], t0 = time[0];
  // Free flight: the occupant's lead on the vehicle, v0 (t - t0) - s(t), reaches 65 mm at t1.
  std::size_t i1 = 0;
  const std::optional<double> t1 = first_root(
      p, 0, t0,
      [&](std::size_t i, double x) { return v0 * (x - t0) - p.displacement(i, x) - kFreeFlight; },
      i1);
  if (!t1) return std::nullopt;
  const double s1 = p.displacement(i1, *t1);
  // Restraint: decelerating at (v0 - v(t)) / (t - t1) from t1, the occupant meets the vehicle's
  // velocity at t having gone 0.5 (v0 + v(t)) (t - t1); its lead grows by that less the
  // vehicle's travel, and t2 is where the growth is 235 mm.
  std::size_t i2 = 0;
  const std::optional<double> t2 = first_root(
      p, i1, *t1,
      [&](std::size_t i, double x) {
        return 0.5 * (v0 + p.velocity(i, x)) * (x - *t1) - (p.displacement(i, x) - s1) - kRestraint;
      },
      i2);
  if (!t2 || !(*t2 > *t1)) return std::nullopt;
  const double olc = (v0 - p.velocity(i2, *t2)) / (*t2 - *t1);  // mm/ms^2 = 1000 m/s^2
  return olc * 1000 / kStandardGravity;
}

}  // namespace macrocrash
