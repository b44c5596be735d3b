// The legs of BVH skeletons by the common naming conventions (io/bvh_legs.hpp): one small fixture per
// convention, written by the test, with its unit and up axis inferred; T-pose detection; the shared clips; the
// errors, each naming the joint it looked for.

#include "mmocap/io/bvh_legs.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "mmocap/core/error.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

using ::testing::HasSubstr;

const std::string kData = test::shared_data_root();

// A joint of a fixture's left leg chain from the root down; `role` names the leg joint it is, if any. Offsets
// in metres, Y up, the subject facing +Z, left +X. The right leg mirrors x and takes `right_name`.
struct ChainJoint {
  std::string name, right_name;
  Eigen::Vector3d offset_m;
};

struct Fixture {
  std::string root;
  std::vector<ChainJoint> chain;
  std::array<std::string, 4> left, right;  // expected hip, knee, ankle, ball
  double metres_per_unit = 1.0;
  char up = 'y';
  bool six_channels = false;  // position channels on every joint (Bandai-Namco)
  bool tpose = false;         // frame 0 a T-pose: all angles zero, the knees bent in the frames after it
};

// The usual leg geometry: hip 10 cm to the side and 5 cm below the root, thigh 45 cm, shank 43 cm, ball 14 cm
// ahead of the ankle.
const Eigen::Vector3d kHip(0.1, -0.05, 0.0), kKnee(0.0, -0.45, 0.0), kAnkle(0.0, -0.43, 0.0),
    kBall(0.0, -0.05, 0.13), kZero = Eigen::Vector3d::Zero();

std::string write_fixture(const Fixture& fx) {
  std::ostringstream o;
  o.precision(10);
  // Y-up offsets in metres -> file axes and units.
  auto v = [&](Eigen::Vector3d p) {
    if (fx.up == 'z') p = Eigen::Vector3d(p.x(), -p.z(), p.y());  // F_z up, a proper rotation about X
    p /= fx.metres_per_unit;
    return std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z());
  };
  const std::string rot = "Zrotation Xrotation Yrotation";
  const std::string joint_channels = fx.six_channels ? "CHANNELS 6 Xposition Yposition Zposition " + rot
                                                     : "CHANNELS 3 " + rot;
  o << "HIERARCHY\nROOT " << fx.root << "\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition " << rot
    << "\n";
  std::vector<Eigen::Vector3d> offsets;  // of the non-root joints, in channel order
  for (int side = 0; side < 2; ++side) {
    for (const ChainJoint& j : fx.chain) {
      Eigen::Vector3d off = j.offset_m;
      if (side == 1) off.x() = -off.x();
      o << "JOINT " << (side == 0 ? j.name : j.right_name) << "\n{\n  OFFSET " << v(off) << "\n  " << joint_channels
        << "\n";
      offsets.push_back(off);
    }
    o << "End Site\n{\n  OFFSET " << v(Eigen::Vector3d(0.0, -0.02, 0.05)) << "\n}\n";
    for (std::size_t k = 0; k < fx.chain.size(); ++k) o << "}\n";
  }
  o << "}\nMOTION\nFrames: 6\nFrame Time: 0.0083333\n";
  for (int f = 0; f < 6; ++f) {
    o << v(Eigen::Vector3d(0.0, 0.93, 0.01 * f)) << " 0 0 0";
    const bool rest = fx.tpose && f == 0;
    for (int side = 0; side < 2; ++side) {
      for (std::size_t k = 0; k < fx.chain.size(); ++k) {
        if (fx.six_channels) o << " " << v(offsets[static_cast<std::size_t>(side) * fx.chain.size() + k]);
        // Every joint named as a knee bends by 30 degrees and then a degree more per frame.
        const bool knee = fx.chain[k].name == fx.left[1];
        o << " 0 " << (knee && !rest ? 30.0 + f : 0.0) << " 0";
      }
    }
    o << "\n";
  }
  return o.str();
}

