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

// A walk from a standing start whose feet stand, by their strapdowns, once: briefly, a third of a metre into it,
// where the strapdown has the foot 3.6 cm behind the chain (the first step off a standing start rolls the foot
// without lifting it, so its "swing" does not start from rest: cmu_16_15's feet, docs/METHOD.md). The chain's
// steps are exact. Then no stance until the end, where both strapdowns have restarted. A scale state that learns
// from that one stance takes 3.6 cm in 0.33 m for steps 10 % long and carries it over the 4.5 m walked.
double end_error_after_one_short_stance(const FootAnchoringParams& params) {
  FootAnchoring f(params);
  const double v = 1.0, dt = 0.01;
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int i = 0; i <= 700; ++i) {
    const double t = i * dt;
    const double x = t < 2 ? 0.0 : t < 6.5 ? v * (t - 2) : 4.5;
    const Eigen::Vector3d root(x, 0.0, 0.9);
    std::array<FootObservation, 2> feet;
    for (std::size_t k = 0; k < 2; ++k) {
      feet[k].p_W_chain = root + Eigen::Vector3d(0.1, k == 0 ? 0.1 : -0.1, -0.9);
      feet[k].p_W_ins = feet[k].p_W_chain;
      feet[k].standing = t < 2 || t >= 6.5;
      feet[k].epoch = t >= 6.5 ? 1 : 0;  // a swing over max_swing_s: the strapdown restarted
    }
    if (t >= 2.33 - 1e-9 && t < 2.37) {
      feet[0].standing = true;
      feet[0].p_W_ins.x() -= 0.036;
    }
    out = f.update(t, root, 0.0, feet);
  }
  return (out.head<2>() - Eigen::Vector2d(4.5, 0.0)).norm();
}

TEST(FootAnchoring, AStanceTooShortToBeEstablishedDoesNotTeachTheStepScale) {
  const double err = end_error_after_one_short_stance({});
  EXPECT_LT(err, 0.5 * 0.036) << err;  // d takes a part of the one stance's error, s nothing
  FootAnchoringParams every_sample;
  every_sample.min_stance_s = 0.0;
  const double err_every = end_error_after_one_short_stance(every_sample);
  EXPECT_GT(err_every, 2 * err) << err_every;  // the scale state would have carried it over the walk
}

}  // namespace
}  // namespace mmocap::displacement
