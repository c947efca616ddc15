// The Occupant Load Criterion (core/occupant_load.hpp, docs/derivations.md §17) against pulses
// whose OLC has a closed form, worked by hand below. Units: ms, mm, m/s = mm/ms, g.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "macrocrash/core/occupant_load.hpp"

namespace macrocrash {
namespace {

constexpr double kG = kStandardGravity / 1000;  // 1 g in mm/ms^2

struct Record {
  std::vector<double> t, v;
};

// The velocity v(t) sampled every h from 0 to `end`.
Record sample(const std::function<double(double)>& v, double end, double h = 0.01) {
  Record r;
  for (int i = 0; i * h <= end + 1e-12; ++i) {
    r.t.push_back(i * h);
    r.v.push_back(v(i * h));
  }
  return r;
}

// (a) Constant deceleration A from v0: v = v0 - A t, the occupant's lead A t^2 / 2.
// Free flight: A t1^2 / 2 = 65 mm. Restraint at a from t1: its velocity v0 - a (t - t1) meets
// v0 - A t at t2 when a tau = A t2 (tau = t2 - t1); its lead grows by
// A (t2^2 - t1^2) / 2 - a tau^2 / 2 = A tau (t2 + t1) / 2 - A t2 tau / 2 = A tau t1 / 2 = 235 mm,
// so tau = 470 / (A t1) and OLC = a = A t2 / tau = A (1 + t1 / tau) = A (1 + A t1^2 / 470)
// = A (1 + 130 / 470) = (60 / 47) A, whatever v0, as long as the vehicle still moves at t2.
// For A = 30 g: OLC = 38.2979 g; t1 = 21.02 ms, tau = 76.00 ms, t2 = 97.02 ms, before the
// vehicle at v0 = 30 m/s stops (at 101.97 ms).
TEST(OccupantLoad, ConstantDecelerationIsSixtyFortySevenths) {
  const double a = 30 * kG;
  for (double v0 : {30.0, 45.0}) {
    const Record r = sample([&](double t) { return v0 - a * t; }, 100);
    const std::optional<double> olc = occupant_load_criterion(r.t, r.v);
    ASSERT_TRUE(olc.has_value()) << "v0 " << v0;
    EXPECT_NEAR(*olc, 30.0 * 60 / 47, 1e-3 * 38.2979) << "v0 " << v0;
  }
}

// (b) A rigid-barrier stop: 56 km/h (v0 = 15.5556 m/s) at a constant 30 g until the vehicle
// stands (ts = v0 / A = 52.874 ms, having gone s_stop = v0^2 / (2 A) = 411.244 mm), then at
// rest. t1 = sqrt(130 / A) = 21.021 ms < ts, where the vehicle has gone s1 = v0 t1 - 65 =
// 261.991 mm. With the vehicle at rest at t2 the occupant stops there: it has gone
// v0 tau / 2 from t1, so v0 tau / 2 - (s_stop - s1) = 235 mm, tau = 2 (235 + s_stop - s1) / v0
// = 49.404 ms (t2 = 70.42 ms > ts, as assumed), and OLC = v0 / tau = 0.31486 mm/ms^2
// = 32.107 g: more than the vehicle's own 30 g, since the occupant has less room to stop in.
TEST(OccupantLoad, RigidBarrierStop) {
  const double a = 30 * kG, v0 = 56 / 3.6;
  const Record r = sample([&](double t) { return std::max(0.0, v0 - a * t); }, 120);
  const std::optional<double> olc = occupant_load_criterion(r.t, r.v);
  ASSERT_TRUE(olc.has_value());
  const double ts = v0 / a, s_stop = v0 * v0 / (2 * a), t1 = std::sqrt(130 / a);
  const double tau = 2 * (235 + s_stop - (v0 * t1 - 65)) / v0;
  ASSERT_GT(t1 + tau, ts);
  EXPECT_NEAR(v0 / tau / kG, 32.107, 1e-3);  // the hand value above
  EXPECT_NEAR(*olc, 32.107, 1e-3 * 32.107);
}

// (c) No OLC: a soft pulse of 10 g for 10 ms from 10 m/s gives the occupant a lead of
// 0.0981 * 100 / 2 = 4.90 mm, then 0.981 mm more each ms: 24.5 mm at 30 ms, never 65 mm in the
// record. A 30 g pulse cut at 50 ms passes 65 mm (t1 = 21.0 ms) but not 300 mm (t2 = 97 ms,
// from (a)). A record at rest, or of one sample, has none either.
TEST(OccupantLoad, NoneWithoutSixtyFiveMillimetres) {
  const Record soft = sample([](double t) { return 10 - 10 * kG * std::min(t, 10.0); }, 30);
  EXPECT_FALSE(occupant_load_criterion(soft.t, soft.v).has_value());
  const Record cut = sample([](double t) { return 30 - 30 * kG * t; }, 50);
  EXPECT_FALSE(occupant_load_criterion(cut.t, cut.v).has_value());
  const Record rest = sample([](double) { return 0.0; }, 100);
  EXPECT_FALSE(occupant_load_criterion(rest.t, rest.v).has_value());
  EXPECT_FALSE(occupant_load_criterion({0.0}, {10.0}).has_value());
}

// Coarse rows: the velocity is taken linear between samples, so a linear pulse sampled every
// 5 ms (as a history of 1000 rows over 5 s would be) gives the same 60/47 A.
TEST(OccupantLoad, CoarseSamplesOfALinearPulse) {
  const double a = 20 * kG;
  const Record r = sample([&](double t) { return 40 - a * t; }, 200, 5);
  const std::optional<double> olc = occupant_load_criterion(r.t, r.v);
  ASSERT_TRUE(olc.has_value());
  EXPECT_NEAR(*olc, 20.0 * 60 / 47, 1e-3 * 20.0 * 60 / 47);
}

}  // namespace
}  // namespace macrocrash
