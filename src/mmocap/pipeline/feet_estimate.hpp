#pragma once
// The feet on their own (one or both foot sensors, with or without the rest of the suit): each foot sensor's
// path and orientation by its zero-velocity strapdown (displacement/foot_ins.hpp), and the gait labels that
// the feet give: each foot's contact, the support leg (both feet), the phase (stand, walk, run). docs/METHOD.md,
// "Feet alone".
//
// Frames and units (docs/CONVENTIONS.md): W has Z up; its X is the direction of the foot's first stride
// (start-to-start of its first two stances at least min_heading_stride_m apart; without one, the foot's forward
// axis at the start, projected), so that a foot sensor strapped on any way gives the walker's forward, and both
// feet share the heading without a magnetometer. Each foot starts at the origin; with a body file the left
// starts at +hip_width/2 on Y and the right at -hip_width/2 (standing side by side), which makes stride width
// measurable. Positions in m, orientations q_WB of the foot (q_WS q_BS* with the body file's mounting, else the
// sensor's own q_WS).
//
// Offline: each swing's velocity error at landing is spread over the swing's samples, growing linearly (the
// same correction foot_ins.hpp applies at landing), or, with swing_smoother.enabled, by the per-stride
// error-state smoother (displacement/swing_smoother.hpp), so the written path has no jump at the landings; or,
// with zupt_smoother.enabled, every sample's position and velocity come from the stance-long zero-velocity filter
// and its smoother (displacement/zupt_smoother.hpp). pipeline/feet_stream.hpp gives the same answer from a recording
// read in chunks (all but the zero-velocity smoother).

#include <optional>
#include <string>

#include "mmocap/core/body.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/core/trajectory.hpp"
#include "mmocap/displacement/foot_ins.hpp"
#include "mmocap/displacement/rolling_rest.hpp"
#include "mmocap/displacement/swing_smoother.hpp"
#include "mmocap/displacement/zupt_smoother.hpp"
#include "mmocap/gait/strides.hpp"
#include "mmocap/orientation/estimate.hpp"
#include "mmocap/pipeline/estimate.hpp"

