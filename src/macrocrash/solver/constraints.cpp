// Constraints of the Iterator: rigid bodies gather their nodes' forces on the master and move
// their nodes with it; see simulation.hpp.
#include "macrocrash/solver/simulation.hpp"

#include "macrocrash/core/rotation.hpp"
#include "macrocrash/solver/simulation_internal.hpp"

namespace macrocrash::solver {
using namespace detail;

void Simulation::transfer_rigid_forces() {
  for (const RigidBody& b : rigid_) {
    const std::size_t k = b.master;
    for (std::size_t s : b.slaves) {
      const Vec3 r = nodes_.x[s] - nodes_.x[k];
      nodes_.f[k] += nodes_.f[s];
      nodes_.m[k] += nodes_.m[s] + r.cross(nodes_.f[s]);
      f_ext_[k] += f_ext_[s];
      m_ext_[k] += m_ext_[s] + r.cross(f_ext_[s]);
      f_wall_[k] += f_wall_[s];
      f_friction_[k] += f_friction_[s];
      m_wall_[k] += r.cross(f_wall_[s]);
      m_friction_[k] += r.cross(f_friction_[s]);
      if (!impulse_excess_f_.empty()) {
        impulse_excess_f_[k] += impulse_excess_f_[s];
        impulse_excess_m_[k] += impulse_excess_m_[s] + r.cross(impulse_excess_f_[s]);
      }
    }
  }
}

void Simulation::update_rigid_slaves() {
  for (const RigidBody& b : rigid_) {
    const std::size_t k = b.master;
    const Mat3& R = nodes_.R[k];
    const Vec3 wg = R * nodes_.w[k];
    for (std::size_t j = 0; j < b.slaves.size(); ++j) {
      const std::size_t s = b.slaves[j];
      const Vec3 arm = R * b.offsets[j];
      v_prev_[s] = nodes_.v[s];
      nodes_.x[s] = nodes_.x[k] + arm;
      nodes_.R[s] = R * b.frames[j];
      nodes_.v[s] = nodes_.v[k] + wg.cross(arm);
      nodes_.w[s] = b.frames[j].transpose() * nodes_.w[k];
    }
  }
}

}  // namespace macrocrash::solver
