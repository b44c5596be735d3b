#pragma once
// Global displacement of the root (paper II.C), pattern-aware: the body chain while a foot is on the ground,
// integration of the root's acceleration while none is. Streaming, one update() per frame, no allocation.
//
// On the ground (eqs. 9-10, with the foot in the chain; docs/METHOD.md, "Walking"): the support leg's contact
// point is what stays fixed in W. It is the lowest sole point (kinematics::calc_body_pose), so it rolls from
// heel to toe; the increment over one frame is taken for the same material sole point at both ends,
//     p_root(t) = p_root(t-1) - (c_k(t) - c_k(t-1)),   c_k = that sole point relative to the root,
// which is eq. 10 with V_hip = hip + V_thigh + V_shank + the foot's ankle -> sole vector; plus
// support_slide_W dt where the foot's own strapdown says the contact slides (slide_fresh_s). A change of support
// leg or of contact point changes only which point is differenced next: the position never jumps.
// The vertical is in addition pulled towards the floor under the support contact (time constant
// floor_time_constant_s), so that height does not random-walk over many steps and a landing's vertical drift
// fades; the floor is where the first support contact stood.
//
// In flight (eq. 8): S_t = S_{t-1} + (v_{t-1} + a_{t-1} dt / 2) dt, v_t = v_{t-1} + a_{t-1} dt, in W with
// gravity removed; here with the acceleration taken as linear between the two samples,
// S_t = S_{t-1} + v_{t-1} dt + (2 a_{t-1} + a_t) dt^2 / 6, v_t = v_{t-1} + (a_{t-1} + a_t) dt / 2, which is
// the same for a constant acceleration and one order better at take-off, where it changes fast. The take-off velocity is the chain's: while on the ground a complementary filter tracks
// the chain's position with the root's measured acceleration as input (bandwidth velocity_bandwidth_hz), and
// its velocity at take-off starts the integration. At touch-down the chain takes over from the integrated
// position (re-anchored on the landing foot), again without a jump.

#include <Eigen/Core>

#include "mmocap/core/segment.hpp"
#include "mmocap/core/trajectory.hpp"
#include "mmocap/kinematics/body_kinematics.hpp"

