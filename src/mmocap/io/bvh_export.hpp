#pragma once
// BVH export of an estimated lower-body motion (docs/REPORTS.md, "BVH export"), for Blender and other
// animation tools: the skeleton from the body file, each segment's orientation q_WB and the root's displacement.
//
// Conventions of the file written:
//  - Y up: the file frame F has F_x = W_y (left), F_y = W_z (up), F_z = W_x (forward at the start), so the
//    subject faces +F_z in the rest pose, as in Xsens MVN's BVH files. W = q_WF * F with the readers' mapping
//    (io/bvh.hpp, q_zup_from_yup).
//  - Length unit: metres by default (Blender imports them at true size with its default scale 1), centimetres
//    on request (what MotionBuilder-style tools expect).
//  - Joints are named after mmocap's segments: ROOT pelvis (at the root, the midpoint of the hip joints), then
//    per leg thigh_<s> (hip), shank_<s> (knee), foot_<s> (ankle), and an End Site at the toe tip (on the sole,
//    length - heel_to_ankle ahead of the ankle). Each BVH joint frame is its segment frame B with F's axis names:
//    the rest pose (all angles 0) is the calibration pose (N-pose, docs/CONVENTIONS.md).
//  - Channels: the root has Xposition Yposition Zposition Zrotation Xrotation Yrotation, the others Zrotation
//    Xrotation Yrotation: intrinsic Euler angles in degrees, q_parent_joint = Rz * Rx * Ry. Angles are unwrapped
//    from frame to frame (no 360 degree jumps), so that an animation tool interpolates them smoothly.
//  - The root's position is p_W_root raised by the standing height (mean over both legs of thigh + shank +
//    ankle_height), so that the soles stand on the floor F_y = 0 at the start, where W's origin is the root.
//  - Frames are evenly spaced (BVH has one Frame Time): at the trajectory's median rate, or the rate asked for,
//    from its first to its last time stamp; positions are interpolated linearly and orientations by slerp.
//    A NaN position or orientation holds the last valid one (identity / the start before any).

#include <string>

#include "mmocap/core/body.hpp"
#include "mmocap/core/trajectory.hpp"
#include "mmocap/core/progress.hpp"

namespace mmocap {

enum class BvhExportUnit { metre, centimetre };

struct BvhExportOptions {
  BvhExportUnit unit = BvhExportUnit::metre;
  double frame_rate_hz = 0.0;   // 0: the trajectory's own rate (1 / median time step)
  bool stand_on_floor = true;   // raise the root by the standing height (see above)
};

// Standing height of the root above the soles in the calibration pose, metres.
double standing_height(const Body& body);

// The BVH text. Throws InputError naming `source` when the trajectory has no orientations for all seven
// segments (columns <seg>_q{w,x,y,z}), fewer than two samples, or a frame rate that is not positive.
std::string make_bvh(const Trajectory& traj, const Body& body, const std::string& source,
                     const BvhExportOptions& options = {}, Progress* progress = nullptr);

// make_bvh written atomically to `path` (an existing file only with overwrite).
void write_bvh(const Trajectory& traj, const Body& body, const std::string& source, const std::string& path,
               bool overwrite, const BvhExportOptions& options = {}, Progress* progress = nullptr);

}  // namespace mmocap
