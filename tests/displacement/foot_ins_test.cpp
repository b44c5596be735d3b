// The foot sensor's zero-velocity strapdown (displacement/foot_ins.hpp) on a synthetic step: stand, one swing
// of a known path, stand again.

#include "mmocap/core/physics.hpp"
#include "mmocap/displacement/foot_ins.hpp"
#include "mmocap/displacement/swing_smoother.hpp"
#include "mmocap/displacement/zupt_smoother.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace mmocap::displacement {
namespace {

constexpr double kG = mmocap::kGravity_mps2;

// A minimum-jerk step of length L (x) rising by `rise` (z; 0: the same height at both ends), over T seconds; its
// acceleration at t.
Eigen::Vector3d step_acc(double t, double L, double T, double rise = 0.0) {
  const double s = t / T;
  const double sdd = (60 * s - 180 * s * s + 120 * s * s * s) / (T * T);
  const double lift = 0.08;  // the foot rises 8 cm in the middle: z = lift * 64 s^3 (1 - s)^3
  const double u = 1 - s;
  const double zdd = lift * 64 * (6 * s * u * u * u - 18 * s * s * u * u + 6 * s * s * s * u) / (T * T);
  return {L * sdd, 0.0, zdd + rise * sdd};
}

// The foot pitches forward and back once in the swing, theta = A sin(2 pi t / T) about y; its sensor reads
// f_S = R^T (a + g e_z) + bias and omega_S = (0, theta', 0) + gyro_bias. A bias along y stays along W's y
// whatever the pitch.
struct Foot {
  // What the strapdown had at each sample (for the swing smoother), when `log` is set.
  struct Logged {
    double t;
    Eigen::Vector3d f_S, omega_S, v, p;  // omega_S as measured (with the gyroscope's bias)
    Eigen::Quaterniond q_nominal;
    bool standing;
  };
  FootIns ins;
  double t = 0.0;
  // The filter's orientation: right while standing unless set, and kept in the swing, where it is wrong.
  Eigen::Quaterniond q_filter_stand = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
  std::vector<Logged>* log = nullptr;
  // The pitch theta = A (1 - cos(2 pi t / T)) / 2 instead: its rate is zero at both ends (no slap at the
  // landing, which the gyroscope's sampling would turn into a tilt error of the landing itself).
  bool smooth_pitch = false;
  void update(const Eigen::Quaterniond& q, const Eigen::Vector3d& f_S, const Eigen::Vector3d& omega_S) {
    ins.update(t, q, f_S, omega_S + gyro_bias);
    if (log) {
      log->push_back({t, f_S, omega_S + gyro_bias, ins.velocity(), ins.position(), ins.strapdown_orientation(),
                      ins.standing()});
    }
  }
  void stand(double seconds, const Eigen::Vector3d& bias) {
    for (double end = t + seconds; t < end - 1e-9; t += 0.01) {
      update(q_filter_stand, Eigen::Vector3d(0, 0, kG) + bias, Eigen::Vector3d::Zero());
    }
  }
  // spin_rad_s adds a steady turn (a foot that never comes to rest); rise: the step climbs this (a stair), m.
  void swing(double L, double T, const Eigen::Vector3d& bias, double spin_rad_s = 0.0, double rise = 0.0) {
    const double t0 = t, A = 0.5, w = 2 * std::numbers::pi / T;
    for (double end = t + T; t < end - 1e-9; t += 0.01) {
      const double u = t - t0;
      const double pitch = smooth_pitch ? A * (1 - std::cos(w * u)) / 2 : A * std::sin(w * u);
      const double rate = smooth_pitch ? A * w * std::sin(w * u) / 2 : A * w * std::cos(w * u);
      const Eigen::Quaterniond q(Eigen::AngleAxisd(pitch + spin_rad_s * u, Eigen::Vector3d::UnitY()));
      const Eigen::Vector3d f_S = q.conjugate() * (step_acc(u, L, T, rise) + Eigen::Vector3d(0, 0, kG)) + bias;
      // The filter's orientation in the swing is deliberately wrong: the strapdown must not use it there.
      update(q_filter_stand, f_S, Eigen::Vector3d(0, rate + spin_rad_s, 0));
    }
  }
};

TEST(FootIns, LandsWhereTheStepEndsDespiteABias) {
  // 0.2 m/s^2 of accelerometer bias along y: integrated plainly it puts the landing b T^2 / 2 = 3.6 cm off.
  const Eigen::Vector3d bias(0.0, 0.2, 0.0);
  Foot r;
  r.stand(1.0, bias);
  EXPECT_TRUE(r.ins.standing());
  r.swing(0.7, 0.6, bias);
  EXPECT_FALSE(r.ins.standing());
  r.stand(0.5, bias);
  ASSERT_TRUE(r.ins.standing());
  EXPECT_NEAR(r.ins.position().x(), 0.7, 0.005);
  EXPECT_NEAR(r.ins.position().y(), 0.0, 0.005);
  EXPECT_NEAR(r.ins.position().z(), 0.0, 0.005);
  const Eigen::Vector3d landed = r.ins.position();
  r.stand(1.0, bias);
  EXPECT_EQ(r.ins.position(), landed);  // standing: it does not move
  EXPECT_EQ(r.ins.epoch(), 0u);
}

// foot_ins.velocity_walk_m2ps3: a swing's error grows with time, and where the samples do not resolve f by the
// trapezoid's miss, (dt |f_k - 2 f_k-1 + f_k-2| / 12)^2 / (3 q): a constant f adds nothing beyond the time, a
// one-sample spike of 100 m/s^2 adds its share at the spike and the two samples after it (1, -2, 1 times it).
TEST(FootIns, TheTrapezoidsMissAtASpikeGrowsTheSwingsError) {
  displacement::FootInsParams p;
  p.velocity_walk_m2ps3 = 0.027;
  displacement::FootIns ins(p);
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d f(0.0, 0.0, kGravity_mps2), turning(0.0, 2.0, 0.0);
  constexpr double dt = 0.01;
  int k = 0;
  for (; k < 20; ++k) ins.update(k * dt, q, f, Eigen::Vector3d::Zero());
  ASSERT_TRUE(ins.standing());
  for (int j = 0; j < 10; ++j, ++k) ins.update(k * dt, q, f, turning);  // smooth: W is the time
  ASSERT_FALSE(ins.standing());
  EXPECT_NEAR(ins.swing_weight(), 10 * dt, 1e-12);
  const auto miss = [&](double second_difference) {
    const double m = second_difference * dt / 12.0;
    return m * m / (3.0 * p.velocity_walk_m2ps3);
  };
  double expected = 10 * dt;
  const double spike[] = {100.0, 0.0, 0.0, 0.0};
  const double second_difference[] = {100.0, -200.0, 100.0, 0.0};
  for (int j = 0; j < 4; ++j, ++k) {
    ins.update(k * dt, q, f + Eigen::Vector3d(0.0, 0.0, spike[j]), turning);
    expected += dt + miss(second_difference[j]);
    EXPECT_NEAR(ins.swing_weight(), expected, 1e-12) << "sample " << j << " from the spike";
  }
}

// The miss is the second difference over the steps the samples really have: a specific force that changes
// linearly (f'' = 0) adds nothing beyond the time, also across a lost sample (review12: the even-step form read
// the ramp's slope times the step there, twice).
TEST(FootIns, ALostSampleIsNoMissOfTheTrapezoid) {
  const auto swing_weight = [](int lost) {
    displacement::FootInsParams p;
    p.velocity_walk_m2ps3 = 0.027;
    displacement::FootIns ins(p);
    const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    constexpr double dt = 0.01;
    int k = 0;
    for (; k < 20; ++k) ins.update(k * dt, q, Eigen::Vector3d(0.0, 0.0, kGravity_mps2), Eigen::Vector3d::Zero());
    EXPECT_TRUE(ins.standing());
    const double t0 = k * dt;
    for (; k < 32; ++k) {
      if (k == lost) continue;
      ins.update(k * dt, q, Eigen::Vector3d(0.0, 0.0, kGravity_mps2 + 5.0 * (k * dt - t0)), {0.0, 2.0, 0.0});
    }
    EXPECT_FALSE(ins.standing());
    return ins.swing_weight();
  };
  const double all = swing_weight(-1);
  EXPECT_GT(all, 0.12 + 1e-9);  // 12 steps, and the ramp's kink where it starts is a miss
  EXPECT_NEAR(swing_weight(25), all, 1e-12);
}

TEST(FootIns, AKnownRestSampleEndsTheSwingWhereTheStillTestWouldNot) {
  // A rolling foot: at the end of the step it still turns at 1 rad/s, which the still test never passes, but an
  // offline detector (rolling_rest.hpp) knows its velocity is zero there: the landing correction applies at once.
  const Eigen::Vector3d bias(0.0, 0.2, 0.0);
  Foot r;
  r.stand(1.0, bias);
  r.swing(0.7, 0.6, bias);
  const Eigen::Vector3d rolling(0.0, 1.0, 0.0);
  r.ins.update(r.t, Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, kG) + bias, rolling);
  EXPECT_FALSE(r.ins.standing());  // the still test alone: still swinging
  r.t += 0.01;
  r.ins.update_at_rest(r.t, Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, kG) + bias, rolling);
  ASSERT_TRUE(r.ins.standing());
  EXPECT_NEAR(r.ins.position().x(), 0.7, 0.01);
  EXPECT_NEAR(r.ins.position().y(), 0.0, 0.01);
  EXPECT_EQ(r.ins.velocity(), Eigen::Vector3d::Zero());
  // The next rolling sample is a swing again.
  r.t += 0.01;
  r.ins.update(r.t, Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, kG + 2.0) + bias, rolling);
  EXPECT_FALSE(r.ins.standing());
}

