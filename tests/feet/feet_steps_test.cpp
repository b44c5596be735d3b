// The steps of a foot's estimate (pipeline/feet_steps.hpp) on hand-made rows: clip_step, the part of a swing's
// velocity error at landing that its clipped samples lost.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mmocap/pipeline/feet_steps.hpp"

namespace mmocap {
namespace {

// The row accessor clip_step reads (feet_steps.hpp): times, samples, which were measured, the strapdown's
// orientation q_ES after each.
struct Rows {
  std::vector<double> time;
  std::vector<ImuSample> samples;
  std::vector<bool> has;
  std::vector<Eigen::Quaterniond> q;
  double t(std::size_t j) const { return time[j]; }
  const ImuSample& imu(std::size_t j) const { return samples[j]; }
  bool measured(std::size_t j) const { return has[j]; }
  const Eigen::Quaterniond& q_nom(std::size_t j) const { return q[j]; }
};

// Eight samples at 100 Hz of a swing, f_S (1, 2, 9.81) m/s^2, each turned by its own 10 deg more about X.
Rows swing() {
  Rows r;
  for (int j = 0; j < 8; ++j) {
    r.time.push_back(0.01 * j);
    ImuSample s;
    s.acc_S = Eigen::Vector3d(1.0, 2.0, 9.81);
    s.gyr_S = Eigen::Vector3d::Zero();
    r.samples.push_back(s);
    r.has.push_back(true);
    r.q.emplace_back(Eigen::AngleAxisd(0.1745 * j, Eigen::Vector3d::UnitX()));
  }
  return r;
}

// The velocity error whose lost impulse in S (what clip_step takes as lost) is lost_S at orientation q: the
// error holds -q lost_S.
Eigen::Vector3d error_losing(const Eigen::Quaterniond& q, const Eigen::Vector3d& lost_S) { return -(q * lost_S); }

TEST(ClipStep, NoClippedSampleNoStep) {
  const Rows r = swing();
  const auto step = pipeline::clip_step(r, 0, 7, Eigen::Vector3d(0.3, -0.2, 0.1), displacement::FootInsParams{});
  EXPECT_TRUE(step.v_E.isZero(0.0));
  EXPECT_EQ(step.t_s, 0.0);
}

TEST(ClipStep, OnlyTheClippedAxisMovesWithItsSignAtTheClippedSamplesTime) {
  Rows r = swing();
  const displacement::FootInsParams fp;  // clipped at 150 m/s^2, at most 300 m/s^2 hidden
  r.samples[3].acc_S = Eigen::Vector3d(1.0, 2.0, 160.0);  // +z at the range
  const Eigen::Quaterniond& q = r.q[3];
  // An error that would say the sample lost 0.3 / -0.2 / 0.5 m/s along x / y / z of S: x and y did not clip.
  const auto step = pipeline::clip_step(r, 0, 7, error_losing(q, {0.3, -0.2, 0.5}), fp);
  const Eigen::Vector3d lost_S = -(q.conjugate() * step.v_E);
  EXPECT_NEAR(lost_S.x(), 0.0, 1e-12);
  EXPECT_NEAR(lost_S.y(), 0.0, 1e-12);
  EXPECT_NEAR(lost_S.z(), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(step.t_s, r.t(3));
  // A reading clipped at +range cannot have lost a negative impulse: no step.
  const auto wrong_sign = pipeline::clip_step(r, 0, 7, error_losing(q, {0.0, 0.0, -0.5}), fp);
  EXPECT_TRUE(wrong_sign.v_E.isZero(0.0));
  // Clipped at -range, the negative impulse is taken.
  r.samples[3].acc_S.z() = -160.0;
  const auto down = pipeline::clip_step(r, 0, 7, error_losing(q, {0.0, 0.0, -0.5}), fp);
  EXPECT_NEAR((-(q.conjugate() * down.v_E)).z(), -0.5, 1e-12);
}

TEST(ClipStep, TheStepIsAtMostWhatTheClippedSamplesCouldHaveHidden) {
  Rows r = swing();
  const displacement::FootInsParams fp;
  r.samples[3].acc_S = Eigen::Vector3d(1.0, 2.0, 160.0);
  r.samples[5].acc_S = Eigen::Vector3d(0.0, 0.0, 155.0);
  r.has[4] = false;  // a dropped sample: the clipped sample after it covers the time since the last measured one
  // Each clipped sample's room on its clipped axis: (clip_peak_max_mps2 - |f_z|) over its time since the last one.
  const double room = (fp.clip_peak_max_mps2 - 160.0) * 0.01 + (fp.clip_peak_max_mps2 - 155.0) * 0.02;
  const Eigen::Quaterniond& q = r.q[5];  // the orientation of the last clipped sample turns the error
  const auto step = pipeline::clip_step(r, 0, 7, error_losing(q, {0.0, 0.0, 10.0}), fp);
  const Eigen::Vector3d lost_S = -(q.conjugate() * step.v_E);
  EXPECT_NEAR(lost_S.z(), room, 1e-12);
  EXPECT_NEAR(lost_S.head<2>().norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(step.t_s, r.t(5));
  // Under the bound the error's own part is taken whole.
  const auto under = pipeline::clip_step(r, 0, 7, error_losing(q, {0.0, 0.0, 0.5 * room}), fp);
  EXPECT_NEAR((-(q.conjugate() * under.v_E)).z(), 0.5 * room, 1e-12);
  // A sample before the swing (at or before last_stand) is not the swing's.
  const auto later = pipeline::clip_step(r, 5, 7, error_losing(q, {0.0, 0.0, 0.5}), fp);
  EXPECT_TRUE(later.v_E.isZero(0.0));
}

}  // namespace
}  // namespace mmocap
