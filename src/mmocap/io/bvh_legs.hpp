#pragma once
// The legs of a BVH skeleton, whatever program wrote it: which joints are the hips, knees, ankles and balls of the
// feet, which axis is up, what the length unit is, and whether the first frame is a T-pose rather than motion.
// Used by the simulator's BVH mode (simulation/bvh_motion.hpp); docs/SIMULATOR.md lists the conventions.
//
// Frames and units: everything here is in the file's frame F and unit, except where metres are named.
//
// Joint names, compared without case and after dropping a namespace prefix up to the last ':' (Mixamo's
// "mixamorig:"), left side (the right side mirrors Left/Right, l/r and _L/_R):
//   hip    lfemur (CMU ASF), LeftUpLeg (CMU cgspeed, Xsens MVN, Mixamo), LeftHip (3ds Max, bvh11), UpperLeg_L
//          (Bandai-Namco), lThigh (DAZ/Poser), LeftThigh
//   knee   ltibia, LeftLeg, LeftKnee, LowerLeg_L, lShin, LeftShin
//   ankle  lfoot, LeftFoot, LeftAnkle, Foot_L
//   ball   ltoes, LeftToeBase, LeftToe, Toes_L, lToe; absent: the ankle's first child (or End Site)
// Each joint is looked for below the previous one (so joints between them, such as CMU's LHipJoint above the
// hip or a twist joint between hip and knee, are skipped); where several joints carry a hip name, the one
// nearest the knee is the hip.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "mmocap/io/bvh.hpp"

namespace mmocap {

// CMU's ASF length unit: 1/0.45 inch, in metres.
inline constexpr double kCmuAsfUnit_m = 0.0254 / 0.45;

// One leg's joints, as indices into BvhClip::joints.
struct BvhLeg {
  std::size_t hip = 0, knee = 0, ankle = 0, ball = 0;
};

// Left then right (index(Side) order). Throws InputError naming the file and the joint it looked for (and
// the names it tried) when a leg is incomplete.
std::array<BvhLeg, 2> find_bvh_legs(const BvhClip& clip);

// The length of a leg from hip to ankle in the rest pose (the OFFSETs along the chain), file units.
double rest_leg_length(const BvhClip& clip, const BvhLeg& leg);

// A length unit by name: m, cm, mm, inch, asf (CMU ASF units: 1/0.45 inch = 0.056444 m). None for another name.
std::optional<double> parse_bvh_unit(std::string_view name);

// Metres per file unit inferred from the legs: the unit (m, cm, mm, inch, CMU ASF) that makes the rest pose's
// mean hip-to-ankle length a human's, 0.55 m to 1.15 m (the ranges do not overlap). Throws InputError naming the
// file and the length found when none does.
double infer_metres_per_unit(const BvhClip& clip, const std::array<BvhLeg, 2>& legs);

// The up axis (1: Y, 2: Z) inferred from the rest pose: the legs hang down along it (hip midpoint to ankle
// midpoint mostly along -up). Throws InputError when they hang along X or upwards.
int infer_up_axis(const BvhClip& clip, const std::array<BvhLeg, 2>& legs);

// True when frame 0 is a synthetic pose (a T-pose) rather than the first frame of the motion: some leg joint,
// relative to the root, moves between frames 0 and 1 by more than 5 cm and by more than five times as much as
// between frames 1 and 2 (a capture moves smoothly from frame to frame). False for clips of fewer than 3 frames.
bool first_frame_is_tpose(const BvhClip& clip, const std::array<BvhLeg, 2>& legs, double metres_per_unit);

// The frames [first, end) of a clip (end clamped to the frame count). Throws InputError naming the file when
// fewer than 4 frames remain.
BvhClip bvh_frames(const BvhClip& clip, std::size_t first, std::size_t end);

}  // namespace mmocap
