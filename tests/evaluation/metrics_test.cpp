#include "mmocap/evaluation/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mmocap/core/error.hpp"

namespace mmocap::evaluation {
namespace {

Trajectory circle(std::size_t n, double dt, double radius) {
  Trajectory t;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n - 1);
    t.time_s.push_back(static_cast<double>(i) * dt);
    t.p_W_root.emplace_back(radius * std::sin(a), radius * (1 - std::cos(a)), 0.0);
  }
  return t;
}

TEST(Metrics, ConstantOffsetGivesPerAxisRmse) {
  const Trajectory truth = circle(101, 0.1, 10.0);
  Trajectory est = truth;
  for (std::size_t i = 1; i < est.size(); ++i) est.p_W_root[i] += Eigen::Vector3d(0.3, -0.4, 0.1);
  const Metrics m = evaluate(est, truth, Alignment::none);
  EXPECT_NEAR(m.rmse_m.x(), 0.3 * std::sqrt(100.0 / 101.0), 1e-9);
  EXPECT_NEAR(m.rmse_m.y(), 0.4 * std::sqrt(100.0 / 101.0), 1e-9);
  EXPECT_NEAR(m.rmse_horizontal_m, 0.5 * std::sqrt(100.0 / 101.0), 1e-9);
  EXPECT_NEAR(m.end_error_horizontal_m, 0.5, 1e-9);
  EXPECT_NEAR(m.distance_m, 2 * std::numbers::pi * 10.0, 0.05);
  EXPECT_NEAR(m.end_error_percent, 100.0 * std::sqrt(0.26) / m.distance_m, 1e-6);
}

TEST(Metrics, StartAndYawAlignmentUndoesATurnAndAShift) {
  const Trajectory truth = circle(200, 0.05, 10.0);
  Trajectory est = truth;
  const Eigen::AngleAxisd turn(0.2, Eigen::Vector3d::UnitZ());
  for (auto& p : est.p_W_root) p = turn * p + Eigen::Vector3d(1.0, 2.0, 0.5);
  const Metrics start = evaluate(est, truth, Alignment::start);
  EXPECT_GT(start.rmse_horizontal_m, 1.0);
  EXPECT_NEAR(start.rmse_m.z(), 0.0, 1e-12);
  const Metrics yaw = evaluate(est, truth, Alignment::start_yaw);
  EXPECT_NEAR(yaw.alignment.yaw_rad, -0.2, 1e-9);
  EXPECT_LT(yaw.rmse_3d_m, 1e-9);
  EXPECT_EQ(name(Alignment::start_yaw), "start+yaw");
  EXPECT_EQ(find_alignment("start+yaw"), Alignment::start_yaw);
  EXPECT_FALSE(find_alignment("yaw"));
  // aligned() draws it where evaluate laid it: on the truth.
  const Trajectory drawn = aligned(est, yaw.alignment);
  for (std::size_t i = 0; i < drawn.size(); i += 37) EXPECT_LT((drawn.p_W_root[i] - truth.p_W_root[i]).norm(), 1e-9);
  EXPECT_LT(evaluate(drawn, truth, Alignment::none).rmse_3d_m, 1e-9);
  // unaligned() is the other way round: the truth drawn on the estimate's axes, where the estimate is.
  const Trajectory truth_on_est = unaligned(truth, yaw.alignment);
  for (std::size_t i = 0; i < est.size(); i += 37) EXPECT_LT((truth_on_est.p_W_root[i] - est.p_W_root[i]).norm(), 1e-9);
}

TEST(Metrics, AlignmentTurnsSegmentOrientationsWithThePath) {
  Trajectory t = circle(10, 0.1, 1.0);
  for (auto& seg : t.q_WB) seg.assign(t.size(), Eigen::Quaterniond::Identity());
  const AlignmentUsed a{Alignment::start_yaw, Eigen::Vector3d(1, 2, 3), 0.5};
  const Trajectory there = aligned(t, a);
  EXPECT_NEAR(there.q_WB[0][3].angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()))), 0.0, 1e-12);
  const Trajectory back = unaligned(there, a);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_LT((back.p_W_root[i] - t.p_W_root[i]).norm(), 1e-12);
    EXPECT_NEAR(back.q_WB[6][i].angularDistance(t.q_WB[6][i]), 0.0, 1e-12);
  }
}

