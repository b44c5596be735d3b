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
// Time: the clip is preceded by 2.5 s holding its first frame with a foot down and eased in (its clock accelerates
// from rest over 1 s, or less where the foot leaves the floor sooner), and eased out in the same way at its last
// frame with a foot down, so that every velocity and acceleration is continuous and no flight is slowed
// (BvhClock).
// Contacts and phases come from the clip's kinematics (heel and ball of each foot near their flat heights and
// slow, with hysteresis and minimum durations; flight only when no foot is down for a while and the root falls
// freely); docs/SIMULATOR.md gives the rule and its numbers.

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <string>

#include "mmocap/core/body.hpp"
#include "mmocap/simulation/motion.hpp"

namespace mmocap::sim {

inline constexpr double kBvhCutoff_Hz = 10.0;  // zero-phase low-pass of the joints' positions (marker jitter)
inline constexpr double kBvhRootTolerance_m = 0.8e-3;  // the root keeps this close to the clip's at every frame
inline constexpr double kBvhRootCorrection_s = 0.008;  // width (sigma) of the corrections that keep it there
inline constexpr double kBvhHold_s = 2.5;  // still first frame before the clip
inline constexpr double kBvhEase_s = 1.0;  // its clock ramps 0 -> 1 (and 1 -> 0 at the end) over this time ...
inline constexpr double kBvhShortEase_s = 0.5;  // ... or a third of a shorter clip, but at least this long

inline constexpr double kBvhGlitch_mps2 = 60.0;  // a hip midpoint thrown out and back this hard is a glitch

// Single-frame capture glitches in a path sampled every frame_time_s (the hip midpoint, metres): frames whose
// second difference exceeds kBvhGlitch_mps2 with both neighbours' pointing the other way by more than a quarter
// of its size (the point thrown out and back in one frame, as in 09_03 at frame 110 of the file).
// A real impact changes the velocity once and does not come back. The simulator replaces such a frame's joints
// by their neighbours' mean.
std::vector<std::size_t> bvh_glitch_frames(const std::vector<Eigen::Vector3d>& p_m, double frame_time_s);

// The ease-in (and ease-out) time of a clip of that duration: kBvhEase_s, or a third of a clip shorter than
// 3 s (a run of 1.4 s would otherwise be slowed down over most of its length), at least kBvhShortEase_s.
double bvh_ease_s(double clip_duration_s);

// The clock of a BVH clip: simulation time -> the clip's own time. The clip's frame at begin_s is held for
// kBvhHold_s, the clock accelerates from rest over ease_in_s (simulation time), runs at the clip's pace, and comes
// to rest at end_s over ease_out_s; end_s is held from then on. A changing clock rate r scales the clip's
// accelerations by r^2 and adds r' times its velocity, which a flight cannot have (the root would no longer fall
// as the clip's does), so both ramps lie where a foot is on the floor: begin_s is the clip's first frame with a
// foot down, end_s its last, and each ramp covers (ease / 2 of clip time) at most its contact (docs/SIMULATOR.md).
struct BvhClock {
  double begin_s = 0.0;              // clip time of the held first frame, s
  double end_s = 0.0;                // clip time of the held last frame, s
  double ease_in_s = kBvhEase_s;     // simulation time of the ramp 0 -> 1
  double ease_out_s = kBvhEase_s;    // simulation time of the ramp 1 -> 0
  // Simulation time at which the last frame is reached (and held from then on).
  double end_of_clip_s() const { return kBvhHold_s + (end_s - begin_s) + 0.5 * (ease_in_s + ease_out_s); }
  // The clip's time at simulation time t: begin_s while held, then eased in; begin_s + t - kBvhHold_s -
  // ease_in_s / 2 in the middle; end_s once eased out.
  double clip_time(double t_s) const;
  // d(clip time)/dt at simulation time t: 0 while held, 1 in the middle.
  double rate(double t_s) const;
};

// How to read a clip where the file does not say (`mmocap simulate --bvh-unit, --bvh-up, --bvh-start,
// --bvh-end`); each left unset is inferred (io/bvh_legs.hpp).
struct BvhOptions {
  std::optional<double> metres_per_unit;   // none: from the legs' length (m, cm, mm, inch or CMU ASF units)
  std::optional<int> up_axis;              // 1 (Y) or 2 (Z); none: the axis the rest pose's legs hang along
  std::optional<std::size_t> start_frame;  // first frame used (0-based); none: 1 if frame 0 is a T-pose, else 0
  std::optional<std::size_t> end_frame;    // frames from this one on are dropped; none: keep all
};

// Reads the BVH file, maps its joints to the seven segments and returns a plan that reproduces it. `body`
// receives the skeleton's lengths and toe yaws; its sensor mountings (drawn on the joints' frames) are restated
// relative to the calibration frames. The legs are found by the naming conventions of io/bvh_legs.hpp (CMU
// ASF and cgspeed, 3ds Max, Xsens MVN, Mixamo, Bandai-Namco, DAZ/Poser). Throws InputError naming the file
// (and the joint it looked for) when it cannot be used.
MotionPlan bvh_motion_plan(const std::string& path, Body& body, std::optional<double> duration_s,
                           const BvhOptions& options = {});

// The clock of a plan made by bvh_motion_plan; nullptr for any other plan.
const BvhClock* bvh_clock(const MotionPlan& plan);

}  // namespace mmocap::sim
