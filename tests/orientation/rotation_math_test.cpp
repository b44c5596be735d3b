// The rotation kernels' fast paths (series, Newton renormalisation, atan by anchors) against their closed forms.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mmocap/core/atan_ratio.hpp"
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

TEST(RotationMath, AtanRatioAgreesWithAtan2OverEveryDirectionAndScale) {
  // Random directions of the right half plane at magnitudes from 1e-6 to 1e6, the anchors' midpoints and ends
  // (t = (k + 1/2) / 16, 0, 1) and both signs.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> angle(-1.5707963, 1.5707963);
  std::uniform_real_distribution<double> log_scale(-6.0, 6.0);
  double worst = 0.0;
  const auto check = [&](double y, double x) {
    const double err = std::abs(rotation::atan_ratio(y, x) - std::atan2(y, x));
    worst = std::max(worst, err);
    ASSERT_LT(err, 4e-16) << "y " << y << " x " << x;
  };
  for (int i = 0; i < 200000; ++i) {
    const double a = angle(rng), r = std::pow(10.0, log_scale(rng));
    check(r * std::sin(a), r * std::cos(a));
  }
  for (int k = 0; k <= 16; ++k) {
    for (double t : {k / 16.0, (k + 0.5) / 16.0}) {
      for (double sign : {1.0, -1.0}) {
        check(sign * t * 3.0, 3.0);
        if (t > 0) check(sign * 3.0, t * 3.0);
      }
    }
  }
  EXPECT_GT(worst, 0.0);  // it is a different computation, not atan2 itself
}

}  // namespace
}  // namespace mmocap
