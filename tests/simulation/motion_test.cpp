// The kinematic body: C2 tracks, rolling feet, closed chains, physiological knee angles, scenario geometry.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mmocap/simulation/foot_contact.hpp"
#include "mmocap/simulation/leg_ik.hpp"
#include "mmocap/simulation/plan_builder.hpp"
#include "mmocap/simulation/scenarios.hpp"
#include "mmocap/simulation/simulate.hpp"
#include "mmocap/simulation/track.hpp"

namespace mmocap::sim {
namespace {

constexpr double kRad2Deg = 180.0 / std::numbers::pi;

TEST(Track, QuinticSpanMatchesBothKnots) {
  Track t;
  t.add(1.0, 2.0, -1.0, 3.0);
  t.add(1.7, -0.5, 0.4, -2.0);
  const Knot a = t.state(1.0), b = t.state(1.7);
  EXPECT_NEAR(a.x, 2.0, 1e-12);
  EXPECT_NEAR(a.v, -1.0, 1e-12);
  EXPECT_NEAR(a.a, 3.0, 1e-12);
  EXPECT_NEAR(b.x, -0.5, 1e-12);
  EXPECT_NEAR(b.v, 0.4, 1e-12);
  EXPECT_NEAR(b.a, -2.0, 1e-11);
  // Past the end: the end knot's Taylor polynomial.
  EXPECT_NEAR(t.value(2.7), -0.5 + 0.4 - 1.0, 1e-12);
}

TEST(Track, ReproducesAParabolaExactly) {
  // A ballistic flight given by its end states is the parabola itself.
  Track t;
  t.add(0.0, 1.0, 2.3, -9.81);
  t.add(0.47, 1.0 + 2.3 * 0.47 - 0.5 * 9.81 * 0.47 * 0.47, 2.3 - 9.81 * 0.47, -9.81);
  for (double s = 0.0; s <= 0.47; s += 0.01) {
    EXPECT_NEAR(t.state(s).a, -9.81, 1e-9);
    EXPECT_NEAR(t.value(s), 1.0 + 2.3 * s - 0.5 * 9.81 * s * s, 1e-12);
  }
}

TEST(Track, ValueFindsItsSpanOnEvenAndUnevenKnots) {
  // value() guesses the span from t (even knots) and searches where the guess is off (clustered knots): both
  // must give the polynomial of the right span, as state() does with its own search.
  for (bool clustered : {false, true}) {
    Track t;
    double time = 0.0;
    for (int k = 0; k < 400; ++k) {
      t.add(time, std::sin(0.1 * k), std::cos(0.3 * k), 0.5 * std::sin(0.7 * k));
      time += clustered && k % 50 < 45 ? 0.001 : 0.05;
    }
    for (double s = 0.0003; s < time; s += 0.0071) EXPECT_EQ(t.value(s), t.state(s).x) << clustered << " t " << s;
  }
}

TEST(FootContact, RollingContactPointDoesNotSlide) {
  const SoleProfile sole = make_sole(FootGeometry{});
  Footprint fp;
  fp.ground_W = {1.0, 0.5};
  fp.heading_rad = 0.4;
  for (double roll : {0.3, 0.1, 0.01, -0.01, -0.4, -0.8}) {
    const double h = 1e-6;
    const FootOnGround g0 = foot_on_ground(fp, roll - h, sole), g1 = foot_on_ground(fp, roll + h, sole);
    const FootOnGround g = foot_on_ground(fp, roll, sole);
    // The material point at the contact: p_ankle + R (c_B); its change per roll step must vanish.
    const Eigen::Vector3d c_B = g.q_W_foot.conjugate() * (g.p_W_contact - g.p_W_ankle);
    const Eigen::Vector3d m0 = g0.p_W_ankle + g0.q_W_foot * c_B, m1 = g1.p_W_ankle + g1.q_W_foot * c_B;
    EXPECT_LT((m1 - m0).norm() / (2 * h), 1e-6) << "roll " << roll;
    EXPECT_NEAR(g.p_W_contact.z(), 0.0, 1e-12);
  }
}

TEST(FootContact, FootTurnIsTheRotationProductWithItsAngles) {
  for (double h : {-2.9, -0.4, 0.0, 0.7, 3.1}) {
    for (double r : {-0.8, -0.01, 0.0, 0.3}) {
      const FootTurn f = foot_turn(h, r);
      const Eigen::Quaterniond q(Eigen::AngleAxisd(h, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(-r, Eigen::Vector3d::UnitY()));
      EXPECT_LT(f.q_W_foot.angularDistance(q), 1e-12) << h << " " << r;
      EXPECT_NEAR(f.q_W_foot.norm(), 1.0, 1e-15);
      EXPECT_NEAR(f.forward_W.x(), std::cos(h), 1e-15);
      EXPECT_NEAR(f.forward_W.y(), std::sin(h), 1e-15);
      EXPECT_NEAR(f.cos_roll, std::cos(r), 1e-15);
      EXPECT_NEAR(f.sin_roll, std::sin(r), 1e-15);
    }
  }
}

TEST(LegIk, LengthsExactAndStraightLegIsIdentity) {
  const LegSolution s = solve_leg({0, 0.11, 0.96}, {0, 0.11, 0.08}, {1, 0, 0}, 0.45, 0.43);
  EXPECT_LT(s.q_W_thigh.angularDistance(Eigen::Quaterniond::Identity()), 1e-9);
  EXPECT_LT(s.q_W_shank.angularDistance(Eigen::Quaterniond::Identity()), 1e-9);
  const LegSolution b = solve_leg({0.1, 0.11, 0.9}, {0.35, 0.2, 0.15}, {1, 0.1, 0}, 0.45, 0.43);
  EXPECT_NEAR((b.p_W_knee - Eigen::Vector3d(0.1, 0.11, 0.9)).norm(), 0.45, 1e-12);
  EXPECT_NEAR((b.p_W_knee - Eigen::Vector3d(0.35, 0.2, 0.15)).norm(), 0.43, 1e-12);
  // Thigh vector hip -> knee is [0, 0, -L] in B.
  EXPECT_LT((b.q_W_thigh.conjugate() * (b.p_W_knee - Eigen::Vector3d(0.1, 0.11, 0.9)) -
             Eigen::Vector3d(0, 0, -0.45)).norm(), 1e-12);
  EXPECT_FALSE(b.overstretched);
  // The frames come from orthonormal axes without a final normalisation: unit all the same.
  EXPECT_NEAR(b.q_W_thigh.norm(), 1.0, 1e-14);
  EXPECT_NEAR(b.q_W_shank.norm(), 1.0, 1e-14);
}

struct Range {
  double lo = 1e9, hi = -1e9;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

// Samples a scenario's plan and checks what must hold for every sample.
void check_plan(Scenario s, std::uint64_t seed, Range* knee_walk = nullptr) {
  const Body body = default_true_body();
  ScenarioOptions o;
  const MotionPlan plan = build_scenario(s, o, body, seed);
  Range knee;
  const double h = 1e-4;
  int overstretched = 0;
  for (double t = 0.0; t <= plan.duration_s; t += 0.005) {
    const BodyState st = evaluate(plan, body, t);
    if (st.overstretched) ++overstretched;
    for (Side side : kSides) {
      const std::size_t i = index(side);
      knee.add(st.knee_flexion_rad[i] * kRad2Deg);
      const Eigen::Vector3d hip = st.p_W_origin[index(thigh(side))], knee_p = st.p_W_origin[index(shank(side))],
                            ankle = st.p_W_origin[index(foot(side))];
      ASSERT_NEAR((knee_p - hip).norm(), body.leg(side).thigh_length_m, 1e-9) << name(s) << " t " << t;
      ASSERT_NEAR((ankle - knee_p).norm(), body.leg(side).shank_length_m, 1e-9) << name(s) << " t " << t;
      if (st.contact[i]) {
        // The sole's contact point does not move: its material point has zero velocity.
        const BodyState a = evaluate(plan, body, t - h), b = evaluate(plan, body, t + h);
        if (!a.contact[i] || !b.contact[i]) continue;
        const std::size_t f = index(foot(side));
        const Eigen::Vector3d c_B = st.q_WB[f].conjugate() * (st.p_W_contact[i] - st.p_W_origin[f]);
        const Eigen::Vector3d ma = a.p_W_origin[f] + a.q_WB[f] * c_B, mb = b.p_W_origin[f] + b.q_WB[f] * c_B;
        ASSERT_LT((mb - ma).norm() / (2 * h), 1e-3) << name(s) << " t " << t << " side " << name(side);
      }
    }
  }
  EXPECT_EQ(overstretched, 0) << name(s);
  std::printf("%-14s seed %llu: knee flexion %.1f .. %.1f deg, %.1f s\n", std::string(name(s)).c_str(),
              static_cast<unsigned long long>(seed), knee.lo, knee.hi, plan.duration_s);
  if (knee_walk) *knee_walk = knee;
}

TEST(Scenarios, EveryScenarioKeepsLengthsContactsAndKnees) {
  for (const auto& info : scenario_list()) check_plan(info.id, 11);
}

TEST(Scenarios, WalkKneeAnglesArePhysiological) {
  Range k;
  check_plan(Scenario::walk_line, 3, &k);
  EXPECT_GE(k.lo, -0.01);
  EXPECT_GT(k.hi, 45.0);  // swing-phase knee flexion of normal gait: ~60 deg
  EXPECT_LT(k.hi, 80.0);
}

}  // namespace
}  // namespace mmocap::sim
