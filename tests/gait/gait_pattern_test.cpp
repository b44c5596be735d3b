#include "mmocap/gait/gait_pattern.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace mmocap::gait {
namespace {

constexpr double g = 9.81;

struct Signals {
  double root_z = g;
  double foot_acc = g;
  double foot_gyr = 0.0;
  double height = 0.96;
  std::array<double, 2> contact_z{-0.96, -0.96};  // left, right contact relative to the root
};

// Runs the detector at `rate` Hz for `duration` s with signals given as functions of time.
std::vector<Phase> run(double rate, double duration, const std::function<Signals(double)>& at,
                       GaitPatternDetector& det) {
  std::vector<Phase> out;
  const auto n = static_cast<std::size_t>(duration * rate);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / rate;
    const Signals s = at(t);
    GaitInput in;
    in.time_s = t;
    in.f_W_root_z_mps2 = s.root_z;
    in.foot_acc_norm_mps2 = {s.foot_acc, s.foot_acc};
    in.foot_gyr_norm_radps = {s.foot_gyr, s.foot_gyr};
    in.root_height_m = s.height;
    in.contact_z_m = s.contact_z;
    out.push_back(det.update(in));
  }
  return out;
}

// A vertical jump: still until 1 s, push-off with a peak of 2.2 g for 0.3 s, flight of 0.4 s, landing peak.
Signals jump(double t) {
  Signals s;
  if (t >= 1.0 && t < 1.3) {
    const double u = (t - 1.0) / 0.3;
    s.root_z = g + 1.2 * g * std::sin(std::numbers::pi * u) - g * u * u * u * u;  // falls towards 0 at take-off
    s.foot_gyr = 2.0 * u;
  } else if (t >= 1.3 && t < 1.7) {
    s.root_z = 0.0;
    s.foot_acc = 0.3;
    s.foot_gyr = 1.0;
  } else if (t >= 1.7 && t < 2.0) {
    const double u = (t - 1.7) / 0.3;
    s.root_z = g + 2.0 * g * std::sin(std::numbers::pi * u);
    s.foot_acc = g + 3.0 * std::sin(std::numbers::pi * u);
  }
  return s;
}

TEST(GaitPattern, StandingIsStand) {
  GaitPatternDetector det;
  const auto phases = run(100, 2.0, [](double) { return Signals{}; }, det);
  for (Phase p : phases) EXPECT_EQ(p, Phase::stand);
  EXPECT_EQ(det.jumps(), 0u);
}

TEST(GaitPattern, WalkingIsWalkAndNeverAJump) {
  GaitPatternDetector det;
  const auto phases = run(100, 5.0, [](double t) {
    Signals s;
    s.root_z = g + 2.5 * std::sin(2 * std::numbers::pi * 1.8 * t);
    s.foot_acc = g + 8.0 * std::sin(2 * std::numbers::pi * 0.9 * t);
    s.foot_gyr = 4.0 * std::abs(std::sin(2 * std::numbers::pi * 0.9 * t));
    return s;
  }, det);
  std::size_t walk = 0;
  for (Phase p : phases) walk += p == Phase::walk ? 1 : 0;
  EXPECT_GT(walk, phases.size() * 9 / 10);
  EXPECT_EQ(det.jumps(), 0u);
}

class GaitPatternAtRate : public ::testing::TestWithParam<double> {};

TEST_P(GaitPatternAtRate, JumpIsPushFlightLanding) {
  const double rate = GetParam();
  GaitPatternDetector det;
  const auto phases = run(rate, 3.0, jump, det);
  EXPECT_EQ(det.jumps(), 1u);
  auto at = [&](double t) { return phases[static_cast<std::size_t>(t * rate)]; };
  EXPECT_EQ(at(0.5), Phase::stand);
  EXPECT_EQ(at(1.5), Phase::flight);
  EXPECT_EQ(at(1.8), Phase::landing);
  EXPECT_EQ(at(2.8), Phase::stand);
  // Flight starts and ends within 30 ms of the truth.
  std::size_t first = phases.size();
  std::size_t last = 0;
  for (std::size_t i = 0; i < phases.size(); ++i) {
    if (phases[i] == Phase::flight) {
      first = std::min(first, i);
      last = i;
    }
  }
  EXPECT_NEAR(static_cast<double>(first) / rate, 1.3, 0.03);
  EXPECT_NEAR(static_cast<double>(last + 1) / rate, 1.7, 0.03);
}