namespace mmocap::displacement {

struct DisplacementParams {
  double floor_time_constant_s = 0.2;   // vertical pull towards the floor; <= 0 turns it off, s (docs/METHOD.md)
  // Complementary filter that gives the take-off velocity, Hz: below it the chain's velocity, above it the
  // integrated acceleration. The chain's velocity is as long as the body file's legs (a 1 cm tape-measure error
  // is 2 % of a 1.5 m/s take-off), the acceleration's error over a 0.5 s push-off is smaller; at 1 Hz the
  // push-off comes mostly from the accelerometer. Forward jumps, X RMSE (reproduce, seeds 1-5 / 11-20): 2 Hz
  // 0.022 / 0.034 m, 1 Hz 0.010 / 0.024 m (docs/METHOD.md).
  double velocity_bandwidth_hz = 1.0;
  // A pelvis accelerometer sample with an axis at or beyond this has clipped at the sensor's range (16 g,
  // 157 m/s^2, on most body-worn MEMS): it is no measurement of the root's acceleration along that axis. The
  // pipeline holds the last unclipped one instead, as for a dropped sample (the gait pattern and this stage; INT
  // takes the sample as read), and at the next measured sample on the ground (or the first ground frame after an
  // airborne stretch with such a sample) the take-off filter takes the chain's velocity over that frame along
  // the clipped axes. A single clipped push-off sample of CMU 83_45 turned its take-off velocity by 2.5 m/s
  // (docs/METHOD.md, "A clipped pelvis sample is no measurement"), m/s^2.
  double pelvis_saturation_mps2 = 150.0;
  // The support foot rolls off: its rate about W's horizontal axes rises through this (heel-off, the foot
  // turning over its toe). If the root takes off within takeoff_lookback_s of it, the flight starts from the
  // state at the roll-off, carried by the measured acceleration, not from the chain's in between: the chain
  // stands on a rigid sole at a toe that leaves the ground before the pelvis reads free fall (docs/METHOD.md,
  // "Take-off at the roll-off"). From a stance on one foot or on both: a two-footed jump rolls off over the toes
  // too. <= 0 turns it off, rad/s.
  double takeoff_roll_rate_radps = 6.0;
  double takeoff_lookback_s = 0.12;  // the longest roll-off -> take-off stretch carried so, s
  // The support foot slides (issue 12, session 13; docs/METHOD.md, "A sliding support foot"): its own strapdown
  // (FootIns, from rest) says its sensor moves otherwise than the chain has it turn about the fixed contact. The
  // pipeline passes that difference (DisplacementInput::support_slide_W, horizontal) while the strapdown left rest
  // less than slide_fresh_s ago (its error is then millimetres), the foot turns slower than slide_max_rate_radps
  // (a flat foot, not a roll-off over the sole model's forefoot) and the difference is at least slide_min_mps
  // (below it the chain's and the strapdown's own errors). slide_fresh_s <= 0 turns it off.
  double slide_fresh_s = 0.3;
  double slide_max_rate_radps = 1.0;
  double slide_min_mps = 0.1;
};

struct DisplacementInput {
  double time_s = 0.0;
  const kinematics::BodyPose* pose = nullptr;          // this frame's joints and contacts relative to the root
  const kinematics::Orientations* q_WB = nullptr;      // this frame's segment orientations
  Eigen::Vector3d a_W_root = Eigen::Vector3d::Zero();  // root's acceleration in W, gravity removed, m/s^2
  Phase phase = Phase::stand;
  bool airborne = false;                               // integrate (eq. 8) instead of the chain
  // The airborne stretch is a confirmed flight (both feet have left the ground: the pipeline sets it from
  // gait::GaitPatternDetector::in_flight(); a caller that does not treats every airborne stretch as one). One that
  // returns to the ground unconfirmed was a dip of the root's force, not a take-off: a roll-off state carried into
  // it goes on being carried.
  bool flight_confirmed = true;
  Side anchor = Side::left;                            // support leg
  // a_W_root is no measurement at this frame (the pelvis accelerometer clipped, pelvis_saturation_mps2): the last
  // acceleration is held, and at the next measured sample on the ground the take-off filter takes the chain's
  // velocity over that frame along the clipped axes (clipped_W); where a take-off comes first, the flight starts
  // with the chain's velocity over the last clipped ground frame along them.
  bool acc_clipped = false;
  // The clipped sensor axes' directions in W: the sum of their outer products (a projection; zero when none).
  Eigen::Matrix3d clipped_W = Eigen::Matrix3d::Zero();
  // The support foot's rate about W's horizontal axes (its pitch and roll, not its turn about the vertical), rad/s.
  double anchor_roll_rate_radps = 0.0;
  // The support contact's own velocity in W, horizontal (zero unless the support foot's strapdown says it slides,
  // DisplacementParams::slide_fresh_s): on the ground the root moves with it as well as by eq. 10, m/s.
  Eigen::Vector3d support_slide_W = Eigen::Vector3d::Zero();
};

class PatternAwareDisplacement {
 public:
  PatternAwareDisplacement(const kinematics::KinematicModel& model, const DisplacementParams& params = {})
      : model_(&model), p_(params) {}
  // The root's displacement in W at this frame; 0 at the first frame.
  const Eigen::Vector3d& update(const DisplacementInput& in);
  // The chain's pose changed by more than the body moved (a segment's heading was turned): the next update
  // differences the contacts from `pose`, so the root does not move by the change.
  void rebase(const kinematics::BodyPose& pose) { prev_ = pose; }
  const Eigen::Vector3d& position() const { return pos_; }
  const Eigen::Vector3d& velocity() const { return vel_; }  // filtered on the ground, integrated in flight

 private:
  const kinematics::KinematicModel* model_;
  DisplacementParams p_;
  bool started_ = false;
  bool airborne_ = false;
  bool acc_lost_ = false;  // a clipped sample not yet followed by a measured one on the ground
  Eigen::Matrix3d lost_W_ = Eigen::Matrix3d::Zero();  // every clipped_W since then, as one projection
  Eigen::Vector3d clip_chain_vel_ = Eigen::Vector3d::Zero();  // the chain's velocity over the last clipped
  bool clip_chain_known_ = false;                             // ground frame, m/s (for a take-off right after)
  double t_prev_ = 0.0;
  double floor_z_ = 0.0;
  kinematics::BodyPose prev_;
  Eigen::Vector3d a_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos_filt_ = Eigen::Vector3d::Zero();  // complementary filter's position
  // Since the support foot rolled off (takeoff_roll_rate_radps): the state there, carried by eq. 8.
  bool rolled_ = false;   // the support foot's rate was above the threshold at the last frame
  bool carry_ = false;    // a roll-off state is being carried
  double carry_since_ = 0.0;
  Side carry_side_ = Side::left;
  Eigen::Vector3d carry_pos_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d carry_vel_ = Eigen::Vector3d::Zero();
};

// The paper's baseline "INT": double integration (eq. 8) of the pelvis sensor's acceleration in W from rest
// at the first frame, for the whole recording.
class IntegrationBaseline {
 public:
  const Eigen::Vector3d& update(double time_s, const Eigen::Vector3d& a_W);
  const Eigen::Vector3d& position() const { return pos_; }

 private:
  bool started_ = false;
  double t_prev_ = 0.0;
  Eigen::Vector3d a_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_ = Eigen::Vector3d::Zero();
};

}  // namespace mmocap::displacement
