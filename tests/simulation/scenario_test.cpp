// The scenarios of issue 12 (runs, backward and side steps, hops, jumping jacks, jump rope, figure-eight,
// start-stop): their truth is physically right (no foot down exactly in a flight, and then the root falls
// freely; the phase says run, flight, jump or landing where it should) and they go where they say.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mmocap/core/physics.hpp"
#include "mmocap/simulation/plan_builder.hpp"
#include "mmocap/simulation/scenarios.hpp"
#include "mmocap/simulation/simulate.hpp"

namespace mmocap::sim {
namespace {

struct Flight {
  double begin, end;
};

struct Summary {
  std::vector<Flight> flights;        // stretches with no foot down
  double run_s = 0.0, flight_s = 0.0;  // time labelled run, flight
  double jump_s = 0.0, landing_s = 0.0;
  Eigen::Vector3d end = Eigen::Vector3d::Zero();  // root at the end, from its start
  double worst_ballistic = 0.0;      // |a_z + g| of the root where no foot is down, m/s^2
  double worst_phase = 0.0;          // time where no foot is down but the phase is neither flight nor run
  double max_abs_y = 0.0;
  MotionPlan plan;
  Body body;
};

constexpr double kStep = 0.005;

Summary run_scenario(Scenario s, ScenarioOptions o = {}, std::uint64_t seed = 3) {
  Summary r;
  r.body = default_true_body();
  r.plan = build_scenario(s, o, r.body, seed);
  const double h = 1e-3;
  const Eigen::Vector3d start = evaluate(r.plan, r.body, 0.0).p_W_root;
  bool in_flight = false;
  for (double t = 0.0; t <= r.plan.duration_s; t += kStep) {
    const BodyState st = evaluate(r.plan, r.body, t);
    const bool airborne = !st.contact[0] && !st.contact[1];
    if (airborne && !in_flight) r.flights.push_back({t, t});
    if (airborne) r.flights.back().end = t;
    in_flight = airborne;
    if (st.phase == Phase::run) r.run_s += kStep;
    if (st.phase == Phase::flight) r.flight_s += kStep;
    if (st.phase == Phase::jump) r.jump_s += kStep;
    if (st.phase == Phase::landing) r.landing_s += kStep;
    if (airborne && st.phase != Phase::flight && st.phase != Phase::run) r.worst_phase += kStep;
    r.max_abs_y = std::max(r.max_abs_y, std::abs(st.p_W_root.y() - start.y()));
    const BodyState a = evaluate(r.plan, r.body, t - h), b = evaluate(r.plan, r.body, t + h);
    if (airborne && !a.contact[0] && !a.contact[1] && !b.contact[0] && !b.contact[1]) {
      const double a_z = (a.p_W_root.z() - 2.0 * st.p_W_root.z() + b.p_W_root.z()) / (h * h);
      r.worst_ballistic = std::max(r.worst_ballistic, std::abs(a_z + kGravity_mps2));
    }
  }
  r.end = evaluate(r.plan, r.body, r.plan.duration_s).p_W_root - start;
  return r;
}

void print(const char* what, const Summary& r) {
  std::printf("%-14s %zu flights, run %.2f s, flight %.2f s, jump %.2f s, landing %.2f s, end (%.2f, %.2f) m, "
              "|a_z + g| <= %.3f in flight\n",
              what, r.flights.size(), r.run_s, r.flight_s, r.jump_s, r.landing_s, r.end.x(), r.end.y(),
              r.worst_ballistic);
}

// In every scenario, no foot down means a flight: the phase says flight (or run) and the root falls freely.
TEST(Scenarios, NoFootDownIsAFlightAndTheRootFallsFreely) {
  for (const auto& info : scenario_list()) {
    const Summary r = run_scenario(info.id);
    EXPECT_EQ(r.worst_phase, 0.0) << info.name;
    EXPECT_LT(r.worst_ballistic, 0.05) << info.name;
  }
}

TEST(Scenarios, RunIsLabelledRunWithAFlightEveryStepAtItsSpeed) {
  for (double v : {2.5, 3.0, 5.0}) {
    ScenarioOptions o;
    o.speed_mps = v;
    const Summary r = run_scenario(Scenario::run, o);
    print("run", r);
    EXPECT_GE(r.flights.size(), 8u) << v;
    EXPECT_GT(r.run_s, 2.0) << v;
    EXPECT_EQ(r.flight_s, 0.0) << v << ": the flights of a run are part of the run";
    EXPECT_NEAR(r.end.x(), 20.0, 0.05) << v;
    // The speed once under way: from the middle flight to the last one, as planned (within 10 %).
    const Flight& a = r.flights[r.flights.size() / 2 - 1];
    const Flight& b = r.flights[r.flights.size() - 2];
    const double xa = evaluate(r.plan, r.body, a.begin).p_W_root.x(), xb = evaluate(r.plan, r.body, b.begin).p_W_root.x();
    EXPECT_NEAR((xb - xa) / (b.begin - a.begin), v, 0.1 * v);
  }
}

TEST(Scenarios, HopsJacksAndRopeAreJumpsOneFlightEach) {
  struct Case {
    Scenario s;
    std::size_t jumps;
    double forward_lo, forward_hi;  // distance travelled, m
  };
  for (const Case& c : {Case{Scenario::hops, 8, 2.5, 5.0}, Case{Scenario::hop_one_leg, 8, 1.5, 4.0},
                        Case{Scenario::jumping_jacks, 10, -0.1, 0.1},
                        Case{Scenario::jump_rope, 20, -0.1, 0.1}}) {
    const Summary r = run_scenario(c.s);
    print(std::string(name(c.s)).c_str(), r);
    EXPECT_EQ(r.flights.size(), c.jumps) << name(c.s);
    EXPECT_GT(r.jump_s, 0.0) << name(c.s);
    EXPECT_GT(r.landing_s, 0.0) << name(c.s);
    EXPECT_GT(r.end.x(), c.forward_lo) << name(c.s);
    EXPECT_LT(r.end.x(), c.forward_hi) << name(c.s);
    EXPECT_LT(std::abs(r.end.y()), 0.05) << name(c.s);
    for (const Flight& f : r.flights) {
      EXPECT_GT(f.end - f.begin, 0.12) << name(c.s);
      EXPECT_LT(f.end - f.begin, 0.45) << name(c.s);
    }
  }
  // One-legged hops: the other foot stays up through all of them (one foot down on each side's hops).
  {
    const Summary h = run_scenario(Scenario::hop_one_leg);
    std::array<double, 2> up_while_hopping{};
    for (std::size_t k = 0; k < h.flights.size(); ++k) {
      const BodyState st = evaluate(h.plan, h.body, h.flights[k].end + 0.05);  // just landed
      EXPECT_NE(st.contact[0], st.contact[1]) << "hop " << k;
      up_while_hopping[k < 4 ? 0 : 1] += st.contact[k < 4 ? 1 : 0] ? 0.0 : 1.0;
    }
    EXPECT_EQ(up_while_hopping[0], 4.0);  // the right foot up while hopping on the left
    EXPECT_EQ(up_while_hopping[1], 4.0);
  }
  // Skipping: each hop lands on the foot it left from, the other up; the legs alternate from hop to hop, and a
  // step (labelled walk) comes between.
  {
    const Summary k = run_scenario(Scenario::skip);
    print("skip", k);
    ASSERT_EQ(k.flights.size(), 6u);
    EXPECT_GT(k.end.x(), 2.5);
    EXPECT_LT(k.end.x(), 5.5);
    EXPECT_LT(std::abs(k.end.y()), 0.05);
    for (std::size_t j = 0; j < k.flights.size(); ++j) {
      const BodyState before = evaluate(k.plan, k.body, k.flights[j].begin - 0.05);
      const BodyState after = evaluate(k.plan, k.body, k.flights[j].end + 0.05);
      const std::size_t hopping = j % 2 == 0 ? 0 : 1;  // left first
      EXPECT_TRUE(before.contact[hopping] && !before.contact[1 - hopping]) << "take-off " << j;
      EXPECT_TRUE(after.contact[hopping] && !after.contact[1 - hopping]) << "landing " << j;
      if (j + 1 < k.flights.size()) {
        bool walked = false;
        for (double t = k.flights[j].end; t < k.flights[j + 1].begin; t += kStep) {
          walked = walked || evaluate(k.plan, k.body, t).phase == Phase::walk;
        }
        EXPECT_TRUE(walked) << "step after hop " << j;
      }
    }
  }
  // Jumping jacks land with the feet apart, then together.
  const Summary r = run_scenario(Scenario::jumping_jacks);
  auto width = [&](double t) {
    const BodyState st = evaluate(r.plan, r.body, t);
    return (st.p_W_origin[index(Segment::foot_l)] - st.p_W_origin[index(Segment::foot_r)]).head<2>().norm();
  };
  const double apart = width(r.flights[0].end + 0.3), together = width(r.flights[1].end + 0.3);
  EXPECT_NEAR(apart - together, 0.4, 0.02);
  EXPECT_NEAR(together, r.body.hip_width_m, 0.02);
}

TEST(Scenarios, WalksGoWhereTheySay) {
  const Summary back = run_scenario(Scenario::walk_backward);
  EXPECT_NEAR(back.end.x(), -5.0, 0.05);
  const Summary side = run_scenario(Scenario::side_step);
  EXPECT_LT(side.end.head<2>().norm(), 0.05);
  EXPECT_NEAR(side.max_abs_y, 2.0, 0.05);
  EXPECT_EQ(find_scenario("walk-sideways"), Scenario::side_step);  // the old name still works
  const Summary eight = run_scenario(Scenario::figure_eight);
  EXPECT_LT(eight.end.head<2>().norm(), 0.05);
  EXPECT_NEAR(eight.max_abs_y, 3.0, 0.1);  // both loops: 1.5 m radius, to the left and then to the right
  for (const Summary* r : {&back, &side, &eight}) EXPECT_TRUE(r->flights.empty());
  // start-stop: 8 m with three stops, each a second of standing still.
  const Summary ss = run_scenario(Scenario::start_stop);
  EXPECT_NEAR(ss.end.x(), 8.0, 0.05);
  int stops = 0;
  double still = 0.0;
  for (double t = kCalibrationStill_s + 1.5; t <= ss.plan.duration_s; t += kStep) {
    const double v = (evaluate(ss.plan, ss.body, t + 1e-3).p_W_root - evaluate(ss.plan, ss.body, t - 1e-3).p_W_root).norm() / 2e-3;
    const bool stopped = v < 1e-6 && phase_at(ss.plan, t) == Phase::stand;
    if (stopped) {
      if (still == 0.0) ++stops;
      still += kStep;
    } else {
      still = 0.0;
    }
  }
  EXPECT_EQ(stops, 3);
}

}  // namespace
}  // namespace mmocap::sim