INSTANTIATE_TEST_SUITE_P(Rates, GaitPatternAtRate, ::testing::Values(60.0, 100.0, 400.0, 1000.0));

// The jump above with a pelvis that is not ballistic through the second half of its flight (a CMU clip's markers
// read 5-10 m/s^2 in the air): from 1.45 s its force ramps up to 6 m/s^2, the feet still out of the band.
Signals jump_with_a_heavy_flight(double t) {
  Signals s = jump(t);
  if (t >= 1.45 && t < 1.7) s.root_z = 6.0 * std::min(1.0, (t - 1.45) / 0.1);
  return s;
}

double landing_time(const GaitPatternParams& params) {
  const double rate = 100.0;
  GaitPatternDetector det(params);
  const auto phases = run(rate, 3.0, jump_with_a_heavy_flight, det);
  EXPECT_EQ(det.jumps(), 1u);
  std::size_t last = 0;
  for (std::size_t i = 0; i < phases.size(); ++i) {
    if (phases[i] == Phase::flight) last = i;
  }
  return static_cast<double>(last + 1) / rate;
}

TEST(GaitPattern, AFlightMayBeHeldToLandWhenTheLegsTakeTheWeight) {
  EXPECT_LT(landing_time({}), 1.6);  // the default lands at 5 m/s^2, 0.1 s before the feet are down
  GaitPatternParams weight;
  weight.land_confirmed_acc_mps2 = 9.0;
  EXPECT_NEAR(landing_time(weight), 1.7, 0.03);
}

// ... and it lands at land_acc_mps2 all the same where a foot's sensor reads the touch-down's impact: the
// simulated run's pelvis is ballistic and its force ramps up only after the foot is down (0 -> 3 -> 6 -> 8 -> 11
// m/s^2 per 10 ms), while the landing foot's |f| steps from 17 to 45 m/s^2 within 10 ms (docs/METHOD.md,
// "Landing"). Without the impact rule the held flight waits two more samples for 9 m/s^2 (landing seen late).
Signals jump_with_an_impact(double t) {
  Signals s = jump(t);
  if (t >= 1.3 && t < 1.7) s.foot_acc = 17.0;  // the swinging feet, out of the band
  if (t >= 1.7 && t < 1.75) {
    s.root_z = 3.0 * std::round((t - 1.7) / 0.01 + 1.0);  // 3, 6, 9, 12, 15 m/s^2
    s.foot_acc = 45.0;
  }
  return s;
}

TEST(GaitPattern, AHeldFlightLandsAtTheFootsImpact) {
  const auto landing = [](const GaitPatternParams& params) {
    GaitPatternDetector det(params);
    const auto phases = run(100, 3.0, jump_with_an_impact, det);
    EXPECT_EQ(det.jumps(), 1u);
    std::size_t last = 0;
    for (std::size_t i = 0; i < phases.size(); ++i) {
      if (phases[i] == Phase::flight) last = i;
    }
    return static_cast<double>(last + 1) / 100.0;
  };
  GaitPatternParams held;
  held.land_confirmed_acc_mps2 = 9.0;
  GaitPatternParams held_no_impact = held;
  held_no_impact.land_impact_mps3 = 0.0;
  EXPECT_NEAR(landing({}), 1.71, 1e-9);  // the force past 5 m/s^2: the second sample of the ramp
  EXPECT_NEAR(landing(held), 1.71, 1e-9);
  EXPECT_NEAR(landing(held_no_impact), 1.73, 1e-9);  // past 9 m/s^2
  // The heavy flight of the CMU clips has no impact (its feet go from 0.3 to g, 950 m/s^3): still held.
  EXPECT_NEAR(landing_time(held), 1.7, 0.03);
}