TEST(FootIns, ARestSampleWithAVelocityTakesOnlyTheRestAsTheSwingsError) {
  // A rolling foot's least-motion instant where its sensor still moves at v_rest (omega x lever arm): the swing's
  // error is its end velocity less v_rest, spread linearly, so the landing comes v_rest T / 2 further than with a
  // zero-velocity update, and the next swing starts from v_rest.
  const Eigen::Vector3d v_rest(0.1, 0.0, 0.0), zero = Eigen::Vector3d::Zero();
  double x[2];
  for (int with : {0, 1}) {
    Foot r;
    r.stand(1.0, zero);
    const double t0 = r.t - 0.01;  // the last standing sample: the swing's start
    r.swing(0.7, 0.6, zero);
    const double T = r.t - 0.01 - t0;
    r.ins.update_at_rest(r.t, Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, kG), zero, with ? v_rest : zero);
    ASSERT_TRUE(r.ins.standing());
    EXPECT_EQ(r.ins.velocity(), with ? v_rest : zero);
    x[with] = r.ins.position().x();
    if (with) {
      EXPECT_NEAR(x[1] - x[0], v_rest.x() * T / 2, 1e-3);
      r.t += 0.01;
      r.ins.update(r.t, Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, kG + 2.0), Eigen::Vector3d(0, 1, 0));
      EXPECT_FALSE(r.ins.standing());
      // From v_rest (not from zero), plus one trapezoid step of 10 ms (its landing end turned with the swing's
      // orientation, a little off level: a few mm/s).
      EXPECT_NEAR(r.ins.velocity().x(), v_rest.x(), 0.005);
    }
  }
}

