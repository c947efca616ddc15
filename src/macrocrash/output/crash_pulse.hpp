// The crash pulse (issue 12): the motion of the vehicle, a rigid body's centre of mass or the
// whole model's (`output.crash_body`), along its direction of travel, and the figures crash
// engineers read off it: dynamic crush, time to zero velocity, rebound, peak and mean
// deceleration (raw and CFC 60) and the Occupant Load Criterion. docs/derivations.md §17.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "macrocrash/model/model.hpp"
#include "macrocrash/solver/simulation.hpp"

namespace macrocrash::output {

// Along the direction of travel: displacement and velocity positive forward, deceleration
// positive when slowing down. Times in ms, lengths in mm, velocities in m/s, decelerations in g.
struct CrashPulse {
  std::string body;                               // "cg" or the rigid body's name
  solver::Vec3 direction = solver::Vec3::Zero();  // unit; zero when the body never moves
  // The frame every velocity and displacement here is relative to (m/s): what the body strikes,
  // when all the walls move with one velocity, else the ground (zero).
  solver::Vec3 frame_velocity = solver::Vec3::Zero();
  double initial_velocity = 0;
  double dynamic_crush = 0, time_of_dynamic_crush = 0;
  std::optional<double> time_to_zero_velocity;
  double rebound_velocity = 0;  // -(velocity at the end): positive moving backwards
  double mass = 0;              // kg, of what the pulse is taken from
  // At the end, as a vector: with the mass and the initial velocity, the momentum the walls
  // and barriers took (their impulses are checked against it).
  solver::Vec3 end_velocity = solver::Vec3::Zero();
  double peak_deceleration = 0, time_of_peak_deceleration = 0;
  std::optional<double> peak_deceleration_cfc60, time_of_peak_deceleration_cfc60;
  double mean_deceleration = 0;
  std::optional<double> olc;
  // Per history row; deceleration_cfc60 is empty when the rows are too far apart for CFC 60.
  std::vector<double> displacement, velocity, deceleration, deceleration_cfc60;
};

class CrashPulseRecorder {
 public:
  // Records when the model has a wall or a barrier, or names output.crash_body, and has mass.
  CrashPulseRecorder(const model::Model& m, const solver::Simulation& sim);
  bool enabled() const { return enabled_; }
  void observe(const solver::Simulation& sim);  // every step
  void record(const solver::Simulation& sim);   // at every history row
  CrashPulse result() const;

 private:
  struct Motion {
    solver::Vec3 displacement, velocity;
  };
  Motion motion(const solver::Simulation& sim) const;

  bool enabled_ = false;
  std::string body_;
  long master_ = -1;  // the rigid body's centre node, or -1 for the whole model's
  // The direction of travel: the initial velocity's, or for a body that starts at rest its
  // velocity's at the first step it moves.
  solver::Vec3 direction_ = solver::Vec3::Zero();
  solver::Vec3 frame_velocity_ = solver::Vec3::Zero();  // CrashPulse::frame_velocity
  double initial_velocity_ = 0;
  double crush_ = 0, crush_time_ = 0;
  bool forward_seen_ = false;
  std::optional<double> zero_time_;
  double zero_velocity_ = 0;  // the forward velocity at zero_time_
  double end_time_ = 0, end_velocity_ = 0;
  double mass_ = 0;
  solver::Vec3 end_velocity_vector_ = solver::Vec3::Zero();
  std::vector<double> times_;
  std::vector<Motion> rows_;
};

}  // namespace macrocrash::output