std::vector<Fixture> conventions() {
  const double asf = kCmuAsfUnit_m;
  return {
      // CMU ASF names (16_15), root "root", lhipjoint above the femur.
      {"root",
       {{"lhipjoint", "rhipjoint", kZero}, {"lfemur", "rfemur", kHip}, {"ltibia", "rtibia", kKnee},
        {"lfoot", "rfoot", kAnkle}, {"ltoes", "rtoes", kBall}},
       {"lfemur", "ltibia", "lfoot", "ltoes"}, {"rfemur", "rtibia", "rfoot", "rtoes"}, 0.01},
      // CMU cgspeed (the runs and jumps): LHipJoint above LeftUpLeg, ASF units, a T-pose first.
      {"Hips",
       {{"LHipJoint", "RHipJoint", kZero}, {"LeftUpLeg", "RightUpLeg", kHip}, {"LeftLeg", "RightLeg", kKnee},
        {"LeftFoot", "RightFoot", kAnkle}, {"LeftToeBase", "RightToeBase", kBall}},
       {"LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase"}, {"RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"},
       asf, 'y', false, true},
      // 3ds Max / bvh11 (131_01) in inches, Z up.
      {"Hips",
       {{"LeftHip", "RightHip", kHip}, {"LeftKnee", "RightKnee", kKnee}, {"LeftAnkle", "RightAnkle", kAnkle},
        {"LeftToe", "RightToe", kBall}},
       {"LeftHip", "LeftKnee", "LeftAnkle", "LeftToe"}, {"RightHip", "RightKnee", "RightAnkle", "RightToe"}, 0.0254,
       'z'},
      // Mixamo: a namespace prefix, cm.
      {"mixamorig:Hips",
       {{"mixamorig:LeftUpLeg", "mixamorig:RightUpLeg", kHip}, {"mixamorig:LeftLeg", "mixamorig:RightLeg", kKnee},
        {"mixamorig:LeftFoot", "mixamorig:RightFoot", kAnkle},
        {"mixamorig:LeftToeBase", "mixamorig:RightToeBase", kBall}},
       {"mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot", "mixamorig:LeftToeBase"},
       {"mixamorig:RightUpLeg", "mixamorig:RightLeg", "mixamorig:RightFoot", "mixamorig:RightToeBase"}, 0.01},
      // Bandai-Namco: _L/_R suffixes and six channels on every joint, cm.
      {"Hips",
       {{"UpperLeg_L", "UpperLeg_R", kHip}, {"LowerLeg_L", "LowerLeg_R", kKnee}, {"Foot_L", "Foot_R", kAnkle},
        {"Toes_L", "Toes_R", kBall}},
       {"UpperLeg_L", "LowerLeg_L", "Foot_L", "Toes_L"}, {"UpperLeg_R", "LowerLeg_R", "Foot_R", "Toes_R"}, 0.01, 'y',
       true},
      // DAZ/Poser: hip > lButtock > lThigh, a twist joint inside the thigh (skipped), no toe joint (the End Site
      // is the ball), mm.
      {"hip",
       {{"lButtock", "rButtock", kZero}, {"lThigh", "rThigh", kHip},
        {"lThighTwist", "rThighTwist", Eigen::Vector3d(0.0, -0.2, 0.0)}, {"lShin", "rShin", Eigen::Vector3d(0.0, -0.25, 0.0)},
        {"lFoot", "rFoot", kAnkle}},
       {"lThigh", "lShin", "lFoot", "lFoot_EndSite"}, {"rThigh", "rShin", "rFoot", "rFoot_EndSite"}, 0.001},
  };
}

TEST(BvhLegs, EveryConventionFindsItsLegsUnitAndUpAxis) {
  for (const Fixture& fx : conventions()) {
    const BvhClip clip = parse_bvh(write_fixture(fx), fx.root + " fixture");
    const auto legs = find_bvh_legs(clip);
    for (std::size_t s = 0; s < 2; ++s) {
      const auto& want = s == 0 ? fx.left : fx.right;
      EXPECT_EQ(clip.joints[legs[s].hip].name, want[0]) << fx.root;
      EXPECT_EQ(clip.joints[legs[s].knee].name, want[1]) << fx.root;
      EXPECT_EQ(clip.joints[legs[s].ankle].name, want[2]) << fx.root;
      EXPECT_EQ(clip.joints[legs[s].ball].name, want[3]) << fx.root;
      EXPECT_NEAR(rest_leg_length(clip, legs[s]) * fx.metres_per_unit, 0.88, 1e-6) << fx.root;
    }
    EXPECT_DOUBLE_EQ(infer_metres_per_unit(clip, legs), fx.metres_per_unit) << fx.root;
    EXPECT_EQ(infer_up_axis(clip, legs), fx.up == 'y' ? 1 : 2) << fx.root;
    EXPECT_EQ(first_frame_is_tpose(clip, legs, fx.metres_per_unit), fx.tpose) << fx.root;
  }
}

