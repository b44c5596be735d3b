// The foot sensor's zero-velocity strapdown (displacement/foot_ins.hpp) on a synthetic step: stand, one swing
// of a known path, stand again.

#include "mmocap/displacement/foot_ins.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mmocap::displacement {
namespace {

constexpr double kG = 9.81;

// A minimum-jerk step of length L (x) and height 0 at both ends, over T seconds; its acceleration at t.
Eigen::Vector3d step_acc(double t, double L, double T) {
  const double s = t / T;
  const double sdd = (60 * s - 180 * s * s + 120 * s * s * s) / (T * T);
  const double lift = 0.08;  // the foot rises 8 cm in the middle: z = lift * 64 s^3 (1 - s)^3
  const double u = 1 - s;
  const double zdd = lift * 64 * (6 * s * u * u * u - 18 * s * s * u * u + 6 * s * s * s * u) / (T * T);
  return {L * sdd, 0.0, zdd};
}

struct Foot {
  FootIns ins;
  double t = 0.0;
  void stand(double seconds, const Eigen::Vector3d& bias) {
    for (double end = t + seconds; t < end - 1e-9; t += 0.01) {
      ins.update(t, Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, kG) + bias, Eigen::Vector3d::Zero());
    }
  }
  void swing(double L, double T, const Eigen::Vector3d& bias) {
    const double t0 = t;
    for (double end = t + T; t < end - 1e-9; t += 0.01) {
      const Eigen::Vector3d f = step_acc(t - t0, L, T) + Eigen::Vector3d(0, 0, kG) + bias;
      ins.update(t, Eigen::Quaterniond::Identity(), f, Eigen::Vector3d(0, 3.0, 0));  // turning: not standing
    }
  }
};

TEST(FootIns, LandsWhereTheStepEndsDespiteABias) {
  // 0.2 m/s^2 of accelerometer bias along x: integrated plainly it puts the landing b T^2 / 2 = 3.6 cm off.
  const Eigen::Vector3d bias(0.2, 0.0, 0.0);
  Foot r;
  r.stand(1.0, bias);
  EXPECT_TRUE(r.ins.standing());
  r.swing(0.7, 0.6, bias);
  EXPECT_FALSE(r.ins.standing());
  r.stand(0.5, bias);
  ASSERT_TRUE(r.ins.standing());
  EXPECT_NEAR(r.ins.position().x(), 0.7, 0.005);
  EXPECT_NEAR(r.ins.position().z(), 0.0, 0.005);
  const Eigen::Vector3d landed = r.ins.position();
  r.stand(1.0, bias);
  EXPECT_EQ(r.ins.position(), landed);  // standing: it does not move
  EXPECT_EQ(r.ins.epoch(), 0u);
}

TEST(FootIns, ASwingTooLongToTrustRestartsFromTheLastStance) {
  Foot r;
  r.stand(1.0, Eigen::Vector3d::Zero());
  r.swing(0.7, 0.6, Eigen::Vector3d::Zero());
  r.stand(0.5, Eigen::Vector3d::Zero());
  const Eigen::Vector3d first = r.ins.position();
  r.swing(0.7, 2.5, Eigen::Vector3d(0.5, 0, 0));  // longer than max_swing_s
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
