#pragma once
// The body model of the paper's Section II.A: seven segments, their lengths as a tape measure gives them, and
// how each sensor sits on its segment. Immutable once built; per-frame state lives elsewhere.
//
// Frames (docs/CONVENTIONS.md): each segment frame B has its origin at the proximal joint and, in the upright
// calibration pose, x forward, y left, z up. Hip joints sit at [0, +-hip_width/2, 0] in the pelvis frame
// (+ left); a thigh spans hip -> knee = [0, 0, -thigh_length] in B, a shank knee -> ankle = [0, 0, -shank_length];
// a foot's origin is the ankle, its sole ankle_height below, its heel heel_to_ankle behind the ankle.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>

#include "mmocap/core/segment.hpp"

namespace mmocap {

struct FootGeometry {
  double ankle_height_m = 0.08;    // ankle joint centre above the sole
  double length_m = 0.25;          // heel to toe tip
  double heel_to_ankle_m = 0.0625; // heel to the point under the ankle, along the foot (default length / 4)
  // The foot's long axis (heel -> toe) in its frame B, turned about z from B's x by this (+ towards y, left),
  // rad. B faces forward at the calibration pose; a foot that stood turned out there (toe-out) has its sole at
  // an angle to it. 0: the foot stood straight.
  double toe_yaw_rad = 0.0;
};

struct Leg {
  double thigh_length_m = 0.45;  // hip joint centre to knee joint centre
  double shank_length_m = 0.43;  // knee joint centre to ankle joint centre
  FootGeometry foot;
};

// How a sensor sits on its segment. Either part may be unknown: q_BS is then found by calibration from the
// recording, and the position defaults to mid-segment (default_sensor_position).
struct SensorMounting {
  std::optional<Eigen::Quaterniond> q_BS;   // sensor frame S to segment frame B (unit)
  std::optional<Eigen::Vector3d> p_B_sensor; // sensor origin in B, metres
};

struct Body {
  double hip_width_m = 0.22;  // distance between the two hip joint centres
  std::array<Leg, 2> legs;    // indexed by index(Side)
  std::array<SensorMounting, kSegmentCount> sensors;  // indexed by index(Segment)

  const Leg& leg(Side s) const { return legs[index(s)]; }
  Leg& leg(Side s) { return legs[index(s)]; }
  const SensorMounting& sensor(Segment s) const { return sensors[index(s)]; }
  SensorMounting& sensor(Segment s) { return sensors[index(s)]; }
  // Every sensor's q_BS is known (no calibration needed).
  bool has_all_mountings() const;
};

// Hip joint centre of a leg in the pelvis frame: [0, +-hip_width/2, 0].
Eigen::Vector3d hip_in_pelvis(const Body& body, Side side);

// Where a sensor sits when the body file does not say: pelvis origin for the pelvis, mid-segment on the axis
// for thigh and shank, above the middle of the sole's length at ankle height for a foot.
Eigen::Vector3d default_sensor_position(const Body& body, Segment seg);

// The sensor's position in B: the mounting's, or default_sensor_position.
Eigen::Vector3d sensor_position(const Body& body, Segment seg);

}  // namespace mmocap
