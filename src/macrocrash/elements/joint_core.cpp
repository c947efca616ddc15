// Deformable SuperJoint cores; see joint_core.hpp and docs/derivations.md §14.
#include "macrocrash/elements/joint_core.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "macrocrash/core/rotation.hpp"

namespace macrocrash::elements {

using solver::Mat3;
using solver::Vec3;

namespace {

// EN 1993-1-8 (2005) Tables 7.11 and 7.14 for a T joint of rectangular hollow sections with
// the branch square to the chord (theta = 90 deg), k_n = 1, at the yield stress, no partial
// factor: chord face plastification (yield lines, beta <= 0.85) and chord side wall failure
// (bearing over h1 + 5 t0, beta = 1); in between, linear in beta (the standard's rule for N).
CoreCapacities face_capacities(const CoreGeometry& g, double beta) {
  const double t2 = g.chord_thickness * g.chord_thickness, s = g.yield;
  const double b0 = g.face_width, h1 = g.branch_depth, b1 = beta * b0;
  const double eta = h1 / b0, r = std::sqrt(1 - beta);
  CoreCapacities c;
  c.axial = s * t2 / (1 - beta) * (2 * eta + 4 * r);
  c.in_plane = s * t2 * h1 * (1 / (2 * eta) + 2 / r + eta / (1 - beta));
  c.out_of_plane =
      s * t2 *
      (h1 * (1 + beta) / (2 * (1 - beta)) + std::sqrt(2 * b0 * b1 * (1 + beta) / (1 - beta)));
  return c;
}

CoreCapacities side_wall_capacities(const CoreGeometry& g) {
  const double t0 = g.chord_thickness, s = g.yield;
  const double l = g.branch_depth + 5 * t0;
  CoreCapacities c;
  c.axial = 2 * s * t0 * l;           // two walls in bearing
  c.in_plane = 0.5 * s * t0 * l * l;  // each wall: +s t0 over one half of l, -s t0 over the other
  c.out_of_plane = s * t0 * g.face_width * l;  // one wall pushed, the other pulled, b0 apart
  return c;
}

}  // namespace

CoreCapacities core_capacities(const CoreGeometry& g) {
  constexpr double kFaceLimit = 0.85;
  const double beta = std::min(1.0, g.branch_width / g.face_width);
  CoreCapacities c;
  if (beta <= kFaceLimit) {
    c = face_capacities(g, beta);
  } else {
    const CoreCapacities f = face_capacities(g, kFaceLimit), w = side_wall_capacities(g);
    const double u = (beta - kFaceLimit) / (1 - kFaceLimit);
    c.axial = f.axial + u * (w.axial - f.axial);
    c.in_plane = f.in_plane + u * (w.in_plane - f.in_plane);
    c.out_of_plane = f.out_of_plane + u * (w.out_of_plane - f.out_of_plane);
    c.side_wall_share = u;
  }
  c.bearing_length = g.branch_depth + 5 * g.chord_thickness;
  return c;
}

double side_wall_energy(const CoreGeometry& g, double theta, double spread) {
  // docs/derivations.md §14: hinge lines 4 mp th (l + a), the panels' twist th / a over the two
  // spreads 2 mp th h0, and each generator at height y stretched by (u^2 + v^2) / a over them,
  // integrated over the wall's height np h0^2 delta / (6 a).
  const double t0 = g.chord_thickness, h0 = g.chord_depth, s = g.yield;
  const double mp = s * t0 * t0 / 4, np = s * t0;
  const double l = g.branch_depth + 5 * t0;
  const double delta = h0 * (1 - std::cos(theta));
  return 4 * mp * theta * (l + spread) + 2 * mp * theta * h0 +
         (spread > 0 ? np * h0 * h0 * delta / (6 * spread) : 0.0);
}

double side_wall_spread(const CoreGeometry& g, double theta) {
  const double h0 = g.chord_depth;
  return theta > 0
             ? std::sqrt(h0 * h0 * h0 * (1 - std::cos(theta)) / (6 * g.chord_thickness * theta))
             : 0.0;
}

double side_wall_residual(const CoreGeometry& g, double dent) {
  // P = dE/d delta along the least energy (the spread's own term vanishes there):
  // P / (sigma t0 l) = [t0 (l + h0/2) / h0 + sqrt(t0 h0 / 6) f' / sqrt(f)] / (l sin th),
  // f = th (1 - cos th), f' = 1 - cos th + th sin th.
  const double t0 = g.chord_thickness, h0 = g.chord_depth;
  const double l = g.branch_depth + 5 * t0;
  const double c = std::max(0.0, 1 - std::min(dent, h0) / h0);
  const double sin_theta = std::sqrt(std::max(0.0, 1 - c * c));
  if (!(sin_theta > 0)) return 1.0;
  const double theta = std::acos(c);
  const double f = theta * (1 - c), df = 1 - c + theta * sin_theta;
  const double force = t0 * (l + 0.5 * h0) / h0 + std::sqrt(t0 * h0 / 6) * df / std::sqrt(f);
  return std::min(1.0, force / (l * sin_theta));
}

void JointCoreGroup::add(int id, const solver::Interface& a, const solver::Interface& b,
                         const JointCoreProperties& p) {
  add_two_ended(id, a, b);
  props.push_back(p);
  state.emplace_back();
}

const std::vector<std::string>& JointCoreGroup::output_names() const {
  static const std::vector<std::string> names{
      "N_kN", "M_ip_kN_mm", "M_op_kN_mm", "utilisation", "dent_mm", "energy_J", "plastic_work_J"};
  return names;
}

void JointCoreGroup::outputs(std::size_t i, double* values) const {
  const JointCoreState& s = state[i];
  const CoreCapacities& c = props[i].capacities;
  values[0] = s.force[2];
  values[1] = s.force[4];
  values[2] = s.force[3];
  values[3] = std::abs(s.force[2]) / c.axial + std::abs(s.force[4]) / c.in_plane +
              std::abs(s.force[3]) / c.out_of_plane;
  values[4] = s.dent;
  values[5] = s.energy;
  values[6] = s.dissipated;
}

void JointCoreGroup::stiffness(const solver::NodeStore& nodes, std::size_t i, solver::Mat12& K,
                               solver::Mat12& C) const {
  // d = B u: the face point moves with node a (u_a + theta_a x arm), the branch end with b.
  const solver::Interface& ia = interfaces[2 * i];
  const solver::SectionFrame fa = ia.kinematics(nodes);
  const Vec3 arm = fa.x - nodes.x[ia.node];
  Eigen::Matrix<double, 6, 12> B = Eigen::Matrix<double, 6, 12>::Zero();
  const Mat3 Qt = fa.Q.transpose();
  B.block<3, 3>(0, 0) = -Qt;
  B.block<3, 3>(0, 3) = Qt * rotation::skew(arm);
  B.block<3, 3>(0, 6) = Qt;
  B.block<3, 3>(3, 3) = -Qt;
  B.block<3, 3>(3, 9) = Qt;
  Eigen::Matrix<double, 6, 6> k = Eigen::Matrix<double, 6, 6>::Zero();
  for (int d = 0; d < 6; ++d) k(d, d) = props[i].stiffness[std::size_t(d)];
  K = B.transpose() * k * B;
  C.setZero();
}

void JointCoreGroup::update(const solver::NodeStore& nodes, double dt, std::size_t begin,
                            std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    const JointCoreProperties& p = props[i];
    JointCoreState& s = state[i];
    const solver::Interface& ia = interfaces[2 * i];
    const solver::Interface& ib = interfaces[2 * i + 1];
    const solver::SectionFrame fa = ia.kinematics(nodes), fb = ib.kinematics(nodes);
    // Relative motion of the branch's end against the face, in the core frame.
    const Vec3 du = fa.Q.transpose() * (fb.x - fa.x);
    const Mat3 relative = fa.Q.transpose() * fb.Q;
    // The increment in the core frame: relative = previous exp(delta_b), delta_a = R delta_b,
    // with R the mean of the two relative rotations (midpoint rule).
    const Vec3 delta_b = rotation::log_map(s.relative.transpose() * relative);
    const Vec3 delta = s.relative * rotation::exp_map(0.5 * delta_b) * delta_b;
    s.relative = relative;
    std::array<double, 6> d{du.x(),
                            du.y(),
                            du.z(),
                            s.deformation[3] + delta.x(),
                            s.deformation[4] + delta.y(),
                            s.deformation[5] + delta.z()};
    std::array<double, 6> q{};
    for (int k = 0; k < 6; ++k)
      q[std::size_t(k)] =
          p.stiffness[std::size_t(k)] * (d[std::size_t(k)] - s.plastic[std::size_t(k)]);
    // Capacities at the middle of the step (the dent extrapolated from the last increment, as
    // the SuperBeam sizes its surface): collapse values times what the side walls keep.
    const CoreCapacities& c = p.capacities;
    const double residual =
        1 - c.side_wall_share * (1 - side_wall_residual(p.geometry, s.dent + 0.5 * s.last_dent));
    // The yield function, linear in the three actions for their signs: |N|/Nc + |Mip|/Mipc +
    // |Mop|/Mopc <= 1 (EN 1993-1-8 eq. 7.4). Closest point in the elastic metric on the face
    // of the surface the trial lies beyond; an action that would change sign is held at zero
    // (the edge of that face) and the others returned again.
    const std::array<int, 3> action{2, 4, 3};  // N along z, M_ip about y, M_op about x
    // Bottomed out: once the dent has folded the side walls flat (the face on the far face, two
    // wall thicknesses apart), a push meets the far wall and the branch bears on the whole
    // through-member: the core is elastic in compression beyond (before, the side walls' law
    // carried on past its flat fold and the branch went 155 mm through a 60 mm tube).
    const double flat = p.geometry.chord_depth - 2 * p.geometry.chord_thickness;
    const bool bottomed = s.dent >= flat && q[2] < 0;
    const std::array<double, 3> capacity{
        bottomed ? std::numeric_limits<double>::infinity() : c.axial * residual,
        c.in_plane * residual, c.out_of_plane * residual};
    std::array<bool, 3> held{false, false, false};
    std::array<double, 3> sign{};
    for (int k = 0; k < 3; ++k)
      sign[std::size_t(k)] = q[std::size_t(action[std::size_t(k)])] < 0 ? -1.0 : 1.0;
    auto value = [&](const std::array<double, 6>& f) {
      double v = -1;
      for (int k = 0; k < 3; ++k)
        v += std::abs(f[std::size_t(action[std::size_t(k)])]) / capacity[std::size_t(k)];
      return v;
    };
    const double last_dent = s.dent;
    if (value(q) > 0) {
      s.collapsed = true;
      const std::array<double, 6> trial = q;
      for (int pass = 0; pass < 3; ++pass) {
        // f(q_trial - lambda K a) = 0 with a_k = sign_k / capacity_k on the free actions.
        double num = -1, den = 0;
        for (int k = 0; k < 3; ++k) {
          const auto j = std::size_t(action[std::size_t(k)]);
          if (held[std::size_t(k)]) continue;
          const double a = sign[std::size_t(k)] / capacity[std::size_t(k)];
          num += a * trial[j];
          den += a * a * p.stiffness[j];
        }
        const double lambda = den > 0 ? std::max(0.0, num / den) : 0.0;
        bool changed = false;
        q = trial;
        for (int k = 0; k < 3; ++k) {
          const auto j = std::size_t(action[std::size_t(k)]);
          if (held[std::size_t(k)]) {
            q[j] = 0;
            continue;
          }
          q[j] =
              trial[j] - lambda * p.stiffness[j] * sign[std::size_t(k)] / capacity[std::size_t(k)];
          if (q[j] * sign[std::size_t(k)] < 0) {
            held[std::size_t(k)] = true;
            changed = true;
          }
        }
        if (!changed) break;
      }
      // Plastic deformation: what the return took off, in the elastic metric.
      double dent_increment = 0;
      for (int k = 0; k < 3; ++k) {
        const auto j = std::size_t(action[std::size_t(k)]);
        const double dp = (trial[j] - q[j]) / p.stiffness[j];
        s.plastic[j] += dp;
        // How far the walls' loaded edges go in: the push itself (a pull, dp > 0 along z away
        // from the face, bears on the walls in tension and folds nothing), and a rotation's at
        // the loaded edge, one edge pushed whichever way it turns (half the bearing length
        // along the through-member, half the face width across it).
        const double pushed_in = j == 2 ? std::max(0.0, -dp) : std::abs(dp);
        const double lever =
            j == 2 ? 1.0 : (j == 4 ? 0.5 * c.bearing_length : 0.5 * p.geometry.face_width);
        dent_increment += pushed_in * lever;
        s.dissipated += 0.5 * (q[j] + s.force[j]) * dp;
      }
      s.dent += dent_increment;
    }
    s.last_dent = s.dent - last_dent;
    s.largest_utilisation = std::max(s.largest_utilisation, value(q) + 1);
    // Work of the element's forces (trapezoidal, as the nodes' work, docs/derivations.md §6).
    for (int k = 0; k < 6; ++k) {
      const auto j = std::size_t(k);
      s.energy += 0.5 * (q[j] + s.work_force[j]) * (d[j] - s.deformation[j]);
      s.deformation[j] = d[j];
      s.work_force[j] = dt > 0 ? q[j] : 0.5 * q[j];
    }
    s.force = q;
    // Forces on the branch end (b) and, opposite, on the face point (a), global axes.
    const Vec3 F = fa.Q * Vec3(q[0], q[1], q[2]), M = fa.Q * Vec3(q[3], q[4], q[5]);
    ia.reduce(nodes, F, M, &slot_forces[12 * i]);
    ib.reduce(nodes, -F, -M, &slot_forces[12 * i + 6]);
  }
}

}  // namespace macrocrash::elements
