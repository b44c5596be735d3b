#pragma once
// The paper's method as one streaming step per frame (Fig. 1): segment orientations -> body kinematics ->
// gait pattern and support leg -> pattern-aware displacement, plus the INT baseline beside it. update() does no
// heap allocation; the offline drivers (estimate.hpp) run it over a recording.

#include <Eigen/Core>
#include <array>

#include "mmocap/core/body.hpp"
#include "mmocap/core/physics.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/core/trajectory.hpp"
#include "mmocap/displacement/displacement.hpp"
#include "mmocap/displacement/foot_anchoring.hpp"
#include "mmocap/displacement/foot_ins.hpp"
#include "mmocap/displacement/swing_smoother.hpp"
#include "mmocap/displacement/zupt_smoother.hpp"
#include "mmocap/gait/gait_pattern.hpp"
#include "mmocap/gait/support_leg.hpp"
#include "mmocap/kinematics/body_kinematics.hpp"
#include "mmocap/kinematics/joint_heading.hpp"
#include "mmocap/pipeline/gap_tracker.hpp"

namespace mmocap::pipeline {

// paper: the gait pattern-aware method; int_baseline: the paper's INT; zupt: the paper's chain re-anchored on
// the feet's zero-velocity strapdowns (displacement/foot_anchoring.hpp; not in the paper).
enum class Method { paper, int_baseline, zupt };

// The feet-alone estimate's own strapdown settings (pipeline/feet_estimate.hpp: feet_options() puts them into the
// feet's FootInsParams in place of foot_ins.*'s), where the feet alone and the seven-sensor chain's anchoring want
// different values; the chain keeps foot_ins.*. docs/GAIT.md, "The trapezoid's miss at the impact".
struct FeetAloneParams {
  // FootInsParams::velocity_walk_m2ps3 for the feet alone: q of the recordings' own swing end errors (no truth),
  // m^2/s^3. The chain keeps foot_ins.velocity_walk_m2ps3 = 0 (it costs the simulated run's anchoring).
  double velocity_walk_m2ps3 = 0.027;
  // CkfParams::bias_noise for the feet alone's orientation filter (the chain keeps ckf.bias_noise, 2e-5): how fast
  // its gyroscope bias may drift, rad/s/sqrt(s). A walking foot's tilt reference, its specific force low-passed in
  // N, is off by the foot's own velocity change every stride; with a bias free to drift the tilt updates move it,
  // its vertical part too, and that turns the heading: x-io's long loop ends 0.423 m off horizontally with 2e-5,
  // 0.238 m with 2e-6 (0.232 m with 0), gaitmap's strides, the simulations and CMU the same to the digit printed
  // (docs/GAIT.md, "Why x-io's long loop ends 0.42 m off"). Not 0: the bias must still follow a long recording's
  // drift at its rests (2e-6 lets it move 0.02 deg/s in 8 hours).
  double ckf_bias_noise = 2e-6;
  // The share of the foot's own acceleration taken off its specific force before the orientation filter sees it,
  // 1 (0: off, the default): the filter's tilt reference is then gravity as the zero-velocity strapdown sees it, not
  // the specific force low-passed through the swings, which holds the foot's velocity change (a first pass gives
  // the strapdown's landing-corrected velocity v_E, its central difference a_E in the swings; the filter and the
  // strapdown then run again on f_S - share R_ES' a_E). Opt-in: x-io's loops 0.418 / 0.533 -> 0.078 / 0.232 m,
  // gaitmap 2.67 -> 2.58 cm (with the gate below; 2.84 without), but the simulated run seeds 2 / 3 0.15 / 0.04 ->
  // 0.23 / 0.12 % (docs/GAIT.md, "x-io's loops against x-io's own method"). Needs the whole series: not streamed.
  double acc_compensation = 0.0;
  // A swing sample whose compensated specific force is more than this off g (m/s^2; 1 g) keeps its reading for the
  // filter: there the first pass' acceleration is not the readings' (a landing's velocity reset in the central
  // difference, the impact's share of the correction). Without it (a huge value) gaitmap 2.84 cm.
  double acc_compensation_gate_mps2 = 9.81;
};

struct PipelineParams {
  kinematics::HeadingReference heading = kinematics::HeadingReference::per_sensor;  // E -> W per sensor
  kinematics::JointHeadingParams joint_heading;  // the joints' check of those headings (streaming estimator)
  kinematics::SoleParams sole;
  gait::GaitPatternParams gait;
  gait::SupportParams support;
  displacement::DisplacementParams displacement;
  displacement::FootInsParams foot_ins;
  displacement::SwingSmootherParams swing_smoother;  // the feet-alone strapdowns' per-stride smoother
  displacement::ZuptSmootherParams zupt_smoother;    // ... or their stance-long zero-velocity filter
  FeetAloneParams feet;                              // ... and their strapdowns' own settings
  displacement::FootAnchoringParams foot_anchoring;
  // Move the pelvis sensor's acceleration to the root (rigid-body lever arm from its gyroscope); the INT
  // baseline never does, as in the paper.
  bool lever_arm = true;
  // Streaming estimator only: remove each sensor's own acceleration, as the chain and the displacement give it,
  // from its accelerometer before the orientation filter sees it (docs/METHOD.md, "Acceleration
  // compensation"). Off by default: with ideal sensors it removes the filters' systematic inclination error,
  // but with the simulated MEMS errors and on neura-s02 the result was worse (the filters' heading errors).
  bool acc_compensation = false;
  // Bridge a gap in one sensor from the others (docs/RELIABILITY.md, "Bridging a gap"): its segment's orientation
  // carried by its neighbours (gap_bridge.hpp, streaming estimator), a foot in a gap neither read as standing
  // by the anchoring nor judged by its last sample held for the support leg (its shank's sensor stands in), and
  // during a thigh, shank or pelvis gap the anchoring's chain error free to follow the feet
  // (FootAnchoringParams::degraded_drift_m_per_sqrt_s; so it is for 2 s after the joints' check turns a segment).
  // false: the filters' held attitudes and the last samples, as before issue 14's item 3 (for comparison).
  bool bridge_gaps = true;
};

struct FrameOutput {
  Eigen::Vector3d p_W_root = Eigen::Vector3d::Zero();      // pattern-aware displacement, m
  Eigen::Vector3d p_W_root_int = Eigen::Vector3d::Zero();  // INT baseline, m
  Eigen::Vector3d p_W_root_zupt = Eigen::Vector3d::Zero(); // pattern-aware, re-anchored on the feet, m
  Phase phase = Phase::stand;
  Support support = Support::both;
  Side anchor = Side::left;
  kinematics::BodyPose pose;
};

class Pipeline {
 public:
  // q_BS: each sensor's mounting on its segment (sensor -> segment).
  Pipeline(const Body& body, const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS,
           const PipelineParams& params = {});
  Pipeline(const Pipeline&) = delete;  // the displacement stage points at model_
  Pipeline& operator=(const Pipeline&) = delete;

