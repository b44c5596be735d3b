// The anchoring filter (displacement/foot_anchoring.hpp) on a synthetic walk whose chain error and leg biases
// are known: 4 m out along +X, a 180 degree turn, 4 m back. The chain's steps are 10 % short (its error grows
// with the way walked) and each leg's root -> foot vector is off by its own constant in the heading frame.

#include "mmocap/displacement/foot_anchoring.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace mmocap::displacement {
namespace {

Eigen::Vector2d rot(double a, const Eigen::Vector2d& v) { return Eigen::Rotation2Dd(a) * v; }

struct Result {
  double worst_after_turn_m = 0;
  double chain_worst_m = 0;
  Eigen::Vector2d bias_l, bias_r;
  double scale_error = 0;
};

Result walk(const FootAnchoringParams& params) {
  const std::array<Eigen::Vector2d, 2> b{Eigen::Vector2d(0.10, 0.02), Eigen::Vector2d(0.08, -0.03)};
  FootAnchoring f(params);
  Result r;
  const double v = 1.0, dt = 0.01;
  for (int i = 0; i <= 1100; ++i) {
    const double t = i * dt;
    // Out for 4 s, turn on the spot for 1 s, back for 4 s, stand 2 s.
    double heading = 0;
    Eigen::Vector2d p(0, 0);
    if (t < 4) {
      p = {v * t, 0};
    } else if (t < 5) {
      p = {4, 0};
      heading = std::numbers::pi * (t - 4);
    } else if (t < 9) {
      p = {4 - v * (t - 5), 0};
      heading = std::numbers::pi;
    } else {
      heading = std::numbers::pi;  // standing where it started
    }
    // The chain walks 90 % of every step: its root is at 0.9 p, its error 0.1 p.
    const Eigen::Vector2d d_true = 0.1 * p;
    const Eigen::Vector3d root_chain(p.x() - d_true.x(), p.y() - d_true.y(), 0.9);
    std::array<FootObservation, 2> feet;
    const bool left = std::fmod(t, 1.0) < 0.5;  // one foot stands at a time, half a second each
    for (std::size_t k = 0; k < 2; ++k) {
      feet[k].standing = t < 0.5 || t >= 9 || (k == 0) == left;
      const Eigen::Vector3d rel(0.1, k == 0 ? 0.1 : -0.1, -0.9);
      feet[k].p_W_chain = root_chain + rel;
      const Eigen::Vector2d z = d_true + rot(0, b[k]) - rot(heading, b[k]);
      feet[k].p_W_ins = feet[k].p_W_chain + Eigen::Vector3d(z.x(), z.y(), 0.0);
    }
    const Eigen::Vector3d& out = f.update(t, root_chain, heading, feet);
    if (t > 7) {
      r.worst_after_turn_m = std::max(r.worst_after_turn_m, (out.head<2>() - p).norm());
      r.chain_worst_m = std::max(r.chain_worst_m, (root_chain.head<2>() - p).norm());
    }
  }
  r.bias_l = f.bias(0);
  r.bias_r = f.bias(1);
  r.scale_error = f.scale_error();
  return r;
}

TEST(FootAnchoring, TakesOutTheChainsShortStepsAndLearnsTheLegBiasesAtTheTurn) {
  const Result r = walk({});
  EXPECT_GT(r.chain_worst_m, 0.15);
  EXPECT_LT(r.worst_after_turn_m, 0.01) << r.worst_after_turn_m;
  // The chain walks 0.9 of every step: its error grows by s = 0.1 / 0.9 of the chain's own step.
  EXPECT_NEAR(r.scale_error, 0.1 / 0.9, 0.01);
  // Each leg's bias is observable only through the turn: there it is learned to within 2 cm.
  EXPECT_LT((r.bias_l - Eigen::Vector2d(0.10, 0.02)).norm(), 0.02);
  EXPECT_LT((r.bias_r - Eigen::Vector2d(0.08, -0.03)).norm(), 0.02);
}

TEST(FootAnchoring, WithoutTheBiasStatesTheTurnLeavesTwiceTheBias) {
  FootAnchoringParams no_bias;
  no_bias.bias_prior_m = 1e-6;
  const Result r = walk(no_bias);
  EXPECT_GT(r.worst_after_turn_m, 0.12) << r.worst_after_turn_m;  // |2 b| is 0.2 and 0.17 m
}

}  // namespace
}  // namespace mmocap::displacement