// ... but only a flight the feet confirmed: the same heavy dip with the feet on the ground throughout (a fast
// squat's, a foot spinning in a turn) ends at land_acc_mps2 whatever land_confirmed_acc_mps2 says (review12).
TEST(GaitPattern, AnUnconfirmedDipEndsAtTheUsualLanding) {
  // The samples the detector reads as airborne (its force below flight_acc_mps2 until it is back past the landing
  // threshold), confirmed by the feet or not.
  const auto airborne = [](const GaitPatternParams& params) {
    GaitPatternDetector det(params);
    std::vector<bool> out;
    run(100, 3.0, [&](double t) {
      Signals s = jump_with_a_heavy_flight(t);
      s.foot_acc = g;  // the feet on the ground throughout: no flight to confirm
      s.foot_gyr = 0.0;
      out.push_back(det.airborne());
      return s;
    }, det);
    return out;
  };
  GaitPatternParams weight;
  weight.land_confirmed_acc_mps2 = 9.0;
  const std::vector<bool> usual = airborne({}), held = airborne(weight);
  EXPECT_NE(std::find(usual.begin(), usual.end(), true), usual.end()) << "the dip reads as airborne for a while";
  EXPECT_EQ(usual, held);
}

TEST(GaitPattern, FastSquatWithFeetOnTheGroundIsNoJump) {
  GaitPatternDetector det;
  // The root drops almost into free fall and pushes back up hard, but the feet stay still at g.
  const auto phases = run(100, 3.0, [](double t) {
    Signals s;
    if (t >= 1.0 && t < 1.25) s.root_z = 0.5;
    if (t >= 1.25 && t < 1.6) s.root_z = 2.2 * g;
    if (t >= 1.6 && t < 1.8) s.root_z = 0.8;
    if (t >= 1.1 && t < 2.2) s.height = 0.75;
    return s;
  }, det);
  EXPECT_EQ(det.jumps(), 0u);
  for (Phase p : phases) EXPECT_NE(p, Phase::flight);
  EXPECT_EQ(phases[150], Phase::squat);
}

// A foot spinning on the floor (CMU 131_01's turns): its sensor reads g + 13 m/s^2 of centripetal force, out of
// the band, while the root's force dips below 3 m/s^2 for 30 ms. That is no flight, at any rate; the offline
// pass takes the label back, and the body walks on without a landing phase.
TEST_P(GaitPatternAtRate, ADipShorterThanAFlightIsNoJump) {
  const double rate = GetParam();
  GaitPatternDetector det;
  auto at = [](double t) {
    Signals s;
    s.foot_acc = g + 13.0;
    s.foot_gyr = 15.0;
    if (t >= 1.0 && t < 1.03) s.root_z = 2.5;
    return s;
  };
  std::vector<Phase> phases = run(rate, 2.0, at, det);
  EXPECT_EQ(det.jumps(), 0u);
  std::vector<double> time(phases.size());
  for (std::size_t i = 0; i < time.size(); ++i) time[i] = static_cast<double>(i) / rate;
  label_short_flights(time, phases, GaitPatternParams{}.min_flight_s);
  for (Phase p : phases) {
    EXPECT_NE(p, Phase::flight);
    EXPECT_NE(p, Phase::landing);
  }
  // The same dip for 0.1 s with the feet off the ground is a jump.
  GaitPatternDetector det2;
  std::vector<Phase> jumped = run(rate, 2.0, [](double t) {
    Signals s;
    if (t >= 1.0 && t < 1.1) {
      s.root_z = 0.0;
      s.foot_acc = 0.3;
    }
    return s;
  }, det2);
  EXPECT_EQ(det2.jumps(), 1u);
  label_short_flights(time, jumped, GaitPatternParams{}.min_flight_s);
  EXPECT_EQ(jumped[static_cast<std::size_t>(1.05 * rate)], Phase::flight);
}

