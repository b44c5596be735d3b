#pragma once
// Body kinematics (paper II.A and eqs. 1-3): segment orientations in the world frame W from the sensors'
// orientations and their mountings, and the positions of the joints and of the soles relative to the root.
//
// Frames (docs/CONVENTIONS.md): W is Z up, X forward at the start, Y left, and is the filter's earth frame E
// turned about Z by the initial heading: q_WB = q_WE * q_ES * q_SB with q_SB = q_BS^-1.
// The paper writes eqs. 1-2 passively (V_t = q^-1 * V_0 * q) in a Z-down frame; here v_W = q_WB * v_B with
// thigh hip->knee = [0, 0, -L_thigh] and shank knee->ankle = [0, 0, -L_shank] in B.
//
// Everything here is a pure function of an immutable KinematicModel and one frame's orientations, with no heap
// allocation, so that the streaming pipeline can call it per frame.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <cstddef>

#include "mmocap/core/body.hpp"
#include "mmocap/core/segment.hpp"

namespace mmocap::kinematics {

using Orientations = std::array<Eigen::Quaterniond, kSegmentCount>;  // indexed by index(Segment)

// The most points a sole may be sampled with.
inline constexpr std::size_t kMaxSolePoints = 64;

// How the sole is modelled for the rolling contact (docs/METHOD.md, "Contact point"). A foot does not pivot
// about its ankle: it rolls on a rounded heel at heel strike, stands flat, and rolls over the forefoot (the
// metatarsal heads) from heel-off to toe-off. The sole is therefore a flat stretch ankle_height below the ankle
// between two circular arcs tangent to it: the heel arc and the forefoot arc. Both arcs are sampled every
// step_rad of roll; the contact point is the sample lowest in W. The defaults are anatomical round numbers
// (heel radius 3.5 cm, forefoot radius 5 cm, ball of the foot at 75 % of the length from the heel). A radius of
// 0 gives a sharp corner there (heel tip or toe tip). The sole runs along the foot's long axis, turned from B's x
// by FootGeometry::toe_yaw_rad.
struct SoleParams {
  double heel_radius_m = 0.035;        // radius of the heel arc, m
  double heel_flat_offset_m = 0.027;   // the heel arc meets the flat sole this far in front of the heel tip, m
  double forefoot_radius_m = 0.05;     // radius of the forefoot arc, m
  double ball_fraction = 0.75;         // the forefoot arc meets the flat sole here, fraction of heel -> toe tip
  double heel_arc_max_rad = 0.7;       // the heel arc is sampled up to this roll (toe up), rad
  double forefoot_arc_max_rad = 1.4;   // the forefoot arc up to this roll (heel up), rad
  double step_rad = 0.05;              // sample spacing along both arcs, rad
};

// The immutable geometry the per-frame kinematics needs, built once from a Body.
struct KinematicModel {
  std::array<Eigen::Vector3d, 2> p_pelvis_hip;    // hip joint centre in the pelvis frame, per Side
  std::array<Eigen::Vector3d, 2> v_thigh_knee;    // hip -> knee in the thigh frame, per Side
  std::array<Eigen::Vector3d, 2> v_shank_ankle;   // knee -> ankle in the shank frame, per Side
  std::array<std::array<Eigen::Vector3d, kMaxSolePoints>, 2> p_foot_sole;  // sole samples in the foot frame
  std::size_t sole_points = 2;
};

KinematicModel make_kinematic_model(const Body& body, const SoleParams& sole = {});

// The heading turn that makes W from E: the rotation about Z that takes the pelvis' forward axis (x of B) in E
// onto +X. q_EB_pelvis is the pelvis segment's orientation in E at the start.
Eigen::Quaterniond calc_heading_W_from_E(const Eigen::Quaterniond& q_EB_pelvis);

// How each sensor's earth frame E is turned into W.
enum class HeadingReference : std::uint8_t {
  // Every sensor by its own heading at the calibration pose: each segment faces +X there, as CONVENTIONS.md's
  // B frames do. Sensors whose magnetometers a floor disturbs (or that run without one) each have their own
  // earth frame, turned from the others by a constant yaw (on neura-s02 up to 180 degrees at a shank).
  per_sensor,
  // Every sensor by the pelvis' heading: one common earth frame, for magnetometers that all see the same field
  // and mountings that say how each segment is turned at the start (a simulation's true ones, say).
  pelvis,
};

// W from each sensor's E, given q_ES at the calibration pose (a sample where the subject stands in it, e.g.
// the first): calc_heading_W_from_E of every segment's (per_sensor) or of the pelvis' (pelvis) orientation.
std::array<Eigen::Quaterniond, kSegmentCount> calc_headings_W_from_E(
    const std::array<Eigen::Quaterniond, kSegmentCount>& q_ES_calibration_pose,
    const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS,
    HeadingReference reference = HeadingReference::per_sensor);

// q_WB = q_WE[i] * q_ES * q_SB for each segment i. q_BS[i] is how sensor i sits on segment i.
void calc_segment_orientations(const std::array<Eigen::Quaterniond, kSegmentCount>& q_ES,
                               const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS,
                               const std::array<Eigen::Quaterniond, kSegmentCount>& q_WE, Orientations& q_WB);

// One leg's chain relative to the root, in W (metres).
struct LegPose {
  Eigen::Vector3d hip = Eigen::Vector3d::Zero();
  Eigen::Vector3d knee = Eigen::Vector3d::Zero();
  Eigen::Vector3d ankle = Eigen::Vector3d::Zero();  // eq. 3 with the hip offset: hip + V_thigh + V_shank
  std::size_t lowest_sole_point = 0;                // index into the model's sole samples
  Eigen::Vector3d contact = Eigen::Vector3d::Zero(); // the lowest sole point: the rolling contact point
};

struct BodyPose {
  std::array<LegPose, 2> legs;  // indexed by index(Side)
  const LegPose& leg(Side s) const { return legs[index(s)]; }
};

// Joint and contact positions relative to the root (the midpoint of the hips), in W.
BodyPose calc_body_pose(const KinematicModel& model, const Orientations& q_WB);

// A sole sample of one foot, relative to the root in W, for a pose that has already been computed (its ankle).
Eigen::Vector3d calc_sole_point(const KinematicModel& model, const Orientations& q_WB, const LegPose& leg,
                                Side side, std::size_t point);

// A point fixed to a segment (p_B in its frame B, origin at the proximal joint; the pelvis' at the root), e.g.
// its sensor, relative to the root in W, for a computed pose.
Eigen::Vector3d calc_segment_point(const BodyPose& pose, const Orientations& q_WB, Segment seg,
                                   const Eigen::Vector3d& p_B);

}  // namespace mmocap::kinematics
