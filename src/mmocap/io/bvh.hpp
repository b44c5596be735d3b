#pragma once
// Biovision Hierarchy (BVH) motion files: a joint hierarchy (offsets and channel order per joint), then one line
// of channel values per frame. Used as a peer estimate (Xsens MVN's BVH export) and as the source of truth
// motions for the simulator (CMU clips). docs/FORMATS-REAL.md says what is read and how the frames map.
//
// Frames and units. A BVH file has its own fixed frame F (usually Y up; which horizontal axis is forward is the
// file's business) and its own length unit (cm, mm, m or inches; the file does not say which). Everything that
// this header's parse/calc functions return is in F and in the file's unit. The conversion helpers at the end
// (BvhAxes, to_world) turn a pose into W-style axes (Z up) and metres.
//
// Semantics that readers disagree on, as mmocap reads them:
//  - Rotation channels are Euler angles in degrees, applied in the order the CHANNELS line lists them, each
//    about the joint's own, already rotated axes (intrinsic): "Zrotation Xrotation Yrotation" gives
//    q_parent_joint = Rz(a) * Rx(b) * Ry(c). That is every mainstream exporter's meaning (MVN, CMU, Motion Builder).
//  - A joint's local translation is its OFFSET, except that an axis with a position channel takes the channel's
//    value instead (the CMU clips write the first frame's root position as the root OFFSET, so adding would
//    count it twice; MVN writes a zero root OFFSET, where either reading agrees).
//  - "End Site" blocks become joints without channels, named "<parent>_EndSite", so that toe tips and the like
//    have positions too.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mmocap {

enum class BvhChannel : std::uint8_t { x_position, y_position, z_position, x_rotation, y_rotation, z_rotation };

// "Xposition", "Zrotation", ...: as a BVH file writes it.
std::string_view name(BvhChannel c);

struct BvhJoint {
  std::string name;
  std::optional<std::size_t> parent;     // index into BvhClip::joints; none for the root
  Eigen::Vector3d offset_F = Eigen::Vector3d::Zero();  // from the parent joint, in the parent's frame, file units
  std::vector<BvhChannel> channels;      // in the file's order (empty for an end site)
  std::size_t first_channel = 0;         // where this joint's values start in a frame's row
  bool end_site = false;                 // an "End Site" block (no channels, no children)
  std::size_t line = 0;                  // 1-based line of its ROOT/JOINT/End Site keyword, for messages
};

struct BvhClip {
  std::string source;                 // the file, for messages
  std::vector<BvhJoint> joints;       // in file order: every parent comes before its children; [0] is the root
  std::size_t channel_count = 0;      // values per frame
  double frame_time_s = 0;            // the file's "Frame Time", seconds (1e-4 to 1: 1 Hz to 10 kHz)
  std::vector<double> values;         // frame_count() x channel_count, row-major, as written (degrees, file units)

  std::size_t frame_count() const { return channel_count == 0 ? 0 : values.size() / channel_count; }
  // One frame's channel values (channel_count of them).
  std::span<const double> frame(std::size_t i) const;
  // Index of the joint with that name (exact, case-sensitive); none if absent.
  std::optional<std::size_t> find_joint(std::string_view joint_name) const;
  // Same, but throws InputError naming the file and the joint when it is absent.
  std::size_t require_joint(std::string_view joint_name) const;
  // Time stamp of frame i, seconds from the first frame: i * frame_time_s (computed, not accumulated).
  double time_s(std::size_t i) const { return static_cast<double>(i) * frame_time_s; }
};

// Reads a BVH file. Throws InputError "FILE:LINE: what was expected" for anything it cannot read: a missing or
// misplaced keyword or brace, an unknown channel name, a wrong number of values, a value that is not a finite
// number, a frame count that does not match "Frames:" or that the file's size cannot hold, a frame time outside
// 0.1 ms to 1 s, duplicate joint names, a file that is not a regular file or is over 1 GiB (io/input_limits.hpp).
BvhClip read_bvh(const std::string& path);
// Same, from text; `source` names it in messages.
BvhClip parse_bvh(std::string_view text, const std::string& source);

// A joint's pose in the file frame F: p_F (file units) and q_FJ (the joint's frame J to F). J is the BVH joint
// frame, whose axes are F's in the rest pose (all angles zero): not mmocap's segment frame B.
struct BvhPose {
  Eigen::Vector3d p_F = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_FJ = Eigen::Quaterniond::Identity();
};

// Local rotation of one joint at one frame (parent joint frame to this joint's frame), from its rotation
// channels in their order; identity for a joint without rotation channels.
Eigen::Quaterniond calc_local_rotation(const BvhClip& clip, std::size_t joint, std::size_t frame);

// Every joint's global pose at one frame (forward kinematics down the hierarchy), indexed like clip.joints.
std::vector<BvhPose> calc_global_poses(const BvhClip& clip, std::size_t frame);

// Every joint's global pose at every frame: [frame][joint].
std::vector<std::vector<BvhPose>> calc_all_global_poses(const BvhClip& clip);

// The rest pose (all channel values zero, translations = OFFSETs): positions in F, file units.
std::vector<Eigen::Vector3d> calc_rest_positions(const BvhClip& clip);

// ---- conversion to metres and Z up --------------------------------------------------------------------------

enum class BvhLengthUnit : std::uint8_t { metre, centimetre, millimetre, inch };

// Metres per file unit: 1, 0.01, 0.001, 0.0254.
double metres_per_unit(BvhLengthUnit unit);

// The unit that makes the rest pose's vertical extent (max - min of the `up_axis` coordinate over all joints,
// end sites included) a human's: 0.4 m to 2.5 m, trying metre, centimetre, millimetre in that order. None when
// no unit fits (a clip of something else, or inches: pass the unit explicitly then).
std::optional<BvhLengthUnit> guess_length_unit(const BvhClip& clip, int up_axis = 1);

// How F maps onto a Z-up world: p_W = metres_per_unit * R_WF * p_F, q_WJ = q_WF * q_FJ.
struct BvhAxes {
  Eigen::Quaterniond q_WF = Eigen::Quaterniond::Identity();  // rotation F -> W (a proper rotation)
  double metres_per_unit = 1.0;
};

// The usual Y-up file onto Z up by a cyclic permutation: W_x = F_z, W_y = F_x, W_z = F_y. This is the mapping
// the gait toolbox uses for Xsens MVN files (MVN: the subject faces +F_z at rest, +F_x is left), so that there
// W_x is the rest pose's forward and W_y its left, as in docs/CONVENTIONS.md.
Eigen::Quaterniond q_zup_from_yup();

// BvhAxes for a Y-up file in the given unit (q_zup_from_yup()).
BvhAxes yup_axes(BvhLengthUnit unit);

// A pose in W axes and metres. The joint frame J is carried along unchanged (q_WJ = q_WF * q_FJ).
struct WorldPose {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();   // metres
  Eigen::Quaterniond q_WJ = Eigen::Quaterniond::Identity();
};
WorldPose to_world(const BvhPose& pose, const BvhAxes& axes);
std::vector<WorldPose> to_world(const std::vector<BvhPose>& poses, const BvhAxes& axes);

}  // namespace mmocap
