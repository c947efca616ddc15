// The crash pulse; see crash_pulse.hpp and docs/derivations.md §17.
#include "macrocrash/output/crash_pulse.hpp"

#include <algorithm>
#include <optional>
#include <tuple>
#include <utility>

#include "macrocrash/core/cfc_filter.hpp"
#include "macrocrash/core/occupant_load.hpp"

namespace macrocrash::output {
namespace {

// Below this speed a body is at rest: round-off cannot set the direction of travel.
constexpr double kAtRest = 1e-6;  // m/s
// (m/s) / ms = 1000 m/s^2, in g.
constexpr double kPerMsInG = 1000 / kStandardGravity;

}  // namespace

CrashPulseRecorder::CrashPulseRecorder(const model::Model& m, const solver::Simulation& sim)
    : body_(m.output.crash_body) {
  if (body_ != "cg") {
    const auto& bodies = m.rigid_bodies;
    for (std::size_t k = 0; k < bodies.size(); ++k)
      if (bodies[k].name == body_) master_ = long(sim.rigid_body_node(k));
  }
  // The frame the pulse is read in: that of what the body strikes, the moving walls', when
  // they all move with one velocity and no barrier (standing still) is struck, else the
  // ground. Walls that stand still beside them are supports (a floor). A wall moving into a sled
  // at rest: the sled's crush is its approach to the wall and its pulse the wall's push (in the
  // ground's frame its travel was the "crush" and the push a negative deceleration).
  bool one = m.barriers.empty();
  for (const model::Wall& w : m.walls) {
    if (w.velocity.isZero()) continue;
    if (frame_velocity_.isZero())
      frame_velocity_ = w.velocity;
    else if (w.velocity != frame_velocity_)
      one = false;
  }
  if (!one) frame_velocity_ = solver::Vec3::Zero();
  const bool impact = !sim.walls().empty() || !sim.barriers().empty() || m.output.crash_body_given;
  const double mass =
      master_ >= 0 ? sim.nodes().mass[std::size_t(master_)] : sim.mass_centre().mass;
  mass_ = mass;
  enabled_ = impact && mass > 0;
}

CrashPulseRecorder::Motion CrashPulseRecorder::motion(const solver::Simulation& sim) const {
  // At t = 0 the velocity before the first kick: an impact at t = 0 (a car that starts on the
  // wall) is then all in the first interval's deceleration, and the pulse starts from the
  // model's initial velocity, not from halfway through that impulse (docs/derivations.md §17).
  const bool start = sim.steps() == 0;
  // Relative to the frame (m/s and mm/ms agree).
  const solver::Vec3 frame_travel = sim.time() * frame_velocity_;
  if (master_ >= 0) {
    const auto n = std::size_t(master_);
    return {sim.displacement(n) - frame_travel,
            (start ? sim.velocity_before_kick(n) : sim.velocity(n)) - frame_velocity_};
  }
  const solver::Simulation::MassCentre c = sim.mass_centre(start);
  return {c.displacement - frame_travel, c.velocity - frame_velocity_};
}

void CrashPulseRecorder::observe(const solver::Simulation& sim) {
  if (!enabled_) return;
  const Motion now = motion(sim);
  // A state that is no longer finite stops the run at its history row; it is not a figure.
  if (!now.displacement.allFinite() || !now.velocity.allFinite()) return;
  const double t = sim.time();
  if (direction_.isZero()) {
    if (now.velocity.norm() <= kAtRest) return;
    direction_ = now.velocity.normalized();
    if (sim.steps() == 0) initial_velocity_ = now.velocity.norm();
  }
  const double d = now.displacement.dot(direction_), v = now.velocity.dot(direction_);
  if (d > crush_) {
    crush_ = d;
    crush_time_ = t;
  }
  if (v > 0) forward_seen_ = true;
  if (forward_seen_ && !zero_time_ && v <= 0) {
    zero_time_ = t;
    zero_velocity_ = v;
  }
  end_time_ = t;
  end_velocity_ = v;
  end_velocity_vector_ = now.velocity;
}

void CrashPulseRecorder::record(const solver::Simulation& sim) {
  if (!enabled_) return;
  times_.push_back(sim.time());
  rows_.push_back(motion(sim));
}

CrashPulse CrashPulseRecorder::result() const {
  CrashPulse p;
  p.body = body_;
  p.direction = direction_;
  p.frame_velocity = frame_velocity_;
  p.initial_velocity = initial_velocity_;
  p.dynamic_crush = crush_;
  p.time_of_dynamic_crush = crush_time_;
  p.time_to_zero_velocity = zero_time_;
  p.rebound_velocity = -end_velocity_ + 0.0;
  p.mass = mass_;
  p.end_velocity = end_velocity_vector_;
  const double until = zero_time_.value_or(end_time_);
  const double v_until = zero_time_ ? zero_velocity_ : end_velocity_;
  if (until > 0) p.mean_deceleration = (initial_velocity_ - v_until) / until * kPerMsInG;
  for (const Motion& r : rows_) {
    p.displacement.push_back(r.displacement.dot(direction_) + 0.0);
    p.velocity.push_back(r.velocity.dot(direction_) + 0.0);
  }
  // Slowing down is positive: minus the mean rate of the forward velocity over each row.
  p.deceleration = interval_rates(times_, p.velocity);
  for (double& a : p.deceleration) a = -a * kPerMsInG + 0.0;
  p.deceleration_cfc60 = cfc_filter_rows(times_, p.deceleration, kCrashTestCfc);
  // The largest value of a record at the rows and its time.
  auto peak = [&](const std::vector<double>& record) -> std::optional<std::pair<double, double>> {
    if (record.empty()) return std::nullopt;
    const auto at = std::max_element(record.begin(), record.end());
    return std::pair{*at, times_[std::size_t(at - record.begin())]};
  };
  if (const auto raw = peak(p.deceleration))
    std::tie(p.peak_deceleration, p.time_of_peak_deceleration) = *raw;
  if (const auto filtered = peak(p.deceleration_cfc60)) {
    p.peak_deceleration_cfc60 = filtered->first;
    p.time_of_peak_deceleration_cfc60 = filtered->second;
  }
  // The occupant's lead and the meeting are read between the rows: rows too sparse for the CFC
  // 60 filter move it (4.7 % at 10 ms rows), and it is left out with the filter.
  if (!p.deceleration_cfc60.empty()) p.olc = occupant_load_criterion(times_, p.velocity);
  return p;
}

}  // namespace macrocrash::output
