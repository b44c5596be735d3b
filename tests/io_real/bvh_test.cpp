// BVH reader: the three real files of the shared data (hierarchy, channel orders, frame counts, root paths as
// SOURCES.txt describes them) and one fixture per kind of bad input, each message pinned.

#include "mmocap/io/bvh.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "mmocap/core/error.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

const std::string kData = test::shared_data_root();
const std::string kCmu1615 = kData + "/bvh/cmu_16_15_walk.bvh";
const std::string kCmu13101 = kData + "/bvh/cmu_131_01_start_walk_stop_meters.bvh";
const std::string kMvn = kData + "/neura-s02/xsens/S02-Trial-Walk-1.bvh";

using ::testing::HasSubstr;

std::vector<BvhChannel> channels(std::initializer_list<BvhChannel> c) { return c; }
constexpr auto Xp = BvhChannel::x_position, Yp = BvhChannel::y_position, Zp = BvhChannel::z_position;
constexpr auto Xr = BvhChannel::x_rotation, Yr = BvhChannel::y_rotation, Zr = BvhChannel::z_rotation;

// Horizontal distance between the root's first and last position, in metres after the unit conversion.
double root_path_horizontal_m(const BvhClip& clip, BvhLengthUnit unit, Eigen::Vector3d* first_W = nullptr,
                              Eigen::Vector3d* last_W = nullptr) {
  const auto axes = yup_axes(unit);
  const auto a = to_world(calc_global_poses(clip, 0)[0], axes).p_W;
  const auto b = to_world(calc_global_poses(clip, clip.frame_count() - 1)[0], axes).p_W;
  if (first_W) *first_W = a;
  if (last_W) *last_W = b;
  return (b - a).head<2>().norm();
}

TEST(BvhRealSharedData, Cmu1615Walk) {
  MMOCAP_NEEDS_SHARED_DATA();
  const auto clip = read_bvh(kCmu1615);
  EXPECT_EQ(clip.frame_count(), 471u);
  EXPECT_NEAR(clip.frame_time_s, 1.0 / 120.0, 1e-7);
  ASSERT_FALSE(clip.joints.empty());
  EXPECT_EQ(clip.joints[0].name, "root");
  EXPECT_FALSE(clip.joints[0].parent.has_value());
  EXPECT_EQ(clip.joints[0].channels, channels({Xp, Yp, Zp, Zr, Xr, Yr}));
  const auto lfemur = clip.require_joint("lfemur");
  EXPECT_EQ(clip.joints[lfemur].channels, channels({Zr, Xr, Yr}));
  EXPECT_EQ(guess_length_unit(clip), BvhLengthUnit::centimetre);
  // Straight walk of about 4.3 m along +Z of the file (= +X in W after the Y-up mapping).
  Eigen::Vector3d a, b;
  const double d = root_path_horizontal_m(clip, BvhLengthUnit::centimetre, &a, &b);
  EXPECT_NEAR(d, 4.3, 0.15);
  EXPECT_GT(b.x() - a.x(), 4.0);
  // Root height of a walking adult, metres.
  EXPECT_GT(a.z(), 0.8);
  EXPECT_LT(a.z(), 1.1);
  // The first frame's root position is the file's first three values (position channels replace the OFFSET).
  const auto p0 = calc_global_poses(clip, 0)[0].p_F;
  EXPECT_NEAR(p0.x(), 6.939, 1e-9);
  EXPECT_NEAR(p0.y(), 97.422, 1e-9);
  EXPECT_NEAR(p0.z(), -151.953, 1e-9);
}

TEST(BvhRealSharedData, Cmu13101StartWalkStopInMetres) {
  MMOCAP_NEEDS_SHARED_DATA();
  const auto clip = read_bvh(kCmu13101);
  EXPECT_EQ(clip.frame_count(), 995u);
  EXPECT_NEAR(clip.frame_time_s, 1.0 / 120.0, 1e-6);
  EXPECT_EQ(clip.joints[0].name, "Hips");
  EXPECT_EQ(clip.joints[0].channels, channels({Xp, Yp, Zp, Zr, Yr, Xr}));
  EXPECT_EQ(clip.joints[clip.require_joint("LeftKnee")].channels, channels({Zr, Yr, Xr}));
  EXPECT_EQ(guess_length_unit(clip), BvhLengthUnit::metre);
  Eigen::Vector3d a, b;
  const double d = root_path_horizontal_m(clip, BvhLengthUnit::metre, &a, &b);
  // Starts, walks about 2.6 m along +F_z (+W_x) and stops.
  EXPECT_NEAR(d, 2.594, 0.01);
  EXPECT_GT(b.x() - a.x(), 2.5);
  EXPECT_GT(a.z(), 0.7);
  EXPECT_LT(a.z(), 1.1);
}

