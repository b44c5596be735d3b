#pragma once
// Motion from optical motion capture: a BVH file drives the simulator's body (`mmocap simulate --bvh FILE`).
//
// The joints' positions (forward kinematics of every frame) are low-passed at kBvhCutoff_Hz without phase shift
// (marker jitter of a millimetre, differentiated twice at 120 Hz, would read as tens of m/s^2) and made C2
// functions of time (quintic Hermite through every frame); the bones are then set back to their constant lengths.
// The root (hip midpoint) is the truth that estimates are measured against, so it is not just low-passed: it is
// pulled back to within kBvhRootTolerance_m of the clip's root at every frame (exactly through the first).
// The seven segment frames come from joint positions, not from the BVH joints' own axes (rest poses differ
// between skeletons; CMU's cgspeed clips have the legs slanted in theirs):
//   pelvis   y along the hip line (right -> left hip), z the BVH root joint's up (level at frame 0) made
//            perpendicular to it;
//   thigh    z from knee to hip, turned from the pelvis by the shortest rotation taking the pelvis' z onto it;
//   shank    z from ankle to knee, likewise from the thigh (the knee has no twist);
//   foot     x along ankle -> ball of the foot, turned up by the angle it has when the foot stands flat, y the
//            shank's y made perpendicular to it.
// In upright standing these are aligned with W. The clip's first frame is the calibration pose, where
// docs/CONVENTIONS.md has every B face W's X: each frame is therefore turned about its own z by the constant that
// makes its x face X at the first frame (131_01 starts with the feet turned out by about 20 degrees). The
// sensors stay strapped where they were on the joints' frames: `body` receives their mountings relative to the
// turned frames, and each foot's toe yaw (FootGeometry::toe_yaw_rad) its sole's turn. The body's true lengths are the
// skeleton's (its hip width, thigh and shank lengths); W is the clip's floor frame turned so that the subject
// faces X at the first frame, Y up -> Z up, units from the skeleton's size (cm or m); the truth's origin is the
// root's first position (docs/CONVENTIONS.md).
//
// Time: the clip is preceded by 2.5 s holding its first frame and eased in (its clock accelerates from rest over
// 1 s), and eased out at its end in the same way, so that every velocity and acceleration is continuous.
// Contacts and phases come from the clip's kinematics (heel and ball of each foot near their flat heights and
// slow, with hysteresis and minimum durations; flight only when no foot is down for a while and the root falls
// freely); docs/SIMULATOR.md gives the rule and its numbers.

#include <optional>
#include <string>

#include "mmocap/core/body.hpp"
#include "mmocap/simulation/motion.hpp"

namespace mmocap::sim {

inline constexpr double kBvhCutoff_Hz = 10.0;  // zero-phase low-pass of the joints' positions (marker jitter)
inline constexpr double kBvhRootTolerance_m = 0.8e-3;  // the root keeps this close to the clip's at every frame
inline constexpr double kBvhRootCorrection_s = 0.008;  // width (sigma) of the corrections that keep it there
inline constexpr double kBvhHold_s = 2.5;  // still first frame before the clip
inline constexpr double kBvhEase_s = 1.0;  // its clock ramps 0 -> 1 (and 1 -> 0 at the end) over this time

// The clip's own time at simulation time t (s): 0 while held, then eased in; t - kBvhHold_s - kBvhEase_s / 2 in
// the middle; the clip's duration once eased out.
double bvh_clip_time(double t_s, double clip_duration_s);
// d(clip time)/dt at simulation time t: 0 while held, 1 in the middle.
double bvh_clock_rate(double t_s, double clip_duration_s);

// Reads the BVH file, maps its joints to the seven segments and returns a plan that reproduces it. `body`
// receives the skeleton's lengths and toe yaws; its sensor mountings (drawn on the joints' frames) are restated
// relative to the calibration frames. Joint names: CMU ASF (lfemur, ltibia, lfoot,
// ltoes), CMU cgspeed / bvh11 (LeftHip, LeftKnee, LeftAnkle, LeftToe) or Xsens MVN (LeftUpLeg, LeftLeg,
// LeftFoot, LeftToe). Throws InputError naming the file when it cannot be used.
MotionPlan bvh_motion_plan(const std::string& path, Body& body, std::optional<double> duration_s);

}  // namespace mmocap::sim