TEST(FootIns, LevelGroundTakesATiltErrorsHeightDriftOff) {
  // The filter's pitch 2 degrees off while standing: the swing's forward acceleration leaks into the vertical,
  // sin(2 deg) * 0.7 m = 2.4 cm of height per stride, which the linear velocity correction does not see.
  for (bool level : {false, true}) {
    Foot r{FootIns(FootInsParams{.level_ground = level})};
    r.q_filter_stand = Eigen::Quaterniond(Eigen::AngleAxisd(2.0 * std::numbers::pi / 180, Eigen::Vector3d::UnitY()));
    r.stand(1.0, Eigen::Vector3d::Zero());
    for (int k = 0; k < 3; ++k) {
      r.swing(0.7, 0.6, Eigen::Vector3d::Zero());
      r.stand(0.5, Eigen::Vector3d::Zero());
    }
    ASSERT_TRUE(r.ins.standing());
    EXPECT_NEAR(r.ins.position().x(), 2.1, 0.01) << "level_ground " << level;
    if (level) {
      EXPECT_NEAR(r.ins.position().z(), 0.0, 1e-9);
    } else {
      EXPECT_GT(std::abs(r.ins.position().z()), 0.05);  // three strides' drift: what level_ground removes
    }
  }
}

TEST(FootIns, LevelGroundKeepsAStairsStepsHeight) {
  // The same 2-degree pitch error, climbing two stairs of 0.17 m risers a stride (0.34 m), then two flat strides:
  // level_ground keeps each climb (more than level_ground_max_step_m) with its drift, and levels the flat ones.
  double z_climbed = 0.0;
  for (bool level : {false, true}) {
    Foot r{FootIns(FootInsParams{.level_ground = level})};
    r.q_filter_stand = Eigen::Quaterniond(Eigen::AngleAxisd(2.0 * std::numbers::pi / 180, Eigen::Vector3d::UnitY()));
    r.stand(1.0, Eigen::Vector3d::Zero());
    for (int k = 0; k < 3; ++k) {
      r.swing(0.6, 0.6, Eigen::Vector3d::Zero(), 0.0, 0.34);
      r.stand(0.5, Eigen::Vector3d::Zero());
    }
    ASSERT_TRUE(r.ins.standing());
    EXPECT_NEAR(r.ins.position().z(), 3 * 0.34, 0.08) << "level_ground " << level;  // the stairs' height kept
    if (!level) {
      z_climbed = r.ins.position().z();
    } else {
      EXPECT_NEAR(r.ins.position().z(), z_climbed, 1e-9);  // the same: no climb was levelled
    }
    const double z_top = r.ins.position().z();
    for (int k = 0; k < 2; ++k) {
      r.swing(0.7, 0.6, Eigen::Vector3d::Zero());
      r.stand(0.5, Eigen::Vector3d::Zero());
    }
    if (level) {
      EXPECT_NEAR(r.ins.position().z(), z_top, 1e-9);  // the flat strides at the stairs' top
    } else {
      EXPECT_GT(std::abs(r.ins.position().z() - z_top), 0.03);  // their drift, 2.4 cm a stride
    }
  }
}