TEST(Metrics, TruthIsInterpolatedAtEstimateTimes) {
  Trajectory truth;
  truth.time_s = {0.0, 1.0, 2.0};
  truth.p_W_root = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  Trajectory est;
  est.time_s = {0.0, 0.5, 1.5, 2.5};  // the last is outside the truth and left out
  est.p_W_root = {{0, 0, 0}, {0.5, 0, 0}, {1.5, 0, 0}, {9, 9, 9}};
  const Metrics m = evaluate(est, truth);
  EXPECT_EQ(m.samples, 3u);
  EXPECT_LT(m.rmse_3d_m, 1e-12);
}

TEST(Metrics, SupportAgreementCountsWalkingSamplesAndAcceptsEitherFootInDoubleSupport) {
  Trajectory truth;
  Trajectory est;
  const Support t_sup[] = {Support::left, Support::both, Support::right, Support::right, Support::left};
  const Support e_sup[] = {Support::left, Support::right, Support::right, Support::left, Support::both};
  const Phase t_ph[] = {Phase::walk, Phase::walk, Phase::walk, Phase::walk, Phase::stand};
  for (std::size_t i = 0; i < 5; ++i) {
    for (Trajectory* t : {&truth, &est}) {
      t->time_s.push_back(static_cast<double>(i));
      t->p_W_root.emplace_back(0, 0, 0);
    }
    truth.support.push_back(t_sup[i]);
    truth.phase.push_back(t_ph[i]);
    est.support.push_back(e_sup[i]);
    est.phase.push_back(Phase::walk);
  }
  const Metrics m = evaluate(est, truth);
  ASSERT_TRUE(m.support_agreement);
  EXPECT_EQ(m.support_samples, 4u);
  EXPECT_DOUBLE_EQ(*m.support_agreement, 0.75);
  EXPECT_DOUBLE_EQ(*m.support_agreement_strict, 0.5);
  EXPECT_DOUBLE_EQ(*m.phase_agreement, 0.8);
}

TEST(Metrics, SupportFromContactsWhenTheTruthHasNoSupportColumn) {
  Trajectory truth;
  truth.time_s = {0, 1};
  truth.p_W_root = {{0, 0, 0}, {0, 0, 0}};
  truth.contact[0] = {1, 0};
  truth.contact[1] = {1, 0};
  EXPECT_EQ(truth_support(truth, 0), Support::both);
  EXPECT_EQ(truth_support(truth, 1), Support::none);
}

TEST(Metrics, DisjointTimesAreAnInputError) {
  Trajectory a;
  a.time_s = {0, 1};
  a.p_W_root = {{0, 0, 0}, {0, 0, 0}};
  Trajectory b = a;
  b.time_s = {5, 6};
  EXPECT_THROW(evaluate(a, b), InputError);
  EXPECT_THROW(evaluate(Trajectory{}, b), InputError);
}

}  // namespace
}  // namespace mmocap::evaluation

#include "mmocap/evaluation/jumps.hpp"

namespace mmocap::evaluation {
namespace {

Trajectory phases(const std::vector<Phase>& p) {
  Trajectory t;
  for (std::size_t i = 0; i < p.size(); ++i) {
    t.time_s.push_back(0.1 * static_cast<double>(i));
    t.p_W_root.emplace_back(0, 0, 0);
    t.phase.push_back(p[i]);
  }
  return t;
}

TEST(Jumps, FlightsAreMatchedByOverlap) {
  using P = Phase;
  const Trajectory truth = phases({P::stand, P::flight, P::flight, P::landing, P::stand, P::squat, P::stand, P::flight, P::stand});
  const Trajectory est = phases({P::stand, P::stand, P::flight, P::flight, P::stand, P::flight, P::stand, P::stand, P::stand});
  const JumpCounts c = match_jumps(est, truth, 0.0);
  EXPECT_EQ(c.truth, 2u);
  EXPECT_EQ(c.detected, 1u);
  EXPECT_EQ(c.false_jumps, 1u);  // the squat
  ASSERT_EQ(find_flights(truth).size(), 2u);
  EXPECT_DOUBLE_EQ(find_flights(truth)[0].begin_s, 0.1);
  EXPECT_DOUBLE_EQ(find_flights(truth)[0].end_s, 0.2);
}

}  // namespace
}  // namespace mmocap::evaluation
