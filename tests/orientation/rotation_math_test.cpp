// The rotation kernels' fast paths (series, Newton renormalisation) against their closed forms.

#include <gtest/gtest.h>

#include <cmath>

#include "mmocap/core/rotation_math.hpp"

namespace mmocap {
namespace {

Eigen::Quaterniond exp_closed_form(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  const Eigen::Vector3d axis = theta / angle;
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis));
}

TEST(RotationMath, ExpMapSeriesAgreesWithTheClosedFormOnBothSidesOfItsBound) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (double angle : {1e-7, 1e-4, 0.01, 0.05, 0.0999, 0.1001, 0.3, 2.0}) {
    const Eigen::Quaterniond q = rotation::exp_map(angle * axis);
    const Eigen::Quaterniond ref = exp_closed_form(angle * axis);
    EXPECT_LT((q.coeffs() - ref.coeffs()).cwiseAbs().maxCoeff(), 2e-16) << "angle " << angle;
    EXPECT_NEAR(q.squaredNorm(), 1.0, 4e-16) << "angle " << angle;
  }
}

TEST(RotationMath, RenormalizedEqualsNormalizedNearAndFarFromUnitLength) {
  const Eigen::Quaterniond unit = rotation::exp_map(Eigen::Vector3d(0.2, 0.1, -0.4));
  for (double scale : {1.0, 1.0 + 1e-12, 1.0 - 4e-9, 1.0 + 3e-7, 1.0 + 1e-3, 0.5, 3.0}) {
    const Eigen::Quaterniond q(unit.coeffs() * scale);
    const Eigen::Quaterniond r = rotation::renormalized(q);
    EXPECT_LT((r.coeffs() - q.normalized().coeffs()).cwiseAbs().maxCoeff(), 1e-15) << "scale " << scale;
  }
}

TEST(RotationMath, RenormalizedKeepsAMillionChainedProductsAtUnitLength) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond step = rotation::exp_map(Eigen::Vector3d(0.011, -0.007, 0.013));
  for (int i = 0; i < 1000000; ++i) q = rotation::renormalized(q * step);
  EXPECT_NEAR(q.norm(), 1.0, 1e-14);
}

}  // namespace
}  // namespace mmocap
