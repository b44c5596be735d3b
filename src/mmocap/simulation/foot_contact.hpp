#pragma once
// The rolling foot: a rigid sole with a rounded heel and a rounded forefoot (ball-and-toe rocker), each a circular
// arc tangent to the flat sole. A foot on the ground is described by its footprint (where the flat foot stands)
// and one roll angle: > 0 the foot rolls on the heel arc toe-up (heel strike), 0 it stands flat, < 0 it rolls on
// the forefoot arc heel-up (heel off to toe off). Rolling is without slipping: the material point of the sole that
// touches the ground has zero velocity, and the contact point travels heel -> toe as the roll angle goes from
// positive through zero to negative (walking forward; backward walking runs the angle the other way).
//
// Frames: the foot frame B has its origin at the ankle, x forward along the foot, z up when flat
// (docs/CONVENTIONS.md); the sole lies ankle_height below the ankle, the heel heel_to_ankle behind it.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mmocap/core/body.hpp"

namespace mmocap::sim {

// Where a foot stands when flat: the ground point below the ankle (z = 0) and the foot's heading.
struct Footprint {
  Eigen::Vector2d ground_W = Eigen::Vector2d::Zero();  // metres, in W's horizontal plane
  double heading_rad = 0.0;                             // angle of the foot's x axis from W's X, about Z
};

// Sole geometry in the foot frame's sagittal plane (x forward, z up, origin at the ankle).
struct SoleProfile {
  double ankle_height_m = 0.08;
  double heel_x_m = -0.0625;     // heel tip
  double toe_x_m = 0.1875;       // toe tip
  double heel_radius_m = 0.035;  // radius of the heel arc
  double heel_tangent_x_m = 0.0; // where the heel arc meets the flat sole
  double toe_radius_m = 0.05;    // radius of the forefoot arc
  double toe_tangent_x_m = 0.0;  // where the forefoot arc meets the flat sole (the ball of the foot)
};

// A sole for a foot of the body: heel arc from 1.5 cm in front of the heel, forefoot arc from the ball
// (75 % of the length from the heel).
SoleProfile make_sole(const FootGeometry& foot);

struct FootOnGround {
  Eigen::Vector3d p_W_ankle;
  Eigen::Quaterniond q_W_foot;
  Eigen::Vector2d forward_W;    // the footprint's heading direction
  Eigen::Vector3d p_W_contact;  // the sole's point on the ground (the rolling contact, or the flat foot's
                                // centre of pressure, which the caller moves heel -> toe)
};

// The foot at a roll angle on its footprint (radians; > 0 toe up on the heel arc, < 0 heel up on the forefoot
// arc). For roll == 0 p_W_contact is the point below the ankle.
FootOnGround foot_on_ground(const Footprint& fp, double roll_rad, const SoleProfile& sole);

// Orientation of a foot with a heading (about Z) and a roll/pitch angle with the same sign as above
// (toe up > 0): q = Rz(heading) * Ry(-roll).
Eigen::Quaterniond foot_orientation(double heading_rad, double roll_rad);

// The same orientation with the heading's direction and the roll's cosine and sine, all from the two half-angle
// sine-cosine pairs the quaternion needs (pose evaluation, three times a sample, used to take five or more).
struct FootTurn {
  Eigen::Quaterniond q_W_foot;
  Eigen::Vector2d forward_W;  // (cos heading, sin heading)
  double cos_roll = 1.0, sin_roll = 0.0;
};
FootTurn foot_turn(double heading_rad, double roll_rad);

}  // namespace mmocap::sim
