// Finite rotations for the co-rotational formulation: skew matrices, the exponential map
// (Rodrigues' formula), its inverse (the rotation vector of a rotation matrix) and the Cayley
// map (Rodrigues/Gibbs parameters), which the energy–momentum rotation update uses.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace macrocrash::rotation {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

inline Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

// exp(skew(theta)) by Rodrigues' formula. Below 0.05 rad (a node's turn in a step, nearly
// always) sin(a)/a and (1 - cos a)/a^2 by their series to a^8, whose next terms (a^10/11! and
// a^10/12!) are below 3e-21: exact to round-off without the trigonometric functions; and
// skew(theta)^2 as theta theta^T - a^2 I.
inline Mat3 exp_map(const Vec3& theta) {
  const double a2 = theta.squaredNorm();
  double s, c;  // sin(a)/a and (1-cos a)/a^2
  if (a2 < 0.05 * 0.05) {
    s = 1 - a2 / 6 * (1 - a2 / 20 * (1 - a2 / 42 * (1 - a2 / 72)));
    c = 0.5 * (1 - a2 / 12 * (1 - a2 / 30 * (1 - a2 / 56 * (1 - a2 / 90))));
  } else {
    const double a = std::sqrt(a2);
    s = std::sin(a) / a;
    c = (1 - std::cos(a)) / a2;
  }
  Mat3 R = s * skew(theta) + c * (theta * theta.transpose());
  R.diagonal().array() += 1 - c * a2;
  return R;
}

// The rotation vector theta with exp_map(theta) == R, |theta| <= pi.
inline Vec3 log_map(const Mat3& R) {
  const double cos_a = std::clamp(0.5 * (R.trace() - 1), -1.0, 1.0);
  const Vec3 axial(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // 2 sin(a) n
  const double a = std::acos(cos_a);
  if (a < 1e-4) return 0.5 * (1 + a * a / 6) * axial;
  if (a < 3.14) return a / (2 * std::sin(a)) * axial;
  // Near pi the axial part vanishes: take the axis from the symmetric part, sign from axial.
  const Mat3 B = 0.5 * (R + R.transpose()) - cos_a * Mat3::Identity();  // (1 - cos a) n n^T
  int k = 0;
  B.diagonal().maxCoeff(&k);
  Vec3 n = B.col(k) / std::sqrt(std::max(B(k, k), 1e-300));
  if (n.dot(axial) < 0) n = -n;
  return a * n.normalized();
}

// Cayley map of the Gibbs vector g: the rotation by 2 atan(|g|/2) about g. It maps the implicit
// midpoint rule of the Euler equations exactly onto a rotation (docs/derivations.md §6).
inline Mat3 cayley(const Vec3& g) {
  const Mat3 k = skew(g);
  return Mat3::Identity() + (4.0 / (4.0 + g.squaredNorm())) * (k + 0.5 * k * k);
}

// Re-orthonormalises a rotation matrix that accumulated round-off (Gram–Schmidt on columns).
inline void orthonormalize(Mat3& R) {
  Vec3 e1 = R.col(0).normalized();
  Vec3 e2 = (R.col(1) - e1.dot(R.col(1)) * e1).normalized();
  R.col(0) = e1;
  R.col(1) = e2;
  R.col(2) = e1.cross(e2);
}

}  // namespace macrocrash::rotation
