// Stable step of a beam-like element; see corotational.hpp.
#include "macrocrash/elements/corotational.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <utility>

#include "macrocrash/core/rotation.hpp"

namespace macrocrash::elements {

double stable_dt(const ElasticBeam& p, double L) {
  // Largest eigenvalue of the element's own lumped-mass problem bounds the assembled one
  // (Hughes, "The Finite Element Method", §9.3, element eigenvalue inequality).
  const double m = 0.5 * p.mass, J = p.rotary_inertia;
  double omega2 = 4 * p.EA / (L * p.mass);                   // axial: (2c/L)^2
  if (J > 0) omega2 = std::max(omega2, 2 * p.GJ / (L * J));  // torsion
  // Per bending plane the Timoshenko element of (w1, theta1, w2, theta2) (local_stiffness).
  for (const auto& [EI, GA] : {std::pair{p.EIy, p.GAz}, std::pair{p.EIz, p.GAy}}) {
    const double phi = shear_parameter(EI, GA, L);
    const double a = (4 + phi) * L * L, c = (2 - phi) * L * L;
    Eigen::Matrix4d K;
    K << 12, 6 * L, -12, 6 * L, 6 * L, a, -6 * L, c, -12, -6 * L, 12, -6 * L, 6 * L, c, -6 * L, a;
    K *= EI / (L * L * L * (1 + phi));
    const Eigen::Vector4d s(1 / std::sqrt(m), 1 / std::sqrt(J), 1 / std::sqrt(m), 1 / std::sqrt(J));
    const Eigen::Matrix4d A = s.asDiagonal() * K * s.asDiagonal();
    omega2 =
        std::max(omega2, Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(A, Eigen::EigenvaluesOnly)
                             .eigenvalues()
                             .maxCoeff());
  }
  return 2 / std::sqrt(omega2);
}

namespace {

// B: the linearised map from the 12 node displacements and rotations to the local deformations
// at the current configuration, offsets included.
Eigen::Matrix<double, 6, 12> deformation_map(const solver::NodeStore& nodes,
                                             const solver::Interface& ia,
                                             const solver::Interface& ib) {
  using solver::Mat3;
  using solver::Vec3;
  const Vec3 da = nodes.R[ia.node] * ia.offset, db = nodes.R[ib.node] * ib.offset;
  const Vec3 chord = nodes.x[ib.node] + db - nodes.x[ia.node] - da;
  const double length = chord.norm();
  const Vec3 e1 = chord / length;
  // Any pair of axes normal to the chord: the local y-z stiffness is isotropic in form, and the
  // section's own axes (from the end triads) only decide which EI goes where.
  const Mat3 section = nodes.R[ia.node] * ia.frame;
  Vec3 e3 = section.col(2) - section.col(2).dot(e1) * e1;
  if (e3.norm() < 1e-9) e3 = e1.unitOrthogonal();
  e3.normalize();
  const Vec3 e2 = e3.cross(e1);
  // Section-point displacement of end k: u + theta x d = u - [d]x theta.
  Eigen::Matrix<double, 3, 12> dp = Eigen::Matrix<double, 3, 12>::Zero();  // p_b - p_a
  dp.block<3, 3>(0, 0) = -Mat3::Identity();
  dp.block<3, 3>(0, 3) = rotation::skew(da);
  dp.block<3, 3>(0, 6) = Mat3::Identity();
  dp.block<3, 3>(0, 9) = -rotation::skew(db);
  Eigen::Matrix<double, 6, 12> B = Eigen::Matrix<double, 6, 12>::Zero();
  B.row(0) = e1.transpose() * dp;                                              // stretch
  B.block<1, 3>(1, 3) = -e1.transpose();                                       // twist
  B.block<1, 3>(1, 9) = e1.transpose();                                        //
  const Eigen::Matrix<double, 1, 12> chord_y = -e3.transpose() * dp / length;  // chord rotation
  const Eigen::Matrix<double, 1, 12> chord_z = e2.transpose() * dp / length;   // about y and z
  B.row(2) = -chord_y;
  B.block<1, 3>(2, 3) += e2.transpose();
  B.row(3) = -chord_y;
  B.block<1, 3>(3, 9) += e2.transpose();
  B.row(4) = -chord_z;
  B.block<1, 3>(4, 3) += e3.transpose();
  B.row(5) = -chord_z;
  B.block<1, 3>(5, 9) += e3.transpose();
  return B;
}

}  // namespace

solver::Mat12 beam_node_stiffness(const solver::NodeStore& nodes, const solver::Interface& ia,
                                  const solver::Interface& ib, const ElasticBeam& p, double L) {
  const Eigen::Matrix<double, 6, 12> B = deformation_map(nodes, ia, ib);
  return B.transpose() * local_stiffness(p, L) * B;
}

solver::Mat6x12 beam_node_stiffness_factor(const solver::NodeStore& nodes,
                                           const solver::Interface& ia, const solver::Interface& ib,
                                           const ElasticBeam& p, double L) {
  const Eigen::LLT<Mat6> llt(local_stiffness(p, L));
  return Mat6(llt.matrixL()).transpose() * deformation_map(nodes, ia, ib);
}

}  // namespace macrocrash::elements
