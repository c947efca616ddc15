// The rotation maps (core/rotation.hpp) against their closed forms: Rodrigues' formula with the
// trigonometric functions and the axis–angle rotation they stand for.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "macrocrash/core/rotation.hpp"

namespace macrocrash {
namespace {

using RotationMatrix = Eigen::Matrix3d;
using RotationVector = Eigen::Vector3d;

TEST(Rotation, ExpMapIsTheAxisAngleRotationOnBothSidesOfItsSeries) {
  // exp_map takes the series below 0.05 rad and sin and cos above: on both sides, and across
  // the switch, it is Eigen's AngleAxis rotation to round-off, orthonormal, and log_map undoes it.
  const RotationVector axis = RotationVector(0.3, -0.5, 0.8).normalized();
  for (double a : {1e-12, 1e-6, 1e-4, 0.01, 0.0499999, 0.05, 0.0500001, 0.3, 2.0, 3.0}) {
    const RotationMatrix R = rotation::exp_map(a * axis);
    const RotationMatrix expected = Eigen::AngleAxisd(a, axis).toRotationMatrix();
    EXPECT_LT((R - expected).cwiseAbs().maxCoeff(), 4e-16) << "angle " << a;
    EXPECT_LT((R.transpose() * R - RotationMatrix::Identity()).cwiseAbs().maxCoeff(), 4e-16) << a;
    EXPECT_LT((rotation::log_map(R) - a * axis).norm(), 1e-12 * std::max(a, 1e-4)) << a;
  }
}

}  // namespace
}  // namespace macrocrash
