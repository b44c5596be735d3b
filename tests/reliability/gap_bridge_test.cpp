// A gap in one sensor bridged from its neighbours (pipeline/gap_bridge.hpp, issue 14 item 3): the missing
// segment follows its parent by the relative rotation the two had, the pelvis follows its thighs, a segment back
// from a gap is realigned on its neighbours, and the estimator says per gap how it was bridged.

#include "mmocap/pipeline/gap_bridge.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace mmocap {
namespace {

Eigen::Quaterniond rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

kinematics::Orientations pose(double t) {
  kinematics::Orientations q;
  for (Segment seg : kSegments) q[index(seg)] = rot(0.1 * static_cast<double>(index(seg)) + t, {0.2, 1.0, 0.3});
  return q;
}

std::array<bool, kSegmentCount> all_measured() {
  std::array<bool, kSegmentCount> all{};
  all.fill(true);
  return all;
}

// The one gap clock (pipeline/gap_tracker.hpp): a sensor is in a gap once its last valid sample is more than
// hold_s old, and a gap longer than the filter's max_step ends exactly once, at the first valid sample after it; a
// sensor that never gave a sample is in a gap but never "back from" one.
TEST(GapTracker, RestartsAfterTheFiltersOwnMaxStep) {
  CkfParams ckf;
  ckf.max_step = 0.05;  // the filter integrates through 0.05 s at most: a 0.14 s gap now ends as a restart
  pipeline::GapTracker gaps(ckf);
  EXPECT_EQ(gaps.restart_s(), 0.05);
  std::size_t ended = 0;
  for (int k = 0; k <= 200; ++k) {
    std::array<bool, kSegmentCount> m = all_measured();
    m[1] = !(k >= 100 && k < 115);
    gaps.update(0.01 * k, m);
    ended += gaps.gap_ended()[1] ? 1 : 0;
    if (k == 115) {
      EXPECT_TRUE(gaps.gap_ended()[1]);
    }
  }
  EXPECT_EQ(ended, 1u);
  EXPECT_EQ(pipeline::GapTracker().restart_s(), CkfParams{}.max_step);
}

TEST(GapTracker, HoldsThenGapsAndEndsAGapOnce) {
  pipeline::GapTracker gaps;  // hold 0.1 s, restart after CkfParams{}.max_step = 0.2 s
  std::size_t ended_short = 0, ended_long = 0, ended_late = 0;
  for (int k = 0; k <= 300; ++k) {
    const double t = 0.01 * k;
    std::array<bool, kSegmentCount> m = all_measured();
    m[0] = !(k >= 100 && k < 150);  // 1.00-1.49 s lost: a 0.51 s gap
    m[1] = !(k >= 100 && k < 115);  // 1.00-1.14 s lost: beyond the hold, short of a restart
    m[2] = k >= 200;                // no sample before 2.00 s
    gaps.update(t, m);
    EXPECT_EQ(gaps.time_s(), t);
    if (k == 105) {
      EXPECT_FALSE(gaps.in_gap()[0]) << "0.06 s after its last sample: held";
    }
    if (k == 120) {
      EXPECT_TRUE(gaps.in_gap()[0]);
    }
    if (k == 150) {
      EXPECT_FALSE(gaps.in_gap()[0]) << "its sample is back";
    }
    if (k == 112) {
      EXPECT_TRUE(gaps.in_gap()[1]);
    }
    if (k == 20) {
      EXPECT_TRUE(gaps.in_gap()[2]) << "never measured: a gap from the first frame's hold on";
    }
    if (k == 5) {
      EXPECT_FALSE(gaps.in_gap()[2]);
    }
    if (gaps.gap_ended()[0]) {
      ++ended_long;
      EXPECT_EQ(k, 150);
    }
    ended_short += gaps.gap_ended()[1] ? 1 : 0;
    ended_late += gaps.gap_ended()[2] ? 1 : 0;
    for (std::size_t s = 3; s < kSegmentCount; ++s) {
      EXPECT_FALSE(gaps.in_gap()[s]);
      EXPECT_FALSE(gaps.gap_ended()[s]);
    }
  }
  EXPECT_EQ(ended_long, 1u);
  EXPECT_EQ(ended_short, 0u) << "0.15 s: the filter integrated through it";
  EXPECT_EQ(ended_late, 0u) << "a late start is not the end of a gap";
}

// The bridge with its gap tracker, as the streaming estimator runs them.
struct Bridged {
  pipeline::GapTracker gaps;
  pipeline::GapBridge bridge;
  explicit Bridged(const pipeline::GapBridgeParams& params = {}) : bridge(params) {}
  void update(double time_s, const std::array<bool, kSegmentCount>& measured, kinematics::Orientations& q) {
    gaps.update(time_s, measured);
    bridge.update(gaps, q);
  }
  const std::array<bool, kSegmentCount>& realigned() const { return bridge.realigned(); }
};

// One frame with every sensor measured at t = 0: the bridge learns the relative rotations of `q`.
void learn(Bridged& bridge, kinematics::Orientations q) { bridge.update(0.0, all_measured(), q); }

TEST(GapBridge, AMissingFootFollowsItsShankByTheLastRelativeRotation) {
  Bridged bridge;
  std::array<bool, kSegmentCount> all{};
  all.fill(true);
  kinematics::Orientations q = pose(0.0);
  const Eigen::Quaterniond rel = q[index(Segment::shank_r)].conjugate() * q[index(Segment::foot_r)];
  bridge.update(0.0, all, q);
  // The foot is lost; the shank turns on by half a radian about another axis.
  auto measured = all;
  measured[index(Segment::foot_r)] = false;
  kinematics::Orientations later = pose(0.0);
  later[index(Segment::shank_r)] = rot(0.5, {1.0, 0.0, 0.2}) * later[index(Segment::shank_r)];
  const Eigen::Quaterniond held = later[index(Segment::foot_r)];
  bridge.update(0.01, measured, later);
  const Eigen::Quaterniond expected = later[index(Segment::shank_r)] * rel;
  EXPECT_LT(later[index(Segment::foot_r)].angularDistance(expected), 1e-12);
  EXPECT_GT(held.angularDistance(expected), 0.4) << "the held attitude would be half a radian off";
  // Measured segments are left as they are.
  EXPECT_LT(later[index(Segment::foot_l)].angularDistance(pose(0.0)[index(Segment::foot_l)]), 1e-12);
}

TEST(GapBridge, AShankAndItsFootMissingFollowTheThigh) {
  Bridged bridge;
  std::array<bool, kSegmentCount> measured = all_measured();
  const kinematics::Orientations first = pose(0.0);
  learn(bridge, first);
  measured[index(Segment::shank_l)] = measured[index(Segment::foot_l)] = false;
  kinematics::Orientations later = pose(0.0);
  const Eigen::Quaterniond turn = rot(0.7, {0.0, 1.0, 0.0});
  later[index(Segment::thigh_l)] = turn * later[index(Segment::thigh_l)];
  bridge.update(0.01, measured, later);
  // The whole lower leg turns with the thigh.
  EXPECT_LT(later[index(Segment::shank_l)].angularDistance(turn * first[index(Segment::shank_l)]), 1e-12);
  EXPECT_LT(later[index(Segment::foot_l)].angularDistance(turn * first[index(Segment::foot_l)]), 1e-12);
}

TEST(GapBridge, AMissingPelvisFollowsItsThighs) {
  Bridged bridge;
  std::array<bool, kSegmentCount> measured = all_measured();
  const kinematics::Orientations first = pose(0.0);
  learn(bridge, first);
  measured[index(Segment::pelvis)] = false;
  // Both thighs turned by the same yaw (the body turned): the pelvis turns with them.
  const Eigen::Quaterniond yaw = rot(1.0, Eigen::Vector3d::UnitZ());
  kinematics::Orientations later = first;
  for (Segment seg : kSegments) later[index(seg)] = yaw * first[index(seg)];
  later[index(Segment::pelvis)] = first[index(Segment::pelvis)];  // what the filter held
  bridge.update(0.01, measured, later);
  EXPECT_LT(later[index(Segment::pelvis)].angularDistance(yaw * first[index(Segment::pelvis)]), 1e-9);
  // Only one thigh measured: that one alone.
  measured[index(Segment::thigh_r)] = false;
  kinematics::Orientations one = first;
  one[index(Segment::thigh_l)] = yaw * first[index(Segment::thigh_l)];
  bridge.update(0.02, measured, one);
  EXPECT_LT(one[index(Segment::pelvis)].angularDistance(yaw * first[index(Segment::pelvis)]), 1e-9);
}

TEST(GapBridge, ASegmentBackFromAGapIsRealignedOnItsNeighbours) {
  pipeline::GapBridgeParams params;
  params.realign_window_s = 0.05;
  Bridged bridge(params);
  std::array<bool, kSegmentCount> measured{};
  measured.fill(true);
  const kinematics::Orientations truth = pose(0.0);
  kinematics::Orientations q = truth;
  bridge.update(0.0, measured, q);
  measured[index(Segment::shank_r)] = false;
  q = truth;
  bridge.update(0.01, measured, q);
  bridge.update(0.5, measured, q);  // half a second without the shank
  measured[index(Segment::shank_r)] = true;
  // Back from the gap, its filter is off by a constant turn in W (what it restarted from).
  const Eigen::Quaterniond error = rot(0.3, {0.3, 1.0, 0.0});
  bool realigned = false;
  double t = 0.51;
  for (int i = 0; i < 10 && !realigned; ++i, t += 0.01) {
    q = truth;
    q[index(Segment::shank_r)] = error * truth[index(Segment::shank_r)];
    bridge.update(t, measured, q);
    realigned = bridge.realigned()[index(Segment::shank_r)];
  }
  ASSERT_TRUE(realigned);
  EXPECT_LT(q[index(Segment::shank_r)].angularDistance(truth[index(Segment::shank_r)]), 1e-9);
  EXPECT_FALSE(bridge.realigned()[index(Segment::thigh_r)]);
}

TEST(GapBridge, EachGapIsNamedWithWhereHowLongAndHowItIsBridged) {
  Recording rec;
  rec.source = "walk.csv";
  for (int i = 0; i < 500; ++i) rec.time_s.push_back(0.01 * i);
  for (Segment seg : kSegments) {
    SensorSeries s;
    s.name = std::string(name(seg));
    ImuSample x;
    x.acc_S = {0, 0, 9.81};
    x.gyr_S.setZero();
    s.samples.assign(rec.size(), x);
    rec.sensors.push_back(s);
  }
  auto& foot = rec.find("foot_r")->samples;
  for (int i = 100; i < 300; ++i) foot[i] = ImuSample{};
  auto& pelvis = rec.find("pelvis")->samples;
  for (int i = 450; i < 500; ++i) pelvis[i] = ImuSample{};
  auto& shank = rec.find("shank_l")->samples;
  shank[200] = ImuSample{};  // one dropped sample is no gap
  const auto notes = pipeline::gap_bridge_notes(rec);
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_THAT(notes[0], ::testing::HasSubstr("pelvis: the 0.50 s without data from t = 4.49 s (to the end) is bridged: "
                                             "orientation from the thighs"));
  EXPECT_THAT(notes[1], ::testing::HasSubstr("foot_r: the 2.00 s without data from t = 0.99 s is bridged: orientation "
                                             "from shank_r (the last shank_r -> foot_r rotation), position from the chain"));
}

}  // namespace
}  // namespace mmocap