TEST(FootIns, AStanceEndsWhereTheFootsOwnVelocityLeavesRest) {
  // A slow start: 0.4 s at 0.7 m/s^2 forward (|f| 0.025 m/s^2 over g: the still test calls it standing), 0.28 m/s
  // and 5.6 cm by then, then a swing of 0.6 s (up to 3 m/s) to rest. The still test's stance ends 0.4 s late; with
  // stance_end_band_mps the swing starts where the foot's velocity left rest, with that velocity and distance.
  double x_true = 0.0, x_end[2] = {0.0, 0.0};
  for (int with = 0; with < 2; ++with) {
    Foot r{FootIns(FootInsParams{.stance_end_band_mps = with ? 0.01 : 0.0})};
    r.stand(1.0, Eigen::Vector3d::Zero());
    double v = 0.0, x = 0.0, a_prev = 0.0;  // the true motion, integrated as the strapdown does
    const auto move = [&](double a) {
      r.update(Eigen::Quaterniond::Identity(), Eigen::Vector3d(a, 0, kG), Eigen::Vector3d::Zero());
      v += 0.5 * (a + a_prev) * 0.01;
      x += v * 0.01;
      a_prev = a;
      r.t += 0.01;
    };
    for (int k = 0; k < 40; ++k) move(0.7);
    EXPECT_TRUE(r.ins.standing());  // still, by the still test
    const double T = 0.6, w = 2 * std::numbers::pi / T;
    for (double u = 0.01; u < T - 1e-9; u += 0.01) move(-(0.28 / T) * (1 - std::cos(w * u)) + 30 * std::sin(w * u));
    for (int k = 0; k < 50; ++k) move(0.0);
    ASSERT_TRUE(r.ins.standing());
    x_true = x;
    x_end[with] = r.ins.position().x();
  }
  EXPECT_GT(std::abs(x_end[0] - x_true), 0.08);  // the still test's: the start's 0.28 m/s and 5.6 cm lost
  EXPECT_NEAR(x_end[1], x_true, 0.01);
}

// A swing whose accelerometer clipped is untrusted only if it also ends with a large velocity error: the same
// step with a y bias of 1 m/s^2 (0.6 m/s at the end of its 0.6 s), with and without a clipped sample.
TEST(FootIns, AClippedSwingWithALargeEndErrorIsUntrusted) {
  const Eigen::Vector3d bias(0.0, 1.0, 0.0);
  for (const bool clip : {false, true}) {
    for (const double b : {0.2, 1.0}) {
      FootInsParams p;
      p.saturation_mps2 = clip ? 10.5 : 150.0;  // the swing reads up to ~11 m/s^2 along x, 9.8 standing
      Foot r{FootIns(p)};
      r.stand(1.0, b * bias);
      r.swing(0.7, 0.6, b * bias);
      r.stand(0.5, b * bias);
      ASSERT_TRUE(r.ins.standing());
      EXPECT_EQ(r.ins.swing_untrusted(), clip && b > 0.5) << "clip " << clip << " bias " << b;
    }
  }
}

