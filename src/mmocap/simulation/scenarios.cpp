#include "mmocap/simulation/scenarios.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mmocap/simulation/plan_builder.hpp"

namespace mmocap::sim {

namespace {

// A hop on one leg (hop-one-leg, and skip's hops): 0.6 m/s forward, a 0.3 s countermovement of the given depth,
// landing 8 cm deep, 0.3 s to recover; the take-off speed (vertical, m/s) and the countermovement (m) differ.
JumpParams one_legged_hop(double takeoff_speed_mps, double countermovement_m) {
  JumpParams j;
  j.takeoff_speed_mps = takeoff_speed_mps;
  j.forward_speed_mps = 0.6;
  j.countermovement_m = countermovement_m;
  j.countermovement_s = 0.3;
  j.landing_depth_m = 0.08;
  j.recovery_s = 0.3;
  return j;
}

constexpr std::array<ScenarioInfo, 17> kScenarios = {{
    {Scenario::stand, "stand", "quiet standing with millimetres of postural sway (default 10 s)"},
    {Scenario::walk_line, "walk-line", "walk straight ahead and stop (default 10 m; --duration lengthens it)"},
    {Scenario::walk_circle, "walk-circle",
     "one anticlockwise lap of a circle (--radius, default 10 m), as the paper's first experiment"},
    {Scenario::walk_backward, "walk-backward", "walk 5 m backward, toe first, and stop"},
    {Scenario::side_step, "side-step", "side-step 2 m to the left, then 2 m back to the right (also: walk-sideways)"},
    {Scenario::jump_vertical, "jump-vertical",
     "countermovement jumps on the spot (--count, default 3), as the paper's second experiment"},
    {Scenario::jump_forward, "jump-forward", "standing jumps forward of about 0.8 m (--count, default 3)"},
    {Scenario::squat, "squat", "fast deep squats (--count, default 3): they fool a naive jump detector"},
    {Scenario::run, "run", "run 20 m at --speed (2.5-5 m/s, default 3), a flight phase every step, and stop"},
    {Scenario::compound, "compound",
     "squat, walk around a 3 m loop, jump forward and jump backward, as the paper's third experiment "
     "(--duration repeats it)"},
    {Scenario::hops, "hops", "two-footed hops forward of about 0.45 m, one after the other (--count, default 8)"},
    {Scenario::hop_one_leg, "hop-one-leg",
     "hops forward of about 0.3 m on the left leg, then on the right, the other foot held up (--count per leg, "
     "default 4)"},
    {Scenario::skip, "skip",
     "skipping forward: step-hops, the legs alternating (a hop of about 0.25 m on one foot, then a 0.35 m step "
     "onto the other; --count step-hops, default 6)"},
    {Scenario::jumping_jacks, "jumping-jacks",
     "jumping jacks on the spot: the feet land 0.4 m further apart, then together again (--count jumps, default 10)"},
    {Scenario::jump_rope, "jump-rope", "small quick jumps on the spot on the forefoot, 5 cm high (--count, default 20)"},
    {Scenario::figure_eight, "figure-eight", "walk a figure of eight: a 1.5 m-radius circle anticlockwise, then one clockwise"},
    {Scenario::start_stop, "start-stop", "walk 3 m, stop, walk 2 m, stop, walk 3 m and stop, each stop 1 s"},
}};

constexpr double kPi = std::numbers::pi;

// Backward and sideways walking: short, slow steps with a low swing (people do not see where they step).
WalkParams careful_walk(WalkDirection direction, double step_length_m, double cadence_steps_per_s) {
  WalkParams p;
  p.direction = direction;
  p.step_length_m = step_length_m;
  p.cadence_steps_per_s = cadence_steps_per_s;
  p.clearance_m = 0.04;
  return p;
}

void begin(PlanBuilder& b) {
  b.stand(kCalibrationStill_s);
  b.settle(0.6);
  b.stand(0.6);
}

}  // namespace

const std::array<ScenarioInfo, 17>& scenario_list() { return kScenarios; }

std::optional<Scenario> find_scenario(std::string_view n) {
  for (const auto& s : kScenarios) {
    if (s.name == n) return s.id;
  }
  if (n == "walk-sideways") return Scenario::side_step;
  return std::nullopt;
}

std::string_view name(Scenario s) {
  for (const auto& i : kScenarios) {
    if (i.id == s) return i.name;
  }
  return "?";
}

MotionPlan build_scenario(Scenario s, const ScenarioOptions& o, const Body& body, std::uint64_t seed) {
  PlanBuilder b(body, seed);
  begin(b);
  const double D = o.duration_s.value_or(0.0);
  auto count_or = [&o](int own) { return o.count > 0 ? o.count : own; };
  const int count = count_or(3);
  auto fill = [&](double cycle_s) { return o.duration_s ? b.now() + cycle_s < D : false; };
  switch (s) {
    case Scenario::stand:
      b.stand_with_sway(std::max(1.0, (o.duration_s ? D : 10.0) - b.now()));
      break;
    case Scenario::walk_line: {
      WalkParams p;
      double dist = 10.0;
      // About 1.3 m/s once under way, plus ~1.5 s for starting and stopping and 1.5 s of standing at the end.
      if (o.duration_s) dist = std::max(1.0, 1.3 * (D - b.now() - 3.0));
      b.walk_straight(dist, p);
      b.stand(1.5);
      break;
    }
    case Scenario::walk_circle: {
      Path path(b.root_xy(), b.heading());
      path.arc(o.radius_m, 2.0 * kPi);
      b.walk(path, WalkParams{});
      b.stand(1.5);
      break;
    }
    case Scenario::walk_backward: {
      b.walk_straight(5.0, careful_walk(WalkDirection::backward, 0.45, 1.6));
      b.stand(1.5);
      break;
    }
    case Scenario::side_step: {
      WalkParams p = careful_walk(WalkDirection::left, 0.40, 1.8);
      p.sway_m = 0.01;
      b.walk_straight(2.0, p);
      b.stand(1.0);
      p.direction = WalkDirection::right;
      b.walk_straight(2.0, p);
      b.stand(1.5);
      break;
    }
    case Scenario::jump_vertical:
    case Scenario::jump_forward: {
      JumpParams j;
      if (s == Scenario::jump_forward) {
        j.takeoff_speed_mps = 2.0;
        j.forward_speed_mps = 1.3;
      }
      for (int i = 0; i < count || fill(3.5); ++i) {
        b.jump(j);
        b.stand(1.5);
      }
      break;
    }
    case Scenario::squat:
      for (int i = 0; i < count || fill(3.0); ++i) {
        b.squat(0.40, 0.55, 0.55);
        b.stand(1.5);
      }
      break;
    case Scenario::run: {
      // Faster running: a higher cadence and a shorter stance (about 2.8 steps/s and 35 % at 3 m/s).
      const double v = std::clamp(o.speed_mps, kRunSpeedMin_mps, kRunSpeedMax_mps);
      RunParams r;
      r.speed_mps = v;
      r.cadence_steps_per_s = 2.8 + 0.1 * (v - 3.0);
      r.duty = 0.35 - 0.03 * (v - 3.0);
      b.run_straight(20.0, r);
      b.stand(1.5);
      break;
    }
    case Scenario::hops:
    case Scenario::jumping_jacks:
    case Scenario::jump_rope: {
      JumpParams j;
      j.recovery_s = 0.3;
      int n = 8;
      if (s == Scenario::hops) {
        j.takeoff_speed_mps = 1.7;
        j.forward_speed_mps = 0.8;
        j.countermovement_m = 0.12;
        j.countermovement_s = 0.35;
        j.landing_depth_m = 0.10;
      } else if (s == Scenario::jumping_jacks) {
        j.takeoff_speed_mps = 1.4;
        j.countermovement_m = 0.08;
        j.countermovement_s = 0.3;
        j.landing_depth_m = 0.08;
        n = 10;
      } else {
        j.takeoff_speed_mps = 1.0;
        j.countermovement_m = 0.04;
        j.countermovement_s = 0.2;
        j.landing_depth_m = 0.04;
        j.recovery_s = 0.2;
        n = 20;
      }
      const int jumps = count_or(n);
      for (int i = 0; i < jumps; ++i) {
        if (s == Scenario::jumping_jacks) j.feet_apart_m = i % 2 == 0 ? 0.2 : -0.2;
        b.jump(j);
      }
      // Jumping jacks end with the feet together.
      if (s == Scenario::jumping_jacks && jumps % 2 == 1) {
        j.feet_apart_m = -0.2;
        b.jump(j);
      }
      b.stand(1.5);
      break;
    }
    case Scenario::hop_one_leg: {
      const JumpParams j = one_legged_hop(1.4, 0.10);
      b.hop_one_leg(Side::left, count_or(4), j);
      b.stand(1.0);
      b.hop_one_leg(Side::right, count_or(4), j);
      b.stand(1.5);
      break;
    }
    case Scenario::skip: {
      const JumpParams j = one_legged_hop(1.3, 0.08);
      b.skip(count_or(6), j, 0.35);
      b.stand(1.5);
      break;
    }
    case Scenario::figure_eight: {
      Path eight(b.root_xy(), b.heading());
      eight.arc(1.5, 2.0 * kPi).arc(1.5, -2.0 * kPi);
      b.walk(eight, WalkParams{});
      b.stand(1.5);
      break;
    }
    case Scenario::start_stop: {
      for (double d : {3.0, 2.0, 3.0}) {
        b.walk_straight(d, WalkParams{});
        b.stand(1.0);
      }
      b.stand(0.5);
      break;
    }
    case Scenario::compound: {
      do {
        b.squat(0.40, 0.55, 0.55);
        b.stand(1.0);
        Path loop(b.root_xy(), b.heading());
        loop.line(3.0).arc(1.2, kPi).line(3.0);
        b.walk(loop, WalkParams{});
        b.stand(1.0);
        JumpParams fwd;
        fwd.takeoff_speed_mps = 2.0;
        fwd.forward_speed_mps = 1.3;
        b.jump(fwd);
        b.stand(1.0);
        JumpParams bwd;
        bwd.takeoff_speed_mps = 2.0;
        bwd.forward_speed_mps = -0.8;
        b.jump(bwd);
        b.stand(1.5);
      } while (fill(28.0));
      break;
    }
  }
  return b.finish(D);
}

}  // namespace mmocap::sim