// Ground contacts of `contact_s` alternating with flights of `flight_s`, from t = 1 s, `n` of them. `foot(k)`
// is the foot that carries contact k (-1: both). A foot off the ground is 0.1 m up and reads 3 m/s^2.
Signals bounces(double t, int n, double contact_s, double flight_s, const std::function<int(int)>& foot) {
  Signals s;
  const double period = contact_s + flight_s;
  const double u = t - 1.0;
  const int k = static_cast<int>(std::floor(u / period));
  if (u < 0 || k >= n) return s;
  const double v = u - k * period;
  if (v < contact_s) {
    s.root_z = g + 1.5 * g * std::sin(std::numbers::pi * v / contact_s);
    s.foot_gyr = 3.0;
    const int f = foot(k);
    for (int side = 0; side < 2; ++side) {
      if (f >= 0 && f != side) {
        s.contact_z[static_cast<std::size_t>(side)] = -0.86;
      }
    }
    s.foot_acc = g + 4.0;
  } else {
    s.root_z = 0.0;
    s.foot_acc = 3.0;
    s.foot_gyr = 3.0;
    s.contact_z = {-0.90, -0.90};
    const int next = foot(k + 1);
    if (next >= 0) s.contact_z[static_cast<std::size_t>(next)] = -0.93;  // the landing foot reaches down first
  }
  return s;
}

TEST(GaitPattern, HopsInQuickSuccessionAreEachAJump) {
  // Two-footed hops: each landing takes off again after 0.25 s on the ground, without standing in between.
  GaitPatternDetector det;
  const auto phases = run(100, 5.0, [](double t) { return bounces(t, 6, 0.25, 0.2, [](int) { return -1; }); }, det);
  EXPECT_EQ(det.jumps(), 6u);
  for (Phase p : phases) EXPECT_NE(p, Phase::run);
}

TEST(GaitPattern, HoppingOnOneLegIsJumpsNotRunning) {
  GaitPatternDetector det;
  const auto phases = run(100, 5.0, [](double t) { return bounces(t, 6, 0.25, 0.2, [](int) { return 0; }); }, det);
  EXPECT_EQ(det.jumps(), 6u);
  for (Phase p : phases) EXPECT_NE(p, Phase::run);
}

TEST(GaitPattern, RunningIsRunAndNoJump) {
  // Single supports on alternating feet with flights between: running strides, no jump.
  GaitPatternDetector det;
  const auto phases = run(100, 6.0, [](double t) { return bounces(t, 10, 0.22, 0.12, [](int k) { return k % 2; }); }, det);
  EXPECT_EQ(det.jumps(), 1u);  // the last flight, onto both feet (a leap into standing)
  std::size_t runs = 0;
  for (std::size_t i = 150; i < 380; ++i) runs += phases[i] == Phase::run ? 1 : 0;
  EXPECT_GT(runs, 200u);  // from the first stride's touch-down on, stance and flight alike
  EXPECT_NE(phases[590], Phase::run);
}

TEST(GaitPattern, NaNInputsHoldTheLastValues) {
  GaitPatternDetector det;
  const auto phases = run(100, 3.0, [](double t) {
    Signals s = jump(t);
    if (t > 1.5 && t < 1.52) s.root_z = std::nan("");
    return s;
  }, det);
  EXPECT_EQ(det.jumps(), 1u);
}

// The landing lasts until the body has straightened out of its crouch, not only until the feet are still: here
// the feet and the root's force settle at 2.0 s, the root is 12 cm low until 2.4 s and back up by 2.6 s.
Signals jump_with_crouched_landing(double t) {
  Signals s = jump(t);
  if (t >= 1.7 && t < 2.4) s.height = 0.84;
  if (t >= 2.4 && t < 2.6) s.height = 0.84 + 0.12 * (t - 2.4) / 0.2;
  return s;
}