  // One frame: segment orientations q_WB and the seven sensors' samples (in S), in kSegments order.
  // gaps: which sensors are in a gap, updated for this frame by the caller (the same tracker its orientations
  // were bridged by; read only with bridge_gaps). headings_turned: some segment's heading was turned since the
  // last frame (kinematics::JointHeadingCheck), so the chain's contacts are not differenced across it (the root
  // does not move by the turn).
  const FrameOutput& update(double time_s, const kinematics::Orientations& q_WB,
                            const std::array<const ImuSample*, kSegmentCount>& imu, const GapTracker& gaps,
                            bool headings_turned = false);
  const FrameOutput& output() const { return out_; }
  const gait::GaitPatternDetector& gait_detector() const { return gait_; }

 private:
  // The support contact's slide, horizontal, in W, m/s (DisplacementParams::slide_fresh_s; zero when it does not
  // apply): the support foot strapdown's velocity less its sensor's as the chain turns it about the fixed contact.
  // Reads gap_at_s_, which a turn of the headings sets as a gap does.
  Eigen::Vector3d support_slide(double time_s, double dt, const kinematics::Orientations& q_WB,
                                const std::array<const ImuSample*, kSegmentCount>& imu);

  PipelineParams params_;
  kinematics::KinematicModel model_;
  std::array<Eigen::Quaterniond, kSegmentCount> q_BS_;
  Eigen::Vector3d p_S_root_pelvis_;  // root relative to the pelvis sensor, in the pelvis frame B
  gait::GaitPatternDetector gait_;
  gait::SupportDetector support_;
  displacement::PatternAwareDisplacement disp_;
  displacement::IntegrationBaseline int_;
  std::array<displacement::FootIns, 2> foot_ins_;       // left, right
  std::array<double, 2> stood_at_s_{-1e300, -1e300};    // each foot strapdown's last standing sample, s
  std::array<double, 2> rest_began_s_{-1e300, -1e300};  // ... the first sample of that rest, s
  std::array<double, 2> gap_at_s_{-1e300, -1e300};      // each foot sensor's last sample in a gap or invalid, s
  // root -> each foot sensor in W at the last frame, m (`{}` would not zero Eigen's vectors)
  std::array<Eigen::Vector3d, 2> sensor_rel_prev_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> p_B_foot_sensor_;      // each foot sensor in its foot frame, m
  struct SwingFlags {        // since each foot last stood:
    bool airborne = false;      // the root was airborne (a flight or a candidate the feet had not confirmed)
    bool false_flight = false;  // ... and such a stretch ended as no flight that the sensors misread
    bool flew = false;          // a confirmed flight
  };
  std::array<SwingFlags, 2> swing_{};
  struct AirborneStretch {      // the root's current (or last) airborne stretch, a flight or a candidate:
    int frames = 0;             // how many frames it has lasted
    double start_s = 0;         // its first frame's time, s
    double min_rate_radps = 0;  // the slower foot's least angular rate over it and its end frame, rad/s
  };
  AirborneStretch airborne_;
  bool was_airborne_ = false;
  displacement::FootAnchoring anchoring_;
  FrameOutput out_;
  bool started_ = false;
  double t_prev_ = 0.0;
  Eigen::Vector3d omega_prev_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d acc_prev_S_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyr_prev_S_ = Eigen::Vector3d::Zero();
  bool chain_degraded_ = false;        // a thigh, shank or pelvis gap, or a turn of the joints' check ...
  double chain_degraded_until_ = 0.0;  // ... until then, s
  Phase prev_phase_ = Phase::stand;
  kinematics::BodyPose prev_pose_;
};

}  // namespace mmocap::pipeline
