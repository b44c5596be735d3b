#include "mmocap/pipeline/parameters.hpp"

#include <array>
#include <numbers>

#include "mmocap/core/error.hpp"
#include "mmocap/core/parameter_range.hpp"

namespace mmocap::pipeline {

namespace {

struct Field {
  std::string_view name;
  double& (*get)(PipelineParams&);
  std::string_view note;  // what it is, and its unit
  ParameterRange range;   // the values the stage works with
};

constexpr double kPi = std::numbers::pi;
constexpr ParameterRange kOpenUnit{0.0, 1.0, false, false};         // a fraction strictly inside (0, 1)
constexpr ParameterRange kHalfUnit{0.0, 0.5, true, true};           // a band around 0.5
constexpr ParameterRange kTwoStillness{0.0, 2.0, true, true};       // a sum of two stillnesses, each in [0, 1]
constexpr ParameterRange kHalfTurn{0.0, kPi, true, true};           // an angle up to half a turn, rad
constexpr ParameterRange kPositiveHalfTurn{0.0, kPi, false, true};  // a step angle, rad

constexpr std::array kFields = {
    Field{"sole.heel_radius_m", [](PipelineParams& p) -> double& { return p.sole.heel_radius_m; },
          "radius of the heel arc, m", kNonNegative},
    Field{"sole.heel_flat_offset_m", [](PipelineParams& p) -> double& { return p.sole.heel_flat_offset_m; },
          "the heel arc meets the flat sole this far in front of the heel tip, m", kNonNegative},
    Field{"sole.forefoot_radius_m", [](PipelineParams& p) -> double& { return p.sole.forefoot_radius_m; },
          "radius of the forefoot arc, m", kNonNegative},
    Field{"sole.ball_fraction", [](PipelineParams& p) -> double& { return p.sole.ball_fraction; },
          "the forefoot arc meets the flat sole here, fraction of heel -> toe tip", kOpenUnit},
    Field{"sole.heel_arc_max_rad", [](PipelineParams& p) -> double& { return p.sole.heel_arc_max_rad; },
          "the heel arc is sampled up to this roll (toe up), rad", kHalfTurn},
    Field{"sole.forefoot_arc_max_rad", [](PipelineParams& p) -> double& { return p.sole.forefoot_arc_max_rad; },
          "the forefoot arc up to this roll (heel up), rad", kHalfTurn},
    Field{"sole.step_rad", [](PipelineParams& p) -> double& { return p.sole.step_rad; },
          "sample spacing along both arcs, rad", kPositiveHalfTurn},
    Field{"joint_heading.highpass_s", [](PipelineParams& p) -> double& { return p.joint_heading.highpass_s; },
          "time constant of the high-pass on each joint acceleration, s", kPositive},
    Field{"joint_heading.min_knee_rad", [](PipelineParams& p) -> double& { return p.joint_heading.min_knee_rad; },
          "the hip's check reads knees bent by more than this, rad", kHalfTurn},
    Field{"joint_heading.min_bend_evidence_s", [](PipelineParams& p) -> double& { return p.joint_heading.min_bend_evidence_s; },
          "sum |sin(knee angle)| dt the hip's check needs before it decides, s", kNonNegative},
    Field{"joint_heading.min_product_m2ps4", [](PipelineParams& p) -> double& { return p.joint_heading.min_product_m2ps4; },
          "a sample counts only where |z_P||z_C| reaches this, m^2/s^4", kNonNegative},
    Field{"joint_heading.max_unsure", [](PipelineParams& p) -> double& { return p.joint_heading.max_unsure; },
          "a sample counts only where each sensor's alpha x r is resolved to this fraction of its acceleration "
          "(dimensionless; above 1 lets in samples whose alpha x r may outweigh the joint's acceleration)",
          kNonNegative},
    Field{"joint_heading.min_evidence", [](PipelineParams& p) -> double& { return p.joint_heading.min_evidence; },
          "sum |z_P||z_C| dt a joint needs before it decides, m^2/s^3", kNonNegative},
    Field{"joint_heading.min_coherence", [](PipelineParams& p) -> double& { return p.joint_heading.min_coherence; },
          "... and this coherence (0..1)", kUnitInterval},
    Field{"joint_heading.max_agree_rad", [](PipelineParams& p) -> double& { return p.joint_heading.max_agree_rad; },
          "a segment within this of its parent's frame keeps its heading, rad; pi or more: the check is off", kNonNegative},
    Field{"gait.gravity_mps2", [](PipelineParams& p) -> double& { return p.gait.gravity_mps2; },
          "g", kPositive},
    Field{"gait.arm_acc_mps2", [](PipelineParams& p) -> double& { return p.gait.arm_acc_mps2; },
          "root's vertical specific force that arms the jump search (paper: 15 m/s^2)", kPositive},
    Field{"gait.arm_hold_s", [](PipelineParams& p) -> double& { return p.gait.arm_hold_s; },
          "how long an arming stays valid, s", kPositive},
    Field{"gait.fall_slope_mps3", [](PipelineParams& p) -> double& { return p.gait.fall_slope_mps3; },
          "falling edge: slope below this (paper: -5 m/s^2 per sample at 100 Hz)", kNegative},
    Field{"gait.rise_slope_mps3", [](PipelineParams& p) -> double& { return p.gait.rise_slope_mps3; },
          "rising edge at landing (paper: +7 and +10 m/s^2 per sample at 100 Hz)", kPositive},
    Field{"gait.edge_window_s", [](PipelineParams& p) -> double& { return p.gait.edge_window_s; },
          "the slope is the change over this window (two samples at 100 Hz)", kPositive},
    Field{"gait.flight_acc_mps2", [](PipelineParams& p) -> double& { return p.gait.flight_acc_mps2; },
          "flight: root's vertical specific force below this (free fall reads 0)", kPositive},
    Field{"gait.land_acc_mps2", [](PipelineParams& p) -> double& { return p.gait.land_acc_mps2; },
          "end of flight: root's vertical specific force above this", kPositive},
    Field{"gait.land_confirmed_acc_mps2", [](PipelineParams& p) -> double& { return p.gait.land_confirmed_acc_mps2; },
          "the same once the feet have confirmed the flight (<= 0: gait.land_acc_mps2), m/s^2", kFinite},
    Field{"gait.land_impact_mps3", [](PipelineParams& p) -> double& { return p.gait.land_impact_mps3; },
          "a held flight lands at gait.land_acc_mps2 once a foot's |f| rose faster than this (<= 0: never), m/s^3",
          kFinite},
    Field{"gait.foot_band_mps2", [](PipelineParams& p) -> double& { return p.gait.foot_band_mps2; },
          "e of the paper: a foot with | |f| - g | < e may be on the ground", kPositive},
    Field{"gait.push_max_s", [](PipelineParams& p) -> double& { return p.gait.push_max_s; },
          "a push-off that does not take off within this is no jump, s", kPositive},
    Field{"gait.min_flight_s", [](PipelineParams& p) -> double& { return p.gait.min_flight_s; },
          "an airborne stretch shorter than this is no flight, s", kNonNegative},
    Field{"gait.landing_max_s", [](PipelineParams& p) -> double& { return p.gait.landing_max_s; },
          "the landing phase ends at the latest after this, s", kPositive},
    Field{"gait.landing_min_s", [](PipelineParams& p) -> double& { return p.gait.landing_min_s; },
          "and lasts at least this, s", kNonNegative},
    Field{"gait.still_acc_mps2", [](PipelineParams& p) -> double& { return p.gait.still_acc_mps2; },
          "a foot is still when | |f| - g | is below this ...", kPositive},
    Field{"gait.still_gyr_radps", [](PipelineParams& p) -> double& { return p.gait.still_gyr_radps; },
          "... and |omega| below this", kPositive},
    Field{"gait.walk_hold_s", [](PipelineParams& p) -> double& { return p.gait.walk_hold_s; },
          "walking while a foot moved within this, s", kPositive},
    Field{"gait.squat_depth_m", [](PipelineParams& p) -> double& { return p.gait.squat_depth_m; },
          "root this much below its standing height with still feet: squat", kPositive},
    Field{"gait.stand_tolerance_m", [](PipelineParams& p) -> double& { return p.gait.stand_tolerance_m; },
          "landing ends once the root is back within this of its standing height, m", kPositive},
    Field{"gait.stand_track_s", [](PipelineParams& p) -> double& { return p.gait.stand_track_s; },
          "the standing height follows the chain's root height while standing and near it, s", kPositive},
    Field{"gait.run_gap_m", [](PipelineParams& p) -> double& { return p.gait.run_gap_m; },
          "a stance is on one foot when the other contact is this much higher (running strides), m", kPositive},
    Field{"gait.run_stance_max_s", [](PipelineParams& p) -> double& { return p.gait.run_stance_max_s; },
          "running ends with a stance longer than this, s", kPositive},
    Field{"support.gravity_mps2", [](PipelineParams& p) -> double& { return p.support.gravity_mps2; },
          "", kPositive},
    Field{"support.sigma_acc_mps2", [](PipelineParams& p) -> double& { return p.support.sigma_acc_mps2; },
          "stillness falls to 0.6 at this | |f| - g |", kPositive},
    Field{"support.sigma_gyr_radps", [](PipelineParams& p) -> double& { return p.support.sigma_gyr_radps; },
          "... and at this |omega|", kPositive},
    Field{"support.still_min", [](PipelineParams& p) -> double& { return p.support.still_min; },
          "s_l + s_r below this: the inertial vote is neutral (0.5)", kTwoStillness},
    Field{"support.height_tie_m", [](PipelineParams& p) -> double& { return p.support.height_tie_m; },
          "contact heights this close are a tie for Sup_b", kNonNegative},
    Field{"support.tie_band", [](PipelineParams& p) -> double& { return p.support.tie_band; },
          "|Sup_all - 0.5| below this keeps the previous leg", kHalfUnit},
    Field{"support.planted_window_s", [](PipelineParams& p) -> double& { return p.support.planted_window_s; },
          "window of the relative contact motion, s", kPositive},
    Field{"support.planted_move_m", [](PipelineParams& p) -> double& { return p.support.planted_move_m; },
          "the other contact moved less than this relative to the support's: planted", kPositive},
    Field{"support.swing_move_m", [](PipelineParams& p) -> double& { return p.support.swing_move_m; },
          "... more than this: it swings", kPositive},
    Field{"support.settle_move_m", [](PipelineParams& p) -> double& { return p.support.settle_move_m; },
          "a swung foot whose relative motion stopped falling below this has landed, m", kPositive},
    Field{"support.still_switch", [](PipelineParams& p) -> double& { return p.support.still_switch; },
          "stepping off: other foot's stillness above this ...", kUnitInterval},
    Field{"support.moving_switch", [](PipelineParams& p) -> double& { return p.support.moving_switch; },
          "... and the support foot's below this", kUnitInterval},
    Field{"support.calm_s", [](PipelineParams& p) -> double& { return p.support.calm_s; },
          "both feet planted this long: eqs. 4-7 may choose again, s", kNonNegative},
    Field{"support.double_still", [](PipelineParams& p) -> double& { return p.support.double_still; },
          "double support when both feet are planted and this still", kUnitInterval},
    Field{"support.thrown_acc_mps2", [](PipelineParams& p) -> double& { return p.support.thrown_acc_mps2; },
          "support foot's | |f| - g | above this over the stillness window: it is thrown off the ground", kPositive},
    Field{"support.foot_band_mps2", [](PipelineParams& p) -> double& { return p.support.foot_band_mps2; },
          "... and a lower other foot with | |f| - g | below this takes over", kPositive},
    Field{"support.thrown_ratio", [](PipelineParams& p) -> double& { return p.support.thrown_ratio; },
          "... or below this fraction of the thrown foot's (a landing foot decelerating)", kUnitInterval},
    Field{"support.one_foot_landing_m", [](PipelineParams& p) -> double& { return p.support.one_foot_landing_m; },
          "after a flight, contacts this far apart in height: the support passes to the lower foot, m", kPositive},
    Field{"support.strike_height_m", [](PipelineParams& p) -> double& { return p.support.strike_height_m; },
          "an other foot this much higher than the support's is held up: the support never passes to it, m", kPositive},
    Field{"support.still_window_s", [](PipelineParams& p) -> double& { return p.support.still_window_s; },
          "stillness is the smallest over this trailing window, s", kPositive},
    Field{"displacement.floor_time_constant_s", [](PipelineParams& p) -> double& { return p.displacement.floor_time_constant_s; },
          "vertical pull towards the floor; <= 0 turns it off, s", kFinite},
    Field{"displacement.velocity_bandwidth_hz", [](PipelineParams& p) -> double& { return p.displacement.velocity_bandwidth_hz; },
          "complementary filter that gives the take-off velocity, Hz", kPositive},
    Field{"displacement.pelvis_saturation_mps2", [](PipelineParams& p) -> double& { return p.displacement.pelvis_saturation_mps2; },
          "a pelvis accelerometer axis this large has clipped: the sample is held like a dropped one (not for INT), m/s^2", kPositive},
    Field{"displacement.takeoff_roll_rate_radps", [](PipelineParams& p) -> double& { return p.displacement.takeoff_roll_rate_radps; },
          "support foot's rate about the horizontal rising through this: a take-off soon after starts from there; <= 0 off, rad/s", kFinite},
    Field{"displacement.takeoff_lookback_s", [](PipelineParams& p) -> double& { return p.displacement.takeoff_lookback_s; },
          "... within this, s", kNonNegative},
    Field{"displacement.slide_fresh_s", [](PipelineParams& p) -> double& { return p.displacement.slide_fresh_s; },
          "the support foot slides as its strapdown says, within this of rest; <= 0 off, s", kFinite},
    Field{"displacement.slide_max_rate_radps",
          [](PipelineParams& p) -> double& { return p.displacement.slide_max_rate_radps; },
          "... while the foot turns slower than this, rad/s", kPositive},
    Field{"displacement.slide_min_mps", [](PipelineParams& p) -> double& { return p.displacement.slide_min_mps; },
          "... and the slide is at least this, m/s", kNonNegative},
    Field{"foot_ins.max_gyro_rad_s", [](PipelineParams& p) -> double& { return p.foot_ins.max_gyro_rad_s; },
          "a foot sample is still below this |omega|, rad/s", kPositive},
    Field{"foot_ins.max_acc_deviation_m_s2", [](PipelineParams& p) -> double& { return p.foot_ins.max_acc_deviation_m_s2; },
          "... and with | |f| - g | below this, m/s^2", kPositive},
    Field{"foot_ins.min_still_s", [](PipelineParams& p) -> double& { return p.foot_ins.min_still_s; },
          "still this long in a row: the foot stands, s", kPositive},
    Field{"foot_ins.max_swing_s", [](PipelineParams& p) -> double& { return p.foot_ins.max_swing_s; },
          "a longer swing is not trusted (the strapdown restarts), s", kPositive},
    Field{"foot_ins.gravity_time_constant_s", [](PipelineParams& p) -> double& { return p.foot_ins.gravity_time_constant_s; },
          "exponential mean of |f| while standing (the foot's own g), s", kPositive},
    Field{"foot_ins.saturation_mps2", [](PipelineParams& p) -> double& { return p.foot_ins.saturation_mps2; },
          "an axis of a foot's f this large is clipped, m/s^2", kPositive},
    Field{"foot_ins.clipped_max_end_error_mps", [](PipelineParams& p) -> double& { return p.foot_ins.clipped_max_end_error_mps; },
          "a clipped swing ending with a larger horizontal velocity error is re-based by the anchoring, m/s", kPositive},
    Field{"foot_ins.clip_peak_max_mps2", [](PipelineParams& p) -> double& { return p.foot_ins.clip_peak_max_mps2; },
          "a clipped foot sample hid at most this on its axis (a restored impulse's bound), m/s^2", kPositive},
    Field{"foot_ins.clip_chain_noise_mps", [](PipelineParams& p) -> double& { return p.foot_ins.clip_chain_noise_mps; },
          "the chain's velocity-change noise, taken off a clipped run's restored impulse, m/s", kNonNegative},
    Field{"foot_ins.error_growth_per_rad", [](PipelineParams& p) -> double& { return p.foot_ins.error_growth_per_rad; },
          "a swing's velocity error grows at 1 + this x the foot's rotation so far (0: linearly in time), 1/rad",
          kNonNegative},
    Field{"foot_ins.velocity_walk_m2ps3",
          [](PipelineParams& p) -> double& { return p.foot_ins.velocity_walk_m2ps3; },
          "a swing's velocity error as a random walk of this intensity per axis, plus the trapezoid's miss where the "
          "samples do not resolve f (0: linearly in time), m^2/s^3; the seven-sensor chain's (feet alone: feet.*)",
          kNonNegative},
    Field{"feet.velocity_walk_m2ps3", [](PipelineParams& p) -> double& { return p.feet.velocity_walk_m2ps3; },
          "foot_ins.velocity_walk_m2ps3 for the feet alone (gait, a feet-only estimate; the chain keeps foot_ins'), "
          "m^2/s^3",
          kNonNegative},
    Field{"feet.ckf_bias_noise", [](PipelineParams& p) -> double& { return p.feet.ckf_bias_noise; },
          "ckf.bias_noise for the feet alone's orientation filter (gait, a feet-only estimate; the chain keeps ckf's), "
          "rad/s/sqrt(s)",
          kNonNegative},
    Field{"feet.acc_compensation", [](PipelineParams& p) -> double& { return p.feet.acc_compensation; },
          "the share of the foot's own acceleration (its zero-velocity strapdown's) taken off its specific force "
          "before the feet alone's orientation filter (0: off; not streamed), 1",
          kUnitInterval},
    Field{"feet.acc_compensation_gate_mps2",
          [](PipelineParams& p) -> double& { return p.feet.acc_compensation_gate_mps2; },
          "with feet.acc_compensation, a swing sample whose compensated specific force is more than this off g "
          "keeps its reading for the orientation filter, m/s^2",
          kNonNegative},
    Field{"foot_ins.level_ground_max_step_m",
          [](PipelineParams& p) -> double& { return p.foot_ins.level_ground_max_step_m; },
          "with --level-ground, a landing more than this above or below the stance before is a step (stairs, a "
          "kerb) and keeps its height, m",
          kNonNegative},
    Field{"foot_ins.stance_end_band_mps",
          [](PipelineParams& p) -> double& { return p.foot_ins.stance_end_band_mps; },
          "a swing starts where the foot's velocity, integrated back through its stance, last stayed within this for "
          "0.1 s (0: where the still test ends), m/s",
          kNonNegative},
    Field{"foot_ins.sensor_height_m", [](PipelineParams& p) -> double& { return p.foot_ins.sensor_height_m; },
          "the foot sensor above the sole, where a rolling foot's least-motion instant has its velocity omega x this "
          "height (feet alone, without a body file), m",
          kNonNegative},
    Field{"swing_smoother.tilt_prior_rad", [](PipelineParams& p) -> double& { return p.swing_smoother.tilt_prior_rad; },
          "std of a foot swing's start tilt (the per-stride smoother's prior), rad", kPositive},
    Field{"swing_smoother.gyro_bias_prior_rad_s",
          [](PipelineParams& p) -> double& { return p.swing_smoother.gyro_bias_prior_rad_s; },
          "std of the foot gyroscope's bias in one swing, rad/s", kPositive},
    Field{"swing_smoother.gyro_noise_rad_sqrt_s",
          [](PipelineParams& p) -> double& { return p.swing_smoother.gyro_noise_rad_sqrt_s; },
          "the swing's angle random walk, rad/sqrt(s)", kPositive},
    Field{"swing_smoother.acc_noise_mps_sqrt_s",
          [](PipelineParams& p) -> double& { return p.swing_smoother.acc_noise_mps_sqrt_s; },
          "the swing's velocity random walk, m/s/sqrt(s)", kPositive},
    Field{"swing_smoother.end_tilt_rad", [](PipelineParams& p) -> double& { return p.swing_smoother.end_tilt_rad; },
          "std of the landing's tilt from its still samples' specific force, rad", kPositive},
    Field{"zupt_smoother.tilt_prior_rad", [](PipelineParams& p) -> double& { return p.zupt_smoother.tilt_prior_rad; },
          "std of the stance-long zero-velocity filter's start tilt, rad", kPositive},
    Field{"zupt_smoother.gyro_bias_prior_rad_s",
          [](PipelineParams& p) -> double& { return p.zupt_smoother.gyro_bias_prior_rad_s; },
          "std of the foot gyroscope's bias at the start (the zero-velocity filter), rad/s", kPositive},
    Field{"zupt_smoother.gyro_noise_rad_sqrt_s",
          [](PipelineParams& p) -> double& { return p.zupt_smoother.gyro_noise_rad_sqrt_s; },
          "the zero-velocity filter's angle random walk, rad/sqrt(s)", kPositive},
    Field{"zupt_smoother.acc_noise_mps_sqrt_s",
          [](PipelineParams& p) -> double& { return p.zupt_smoother.acc_noise_mps_sqrt_s; },
          "the zero-velocity filter's velocity random walk, m/s/sqrt(s)", kPositive},
    Field{"zupt_smoother.gyro_bias_walk_rad_s_sqrt_s",
          [](PipelineParams& p) -> double& { return p.zupt_smoother.gyro_bias_walk_rad_s_sqrt_s; },
          "the zero-velocity filter's gyroscope bias random walk, rad/s/sqrt(s)", kPositive},
    Field{"zupt_smoother.acc_bias_prior_mps2", [](PipelineParams& p) -> double& { return p.zupt_smoother.acc_bias_prior_mps2; },
          "std of the foot accelerometer's bias at the start (the zero-velocity filter), m/s^2", kPositive},
    Field{"zupt_smoother.acc_bias_walk_mps2_sqrt_s",
          [](PipelineParams& p) -> double& { return p.zupt_smoother.acc_bias_walk_mps2_sqrt_s; },
          "the zero-velocity filter's accelerometer bias random walk, m/s^2/sqrt(s)", kPositive},
    Field{"zupt_smoother.zero_velocity_mps", [](PipelineParams& p) -> double& { return p.zupt_smoother.zero_velocity_mps; },
          "std of a stance sample's zero velocity, m/s", kPositive},
    Field{"zupt_smoother.zero_rate_rad_s", [](PipelineParams& p) -> double& { return p.zupt_smoother.zero_rate_rad_s; },
          "std of a still sample's zero angular rate (<= 0: not used), rad/s", kFinite},
    Field{"zupt_smoother.stance_tilt_rad", [](PipelineParams& p) -> double& { return p.zupt_smoother.stance_tilt_rad; },
          "std of a still sample's tilt from its specific force (<= 0: not used), rad", kFinite},
    Field{"foot_anchoring.drift_m_per_sqrt_s", [](PipelineParams& p) -> double& { return p.foot_anchoring.drift_m_per_sqrt_s; },
          "random walk of the chain's horizontal error beyond the scale state, m/sqrt(s)", kNonNegative},
    Field{"foot_anchoring.degraded_drift_m_per_sqrt_s",
          [](PipelineParams& p) -> double& { return p.foot_anchoring.degraded_drift_m_per_sqrt_s; },
          "the same while a thigh, shank or the pelvis is bridged over a gap (and 2 s after), m/sqrt(s)", kNonNegative},
    Field{"foot_anchoring.bias_prior_m", [](PipelineParams& p) -> double& { return p.foot_anchoring.bias_prior_m; },
          "prior std of each leg's root -> foot bias, m", kPositive},
    Field{"foot_anchoring.scale_prior", [](PipelineParams& p) -> double& { return p.foot_anchoring.scale_prior; },
          "prior std of the chain's step scale error, 1", kPositive},
    Field{"foot_anchoring.scale_per_sqrt_s", [](PipelineParams& p) -> double& { return p.foot_anchoring.scale_per_sqrt_s; },
          "its random walk, 1/sqrt(s)", kNonNegative},
    Field{"foot_anchoring.foot_heading_prior_rad", [](PipelineParams& p) -> double& { return p.foot_anchoring.foot_heading_prior_rad; },
          "prior std of each foot strapdown's heading error, rad (0: off)", kNonNegative},
    Field{"foot_anchoring.observation_m", [](PipelineParams& p) -> double& { return p.foot_anchoring.observation_m; },
          "std of one standing sample's disagreement, m", kPositive},
    Field{"foot_anchoring.gate_chi2", [](PipelineParams& p) -> double& { return p.foot_anchoring.gate_chi2; },
          "normalised innovation squared above this is not believed (2 dof)", kPositive},
    Field{"foot_anchoring.min_stance_s", [](PipelineParams& p) -> double& { return p.foot_anchoring.min_stance_s; },
          "a stance younger than this does not teach the step scale, s", kNonNegative},
};

const Field* find_field(std::string_view name) {
  for (const auto& f : kFields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::string names_list() {
  std::string names;
  for (const auto& f : kFields) names += (names.empty() ? "" : ", ") + std::string(f.name);
  return names;
}

}  // namespace

void set_parameter(PipelineParams& params, std::string_view name, double value, const std::string& where) {
  const Field* f = find_field(name);
  if (!f) fail_input(where, 0, "unknown parameter '" + std::string(name) + "': expected one of " + names_list());
  check_parameter(where, name, value, f->range);
  f->get(params) = value;
}

void set_parameter(EstimateOptions& options, std::string_view name, double value, const std::string& where) {
  constexpr std::string_view kCkf = "ckf.";
  if (name.starts_with(kCkf)) {
    mmocap::set_parameter(options.orientation, name.substr(kCkf.size()), value, where);
    return;
  }
  const Field* f = find_field(name);
  if (!f) {
    fail_input(where, 0, "unknown parameter '" + std::string(name) + "': expected ckf.NAME (the orientation "
                         "filters'; an unknown one lists them), " + names_list());
  }
  check_parameter(where, name, value, f->range);
  f->get(options.params) = value;
}

void validate(const PipelineParams& params, const std::string& where) {
  PipelineParams copy = params;
  for (const auto& f : kFields) check_parameter(where, f.name, f.get(copy), f.range);
}

std::vector<Parameter> parameters(const PipelineParams& params) {
  PipelineParams copy = params;
  std::vector<Parameter> out;
  for (const auto& f : kFields) out.push_back({std::string(f.name), f.get(copy), std::string(f.note), f.range});
  return out;
}

std::vector<std::string> parameter_names() {
  std::vector<std::string> out;
  for (const auto& f : kFields) out.emplace_back(f.name);
  return out;
}

}  // namespace mmocap::pipeline
