#pragma once
// The kinematic body of the simulator: a motion plan (smooth tracks for the root and pelvis, and for each foot a
// sequence of ground contacts and free movements) and its evaluation at any time into the pose of all seven
// segments. The chain closes exactly: the hips follow from the pelvis, the ankles from the feet, and thigh and
// shank from two-link inverse kinematics with the true (constant) lengths.
//
// Frames (docs/CONVENTIONS.md): W has Z up, X forward at the start, Y left, origin at the root's first position.
// Each segment frame B has its origin at the segment's proximal joint (pelvis: the root; thigh: hip; shank:
// knee; foot: ankle) and is aligned with W in the upright standing pose.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "mmocap/core/body.hpp"
#include "mmocap/core/segment.hpp"
#include "mmocap/core/trajectory.hpp"
#include "mmocap/simulation/foot_contact.hpp"
#include "mmocap/simulation/track.hpp"

namespace mmocap::sim {

// One stretch of a foot's time line.
struct FootInterval {
  enum class Mode { stance, free };
  double t_begin_s = 0.0;  // the interval holds on [t_begin_s, next interval's t_begin_s)
  Mode mode = Mode::stance;

  // stance: the foot rolls on its footprint by `roll` (radians, > 0 toe up on the heel, < 0 heel up).
  Footprint footprint;
  Track roll;
  double flat_begin_s = 0.0;  // while flat, the centre of pressure moves heel -> toe from flat_begin to flat_end
  double flat_end_s = 0.0;    // (equal: it stays below the ankle)

  // free: ankle position (W, metres; relative to the root's position when relative_to_root) plus a ground
  // clearance bump of clearance_m * 64 s^3 (1 - s)^3 on z over [t_begin_s, bump_end_s]; foot heading about Z and
  // foot pitch (same sign as roll), radians.
  Track x, y, z, heading, pitch;
  bool relative_to_root = false;
  double clearance_m = 0.0;
  double bump_end_s = 0.0;
  bool bump_early = false;  // the bump peaks at 3/8 of the interval (s^3 (1 - s)^5): a running swing's heel kick
};

struct PhaseMark {
  double t_begin_s = 0.0;
  Phase phase = Phase::stand;
};

struct BodyState;

// A motion that is not built from tracks but given from outside (optical motion capture): evaluate() asks it for
// the pose. It must be C2 in time and closed (segment lengths of the body it was made for).
class ExternalMotion {
 public:
  virtual ~ExternalMotion() = default;
  virtual BodyState pose(double t_s) const = 0;
};

struct MotionPlan {
  Track root_x, root_y, root_z;                    // root position in W, metres
  Track pelvis_yaw, pelvis_pitch, pelvis_roll;     // q_W_pelvis = Rz(yaw) Ry(pitch) Rx(roll), radians
  // The settle from the straight-legged calibration pose into a slightly flexed stance: the root is lowered by
  // settle_drop_m * S(s)^2 with S a C2 smoothstep over [settle_begin_s, settle_end_s]. The square makes the knee
  // angle (which grows like the square root of the lowering) a smooth function of time.
  double settle_begin_s = 0.0;
  double settle_end_s = 0.0;
  double settle_drop_m = 0.0;
  std::array<std::vector<FootInterval>, 2> feet;  // by index(Side); the first interval holds from -infinity
  std::vector<PhaseMark> phases;                  // sorted by time; the first holds from -infinity
  double duration_s = 0.0;
  std::shared_ptr<const ExternalMotion> external;  // when set, it is the motion (the tracks are unused)
};

// Everything the simulator knows about the body at one instant.
struct BodyState {
  Eigen::Vector3d p_W_root = Eigen::Vector3d::Zero();
  std::array<Eigen::Quaterniond, kSegmentCount> q_WB;
  std::array<Eigen::Vector3d, kSegmentCount> p_W_origin;  // each segment frame's origin
  std::array<bool, 2> contact{};                           // foot on the ground, by index(Side)
  std::array<Eigen::Vector3d, 2> p_W_contact;              // the sole's ground point (valid while in contact)
  std::array<double, 2> knee_flexion_rad{};
  bool overstretched = false;  // a leg could not reach its ankle (a planning error; tests check it never is)
  Phase phase = Phase::stand;
};

// The root's height in the upright calibration pose: the legs straight, the feet flat below the hips.
double upright_root_height(const Body& body);

// The root height (without the settle term) at time t, as evaluate() uses it.
double root_height(const MotionPlan& plan, double t_s);

Eigen::Quaterniond pelvis_orientation(const MotionPlan& plan, double t_s);

// Pose of a foot at time t: ankle position, orientation, and whether (and where) it touches the ground.
struct FootState {
  Eigen::Vector3d p_W_ankle;
  Eigen::Quaterniond q_W_foot;
  bool contact = false;
  Eigen::Vector3d p_W_contact = Eigen::Vector3d::Zero();
  double heading_rad = 0.0;
  Eigen::Vector2d forward_W = Eigen::Vector2d::UnitX();  // (cos heading, sin heading)
};
FootState foot_state(const MotionPlan& plan, const Body& body, Side side, double t_s);

BodyState evaluate(const MotionPlan& plan, const Body& body, double t_s);

Phase phase_at(const MotionPlan& plan, double t_s);

}  // namespace mmocap::sim