// The shared clips: units cm (16_15), m (131_01), CMU ASF (the cgspeed runs and jumps), mm (Xsens MVN); the
// cgspeed clips start with a T-pose and MVN with its reference pose, the CMU walks with motion.
TEST(BvhLegsSharedData, SharedClips) {
  MMOCAP_NEEDS_SHARED_DATA();
  struct Clip {
    std::string file;
    double metres_per_unit;
    bool tpose;
  };
  for (const Clip& c : {Clip{"bvh/cmu_16_15_walk.bvh", 0.01, false},
                        Clip{"bvh/cmu_131_01_start_walk_stop_meters.bvh", 1.0, false},
                        Clip{"bvh/cmu_16_35_run.bvh", kCmuAsfUnit_m, true}, Clip{"bvh/cmu_09_03_run.bvh", kCmuAsfUnit_m, true},
                        Clip{"bvh/cmu_16_06_forward_jump.bvh", kCmuAsfUnit_m, true},
                        Clip{"bvh/cmu_83_45_hop_forward.bvh", kCmuAsfUnit_m, true},
                        // MVN's export starts with its reference pose at the origin, then the capture.
                        Clip{"neura-s02/xsens/S02-Trial-Walk-1.bvh", 0.001, true}}) {
    const BvhClip clip = read_bvh(kData + "/" + c.file);
    const auto legs = find_bvh_legs(clip);
    const double mpu = infer_metres_per_unit(clip, legs);
    EXPECT_DOUBLE_EQ(mpu, c.metres_per_unit) << c.file;
    EXPECT_EQ(infer_up_axis(clip, legs), 1) << c.file;
    EXPECT_EQ(first_frame_is_tpose(clip, legs, mpu), c.tpose) << c.file;
    // Without the T-pose the first frame is motion like any other.
    if (c.tpose) {
      EXPECT_FALSE(first_frame_is_tpose(bvh_frames(clip, 1, clip.frame_count()), legs, mpu)) << c.file;
    }
  }
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(BvhLegs, ErrorsNameWhatWasLookedFor) {
  Fixture fx = conventions()[1];  // cgspeed
  // No hip name at all: the names tried and the joints the file has.
  Fixture no_hip = fx;
  no_hip.chain[1].name = "Thigh_Left";
  no_hip.chain[1].right_name = "Thigh_Right";
  std::string m = error_of([&] { find_bvh_legs(parse_bvh(write_fixture(no_hip), "nohip.bvh")); });
  EXPECT_THAT(m, HasSubstr("nohip.bvh: no left hip joint: looked for lfemur, LeftUpLeg, LeftHip, UpperLeg_L"));
  EXPECT_THAT(m, HasSubstr("the file has: Hips, LHipJoint, Thigh_Left"));
  // A knee missing on the right only.
  Fixture no_knee = fx;
  no_knee.chain[2].right_name = "RightCalf";
  m = error_of([&] { find_bvh_legs(parse_bvh(write_fixture(no_knee), "noknee.bvh")); });
  EXPECT_THAT(m, HasSubstr("no right knee joint below the right hip: looked for rtibia, RightLeg, RightKnee"));
  // An ankle missing.
  Fixture no_ankle = fx;
  no_ankle.chain[3].name = "LeftHeel";
  m = error_of([&] { find_bvh_legs(parse_bvh(write_fixture(no_ankle), "noankle.bvh")); });
  EXPECT_THAT(m, HasSubstr("no left ankle joint below the knee 'LeftLeg' (line"));
  EXPECT_THAT(m, HasSubstr("looked for lfoot, LeftFoot, LeftAnkle, Foot_L"));
  // A skeleton of no human size in any unit (a leg of 0.88 m written as 8800 units).
  Fixture tiny = fx;
  tiny.metres_per_unit = 1e-4;
  const BvhClip tiny_clip = parse_bvh(write_fixture(tiny), "tiny.bvh");
  m = error_of([&] { infer_metres_per_unit(tiny_clip, find_bvh_legs(tiny_clip)); });
  EXPECT_THAT(m, HasSubstr("tiny.bvh: cannot tell the length unit: the rest pose's legs are 8800 file units"));
  EXPECT_THAT(m, HasSubstr("(pass --bvh-unit)"));
  // Legs that point up.
  Fixture upside_down = fx;
  for (auto& j : upside_down.chain) j.offset_m.y() = -j.offset_m.y();
  const BvhClip up_clip = parse_bvh(write_fixture(upside_down), "upside_down.bvh");
  m = error_of([&] { infer_up_axis(up_clip, find_bvh_legs(up_clip)); });
  EXPECT_THAT(m, HasSubstr("upside_down.bvh: cannot tell the up axis: in the rest pose the legs run along +Y"));
  // Too few frames left.
  const BvhClip clip = parse_bvh(write_fixture(fx), "short.bvh");
  m = error_of([&] { bvh_frames(clip, 3, 6); });
  EXPECT_THAT(m, HasSubstr("short.bvh: frames 3 to 6 of the 6 leave fewer than 4 frames"));
}

TEST(BvhLegs, UnitNames) {
  EXPECT_EQ(parse_bvh_unit("m"), 1.0);
  EXPECT_EQ(parse_bvh_unit("cm"), 0.01);
  EXPECT_EQ(parse_bvh_unit("mm"), 0.001);
  EXPECT_EQ(parse_bvh_unit("inch"), 0.0254);
  EXPECT_NEAR(*parse_bvh_unit("asf"), 0.056444, 1e-6);
  EXPECT_FALSE(parse_bvh_unit("feet"));
}

}  // namespace
}  // namespace mmocap
