// JointHeadingCheck starts from its own state, not from whatever its memory held: a check built over memory full
// of garbage decides exactly as one built over zeroed memory. (Its low-passes are Eigen vectors, which `{}` does
// not zero; valgrind found them read uninitialised, and the same simulated walk-backward trial ended 0.114 or
// 2.21 m off from run to run.)

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <new>
#include <numbers>
#include <random>

#include "mmocap/kinematics/joint_heading.hpp"
#include "mmocap/simulation/simulate.hpp"

namespace mmocap::kinematics {
namespace {

struct Decisions {
  std::array<double, kSegmentCount> correction_rad{};
  std::array<double, JointHeadingCheck::kJoints> delta_rad{}, evidence{};
  std::array<bool, JointHeadingCheck::kJoints> decided{};
};

// The check over a buffer whose every byte is `fill`, fed the first 6 s of a simulated walk with the legs'
// frames turned round (so that the joints have something to decide), from frame `start` on; the segments
// `missing` marks have no inertial sample at that first frame.
Decisions run_over(unsigned char fill, const sim::Simulation& s,
                   const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS, std::size_t start = 0,
                   const std::array<bool, kSegmentCount>& missing = {}) {
  alignas(JointHeadingCheck) unsigned char buffer[sizeof(JointHeadingCheck)];
  std::memset(buffer, fill, sizeof buffer);
  auto* check = new (buffer) JointHeadingCheck(s.measured_body, q_BS);
  const std::size_t n = std::min<std::size_t>(s.recording.size(), 600);
  const ImuSample none;  // NaN throughout: no sample
  for (std::size_t i = start; i < n; ++i) {
    std::array<Eigen::Quaterniond, kSegmentCount> q_WS;
    std::array<const ImuSample*, kSegmentCount> imu{};
    for (std::size_t k = 0; k < kSegmentCount; ++k) {
      q_WS[k] = s.truth.q_WB[k][i] * q_BS[k];
      imu[k] = i == start && missing[k] ? &none : &s.recording.sensors[k].samples[i];
    }
    check->update(i == start ? 0.0 : s.recording.time_s[i] - s.recording.time_s[i - 1], q_WS, imu);
  }
  Decisions d;
  d.correction_rad = check->correction_rad();
  for (std::size_t j = 0; j < JointHeadingCheck::kJoints; ++j) {
    d.delta_rad[j] = check->joint_delta_rad(j);
    d.evidence[j] = check->joint_evidence(j);
    d.decided[j] = check->decided(j);
  }
  check->~JointHeadingCheck();
  return d;
}

sim::Simulation walk_backward() {
  sim::SimulationConfig cfg;
  cfg.scenario = sim::Scenario::walk_backward;
  cfg.seed = 5;
  cfg.noise = sim::NoisePreset::mems;
  return sim::simulate(cfg);
}

TEST(JointHeadingCheck, StartsFromItsOwnStateWhateverItsMemoryHeld) {
  const sim::Simulation s = walk_backward();
  // The thighs' and shanks' frames turned by 180 degrees about their own z, as the body file could say.
  std::array<Eigen::Quaterniond, kSegmentCount> q_BS;
  const Eigen::Quaterniond q_turned(Eigen::AngleAxisd(-std::numbers::pi, Eigen::Vector3d::UnitZ()));
  for (Segment seg : kSegments) {
    q_BS[index(seg)] = *s.true_body.sensor(seg).q_BS;
    if (seg != Segment::pelvis && seg != Segment::foot_l && seg != Segment::foot_r) {
      q_BS[index(seg)] = q_turned * q_BS[index(seg)];
    }
  }
  const Decisions zeroed = run_over(0x00, s, q_BS);
  std::size_t decided = 0;
  for (bool b : zeroed.decided) decided += b ? 1 : 0;
  EXPECT_GE(decided, 4u) << "the walk gives the joints enough to decide";
  for (int fill : {0x7f, 0xff, 0x41}) {
    const Decisions garbage = run_over(static_cast<unsigned char>(fill), s, q_BS);
    for (std::size_t j = 0; j < JointHeadingCheck::kJoints; ++j) {
      EXPECT_EQ(garbage.decided[j], zeroed.decided[j]) << "joint " << j << " fill " << int(fill);
      EXPECT_EQ(garbage.delta_rad[j], zeroed.delta_rad[j]) << "joint " << j << " fill " << int(fill);
      EXPECT_EQ(garbage.evidence[j], zeroed.evidence[j]) << "joint " << j << " fill " << int(fill);
    }
    for (std::size_t k = 0; k < kSegmentCount; ++k) {
      EXPECT_EQ(garbage.correction_rad[k], zeroed.correction_rad[k]) << name(kSegments[k]) << " fill " << int(fill);
    }
  }
}

// A sensor without a sample at the first frame (dropped) starts its joints at its own first sample: no angular
// acceleration differenced against a rate it never had (its first rate over dt would be a spike of ~100 omega),
// and the joints' low-passes start at their first input. The left thigh and shank missing at frame 0: their knee
// decides from frame 1 on exactly as in a check that starts at frame 1 with every sensor.
TEST(JointHeadingCheck, ASensorMissingAtTheFirstFrameStartsAtItsOwnFirstSample) {
  const sim::Simulation s = walk_backward();
  std::array<Eigen::Quaterniond, kSegmentCount> q_BS;
  for (Segment seg : kSegments) q_BS[index(seg)] = *s.true_body.sensor(seg).q_BS;
  const std::size_t knee = 1;  // joints: left hip, knee, ankle, then right
  std::array<bool, kSegmentCount> leg_missing{};
  leg_missing[index(Segment::thigh_l)] = leg_missing[index(Segment::shank_l)] = true;
  const Decisions late = run_over(0x00, s, q_BS, 1);
  const Decisions missing = run_over(0x00, s, q_BS, 0, leg_missing);
  ASSERT_GT(late.evidence[knee], 0.0);
  EXPECT_EQ(missing.evidence[knee], late.evidence[knee]);
  EXPECT_EQ(missing.delta_rad[knee], late.delta_rad[knee]);
}

// With the body file's frames facing forward (the simulator's) there is nothing to correct, and every joint must
// say so. Before the angular acceleration was the central difference of the rates (and samples it does not
// resolve were left out) the right ankle read 180 degrees at coherence 1.0 in `skip` on every seed (the first lift
// of the right foot kicks the shank back: alpha x r from a backward difference half a sample late outweighed the
// ankle's own acceleration) and, with only the central difference, in `run` seed 1 (its push-off changes the
// shank's angular acceleration by 100 rad/s^2 within a sample). True orientations: the joints' physics alone.
TEST(JointHeadingCheck, CorrectlyMountedLegsKeepTheirHeadingsThroughSkipAndRun) {
  for (auto [scenario, seed] : {std::pair{sim::Scenario::skip, 1}, {sim::Scenario::skip, 2}, {sim::Scenario::skip, 3},
                                {sim::Scenario::skip, 4}, {sim::Scenario::skip, 5}, {sim::Scenario::run, 1}}) {
    sim::SimulationConfig cfg;
    cfg.scenario = scenario;
    cfg.seed = static_cast<std::uint64_t>(seed);
    cfg.noise = sim::NoisePreset::mems;
    const sim::Simulation s = sim::simulate(cfg);
    std::array<Eigen::Quaterniond, kSegmentCount> q_BS;
    for (Segment seg : kSegments) q_BS[index(seg)] = *s.measured_body.sensor(seg).q_BS;
    const Decisions d = run_over(0x00, s, q_BS);
    for (std::size_t j = 0; j < JointHeadingCheck::kJoints; ++j) {
      EXPECT_TRUE(d.decided[j]) << name(scenario) << " seed " << seed << " joint " << j;
    }
    for (std::size_t k = 0; k < kSegmentCount; ++k) {
      EXPECT_EQ(d.correction_rad[k], 0.0) << name(scenario) << " seed " << seed << " " << name(kSegments[k]);
    }
  }
}

// The same with one sample in ten lost per sensor (NaN, the recording's rows kept): a rate with a neighbour
// missing gives only a one-sided angular acceleration, the lagging kind that turned the right ankle, and such a
// sample must not count. Before it was left out, skip and run turned a correctly mounted foot on some seeds
// (review12: 4 and 3 of seeds 1-20).
TEST(JointHeadingCheck, LostSamplesDoNotTurnCorrectlyMountedLegs) {
  for (sim::Scenario scenario : {sim::Scenario::skip, sim::Scenario::run}) {
    for (int seed = 1; seed <= 20; ++seed) {
      sim::SimulationConfig cfg;
      cfg.scenario = scenario;
      cfg.seed = static_cast<std::uint64_t>(seed);
      cfg.noise = sim::NoisePreset::mems;
      sim::Simulation s = sim::simulate(cfg);
      std::mt19937 lose(static_cast<std::uint32_t>(seed));
      for (auto& sensor : s.recording.sensors) {
        for (ImuSample& sample : sensor.samples) {
          if (lose() % 10 == 0) sample = ImuSample{};
        }
      }
      std::array<Eigen::Quaterniond, kSegmentCount> q_BS;
      for (Segment seg : kSegments) q_BS[index(seg)] = *s.measured_body.sensor(seg).q_BS;
      const Decisions d = run_over(0x00, s, q_BS);
      for (std::size_t k = 0; k < kSegmentCount; ++k) {
        EXPECT_EQ(d.correction_rad[k], 0.0) << name(scenario) << " seed " << seed << " " << name(kSegments[k]);
      }
    }
  }
}

// A frame after a gap of every row is one look at the knee, not evidence for the whole gap: the hips' knee-bend
// test weighed each frame by its time step, so the first frame after a 1.8 s gap decided a hip on its own
// (review12). The walk's frames fed until the left knee has decided, then the rows dropped up to a frame a second
// or more later where the left knee bends by more than 40 degrees: that frame alone must not decide the left hip,
// and the frames after it must, with no turn (the legs mounted as the body says). Once the gap frame no longer
// decided, the hip's accelerations did, wrongly (delta 145 degrees at coherence 1.0): the angular acceleration
// differenced across the gap had restarted the low-passes from a wrong alpha x r.
TEST(JointHeadingCheck, AFrameAfterAGapIsOneLookAtTheKnee) {
  const sim::Simulation s = walk_backward();
  std::array<Eigen::Quaterniond, kSegmentCount> q_BS;
  for (Segment seg : kSegments) q_BS[index(seg)] = *s.measured_body.sensor(seg).q_BS;
  JointHeadingCheck check(s.measured_body, q_BS);
  const std::size_t hip = 0, knee = 1;  // the left leg's
  auto feed = [&](std::size_t i, std::size_t previous) {
    std::array<Eigen::Quaterniond, kSegmentCount> q_WS;
    std::array<const ImuSample*, kSegmentCount> imu{};
    for (std::size_t k = 0; k < kSegmentCount; ++k) {
      q_WS[k] = s.truth.q_WB[k][i] * q_BS[k];
      imu[k] = &s.recording.sensors[k].samples[i];
    }
    check.update(i == previous ? 0.0 : s.recording.time_s[i] - s.recording.time_s[previous], q_WS, imu);
  };
  std::size_t i = 0;
  feed(0, 0);
  while (!check.decided(knee) && i + 1 < s.recording.size()) feed(i + 1, i), ++i;
  ASSERT_TRUE(check.decided(knee)) << "the walk decides the left knee";
  ASSERT_FALSE(check.decided(hip)) << "the hip reads the knee's bend after the knee has decided";
  auto knee_angle = [&](std::size_t f) {
    const Eigen::Vector3d z_thigh = s.truth.q_WB[index(Segment::thigh_l)][f] * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d z_shank = s.truth.q_WB[index(Segment::shank_l)][f] * Eigen::Vector3d::UnitZ();
    return std::acos(std::clamp(z_thigh.dot(z_shank), -1.0, 1.0));
  };
  std::size_t after = i + 100;  // a second of rows later at 100 Hz
  while (after < s.recording.size() && knee_angle(after) < 40.0 * std::numbers::pi / 180.0) ++after;
  ASSERT_LT(after + 50, s.recording.size()) << "the walk bends the knee after the gap";
  feed(after, i);
  EXPECT_FALSE(check.decided(hip)) << "one frame after a gap of " << s.recording.time_s[after] - s.recording.time_s[i]
                                   << " s decided the hip";
  for (std::size_t f = after + 1; f < after + 50 && !check.decided(hip); ++f) feed(f, f - 1);
  EXPECT_TRUE(check.decided(hip)) << "the frames after the gap decide the hip";
  EXPECT_EQ(check.correction_rad()[index(Segment::thigh_l)], 0.0);
}

}  // namespace
}  // namespace mmocap::kinematics