TEST(BvhRealSharedData, XsensMvn) {
  MMOCAP_NEEDS_SHARED_DATA();
  const auto clip = read_bvh(kMvn);
  EXPECT_EQ(clip.frame_count(), 2503u);
  EXPECT_NEAR(clip.frame_time_s, 0.01, 1e-12);
  EXPECT_EQ(clip.joints[0].name, "Hips");
  EXPECT_EQ(clip.joints[0].channels, channels({Xp, Yp, Zp, Yr, Xr, Zr}));
  EXPECT_EQ(clip.channel_count, 78u);
  for (const char* j : {"LeftHip", "LeftKnee", "LeftAnkle", "LeftToe", "RightHip", "RightKnee", "RightAnkle"}) {
    EXPECT_EQ(clip.joints[clip.require_joint(j)].channels, channels({Yr, Xr, Zr})) << j;
  }
  EXPECT_EQ(guess_length_unit(clip), BvhLengthUnit::millimetre);
  EXPECT_TRUE(clip.find_joint("RightToe_EndSite").has_value());
  // Rest pose: hips 176 mm apart along F_x (left = +x), knee 485 mm below the hip.
  const auto rest = calc_rest_positions(clip);
  EXPECT_NEAR((rest[clip.require_joint("LeftHip")] - rest[clip.require_joint("RightHip")]).x(), 176.150904, 1e-6);
  // In W (toolbox mapping W_x = F_z, W_y = F_x, W_z = F_y) the left hip is at +y and the toe ahead, at +x.
  const auto axes = yup_axes(BvhLengthUnit::millimetre);
  const auto w = to_world(calc_global_poses(clip, 0), axes);
  EXPECT_GT(w[clip.require_joint("LeftHip")].p_W.y() - w[clip.require_joint("RightHip")].p_W.y(), 0.15);
  const auto ankle = clip.require_joint("LeftAnkle"), toe = clip.require_joint("LeftToe");
  const Eigen::Vector3d foot_W = w[toe].p_W - w[ankle].p_W;
  // The joint frame J has F's axes at rest, where the subject faces +F_z.
  const Eigen::Vector3d pelvis_fwd_W = w[0].q_WJ * Eigen::Vector3d::UnitZ();
  EXPECT_GT(foot_W.head<2>().normalized().dot(pelvis_fwd_W.head<2>().normalized()), 0.8);
  // Root height at the first frame: 946.47 mm.
  EXPECT_NEAR(w[0].p_W.z(), 0.94647, 1e-5);
  Eigen::Vector3d a, b;
  const double d = root_path_horizontal_m(clip, BvhLengthUnit::millimetre, &a, &b);
  // Out about 4 m and back: start and end lie about 1 m apart.
  EXPECT_NEAR(d, 0.986, 0.01);
}