TEST(GaitPattern, LandingLastsUntilTheRootIsBackUp) {
  GaitPatternDetector det;
  const auto phases = run(100, 4.0, jump_with_crouched_landing, det);
  EXPECT_EQ(det.jumps(), 1u);
  EXPECT_EQ(phases[230], Phase::landing);  // feet still, root still low: not yet a squat or a stand
  EXPECT_EQ(phases[250], Phase::landing);
  EXPECT_EQ(phases[270], Phase::stand);
}

// A landing's recovery that reads free fall for a moment while the feet stay on the ground (the simulated hops'
// rise out of their crouch and decelerate) arms a rebound, which the feet never confirm: the landing goes on
// until the root is back up, as it would without the dip; it was `walk` or `squat` after the dip before.
TEST(GaitPattern, ARecoveryDipThatIsNoFlightKeepsTheLanding) {
  GaitPatternDetector det;
  const auto phases = run(100, 4.0, [](double t) {
    Signals s = jump_with_crouched_landing(t);
    if (t >= 2.1 && t < 2.15) s.root_z = 1.0;  // the feet stay in the band (foot_acc = g)
    return s;
  }, det);
  EXPECT_EQ(det.jumps(), 1u);
  EXPECT_EQ(phases[212], Phase::landing);  // during the dip: the candidate keeps the label it began with
  EXPECT_EQ(phases[220], Phase::landing);
  EXPECT_EQ(phases[250], Phase::landing);
  EXPECT_EQ(phases[270], Phase::stand);
}

// Without the root coming back up the landing still ends after landing_max_s.
TEST(GaitPattern, LandingEndsAtItsLongestIfTheRootStaysLow) {
  GaitPatternDetector det;
  const auto phases = run(100, 4.0, [](double t) {
    Signals s = jump(t);
    if (t >= 1.7) s.height = 0.80;
    return s;
  }, det);
  const GaitPatternParams p;
  EXPECT_EQ(phases[static_cast<std::size_t>((1.7 + p.landing_max_s - 0.05) * 100)], Phase::landing);
  EXPECT_EQ(phases[static_cast<std::size_t>((1.7 + p.landing_max_s + 0.05) * 100)], Phase::squat);
}

// The chain's height drifts while standing (here 8 cm over 40 s): the standing height follows it, so no
// squat is seen and the reference is where the root now stands.
TEST(GaitPattern, TheStandingHeightFollowsASlowDrift) {
  GaitPatternDetector det;
  const auto phases = run(100, 40.0, [](double t) {
    Signals s;
    s.height = 0.96 - 0.002 * t;
    return s;
  }, det);
  for (Phase p : phases) ASSERT_EQ(p, Phase::stand);
  EXPECT_NEAR(det.stand_height_m(), 0.96 - 0.002 * 40.0, 0.01);
}

struct Labelled {
  std::vector<double> t, height;
  std::vector<Phase> phase;
  void add(double time, double h, Phase p) {
    t.push_back(time);
    height.push_back(h);
    phase.push_back(p);
  }
  std::vector<double> depth(double stand_height) const {
    std::vector<double> d;
    for (double h : height) d.push_back(stand_height - h);
    return d;
  }
};

// Standing 0.96 m until 1.0 s, down to 0.80 m and back up to 0.99 m (on the toes) at take-off, 1.6 s: the
// detector called the dip squat and then walk; offline it is all push-off, from where the dip began.
Labelled countermovement_jump(bool with_flight) {
  Labelled l;
  for (int i = 0; i < 300; ++i) {
    const double t = 0.01 * i;
    double h = 0.96;
    Phase p = Phase::stand;
    if (t >= 1.0 && t < 1.3) h = 0.96 - 0.16 * (t - 1.0) / 0.3;
    if (t >= 1.3 && t < 1.6) h = 0.80 + 0.19 * (t - 1.3) / 0.3;
    if (t >= 1.1 && t < 1.4) p = Phase::squat;
    if (t >= 1.4 && t < 1.6) p = Phase::walk;
    if (t >= 1.55 && t < 1.6) p = Phase::jump;  // the paper's BoJ: the falling edge just before take-off
    if (with_flight && t >= 1.6 && t < 2.0) p = Phase::flight;
    if (with_flight && t >= 2.0 && t < 2.5) p = Phase::landing;
    l.add(t, h, p);
  }
  return l;
}