namespace mmocap::pipeline {

struct FeetOptions {
  // The feet's orientation filter; without the magnetometer by default (the floor's steel bends the field at
  // the feet, and the heading is set by the first stride anyway).
  OrientationConfig orientation = [] {
    OrientationConfig c = body_worn_orientation_config();
    c.use_mag = false;
    c.ckf.bias_noise = FeetAloneParams{}.ckf_bias_noise;  // the feet alone's, not the chain's (pipeline.hpp)
    return c;
  }();
  // The strapdown's parameters: the seven-sensor chain's (foot_ins.*) but for what the feet alone set apart
  // (FeetAloneParams, pipeline.hpp: the swing's velocity error as a random walk plus the trapezoid's miss).
  displacement::FootInsParams foot_ins = [] {
    displacement::FootInsParams p;
    p.velocity_walk_m2ps3 = FeetAloneParams{}.velocity_walk_m2ps3;
    return p;
  }();
  // Each swing corrected by an error-state smoother between its two stances (swing_smoother.hpp).
  displacement::SwingSmootherParams swing_smoother;
  // Instead: one zero-velocity filter through the whole series with every stance sample's zero velocity, smoothed
  // (zupt_smoother.hpp; its forward filter alone with smooth = false).
  displacement::ZuptSmootherParams zupt_smoother;
  // Its buffers at most this, bytes: the backward pass keeps ~2.5 kB a sample (an hour at 100 Hz ~0.9 GB a foot),
  // so a longer series is refused (naming the way out) rather than taking the machine's memory.
  double max_zupt_smoother_bytes = 1024.0 * 1024.0 * 1024.0;
  // The stances the still test misses (rolling and running feet; displacement/rolling_rest.hpp); none: off.
  std::optional<displacement::RollingRestParams> rolling_rest = displacement::RollingRestParams{};
  double stand_margin_s = 0.5;        // phase `stand`: no foot in a swing within this time before or after, s
  // A stride this fast or faster is `run`: people change from walking to running at about 2 m/s (Froude number
  // v^2 / (g L) near 0.5 for a leg of 0.9 m). The feet's own stance times cannot tell: their strict stillness
  // (foot flat) covers 2-28 % of a stride in walking and 1-14 % in running alike.
  double run_min_speed_mps = 2.0;
  double min_heading_stride_m = 0.2;  // the first stride at least this long sets W's X, m
  // FeetAloneParams::acc_compensation (pipeline.hpp): the foot's own acceleration taken off before the orientation
  // filter, this share of it; 0: off. Not streamed (can_stream_foot_sensors).
  double acc_compensation = FeetAloneParams{}.acc_compensation;
  double acc_compensation_gate_mps2 = FeetAloneParams{}.acc_compensation_gate_mps2;  // m/s^2
};

struct FeetEstimate {
  // time, p_W_foot and q_WB of the measured feet, contact of the measured feet, support (both feet measured),
  // phase (stand, walk, run); p_W_root stays empty.
  Trajectory trajectory;
  bool feet_apart_known = false;  // both feet measured and placed by the body file's hip width
  // The strides of the measured feet (gait::find_strides on `trajectory`, stride width with feet_apart_known),
  // found once: the phase labels' `run` comes from their speeds.
  std::vector<gait::Stride> strides;
};

// The feet's options from the suit's (the command line's --param foot_ins.*, feet.*, --smooth-orientation; the
// filter's parameters): the same strapdown parameters but feet.* in place of theirs in foot_ins.*, the magnetometer
// left out as above.
FeetOptions feet_options(const EstimateOptions& suit);

// The phase labels of the feet's trajectory (its time and contacts) and strides: stand / walk / run, a sample
// moving within stand_margin_s of a swing of any foot, a moving sample inside a stride at run_min_speed_mps or
// faster running, otherwise walking.
std::vector<Phase> label_feet_phases(const Trajectory& t, const std::vector<gait::Stride>& strides,
                                     const FeetOptions& options);

// The foot sensor's height above the sole, where a rolling foot's least-motion instant has its velocity
// (displacement::rolling_velocity): the body file's (the foot's ankle height plus the sensor's height in B), else
// options.foot_ins.sensor_height_m, m.
double foot_sensor_height_m(const Body* body, Side side, const FeetOptions& options);

// The per-stride smoother's capacity for a series of n samples from t_first_s to t_last_s: the steps of its longest
// swing (foot_ins.max_swing_s at 1.5 times the series' mean rate, and two), 0 where swing_smoother is off.
std::size_t swing_smoother_steps(const FeetOptions& options, std::size_t n, double t_first_s, double t_last_s);

// The foot sensor's mounting q_SB (the body file's q_BS inverted; identity without a body file or a q_BS).
Eigen::Quaterniond foot_q_SB(const Body* body, Side side);

// Where the foot starts in W, m: the origin, or with a body file +-hip_width/2 on Y (left +, right -).
Eigen::Vector3d foot_start_W(const Body* body, Side side);

// The heading in E of the foot's first stride (rad about Z from E's X), both paths': d_E is a standing sample's
// position from the foot's first; none while it is shorter than min_stride_m on the ground.
std::optional<double> stride_heading_E(const Eigen::Vector3d& d_E, double min_stride_m);

// Without a first stride: the heading in E of the foot's forward axis (B's X; q_SB the sensor's mounting) at the
// orientation q_ES, rad; none where q_ES is not finite (no orientation yet).
std::optional<double> forward_heading_E(const Eigen::Quaterniond& q_ES, const Eigen::Quaterniond& q_SB);

// estimate_feet()'s errors for one foot (InputError naming the recording and the foot): no sample with
// accelerometer and gyroscope (!started), or a foot that moved but never landed (no stance to anchor it on).
void check_foot_ran(const std::string& source, const std::string& foot, bool started, bool moved,
                    std::size_t landings, std::size_t swings, const FeetOptions& options);

// Throws InputError naming the recording and the foot: no foot sensor (foot_l / foot_r), or a foot that moves
// but never stands still (no stance to anchor its strapdown on; the message says what "still" takes).
FeetEstimate estimate_feet(const Recording& rec, const Body* body = nullptr, const FeetOptions& options = {});

}  // namespace mmocap::pipeline
