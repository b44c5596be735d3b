// The foot sensor's zero-velocity strapdown (displacement/foot_ins.hpp) on a synthetic step: stand, one swing
// of a known path, stand again.

#include "mmocap/core/physics.hpp"
#include "mmocap/displacement/foot_ins.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mmocap::displacement {
namespace {

constexpr double kG = mmocap::kGravity_mps2;

// A minimum-jerk step of length L (x) and height 0 at both ends, over T seconds; its acceleration at t.
Eigen::Vector3d step_acc(double t, double L, double T) {
  const double s = t / T;
  const double sdd = (60 * s - 180 * s * s + 120 * s * s * s) / (T * T);
  const double lift = 0.08;  // the foot rises 8 cm in the middle: z = lift * 64 s^3 (1 - s)^3
  const double u = 1 - s;
  const double zdd = lift * 64 * (6 * s * u * u * u - 18 * s * s * u * u + 6 * s * s * s * u) / (T * T);
  return {L * sdd, 0.0, zdd};
}

// The foot pitches forward and back once in the swing, theta = A sin(2 pi t / T) about y; its sensor reads
// f_S = R^T (a + g e_z) + bias and omega_S = (0, theta', 0). A bias along y stays along W's y whatever the pitch.
struct Foot {
  FootIns ins;
  double t = 0.0;
  // The filter's orientation: right while standing unless set, and kept in the swing, where it is wrong.
  Eigen::Quaterniond q_filter_stand = Eigen::Quaterniond::Identity();
  void stand(double seconds, const Eigen::Vector3d& bias) {
    for (double end = t + seconds; t < end - 1e-9; t += 0.01) {
      ins.update(t, q_filter_stand, Eigen::Vector3d(0, 0, kG) + bias, Eigen::Vector3d::Zero());
    }
  }
  // spin_rad_s adds a steady turn (a foot that never comes to rest).
  void swing(double L, double T, const Eigen::Vector3d& bias, double spin_rad_s = 0.0) {
    const double t0 = t, A = 0.5, w = 2 * std::numbers::pi / T;
    for (double end = t + T; t < end - 1e-9; t += 0.01) {
      const double u = t - t0;
      const Eigen::Quaterniond q(Eigen::AngleAxisd(A * std::sin(w * u) + spin_rad_s * u, Eigen::Vector3d::UnitY()));
      const Eigen::Vector3d f_S = q.conjugate() * (step_acc(u, L, T) + Eigen::Vector3d(0, 0, kG)) + bias;
      // The filter's orientation in the swing is deliberately wrong: the strapdown must not use it there.
      ins.update(t, q_filter_stand, f_S, Eigen::Vector3d(0, A * w * std::cos(w * u) + spin_rad_s, 0));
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

}  // namespace
}  // namespace mmocap::displacement
