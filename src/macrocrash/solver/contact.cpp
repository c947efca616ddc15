// Contact of the Iterator: kinematic wall contact of rigid bodies (projected Jacobi with
// Coulomb friction, docs/model-file.md `walls`); node-wall contact is part of the kick.
#include "macrocrash/solver/simulation.hpp"

#include <algorithm>
#include <cmath>

#include "macrocrash/core/rotation.hpp"
#include "macrocrash/solver/simulation_internal.hpp"

namespace macrocrash::solver {
using namespace detail;

void Simulation::rigid_wall_contact() {
  // Kinematic walls against the nodes of rigid bodies: sequential impulses on the body (each
  // contact point stops on the wall at the end of the step, through the body's translational
  // and rotational inertia, Coulomb friction up to mu times the normal impulse), turned into
  // the force and moment that give the kick exactly those velocities.
  std::fill(rigid_wall_force_.begin(), rigid_wall_force_.end(), 0.0);
  const double dt = dt_, dta = 0.5 * (dt_prev_ + dt_), cd = damping_;
  const double damp = 1 + 0.5 * cd * dta;
  for (const RigidBody& b : rigid_) {
    const std::size_t k = b.master;
    const double M = nodes_.mass[k];
    const Mat3& R = nodes_.R[k];
    const Vec3& J = nodes_.inertia[k];
    Vec3 vp = ((1 - 0.5 * cd * dta) * nodes_.v[k] + dta * nodes_.f[k] / M) / damp;
    const Vec3 Mb = R.transpose() * nodes_.m[k];
    // No turning about an axis without inertia (nothing can act there, see assemble()).
    const Vec3 Jinv = J.unaryExpr([](double j) { return j > 0 ? 1 / j : 0.0; });
    const Vec3 wb = ((1 - 0.5 * cd * dta) * nodes_.w[k] + dta * Mb.cwiseProduct(Jinv)) / damp;
    Vec3 wg = R * wb;
    Mat3 Iinv = R * Jinv.asDiagonal() * R.transpose();
    // The body's own constraints (global axes of its centre): a held translation takes no
    // impulse, and the free rotations answer with the inverse of the inertia restricted to
    // them, (P I P + 1 - P)^-1 P; the kick then holds the same components.
    const std::uint8_t held = fixed_[k];
    Vec3 free_translation = Vec3::Ones();
    for (int d = 0; d < 3; ++d)
      if (held >> d & 1) {
        free_translation[d] = 0;
        vp[d] = 0;
      }
    if (held >> 3) {
      Vec3 free_rotation = Vec3::Ones();
      for (int d = 0; d < 3; ++d)
        if (held >> (d + 3) & 1) {
          free_rotation[d] = 0;
          wg[d] = 0;
        }
      const Mat3 P = free_rotation.asDiagonal();
      const Mat3 Ig = R * J.asDiagonal() * R.transpose();
      Iinv = (P * Ig * P + Mat3::Identity() - P).inverse() * P;
    }
    const Vec3 inverse_mass = free_translation / M;
    Vec3 normal_lin = Vec3::Zero(), normal_ang = Vec3::Zero();
    Vec3 friction_lin = Vec3::Zero(), friction_ang = Vec3::Zero();
    // Projected Jacobi on accumulated impulses (never pulling; friction within mu times the
    // normal impulse of its own point), so that several points touching at once end with zero
    // approach speed, not with a bounce. Every point's increment is found from the same
    // velocities and all are applied together, relaxed by the number of points pressing:
    // the result does not depend on the order of the nodes, so a block that is symmetric about
    // its path slides straight (Gauss-Seidel let the first corner take the load and its
    // friction turn the body).
    const std::size_t nw = walls_.size();
    std::vector<double>& accumulated = contact_impulses_;
    accumulated.assign(b.slaves.size() * nw, 0.0);  // capacity kept across steps
    std::vector<Vec3>& tangential = contact_friction_;
    tangential.assign(b.slaves.size() * nw, Vec3::Zero());
    std::vector<double>& normal_step = contact_normal_step_;
    std::vector<Vec3>& friction_step = contact_friction_step_;
    auto point_velocity = [&](const Vec3& r) { return Vec3(vp + wg.cross(r)); };
    // Each point's face of each wall, fixed for the step from the body's motion before the
    // impulses: a wall's plane (the point's gap from it less its section reach), or for a solid
    // block the face it is held on (Wall::solid_face), none where it does not touch.
    std::vector<Vec3>& face_normal = contact_face_normal_;
    std::vector<double>& face_offset = contact_face_offset_;
    std::vector<signed char>& face_kind = contact_face_kind_;  // -1 none, 0 front, 1 side
    face_normal.assign(b.slaves.size() * nw, Vec3::Zero());
    face_offset.assign(b.slaves.size() * nw, 0.0);
    face_kind.assign(b.slaves.size() * nw, -1);
    for (std::size_t j = 0; j < b.slaves.size(); ++j) {
      const std::size_t s = b.slaves[j];
      const Vec3 r = R * b.offsets[j];
      for (std::size_t w = 0; w < nw; ++w) {
        const model::Wall& wall = walls_[w].spec;
        if (!walls_[w].applies[s] || wall.contact != model::ContactKind::kinematic) continue;
        const std::size_t c = j * nw + w;
        if (wall.solid) {
          const Vec3 x1 = nodes_.x[s] + dt * point_velocity(r);
          const auto face = walls_[w].solid_face(nodes_.x[s], x1, walls_[w].reach[s], time_, dt);
          if (!face) continue;
          face_normal[c] = face->normal;
          // gap = (x + dt u - p(t + dt)) . n - offset, as for the plane.
          face_offset[c] =
              (x1 - wall.point - (time_ + dt) * wall.velocity).dot(face->normal) - face->gap;
          face_kind[c] = face->side ? 1 : 0;
        } else {  // whether it meets the plane is asked at every pass below
          face_normal[c] = wall.normal;
          face_offset[c] = walls_[w].reach[s];
          face_kind[c] = 0;
        }
      }
    }
    for (int pass = 0; pass < 400; ++pass) {
      normal_step.assign(b.slaves.size() * nw, 0.0);
      friction_step.assign(b.slaves.size() * nw, Vec3::Zero());
      int pressing = 0;
      for (std::size_t j = 0; j < b.slaves.size(); ++j) {
        const std::size_t s = b.slaves[j];
        const Vec3 r = R * b.offsets[j];
        for (std::size_t w = 0; w < nw; ++w) {
          const model::Wall& wall = walls_[w].spec;
          const std::size_t c = j * nw + w;
          if (face_kind[c] < 0) continue;
          if (!wall.solid &&
              !walls_[w].meets(nodes_.x[s], walls_[w].reach[s], time_, dt * vp.norm() + 1))
            continue;
          const Vec3& n = face_normal[c];
          const Vec3 u = point_velocity(r);
          const double gap =
              (nodes_.x[s] + dt * u - wall.point - (time_ + dt) * wall.velocity).dot(n) -
              face_offset[c];
          if (gap >= 0 && accumulated[c] == 0) continue;
          ++pressing;
          const Vec3 rn = r.cross(n);
          normal_step[c] =
              std::max(0.0, accumulated[c] + (-gap / dt) / (n.dot(inverse_mass.cwiseProduct(n)) +
                                                            rn.dot(Iinv * rn))) -
              accumulated[c];
          if (wall.friction > 0) {
            const Vec3 vr = u - wall.velocity;
            const Vec3 vt = vr - vr.dot(n) * n;
            const double speed = vt.norm();
            Vec3 target = tangential[c];
            if (speed > 0) {
              const Vec3 t = vt / speed;
              const Vec3 rt = r.cross(t);
              target -= speed / (t.dot(inverse_mass.cwiseProduct(t)) + rt.dot(Iinv * rt)) * t;
            }
            const double limit = wall.friction * (accumulated[c] + normal_step[c]);
            if (target.norm() > limit) target *= limit / target.norm();
            friction_step[c] = target - tangential[c];
          }
        }
      }
      if (pressing == 0) break;
      const double relax = 1.0 / pressing;
      double largest = 0;
      for (std::size_t j = 0; j < b.slaves.size(); ++j) {
        const Vec3 r = R * b.offsets[j];
        for (std::size_t w = 0; w < nw; ++w) {
          const std::size_t c = j * nw + w;
          const double P = relax * normal_step[c];
          const Vec3 Pt = relax * friction_step[c];
          if (P == 0 && Pt.isZero()) continue;
          const Vec3& n = face_normal[c];
          accumulated[c] += P;
          tangential[c] += Pt;
          vp += inverse_mass.cwiseProduct(P * n + Pt);
          wg += Iinv * r.cross(P * n + Pt);
          normal_lin += P * n;
          normal_ang += P * r.cross(n);
          friction_lin += Pt;
          friction_ang += r.cross(Pt);
          // A solid block's side pushes across the wall's normal: along it only its friction.
          rigid_wall_force_[w] += (face_kind[c] == 0 ? P : Pt.dot(walls_[w].spec.normal)) / dta;
          largest = std::max({largest, std::abs(P), Pt.norm()});
        }
      }
      if (largest <= 1e-12 * M * (vp.norm() + 1e-9)) break;
    }
    const double to_force = damp / dta;
    nodes_.f[k] += (normal_lin + friction_lin) * to_force;
    nodes_.m[k] += (normal_ang + friction_ang) * to_force;
    f_wall_[k] += normal_lin * to_force;
    m_wall_[k] += normal_ang * to_force;
    f_friction_[k] += friction_lin * to_force;
    m_friction_[k] += friction_ang * to_force;
  }
}

}  // namespace macrocrash::solver