// A swing clipped in its acceleration and again in its deceleration (as a rope jump's foot in its push-off and
// landing): the two lost impulses cancel in the end velocity, so the linear drift correction cannot see them, and
// the plain strapdown lands short by the first one times the time between them. Given the chain's position of the
// sensor (here the true one), update_with_chain restores each clipped run's impulse and lands on the step.
TEST(FootIns, AClippedRunsLostImpulseIsRestoredFromTheChain) {
  const double L = 1.5, T = 0.6;
  FootInsParams p;
  p.saturation_mps2 = 20.0;  // the step's |a_x| peaks at 24 m/s^2: clipped early and late; |f_z| stays below
  p.clip_chain_noise_mps = 0.0;  // the chain here is exact
  double landed[2] = {0.0, 0.0};
  for (const bool with_chain : {false, true}) {
    FootIns ins(p);
    const auto feed = [&](double t, const Eigen::Vector3d& a, const Eigen::Vector3d& p_W) {
      const Eigen::Vector3d f_S =
          (a + Eigen::Vector3d(0, 0, kG)).cwiseMax(-p.saturation_mps2).cwiseMin(p.saturation_mps2);
      if (with_chain) {
        ins.update_with_chain(t, Eigen::Quaterniond::Identity(), f_S, Eigen::Vector3d::Zero(), p_W);
      } else {
        ins.update(t, Eigen::Quaterniond::Identity(), f_S, Eigen::Vector3d::Zero());
      }
    };
    double t = 0.0;
    for (; t < 1.0 - 1e-9; t += 0.01) feed(t, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const double t0 = t;
    for (; t < t0 + T - 1e-9; t += 0.01) {
      const double u = (t - t0) / T;
      const double x = L * (10 * u * u * u - 15 * u * u * u * u + 6 * u * u * u * u * u);
      const double z = 0.08 * 64 * u * u * u * (1 - u) * (1 - u) * (1 - u);
      feed(t, step_acc(t - t0, L, T), Eigen::Vector3d(x, 0.0, z));
    }
    for (const double end = t + 0.5; t < end - 1e-9; t += 0.01) feed(t, Eigen::Vector3d::Zero(), Eigen::Vector3d(L, 0, 0));
    ASSERT_TRUE(ins.standing());
    landed[with_chain ? 1 : 0] = ins.position().x();
  }
  EXPECT_LT(landed[0], L - 0.03);  // the plain strapdown: centimetres short
  EXPECT_NEAR(landed[1], L, 0.01);  // restored from the chain
}

// A swing at a constant 4 m/s^2 along x with spikes of +-50 m/s^2 in the x reading (one sample each, at the
// given sample indices), clipped at 20 m/s^2. The chain is the strapdown of the unclipped readings (exact at every
// unclipped sample) whose velocity is off by chain_error_mps from the first spike on. Returns how much the clipped
// strapdown's velocity falls short of the unclipped one's after the spikes, m/s.
double shortfall_after_spikes(const FootInsParams& p, const std::vector<std::pair<int, double>>& spikes,
                              double chain_error_mps) {
  FootIns ins(p), unclipped(p);
  double t = 0.0;
  for (; t < 0.5 - 1e-9; t += 0.01) {
    const Eigen::Vector3d f(0, 0, kG);
    ins.update_with_chain(t, Eigen::Quaterniond::Identity(), f, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    unclipped.update(t, Eigen::Quaterniond::Identity(), f, Eigen::Vector3d::Zero());
  }
  const double t_spike = t + 0.01 * spikes.front().first;
  for (int k = 0; k < 20; ++k, t += 0.01) {
    Eigen::Vector3d f(4.0, 0.0, kG);
    for (const auto& [at, a] : spikes) {
      if (k == at) f.x() = a;
    }
    unclipped.update(t, Eigen::Quaterniond::Identity(), f, Eigen::Vector3d::Zero());
    const Eigen::Vector3d chain =
        unclipped.position() + Eigen::Vector3d(chain_error_mps * std::max(0.0, t - t_spike + 1e-9), 0, 0);
    ins.update_with_chain(t, Eigen::Quaterniond::Identity(), f.cwiseMax(-p.saturation_mps2).cwiseMin(p.saturation_mps2),
                          Eigen::Vector3d::Zero(), chain);
  }
  EXPECT_FALSE(ins.standing());
  return unclipped.velocity().x() - ins.velocity().x();
}

TEST(FootIns, ARestoredImpulseIsAtMostWhatTheClippedSamplesCouldHide) {
  FootInsParams p;
  p.saturation_mps2 = 20.0;
  p.clip_chain_noise_mps = 0.0;
  // One spike: it lost (50 - 20) x 0.01 = 0.3 m/s. An exact chain restores it all.
  EXPECT_NEAR(shortfall_after_spikes(p, {{5, 50.0}}, 0.0), 0.0, 1e-9);
  // A chain 1 m/s over restores no more than the sample could hide below clip_peak_max_mps2 = 30: 0.1 m/s.
  p.clip_peak_max_mps2 = 30.0;
  EXPECT_NEAR(shortfall_after_spikes(p, {{5, 50.0}}, 1.0), 0.3 - 0.1, 1e-9);
  // A run clipped at +20 and then at -20 (lost +0.3 and -0.3) may restore either way, by what each side hid: a
  // chain 0.25 m/s under gets -0.1 (the last clip's sign alone allowed -0.25).
  EXPECT_NEAR(shortfall_after_spikes(p, {{5, 50.0}, {6, -50.0}}, -0.25), 0.0 - -0.1, 1e-9);
}

TEST(FootIns, TheChainsNoiseIsTakenOffARestoredImpulse) {
  FootInsParams p;
  p.saturation_mps2 = 20.0;
  p.clip_chain_noise_mps = 0.2;
  // Lost 0.3 m/s; the chain says 0.45; 0.25 is restored.
  EXPECT_NEAR(shortfall_after_spikes(p, {{5, 50.0}}, 0.15), 0.05, 1e-9);
  // A chain that says less than its noise restores nothing.
  EXPECT_NEAR(shortfall_after_spikes(p, {{5, 50.0}}, -0.15), 0.3, 1e-9);
}

TEST(FootIns, AFootHeldUpThroughAHopIsStillIntegrated) {
  // A skip's held-up foot swings 2.2 s (lifted, held through the hop, stepped down): within max_swing_s, so its
  // stride counts (a 2 s limit restarted it, and the anchoring lost every skip's strides).
  const Eigen::Vector3d bias(0.0, 0.2, 0.0);
  Foot r;
  r.stand(1.0, bias);
  // Turning all the while (no still-looking stretch in the slow swing), one whole turn: it lands level.
  r.swing(0.7, 2.2, bias, 2 * std::numbers::pi / 2.2);
  r.stand(0.5, bias);
  EXPECT_EQ(r.ins.epoch(), 0u);
  // Within 2 cm (100 Hz integration through a whole turn); a restart would leave it at 0.
  EXPECT_NEAR(r.ins.position().x(), 0.7, 0.02);
  EXPECT_NEAR(r.ins.position().y(), 0.0, 0.02);
}

TEST(FootIns, ASwingTooLongToTrustRestartsFromTheLastStance) {
  Foot r;
  r.stand(1.0, Eigen::Vector3d::Zero());
  r.swing(0.7, 0.6, Eigen::Vector3d::Zero());
  r.stand(0.5, Eigen::Vector3d::Zero());
  const Eigen::Vector3d first = r.ins.position();
  r.swing(0.7, 3.5, Eigen::Vector3d(0.5, 0, 0), 3.0);  // longer than max_swing_s (3 s), never still
  r.stand(0.5, Eigen::Vector3d::Zero());
  EXPECT_EQ(r.ins.epoch(), 1u);
  EXPECT_EQ(r.ins.position(), first);
}

TEST(FootIns, DroppedSamplesAreSkipped) {
  Foot r;
  r.stand(0.5, Eigen::Vector3d::Zero());
  r.ins.update(r.t, Eigen::Quaterniond::Identity(), Eigen::Vector3d::Constant(std::nan("")), Eigen::Vector3d::Zero());
  r.t += 0.01;
  r.swing(0.7, 0.6, Eigen::Vector3d::Zero());
  r.stand(0.5, Eigen::Vector3d::Zero());
  EXPECT_NEAR(r.ins.position().x(), 0.7, 0.005);
  EXPECT_TRUE(r.ins.position().allFinite());
}

// The swing smoother (swing_smoother.hpp) on the logged strapdown of one step: stand, swing, stand. Returns the
// smoothed landing's position and the bias it found; `linear` gets the strapdown's own (linear in time) landing.
struct Smoothed {
  Eigen::Vector3d landing, linear, gyro_bias;
  double max_correction_m = 0.0;
};
Smoothed smooth_one_step(const Eigen::Vector3d& gyro_bias, const Eigen::Quaterniond& q_filter_stand,
                         const SwingSmootherParams& params = {}) {
  Foot r;
  r.gyro_bias = gyro_bias;
  r.q_filter_stand = q_filter_stand;
  r.smooth_pitch = true;
  std::vector<Foot::Logged> log;
  r.log = &log;
  r.stand(1.0, Eigen::Vector3d::Zero());
  r.swing(0.7, 0.6, Eigen::Vector3d::Zero());
  r.stand(0.5, Eigen::Vector3d::Zero());
  std::size_t a = 0;
  while (log[a + 1].standing) ++a;  // the last standing sample
  std::size_t b = a + 1;
  while (!log[b].standing) ++b;     // the landing
  const std::size_t last = b - 1;
  SwingSmoother sm(params, 200);
  sm.begin();
  for (std::size_t j = a + 1; j <= last; ++j) {
    sm.propagate(log[j].t - log[j - 1].t, log[j - 1].q_nominal, log[j - 1].f_S, log[j].q_nominal, log[j].f_S);
  }
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  // the still samples before the landing (the last 40 ms)
  for (std::size_t j = last - 3; j <= last; ++j) f_W += log[j].q_nominal * log[j].f_S;
  EXPECT_TRUE(sm.finish(log[last].v, tilt_of(f_W)));
  Smoothed out;
  out.landing = log[last].p - sm.error(last - a).segment<3>(6);
  out.linear = log[b].p;
  out.gyro_bias = sm.error(last - a).tail<3>();
  for (std::size_t k = 0; k < sm.samples(); ++k) {
    out.max_correction_m = std::max(out.max_correction_m, sm.error(k).segment<3>(6).norm());
  }
  return out;
}

TEST(SwingSmoother, AGyroscopeBiasIsFoundAndItsPathErrorTakenOff) {
  // 0.1 rad/s about y: the pitch drifts 3.4 degrees over the 0.6 s swing, the velocity error grows as g b t^2 / 2;
  // its linear correction leaves g b T^3 / 12 = 1.8 cm at the landing, the smoother (bias, tilt) almost none.
  SwingSmootherParams p;
  p.gyro_bias_prior_rad_s = 0.1;  // a prior that admits it
  p.end_tilt_rad = 0.005;         // the synthetic landing's still samples are truly still: their tilt holds
  const Smoothed s = smooth_one_step(Eigen::Vector3d(0.0, 0.1, 0.0), Eigen::Quaterniond::Identity(), p);
  EXPECT_GT((s.linear - Eigen::Vector3d(0.7, 0, 0)).head<2>().norm(), 0.012);
  EXPECT_LT((s.landing - Eigen::Vector3d(0.7, 0, 0)).head<2>().norm(), 0.003);
  EXPECT_NEAR(s.gyro_bias.y(), 0.1, 0.03);
}

TEST(SwingSmoother, ACorrectStrapdownIsLeftAlmostAlone) {
  // Ideal sensors: what is left is the 100 Hz integration's own error (4 mm at the landing, 0.01 m/s).
  const Smoothed s = smooth_one_step(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  EXPECT_LT(s.max_correction_m, 0.005);
  EXPECT_NEAR(s.landing.x(), 0.7, 0.002);
  EXPECT_NEAR(s.gyro_bias.y(), 0.0, 0.002);
}

TEST(SwingSmoother, AStartTiltErrorIsTakenOffAsWellAsTheLinearCorrectionDoes) {
  // The filter's pitch 1 degree off at the stance: a constant tilt, which the linear correction models exactly.
  const Smoothed s = smooth_one_step(Eigen::Vector3d::Zero(),
                                     Eigen::Quaterniond(Eigen::AngleAxisd(0.0175, Eigen::Vector3d::UnitY())));
  EXPECT_NEAR(s.linear.x(), 0.7, 0.005);
  EXPECT_NEAR(s.landing.x(), 0.7, 0.005);
}

// The stance-long zero-velocity filter (zupt_smoother.hpp) on a logged walk of `steps` steps of 0.7 m: the
// landings' x (the strapdown's own, linear in time, and the filter's) and the bias the filter ends with.
struct Walked {
  std::vector<double> linear_x, filtered_x;
  Eigen::Vector3d gyro_bias;
};
Walked walk_through_filter(const Eigen::Vector3d& gyro_bias, int steps, const ZuptSmootherParams& params) {
  Foot r;
  r.gyro_bias = gyro_bias;
  r.smooth_pitch = true;
  std::vector<Foot::Logged> log;
  r.log = &log;
  r.stand(1.0, Eigen::Vector3d::Zero());
  for (int k = 0; k < steps; ++k) {
    r.swing(0.7, 0.6, Eigen::Vector3d::Zero());
    r.stand(0.5, Eigen::Vector3d::Zero());
  }
  ZuptSmoother zs(params, log.size());
  zs.begin(log[0].q_nominal, log[0].f_S, log[0].omega_S, kG);
  FootInsParams still;
  for (std::size_t i = 1; i < log.size(); ++i) {
    zs.step(log[i].t - log[i - 1].t, log[i].f_S, log[i].omega_S, log[i].standing,
            still_sample(still, kG, log[i].f_S, log[i].omega_S));
  }
  zs.smooth();
  Walked out;
  for (std::size_t i = 1; i < log.size(); ++i) {
    if (log[i].standing && !log[i - 1].standing) {  // a landing
      out.linear_x.push_back(log[i].p.x());
      out.filtered_x.push_back(zs.position(i).x());
    }
  }
  out.gyro_bias = zs.gyro_bias(log.size() - 1);
  return out;
}

TEST(ZuptSmoother, AGyroscopeBiasIsFoundFromTheStancesAndEveryStrideLandsRight) {
  // 0.1 rad/s about y (the pitch drifts 3.4 degrees a swing): the linear correction leaves g b T^3 / 12 = 1.8 cm a
  // landing (foot_ins.hpp), growing from step to step; the filter learns the bias from the stances' velocity
  // (gravity leaking in through the tilt) and the smoother puts each landing within a few mm.
  ZuptSmootherParams p;
  p.gyro_bias_prior_rad_s = 0.1;
  const Walked w = walk_through_filter(Eigen::Vector3d(0.0, 0.1, 0.0), 4, p);
  ASSERT_EQ(w.linear_x.size(), 4u);
  ASSERT_EQ(w.filtered_x.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {  // each stride's length
    const double before_linear = k > 0 ? w.linear_x[k - 1] : 0.0, before = k > 0 ? w.filtered_x[k - 1] : 0.0;
    EXPECT_GT(std::abs(w.linear_x[k] - before_linear - 0.7), 0.012) << k;
    EXPECT_NEAR(w.filtered_x[k] - before, 0.7, 0.002) << k;
  }
  EXPECT_NEAR(w.gyro_bias.y(), 0.1, 0.005);
}

TEST(ZuptSmoother, TheCausalFilterFindsTheBiasToo) {
  ZuptSmootherParams p;
  p.gyro_bias_prior_rad_s = 0.1;
  p.smooth = false;
  const Walked w = walk_through_filter(Eigen::Vector3d(0.05, 0.1, 0.0), 3, p);
  EXPECT_NEAR(w.gyro_bias.x(), 0.05, 0.005);
  EXPECT_NEAR(w.gyro_bias.y(), 0.1, 0.005);
}

TEST(ZuptSmoother, IdealSensorsLandWhereTheStepsEnd) {
  const Walked w = walk_through_filter(Eigen::Vector3d::Zero(), 3, ZuptSmootherParams{});
  ASSERT_EQ(w.filtered_x.size(), 3u);
  // Within the 100 Hz integration's own error (~1 mm a step).
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(w.filtered_x[k], 0.7 * static_cast<double>(k + 1), 0.004) << k;
  EXPECT_LT(w.gyro_bias.norm(), 0.002);
}

}  // namespace
}  // namespace mmocap::displacement