TEST(BvhKinematics, ChannelOrderIsIntrinsic) {
  // One joint, "Zrotation Xrotation" of 90 degrees each: q = Rz(90) * Rx(90). A child offset along +y maps to
  // Rz(90) * Rx(90) * y = Rz(90) * z = z.
  const std::string text =
      "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 2 Zrotation Xrotation\n JOINT b\n {\n  OFFSET 0 1 0\n"
      "  CHANNELS 0\n  End Site\n  {\n   OFFSET 0 0 0\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.5\n90 90\n";
  const auto clip = parse_bvh(text, "t.bvh");
  ASSERT_EQ(clip.frame_count(), 1u);
  const auto poses = calc_global_poses(clip, 0);
  EXPECT_NEAR((poses[1].p_F - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
  EXPECT_EQ(clip.joints[2].name, "b_EndSite");
  EXPECT_TRUE(clip.joints[2].end_site);
  EXPECT_EQ(clip.time_s(3), 1.5);
}

TEST(BvhAxes, YupToZupIsAProperRotation) {
  const Eigen::Matrix3d R = q_zup_from_yup().toRotationMatrix();
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_NEAR((R * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
  EXPECT_NEAR((R * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(), 0, 1e-12);
  EXPECT_NEAR((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
}

// ---- bad input: each message names the file, the line and what was expected ---------------------------------

std::string bad(const std::string& text) {
  try {
    parse_bvh(text, "bad.bvh");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kHead = "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n}\n";

TEST(BvhBad, Messages) {
  EXPECT_EQ(bad(""), "bad.bvh:1: expected the keyword HIERARCHY at the start of a BVH file, found the end of the file");
  EXPECT_EQ(bad("HIERARCHY\nROOT a\n{\n OFFSET 0 zero 0\n}\n"),
            "bad.bvh:4: expected the OFFSET's y value (a finite number), found 'zero'");
  EXPECT_EQ(bad("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 1 Wrotation\n}\n"),
            "bad.bvh:5: expected a channel name (Xposition Yposition Zposition Xrotation Yrotation Zrotation), "
            "found 'Wrotation'");
  EXPECT_EQ(bad("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"),
            "bad.bvh:6: expected OFFSET, CHANNELS, JOINT, End Site or '}' in joint 'a', found the end of the file");
  EXPECT_EQ(bad(kHead + "MOTION\nFrames: 2\nFrame Time: 0.01\n1 2 3\n"),
            "bad.bvh:11: the file ends after 1 of the 2 frames that 'Frames:' announces (truncated?)");
  EXPECT_EQ(bad(kHead + "MOTION\nFrames: 1\nFrame Time: 0.01\n1 2\n"),
            "bad.bvh:10: frame 1 has 2 values, expected 3 (the hierarchy's CHANNELS add up to that)");
  EXPECT_EQ(bad(kHead + "MOTION\nFrames: 1\nFrame Time: 0.01\n1 2 3 4\n"),
            "bad.bvh:10: frame 1 has more than the 3 values that the hierarchy's CHANNELS add up to");
  EXPECT_EQ(bad(kHead + "MOTION\nFrames: 1\nFrame Time: 0.01\n1 nan 3\n"),
            "bad.bvh:10: expected a finite number for value 2 of frame 1, found 'nan'");
  EXPECT_EQ(bad(kHead + "MOTION\nFrames: 1\nFrame Time: 0.01\n1 2 3\n4 5 6\n"),
            "bad.bvh:11: more frames than the 1 that 'Frames:' announces");
  EXPECT_EQ(bad(kHead + "MOTION\nFrames: 1\nFrame Time: 0\n1 2 3\n"),
            "bad.bvh:9: expected the frame time in seconds after 'Frame Time:', from 0.0001 to 1 s (1 Hz to 10 kHz), "
            "found '0'");
  EXPECT_EQ(bad(kHead + "MOTION\nFrames: -1\nFrame Time: 0.01\n"),
            "bad.bvh:8: expected the number of frames (a whole number >= 0) after 'Frames:', found '-1'");
  EXPECT_EQ(bad("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n JOINT a\n {\n  OFFSET 0 0 0\n }\n}\n"),
            "bad.bvh:5: joint name 'a' is used twice (first on line 2); joint names must be unique");
  EXPECT_EQ(bad(kHead + "ROOT b\n"), "bad.bvh:7: expected MOTION (mmocap reads files with one ROOT only), found 'ROOT'");
}

TEST(BvhBad, MissingFileAndJoint) {
  EXPECT_THAT(bad("x"), HasSubstr("bad.bvh:1:"));
  try {
    read_bvh("/nonexistent/x.bvh");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/x.bvh: cannot open: no such file");
  }
  const auto clip = parse_bvh(kHead + "MOTION\nFrames: 0\nFrame Time: 0.01\n", "ok.bvh");
  EXPECT_EQ(clip.frame_count(), 0u);
  try {
    (void)clip.require_joint("Hips");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "ok.bvh: no joint named 'Hips' (the file has: a)");
  }
}

}  // namespace
}  // namespace mmocap

namespace mmocap {
namespace {

// A check of the Euler convention on real motion: with the channels composed the right way, the feet come back
// to one floor height at every step; a wrong order lets them drift through the floor and up into the air.
struct FloorStats {
  double lowest = 0;       // lowest foot point over the clip (W z, metres)
  double contact_spread = 0;  // max - min over frames of the lower foot's height
};

FloorStats floor_stats(const BvhClip& clip, BvhLengthUnit unit, std::initializer_list<const char*> foot_points) {
  const auto axes = yup_axes(unit);
  std::vector<std::size_t> ids;
  for (const char* p : foot_points) ids.push_back(clip.require_joint(p));
  double lo = 1e9, hi = -1e9;
  for (std::size_t f = 0; f < clip.frame_count(); ++f) {
    const auto poses = calc_global_poses(clip, f);
    double lowest = 1e9;
    for (auto id : ids) lowest = std::min(lowest, to_world(poses[id], axes).p_W.z());
    lo = std::min(lo, lowest);
    hi = std::max(hi, lowest);
  }
  return {lo, hi - lo};
}

TEST(BvhRealSharedData, FeetReturnToTheFloor) {
  MMOCAP_NEEDS_SHARED_DATA();
  const auto cmu = floor_stats(read_bvh(kCmu1615), BvhLengthUnit::centimetre,
                               {"ltoes_EndSite", "rtoes_EndSite", "lfoot", "rfoot"});
  const auto mvn = floor_stats(read_bvh(kMvn), BvhLengthUnit::millimetre,
                               {"LeftToe_EndSite", "RightToe_EndSite", "LeftAnkle", "RightAnkle"});
  // Measured 0.004 / 0.049 m (CMU) and -0.026 / 0.061 m (MVN); the reversed (extrinsic) order gives a spread of
  // 0.072 m and 0.177 m.
  EXPECT_LT(std::abs(cmu.lowest), 0.03);
  EXPECT_LT(cmu.contact_spread, 0.06);
  EXPECT_LT(std::abs(mvn.lowest), 0.05);
  EXPECT_LT(mvn.contact_spread, 0.09);
}

}  // namespace
}  // namespace mmocap
