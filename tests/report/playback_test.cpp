// The 3D playback's data (report/playback.hpp): per frame the body's points where mmocap's own body model puts
// them, the labels of the sample shown, the truth beside it; decimated to the frame rate asked for.

#include "mmocap/report/playback.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "mmocap/core/error.hpp"
#include "mmocap/io/bvh_export.hpp"
#include "report/synthetic.hpp"

namespace mmocap::report {
namespace {

// Independent of the kinematics module: the chain written out as docs/CONVENTIONS.md states it.
Eigen::Vector3d expected_point(const Trajectory& t, const Body& body, std::size_t i, int k) {
  const Eigen::Vector3d root = t.p_W_root[i];
  if (k == 0) return root;
  const Side s = k <= 5 ? Side::left : Side::right;
  const int j = (k - 1) % 5;  // hip, knee, ankle, heel, toe
  const Leg& leg = body.leg(s);
  const Eigen::Vector3d hip = root + t.q_WB[index(Segment::pelvis)][i] * hip_in_pelvis(body, s);
  const Eigen::Vector3d knee = hip + t.q_WB[index(thigh(s))][i] * Eigen::Vector3d(0, 0, -leg.thigh_length_m);
  const Eigen::Vector3d ankle = knee + t.q_WB[index(shank(s))][i] * Eigen::Vector3d(0, 0, -leg.shank_length_m);
  const Eigen::Quaterniond& q_foot = t.q_WB[index(foot(s))][i];
  const double h = leg.foot.ankle_height_m;
  switch (j) {
    case 0: return hip;
    case 1: return knee;
    case 2: return ankle;
    case 3: return ankle + q_foot * Eigen::Vector3d(-leg.foot.heel_to_ankle_m, 0, -h);
    default: return ankle + q_foot * Eigen::Vector3d(leg.foot.length_m - leg.foot.heel_to_ankle_m, 0, -h);
  }
}

TEST(Playback, FramesHoldTheBodyModelsPointsInMillimetres) {
  const Trajectory walk = test::synthetic_walk();  // 10 s at 100 Hz
  Body body;
  body.leg(Side::left).thigh_length_m = 0.47;  // a leg that differs from the other
  const auto data = nlohmann::json::parse(make_playback_data({&walk, &body, nullptr}, {25.0}));
  const int n = data["n"];
  EXPECT_EQ(n, 251) << "0 to 10 s at 25 frames a second";
  EXPECT_NEAR(data["dt"].get<double>(), 0.04, 1e-12);
  EXPECT_EQ(data["points"].get<int>(), kPlaybackPoints);
  EXPECT_EQ(data["floor"].get<long>(), std::lround(-1000 * standing_height(body)));
  const auto& est = data["est"];
  ASSERT_EQ(est.size(), static_cast<std::size_t>(n * kPlaybackPoints * 3));
  double worst_mm = 0;
  for (int f = 0; f < n; f += 7) {
    const std::size_t i = static_cast<std::size_t>(4 * f);  // frame f shows sample 4 f (100 Hz / 25 Hz)
    for (int k = 0; k < kPlaybackPoints; ++k) {
      const Eigen::Vector3d p = 1000 * expected_point(walk, body, i, k);
      for (int a = 0; a < 3; ++a) worst_mm = std::max(worst_mm, std::abs(est[static_cast<std::size_t>((f * kPlaybackPoints + k) * 3 + a)].get<double>() - p[a]));
    }
    EXPECT_EQ(data["phase"][static_cast<std::size_t>(f)].get<int>(), static_cast<int>(walk.phase[i]));
    EXPECT_EQ(data["support"][static_cast<std::size_t>(f)].get<int>(), static_cast<int>(walk.support[i]));
  }
  EXPECT_LE(worst_mm, 0.5) << "rounded to the millimetre";
  EXPECT_FALSE(data.contains("truth"));
  EXPECT_EQ(data["phases"][static_cast<std::size_t>(Phase::flight)], "flight");
  EXPECT_EQ(data["supports"][static_cast<std::size_t>(Support::both)], "double");
}

TEST(Playback, TheTruthsRootAndBodyWhereItHasOrientations) {
  const Trajectory walk = test::synthetic_walk();
  Trajectory truth = test::synthetic_walk({.offset_m = Eigen::Vector3d(0.1, 0.2, 0.0)});
  // The truth covers 2 to 8 s only: outside, its root is null.
  Trajectory part;
  for (std::size_t i = 200; i <= 800; ++i) {
    part.time_s.push_back(truth.time_s[i]);
    part.p_W_root.push_back(truth.p_W_root[i]);
  }
  Body body;
  auto data = nlohmann::json::parse(make_playback_data({&walk, &body, &part}, {10.0}));
  ASSERT_EQ(data["truth"].size(), static_cast<std::size_t>(data["n"].get<int>() * 3));
  EXPECT_TRUE(data["truth"][0].is_null());
  EXPECT_EQ(data["truth"][static_cast<std::size_t>(50 * 3)].get<long>(), std::lround(1000 * truth.p_W_root[500].x()));
  EXPECT_FALSE(data.contains("truth_body")) << "no orientations in this truth";
  data = nlohmann::json::parse(make_playback_data({&walk, &body, &truth}, {10.0}));
  EXPECT_EQ(data["truth_body"].size(), data["est"].size());
}

TEST(Playback, RefusesAnEstimateWithoutOrientations) {
  Trajectory walk = test::synthetic_walk();
  walk.q_WB[index(Segment::foot_r)].clear();
  Body body;
  EXPECT_THROW(make_playback_data({&walk, &body, nullptr}), InputError);
}

}  // namespace
}  // namespace mmocap::report
