#pragma once
// Builds a MotionPlan from movements laid end to end in time: stand, settle, walk (any path and direction), run,
// jump, squat. Every movement starts and ends at rest in the "ready" stance (feet flat below the hips, knees a
// little flexed, pelvis level), so any sequence of them is C2 in every track.
//
// The motion is planned the way a body solves it: the feet first (footprints on the ground, heel-to-toe roll,
// swing), then the pelvis horizontally, then the pelvis height from the knee angles a person shows at each gait
// event (so the legs are never over-stretched), then the legs by inverse kinematics at evaluation time.

#include <cstdint>
#include <optional>
#include <random>

#include "mmocap/core/body.hpp"
#include "mmocap/core/physics.hpp"
#include "mmocap/simulation/motion.hpp"
#include "mmocap/simulation/path.hpp"

namespace mmocap::sim {

enum class WalkDirection { forward, backward, left, right };

struct WalkParams {
  WalkDirection direction = WalkDirection::forward;
  double step_length_m = 0.70;     // forward/backward: heel to heel of consecutive steps; sideways: per lead step
  double cadence_steps_per_s = 1.85;
  double step_length_sd = 0.04;    // relative step-to-step variation (standard deviation)
  double step_time_sd = 0.02;      // relative variation of step durations
  double heel_strike_deg = 20.0;   // foot angle (toe up) at heel strike
  double toe_off_deg = 45.0;       // foot angle (heel up) at toe off
  double clearance_m = 0.06;       // extra ankle lift at mid-swing
  double sway_m = 0.025;           // lateral pelvis sway amplitude (towards the stance leg)
  double pelvis_rotation_deg = 4.0;
  double pelvis_obliquity_deg = 3.0;
  double pelvis_tilt_deg = 1.5;    // anterior tilt oscillation, twice per stride
};

struct JumpParams {
  double takeoff_speed_mps = 2.3;    // vertical velocity of the root at take-off
  double forward_speed_mps = 0.0;    // horizontal velocity along the heading (< 0: backward)
  double countermovement_m = 0.22;   // how far the root drops before the push-off
  double landing_depth_m = 0.16;     // how far below the ready stance the landing goes
  double countermovement_s = 0.5;    // from the ready stance down to the bottom of the countermovement
  double recovery_s = 0.7;           // from the bottom of the landing back up to the ready stance
  double feet_apart_m = 0.0;         // each foot lands this much further out from the centre line (< 0: in)
};

struct RunParams {
  double speed_mps = 3.0;
  double cadence_steps_per_s = 2.8;
  double duty = 0.35;  // stance fraction of a stride (< 0.5: a flight phase every step)
};

class PlanBuilder {
 public:
  // The plan starts at t = 0 with the body upright: legs straight, feet flat below the hips, root at W's origin,
  // facing X. `seed` drives the step-to-step variation.
  PlanBuilder(const Body& true_body, std::uint64_t seed);

  double now() const { return t_; }
  // Holds the current pose still for duration_s (phase `stand`).
  void stand(double duration_s);
  // From the straight-legged calibration pose into the ready stance (knees flexed a few degrees).
  void settle(double duration_s = 0.6);
  // Quiet standing with a few millimetres of postural sway.
  void stand_with_sway(double duration_s);
  // Walks along a path of length > 0 that starts at the current root position; the path's start heading is the
  // direction of travel (for backward and sideways walking the body faces away from it accordingly).
  void walk(const Path& path, const WalkParams& params);
  // Convenience: a straight walk of distance_m in the given direction relative to the body's heading.
  void walk_straight(double distance_m, const WalkParams& params);
  void run_straight(double distance_m, const RunParams& params);
  void jump(const JumpParams& params);
  void squat(double depth_m, double down_s = 0.6, double up_s = 0.6);
  // One-legged hops on `stance`: the pelvis moves over that foot, the other is lifted behind (knee bent) and held
  // there relative to the pelvis through `count` jumps of `params` on the one leg, then put down beside it.
  void hop_one_leg(Side stance, int count, const JumpParams& params);
  // Skipping: `count` step-hops, the legs alternating (left first). Each is a hop of `hop` on the stance foot,
  // the other held up behind as in hop_one_leg, then a step: the pelvis moves half-way forward, the held foot
  // comes down step_m ahead of the stance foot and the pelvis moves over it (phase `walk`); the foot left behind
  // is lifted for the next hop. Ends with the feet side by side. Every hop starts and ends at rest, as jump() does.
  void skip(int count, const JumpParams& hop, double step_m);

  Eigen::Vector2d root_xy() const { return root_xy_; }
  double heading() const { return heading_; }
  const MotionPlan& plan() const { return plan_; }
  // Pads with still standing up to duration_s (if longer than now) and hands the plan over (moved out, not
  // copied: an hour's plan is tens of megabytes); the builder is spent afterwards.
  MotionPlan finish(double duration_s);

 private:
  void add_phase(double t, Phase p);
  void add_rest_knots(double t);  // every pose track holds its current value at t
  double ready_height() const;
  double hip_height_for_knee(Side side, const Eigen::Vector3d& p_W_ankle, const Eigen::Vector2d& root_xy,
                             const Eigen::Quaterniond& q_W_pelvis, double knee_flexion_rad) const;
  void walk_impl(const Path& path, const WalkParams& p, bool running, const RunParams& rp);
  // The root over a point 40 % of the hip width towards the stance foot from the feet's middle (none: the
  // middle), lowered as far as the legs need, in duration_s.
  void shift_over(std::optional<Side> stance, double duration_s);
  // The root to root_xy over duration_s, at the ready height there (no phase label).
  void shift_to(const Eigen::Vector2d& root_xy, double duration_s);
  // A free foot, relative to the root (which stands still), from where it is to rel_end with the given pitch.
  void move_free_foot(Side side, const Eigen::Vector3d& rel_end, double pitch_end, double duration_s);

  Body body_;
  std::mt19937_64 rng_;
  MotionPlan plan_;
  double t_ = 0.0;
  Eigen::Vector2d root_xy_ = Eigen::Vector2d::Zero();
  double heading_ = 0.0;
  std::array<Footprint, 2> footprint_;
  bool settled_ = false;
  std::optional<Side> lifted_;  // a foot held up (one-legged hops): it has no footprint to stand on
};

}  // namespace mmocap::sim
