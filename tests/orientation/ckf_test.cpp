// The complementary Kalman filter against analytic truth (tests/orientation/scenario.hpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "mmocap/core/error.hpp"
#include "mmocap/orientation/ckf.hpp"
#include "mmocap/orientation/estimate.hpp"
#include "orientation/scenario.hpp"

namespace mmocap {
namespace {

using test::kDeg;
using test::Scenario;

const Eigen::Quaterniond kTilted =
    (rotation::exp_map(Eigen::Vector3d(0, 0, 40 * kDeg)) * rotation::exp_map(Eigen::Vector3d(25 * kDeg, -15 * kDeg, 0)))
        .normalized();

// Runs the filter over [0, duration] at `rate` Hz, returns the final estimate (NWU).
Eigen::Quaterniond run(CkfFilter& f, const Scenario& sc, double duration, double rate) {
  const auto n = static_cast<int>(duration * rate);
  for (int i = 0; i <= n; ++i) f.update(sc.sample(i / rate), i == 0 ? 0.0 : 1.0 / rate);
  return f.q_ES();
}

TEST(Ckf, StillSensorStartsAtTheRightTiltAndHeading) {
  Scenario sc;
  sc.q0_NS = kTilted;
  CkfFilter f;
  const Eigen::Quaterniond q = run(f, sc, 5.0, 100.0);
  EXPECT_LT(test::angle_between(q, kTilted), 0.01 * kDeg);
}

TEST(Ckf, StillSensorConvergesToTheRightTiltFromAWrongStart) {
  Scenario sc;
  sc.q0_NS = kTilted;
  CkfFilter f(CkfParams{}, EarthFrame::nwu, false);
  const Eigen::Quaterniond wrong = rotation::exp_map(Eigen::Vector3d(0.3, -0.2, 0)) * kTilted;  // ~21 deg off
  f.set_state(wrong, Eigen::Vector3d::Zero(), 0.1 * Eigen::Matrix3d::Identity(), 0.01);
  ASSERT_GT(test::tilt_error(f.q_ES(), kTilted), 15 * kDeg);
  const Eigen::Quaterniond q = run(f, sc, 30.0, 200.0);
  EXPECT_LT(test::tilt_error(q, kTilted), 0.2 * kDeg);
}

TEST(Ckf, IntegratesAKnownRotationExactly) {
  // Gyroscope only (both corrections switched off by huge noise): a constant rate about a tilted axis.
  Scenario sc;
  sc.q0_NS = kTilted;
  sc.omega_S = Eigen::Vector3d(0.8, -0.5, 1.1);
  CkfParams p;
  p.acc_noise = 1e9;
  p.mag_noise = 1e9;
  p.init_still_time = 0.0;
  CkfFilter f(p);
  const double rate = 500.0;
  for (int i = 0; i <= 5000; ++i) {
    f.update(sc.sample(i / rate), i == 0 ? 0.0 : 1.0 / rate);
    if (i % 500 == 0) {
      ASSERT_LT(test::angle_between(f.q_ES(), sc.q_NS(i / rate)), 1e-6) << "sample " << i;
    }
  }
}

TEST(Ckf, EstimatesTheBiasOfAStillGyroscope) {
  Scenario sc;
  sc.q0_NS = kTilted;
  sc.bias_S = Eigen::Vector3d(0.01, -0.015, 0.008);  // about 0.6, -0.9, 0.5 deg/s
  CkfFilter f;
  run(f, sc, 20.0, 100.0);
  EXPECT_LT((f.state().b_S - sc.bias_S).norm(), 2e-4);
  EXPECT_LT(test::angle_between(f.q_ES(), kTilted), 0.5 * kDeg);
}

TEST(Ckf, CovarianceStaysExactlySymmetric) {
  // P -= K H P rounds asymmetrically; accumulated over hours (2.4 million samples) the asymmetry made a still
  // pelvis's filter diverge 6.6 h into a standing recording. The filter keeps P symmetric to the bit.
  Scenario sc;
  sc.q0_NS = kTilted;
  sc.omega_S = Eigen::Vector3d(0.3, -0.2, 0.4);
  sc.bias_S = Eigen::Vector3d(0.01, -0.015, 0.008);
  CkfFilter f;
  for (int i = 0; i <= 2000; ++i) {
    f.update(sc.sample(i / 100.0), i == 0 ? 0.0 : 0.01);
    const Eigen::Matrix<double, 6, 6>& P = f.state().P;
    ASSERT_EQ(P, P.transpose()) << "sample " << i;
  }
}

TEST(Ckf, EstimatesTheBiasInMotion) {
  // Turning all the time (no rest): the horizontal bias is observable through the inclination, the rest
  // through the heading.
  Scenario sc;
  sc.q0_NS = kTilted;
  sc.omega_S = Eigen::Vector3d(0.3, 0.2, -0.4);
  sc.bias_S = Eigen::Vector3d(0.01, -0.015, 0.008);
  CkfFilter f;
  run(f, sc, 120.0, 100.0);
  EXPECT_LT((f.state().b_S - sc.bias_S).norm(), 3e-3);  // from 0.02 at the start
  EXPECT_FALSE(f.state().rest);
}

TEST(Ckf, SkipsNaNSamplesAndCarriesTheirTime) {
  Scenario sc;
  sc.q0_NS = kTilted;
  sc.omega_S = Eigen::Vector3d(0.2, 0.6, -0.3);
  CkfFilter f;
  const double rate = 100.0;
  for (int i = 0; i <= 2000; ++i) {
    ImuSample s = sc.sample(i / rate);
    if (i % 7 == 3 || (i > 1000 && i < 1015)) s.gyr_S.setConstant(kNaN);  // dropped packets, a 0.14 s gap
    if (i % 11 == 5) s.acc_S.x() = kNaN;
    if (i % 13 == 6) s.mag_S.setConstant(kNaN);
    f.update(s, i == 0 ? 0.0 : 1.0 / rate);
    ASSERT_TRUE(f.q_ES().coeffs().allFinite()) << "sample " << i;
    ASSERT_TRUE(f.state().P.allFinite()) << "sample " << i;
  }
  EXPECT_LT(test::angle_between(f.q_ES(), sc.q_NS(20.0)), 0.1 * kDeg);
  EXPECT_LT(f.state().b_S.norm(), 1e-3);
}

TEST(Ckf, ARestartMidSwingIsNotPulledOntoThatSamplesTilt) {
  // After a gap the pipeline restarts a filter from the neighbours' orientation (pipeline/gap_bridge.hpp); the
  // segment is often moving then. A first sample with 25 m/s^2 of horizontal push must not become the tilt
  // reference: before, it seeded the 3 s low-pass of the specific force and pulled the attitude 20-50 degrees
  // off a swinging shank (docs/RELIABILITY.md, "Bridging a gap").
  Scenario sc;
  sc.q0_NS = kTilted;
  CkfFilter f;
  const double rate = 100.0;
  for (int i = 0; i <= 500; ++i) f.update(sc.sample(i / rate), i == 0 ? 0.0 : 1.0 / rate);
  f.restart_attitude(kTilted, 0.2);
  ImuSample push = sc.sample(5.01);
  push.acc_S = kTilted.conjugate() * Eigen::Vector3d(25.0, 0.0, test::kG);
  f.update(push, 1.0 / rate);
  double worst = 0.0;
  for (int i = 2; i <= 300; ++i) {
    f.update(sc.sample(5.0 + i / rate), 1.0 / rate);
    worst = std::max(worst, test::tilt_error(f.q_ES(), kTilted));
  }
  EXPECT_LT(worst, 1.0 * kDeg);
}

TEST(Ckf, AfterAGapTheFirstMeasuredSpecificForceStartsTheTiltReference) {
  // The attitude held through a gap is not known to be right (the sensor turned unseen), so the tilt reference
  // restarts at the first sample after it that measures the specific force, also when the gap's first sample
  // has none: seeding gravity as the held attitude sees it would leave the 3 s low-pass at the held, wrong tilt.
  Scenario sc;
  sc.q0_NS = kTilted;
  CkfFilter f;
  const double rate = 100.0;
  for (int i = 0; i <= 300; ++i) f.update(sc.sample(i / rate), i == 0 ? 0.0 : 1.0 / rate);
  const double gap = 2.0 * f.params().max_step;
  ImuSample blind = sc.sample(3.0 + gap);
  blind.acc_S.setZero();  // no specific force measured (an all-zero accelerometer)
  f.update(blind, gap);
  // Turned 20 degrees about N's x during the gap: what the next sample measures.
  const Eigen::Quaterniond q_turned = rotation::exp_map(Eigen::Vector3d(20 * kDeg, 0, 0)) * kTilted;
  ImuSample next = sc.sample(3.0 + gap + 1.0 / rate);
  next.acc_S = q_turned.conjugate() * Eigen::Vector3d(0.0, 0.0, test::kG);
  const Eigen::Vector3d f_N = f.state().q_NS * next.acc_S;  // before the update: where the filter will see it
  f.update(next, 1.0 / rate);
  const Eigen::Vector3d& lp = f.state().f_lp_N;
  // Within the correction this one sample makes (about k_acc of the 20 degrees), not at the held vertical.
  EXPECT_LT(std::acos(std::clamp(lp.normalized().dot(f_N.normalized()), -1.0, 1.0)), 2.0 * kDeg);
}

TEST(Ckf, SetStateStartsTheTiltReferenceAtGravity) {
  // As restart_attitude: the state set is trusted, so the first sample after it does not become the reference.
  CkfFilter f;
  f.set_state(kTilted, Eigen::Vector3d::Zero(), 0.01 * Eigen::Matrix3d::Identity(), 0.01);
  EXPECT_EQ(f.state().f_lp_N, Eigen::Vector3d(0.0, 0.0, f.params().gravity));
}

TEST(Ckf, HandlesIrregularTimeSteps) {
  Scenario sc;
  sc.q0_NS = kTilted;
  sc.omega_S = Eigen::Vector3d(-0.4, 0.3, 0.9);
  CkfFilter f;
  std::mt19937 rng(4);  // fixed seed
  std::uniform_real_distribution<double> step(0.001, 0.03);
  double t = 0;
  f.update(sc.sample(0), 0.0);
  double worst = 0;
  while (t < 30) {
    const double dt = step(rng);
    t += dt;
    f.update(sc.sample(t), dt);
    worst = std::max(worst, test::angle_between(f.q_ES(), sc.q_NS(t)));
  }
  EXPECT_LT(worst, 0.1 * kDeg);
}

TEST(Ckf, RejectsADisturbedFieldWhileStill) {
  // The field turns 45 degrees and grows by half for 20 s: a still sensor's heading must not follow it.
  Scenario sc;
  sc.q0_NS = kTilted;
  CkfFilter f;
  const double rate = 100.0;
  const Eigen::Quaterniond turn = rotation::exp_map(Eigen::Vector3d(0, 0, 45 * kDeg));
  double worst = 0;
  for (int i = 0; i <= 4000; ++i) {
    const double t = i / rate;
    ImuSample s = sc.sample(t);
    if (t > 10 && t < 30) s.mag_S = kTilted.conjugate() * (1.5 * (turn * test::field_N()));
    f.update(s, i == 0 ? 0.0 : 1.0 / rate);
    worst = std::max(worst, test::angle_between(f.q_ES(), kTilted));
  }
  EXPECT_LT(worst, 0.5 * kDeg);
}

TEST(Ckf, TheDipFollowsTheFieldThroughSlowTurnsAndJumps) {
  // The dip is carried from sample to sample by the small angle between the fields in N (update_heading), with
  // atan2 where that angle is not small: over a minute of a slowly steepening field (6000 small steps) it must
  // not drift from the field's dip, and after a jump it must be the new field's.
  Scenario sc;
  sc.q0_NS = kTilted;
  sc.omega_S = Eigen::Vector3d(0.4, -0.3, 0.5);
  CkfFilter f;
  const double rate = 100.0;
  const auto field = [](double dip) -> Eigen::Vector3d {
    return 50.0 * Eigen::Vector3d(std::cos(dip), 0.0, -std::sin(dip));
  };
  for (int i = 0; i <= 9000; ++i) {
    const double t = i / rate;
    // 60 degrees for 10 s, steepening to 75 by t = 70 s, then 30 degrees (a jump).
    const double dip = t < 10 ? 60 * kDeg : t < 70 ? (60 + 15 * (t - 10) / 60) * kDeg : 30 * kDeg;
    ImuSample s = sc.sample(t);
    s.mag_S = sc.q_NS(t).conjugate() * field(dip);
    f.update(s, i == 0 ? 0.0 : 1.0 / rate);
    if (i > 100 && i % 100 == 0) {
      // The filter's own tilt error (a few 0.01 degrees here) is all that separates its dip from the field's.
      ASSERT_NEAR(f.state().mag_last_dip, dip, 0.2 * kDeg) << "t = " << t;
    }
  }
}

TEST(Ckf, ShakingDoesNotTiltIt) {
  // Hops: 1.5 g of horizontal and vertical acceleration at 2 Hz while the sensor keeps its orientation. A
  // filter that trusted each accelerometer sample would tilt by tens of degrees.
  Scenario sc;
  sc.q0_NS = kTilted;
  CkfFilter f;
  const double rate = 200.0;
  double worst = 0;
  for (int i = 0; i <= 6000; ++i) {
    const double t = i / rate;
    ImuSample s = sc.sample(t);
    const double phase = 2 * 3.14159265358979 * 2.0 * t;
    const Eigen::Vector3d a_N(10.0 * std::sin(phase), 5.0 * std::cos(phase), 15.0 * std::sin(2 * phase));
    if (t > 2) s.acc_S = kTilted.conjugate() * (a_N + Eigen::Vector3d(0, 0, test::kG));
    f.update(s, i == 0 ? 0.0 : 1.0 / rate);
    worst = std::max(worst, test::tilt_error(f.q_ES(), kTilted));
  }
  EXPECT_LT(worst, 1.5 * kDeg);  // 1.2 measured; trusting each sample: up to 48 degrees
}

TEST(Ckf, EarthFramesAgree) {
  Scenario sc;
  sc.q0_NS = kTilted;
  sc.omega_S = Eigen::Vector3d(0.5, -0.2, 0.3);
  std::vector<double> t;
  std::vector<ImuSample> samples;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(i / 100.0);
    samples.push_back(sc.sample(t.back()));
  }
  OrientationConfig c;
  const auto nwu = estimate_orientation(t, samples, c);
  c.earth = EarthFrame::enu;
  const auto enu = estimate_orientation(t, samples, c);
  c.earth = EarthFrame::ned;
  const auto ned = estimate_orientation(t, samples, c);
  for (std::size_t i = 0; i < t.size(); i += 100) {
    // Gravity and north seen from the sensor are the same in every frame.
    const Eigen::Vector3d up_S = nwu[i].conjugate() * Eigen::Vector3d::UnitZ();
    EXPECT_LT((enu[i].conjugate() * Eigen::Vector3d::UnitZ() - up_S).norm(), 1e-9);
    EXPECT_LT((ned[i].conjugate() * -Eigen::Vector3d::UnitZ() - up_S).norm(), 1e-9);
    const Eigen::Vector3d north_S = nwu[i].conjugate() * Eigen::Vector3d::UnitX();
    EXPECT_LT((enu[i].conjugate() * Eigen::Vector3d::UnitY() - north_S).norm(), 1e-9);
    EXPECT_LT((ned[i].conjugate() * Eigen::Vector3d::UnitX() - north_S).norm(), 1e-9);
    EXPECT_LT(test::angle_between(nwu[i], sc.q_NS(t[i])), 0.05 * kDeg);
  }
}

TEST(Ckf, SensorFacingEastInEnu) {
  // Level sensor, x to the east: in ENU its orientation is the identity.
  Scenario sc;
  sc.q0_NS = rotation::exp_map(Eigen::Vector3d(0, 0, -90 * kDeg));  // x_S -> -y_NWU = east
  CkfFilter f(CkfParams{}, EarthFrame::enu);
  const Eigen::Quaterniond q = run(f, sc, 1.0, 100.0);
  EXPECT_LT(test::angle_between(q, Eigen::Quaterniond::Identity()), 0.01 * kDeg);
}

TEST(Ckf, WithoutMagnetometerStartsLevelWithoutHeading) {
  Scenario sc;
  sc.q0_NS = kTilted;
  CkfFilter f(CkfParams{}, EarthFrame::nwu, false);
  const Eigen::Quaterniond q = run(f, sc, 2.0, 100.0);
  EXPECT_LT(test::tilt_error(q, kTilted), 0.01 * kDeg);
}

TEST(Ckf, OfflineAgreesWithTruth) {
  Scenario sc;
  sc.q0_NS = kTilted;
  sc.omega_S = Eigen::Vector3d(0.5, -0.2, 0.3);
  sc.bias_S = Eigen::Vector3d(0.005, 0.0, -0.005);
  std::vector<double> t;
  std::vector<ImuSample> samples;
  for (int i = 0; i <= 3000; ++i) {
    t.push_back(i / 100.0);
    samples.push_back(sc.sample(t.back()));
  }
  OrientationConfig c;
  c.offline = true;
  const auto q = estimate_orientation(t, samples, c);
  double worst = 0;
  for (std::size_t i = 0; i < t.size(); ++i) worst = std::max(worst, test::angle_between(q[i], sc.q_NS(t[i])));
  EXPECT_LT(worst, 1.0 * kDeg);
}

TEST(Ckf, UnknownParameterNamesTheChoices) {
  OrientationConfig c;
  try {
    set_parameter(c, "tau_ac", 1.0, "--param");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown ckf parameter 'tau_ac': expected one of gyr_noise"),
              std::string::npos)
        << e.what();
  }
  set_parameter(c, "tau_acc", 1.5, "--param");
  EXPECT_EQ(c.ckf.tau_acc, 1.5);
}

}  // namespace
}  // namespace mmocap