TEST(Countermovement, ThePushOffBeginsWhereTheRootWentDown) {
  Labelled l = countermovement_jump(true);
  label_countermovements(l.t, l.depth(0.96), l.phase);
  const CountermovementParams p;
  // The dip passes the tolerance at 1.0 + 0.3 * tolerance / 0.16 s.
  const double begin = 1.0 + 0.3 * p.tolerance_m / 0.16;
  for (std::size_t i = 0; i < l.t.size(); ++i) {
    const double t = l.t[i];
    if (t < begin - 0.011) {
      EXPECT_EQ(l.phase[i], Phase::stand) << t;
    } else if (t > begin + 0.011 && t < 1.6) {
      EXPECT_EQ(l.phase[i], Phase::jump) << t;
    } else if (t >= 1.6 && t < 2.0) {
      EXPECT_EQ(l.phase[i], Phase::flight) << t;
    } else if (t >= 2.0 && t < 2.5) {
      EXPECT_EQ(l.phase[i], Phase::landing) << t;
    }
  }
}

TEST(Countermovement, ASquatWithoutAFlightKeepsItsLabels) {
  Labelled l = countermovement_jump(false);
  const std::vector<Phase> before = l.phase;
  label_countermovements(l.t, l.depth(0.96), l.phase);
  EXPECT_EQ(l.phase, before);
}

TEST(Countermovement, ADipThatBeganTooLongBeforeTheFlightIsLeftAlone) {
  Labelled l = countermovement_jump(true);
  const std::vector<Phase> before = l.phase;
  CountermovementParams p;
  p.max_s = 0.4;  // the dip began 0.6 s before take-off
  label_countermovements(l.t, l.depth(0.96), l.phase, p);
  EXPECT_EQ(l.phase, before);
}

// A squat from standing (0.96 m) down to 0.76 m over 1.0-1.4 s, held, and up again over 2.0-2.4 s. Streaming,
// it is `squat` only while 10 cm down; offline, from 1 cm down to 1 cm up, and the walk after it stays walk.
TEST(Squats, TheWholeWayDownAndUpIsSquat) {
  Labelled l;
  for (int i = 0; i < 300; ++i) {
    const double t = 0.01 * i;
    double h = 0.96;
    if (t >= 1.0 && t < 1.4) h = 0.96 - 0.2 * (t - 1.0) / 0.4;
    if (t >= 1.4 && t < 2.0) h = 0.76;
    if (t >= 2.0 && t < 2.4) h = 0.76 + 0.2 * (t - 2.0) / 0.4;
    Phase p = 0.96 - h >= 0.10 ? Phase::squat : Phase::stand;
    if (t >= 2.3) p = Phase::walk;
    l.add(t, h, p);
  }
  label_squats(l.depth(0.96), l.phase, 0.01);
  for (std::size_t i = 0; i < l.t.size(); ++i) {
    const double t = l.t[i];
    if (t < 1.0 + 0.4 * 0.01 / 0.2 - 0.011) {
      EXPECT_EQ(l.phase[i], Phase::stand) << t;
    } else if (t > 1.0 + 0.4 * 0.01 / 0.2 + 0.011 && t < 2.3) {
      EXPECT_EQ(l.phase[i], Phase::squat) << t;
    } else if (t >= 2.3) {
      EXPECT_EQ(l.phase[i], Phase::walk) << t;
    }
  }
}

TEST(Squats, StandingLowWithoutASquatLabelStaysStand) {
  Labelled l;
  for (int i = 0; i < 100; ++i) l.add(0.01 * i, 0.90, Phase::stand);
  label_squats(l.depth(0.96), l.phase, 0.01);
  for (Phase p : l.phase) EXPECT_EQ(p, Phase::stand);
}

}  // namespace
}  // namespace mmocap::gait
