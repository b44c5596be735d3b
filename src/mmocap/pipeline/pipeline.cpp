#include "mmocap/pipeline/pipeline.hpp"

#include <cmath>
#include <limits>

#include "mmocap/pipeline/parameters.hpp"

namespace mmocap::pipeline {

namespace {
// The chain counts as degraded this long after a thigh, shank or pelvis gap (the realignment takes 1 s) or a turn
// of the joints' check, s.
constexpr double kDegradedAfter_s = 2.0;

const PipelineParams& validated(const PipelineParams& params) {
  validate(params, "PipelineParams");
  return params;
}
}  // namespace

Pipeline::Pipeline(const Body& body, const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS,
                   const PipelineParams& params)
    : params_(validated(params)),
      model_(kinematics::make_kinematic_model(body, params.sole)),
      q_BS_(q_BS),
      p_S_root_pelvis_(-sensor_position(body, Segment::pelvis)),
      gait_(params.gait),
      support_(params.support),
      disp_(model_, params.displacement),
      foot_ins_{displacement::FootIns(params.foot_ins), displacement::FootIns(params.foot_ins)},
      p_B_foot_sensor_{sensor_position(body, Segment::foot_l), sensor_position(body, Segment::foot_r)},
      anchoring_(params.foot_anchoring) {}

Eigen::Vector3d Pipeline::support_slide(double time_s, double dt, const kinematics::Orientations& q_WB,
                                       const std::array<const ImuSample*, kSegmentCount>& imu) {
  std::array<Eigen::Vector3d, 2> rel;  // root -> each foot sensor in W, from the chain
  for (Side s : kSides) {
    rel[index(s)] = kinematics::calc_segment_point(out_.pose, q_WB, foot(s), p_B_foot_sensor_[index(s)]);
  }
  const std::array<Eigen::Vector3d, 2> rel_prev = sensor_rel_prev_;
  sensor_rel_prev_ = rel;
  const displacement::DisplacementParams& p = params_.displacement;
  if (!started_ || dt <= 0 || p.slide_fresh_s <= 0 || gait_.airborne()) return Eigen::Vector3d::Zero();
  const Side s = out_.anchor;
  const std::size_t i = index(s);
  const ImuSample& f = *imu[index(foot(s))];
  // The strapdown's velocity (at the last frame) is from a rest that began after the foot's last gap or turn of
  // the headings and the realignment after it (kDegradedAfter_s: its attitude is the bridge's until then), and
  // fresh; a flat foot, not rolling over its sole.
  if (foot_ins_[i].standing() || time_s - stood_at_s_[i] >= p.slide_fresh_s ||
      rest_began_s_[i] - gap_at_s_[i] < kDegradedAfter_s ||
      f.gyr_S.norm() >= p.slide_max_rate_radps) {
    return Eigen::Vector3d::Zero();
  }
  // The sensor's velocity as the chain has it, turning about the fixed contact (the same material sole point at
  // both ends, as eq. 10 differences it).
  const std::size_t k = prev_pose_.leg(s).lowest_sole_point;
  const Eigen::Vector3d c_now = kinematics::calc_sole_point(model_, q_WB, out_.pose.leg(s), s, k);
  const Eigen::Vector3d v_chain = ((rel[i] - c_now) - (rel_prev[i] - prev_pose_.leg(s).contact)) / dt;
  Eigen::Vector3d slide = foot_ins_[i].velocity() - v_chain;
  slide.z() = 0.0;  // the height has its floor pull
  return slide.norm() >= p.slide_min_mps ? slide : Eigen::Vector3d::Zero();
}

const FrameOutput& Pipeline::update(double time_s, const kinematics::Orientations& q_WB,
                                    const std::array<const ImuSample*, kSegmentCount>& imu, const GapTracker& gaps,
                                    bool headings_turned) {
  const double dt = started_ ? time_s - t_prev_ : 0.0;
  out_.pose = kinematics::calc_body_pose(model_, q_WB);

  // Root acceleration in W from the pelvis sensor (a dropped sample holds the last one; so does a clipped one,
  // displacement.pelvis_saturation_mps2, except for INT, which takes the sensor as it reads).
  const ImuSample& pel = *imu[index(Segment::pelvis)];
  const Eigen::Vector3d acc_read_S = pel.acc_S.allFinite() ? pel.acc_S : acc_prev_S_;
  const bool clipped = acc_read_S.cwiseAbs().maxCoeff() >= params_.displacement.pelvis_saturation_mps2;
  const Eigen::Vector3d acc_S = clipped ? acc_prev_S_ : acc_read_S;
  const Eigen::Vector3d gyr_S = pel.gyr_S.allFinite() ? pel.gyr_S : gyr_prev_S_;
  const Eigen::Quaterniond q_WS = q_WB[index(Segment::pelvis)] * q_BS_[index(Segment::pelvis)];
  const Eigen::Vector3d f_W = q_WS * acc_S;
  Eigen::Vector3d a_W_root = f_W + kGravity_W;
  Eigen::Vector3d f_W_root = f_W;
  if (params_.lever_arm) {
    const Eigen::Vector3d omega_W = q_WS * gyr_S;
    const Eigen::Vector3d r_W = q_WB[index(Segment::pelvis)] * p_S_root_pelvis_;
    const Eigen::Vector3d alpha_W = dt > 0 ? Eigen::Vector3d((omega_W - omega_prev_W_) / dt) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d lever = alpha_W.cross(r_W) + omega_W.cross(omega_W.cross(r_W));
    a_W_root += lever;
    f_W_root += lever;
    omega_prev_W_ = omega_W;
  }
  acc_prev_S_ = acc_S;
  gyr_prev_S_ = gyr_S;
  // Which sensors are in a gap: without a valid sample for longer than their last one stands in for.
  std::array<bool, kSegmentCount> in_gap{};
  if (params_.bridge_gaps) in_gap = gaps.in_gap();

  gait::GaitInput gin;
  gin.time_s = time_s;
  gin.f_W_root_z_mps2 = f_W_root.z();
  gait::SupportInput sin;
  sin.time_s = time_s;
  for (Side s : kSides) {
    // A foot in a gap is judged by its shank's sensor: its last sample held would say "still" (or "moving") for
    // the whole gap, and the support would stay on (or off) that foot while the body walks on.
    const bool by_shank = in_gap[index(foot(s))] && !in_gap[index(shank(s))];
    const ImuSample& f = *imu[index(by_shank ? shank(s) : foot(s))];
    const double an = f.acc_S.allFinite() ? f.acc_S.norm() : kNaN;
    const double gn = f.gyr_S.allFinite() ? f.gyr_S.norm() : kNaN;
    gin.foot_acc_norm_mps2[index(s)] = an;
    gin.foot_gyr_norm_radps[index(s)] = gn;
    sin.foot_acc_norm_mps2[index(s)] = an;
    sin.foot_gyr_norm_radps[index(s)] = gn;
    sin.contact_z_m[index(s)] = out_.pose.leg(s).contact.z();
  }
  gin.root_height_m = -std::min(sin.contact_z_m[0], sin.contact_z_m[1]);
  gin.contact_z_m = sin.contact_z_m;
  if (started_ && !headings_turned) {
    // Each contact's motion over the frame, the same material sole point at both ends.
    std::array<Eigen::Vector3d, 2> d;
    for (Side s : kSides) {
      const std::size_t k = prev_pose_.leg(s).lowest_sole_point;
      d[index(s)] = kinematics::calc_sole_point(model_, q_WB, out_.pose.leg(s), s, k) - prev_pose_.leg(s).contact;
    }
    sin.d_contact_lr_m = d[index(Side::left)] - d[index(Side::right)];
  }

  out_.phase = gait_.update(gin);
  if (gait_.airborne() && !was_airborne_) airborne_ = {0, time_s, std::numeric_limits<double>::infinity()};
  if (gait_.airborne()) ++airborne_.frames;
  if (gait_.airborne() || gait_.events().false_flight) {
    airborne_.min_rate_radps = std::fmin(airborne_.min_rate_radps,
                                         std::fmin(gin.foot_gyr_norm_radps[0], gin.foot_gyr_norm_radps[1]));
  }
  was_airborne_ = gait_.airborne();
  // A false flight the sensors misread (docs/METHOD.md, "A false flight re-bases"): a single sample or one of at
  // most kShortestBodyDip_s (no motion of the body is that short: a clip's content above the sampling rate, an
  // impact; in time, so that it reads the same at any rate), or one through which no foot stood still (both
  // turning at foot_ins.max_gyro_rad_s or more: a foot spinning on the floor, CMU 131_01's turns). A walk's own
  // dip, tens of milliseconds with a foot planted (the figure-eight's turns), is no misreading.
  constexpr double kShortestBodyDip_s = 0.011;  // 1 / 2 / 4 frames at 100 / 200 / 400 Hz, with jitter's margin
  const bool too_short = airborne_.frames <= 1 || time_s - airborne_.start_s <= kShortestBodyDip_s;
  const bool misread = gait_.events().false_flight &&
                       (too_short || airborne_.min_rate_radps >= params_.foot_ins.max_gyro_rad_s);
  sin.airborne = gait_.in_flight();
  const gait::SupportOutput& sup = support_.update(sin);
  out_.anchor = sup.anchor;
  out_.support = gait_.in_flight() ? Support::none : sup.label;

  displacement::DisplacementInput din;
  din.time_s = time_s;
  din.pose = &out_.pose;
  din.q_WB = &q_WB;
  din.a_W_root = a_W_root;
  din.phase = out_.phase;
  din.airborne = gait_.airborne();
  din.flight_confirmed = gait_.in_flight();
  din.anchor = out_.anchor;
  din.acc_clipped = clipped;
  if (clipped) {  // the clipped axes' directions in W
    const Eigen::Matrix3d R_WS = q_WS.toRotationMatrix();
    for (int i = 0; i < 3; ++i) {
      if (std::abs(acc_read_S(i)) < params_.displacement.pelvis_saturation_mps2) continue;
      din.clipped_W += R_WS.col(i) * R_WS.col(i).transpose();
    }
  }
  {
    const std::size_t k = index(foot(out_.anchor));
    const Eigen::Vector3d& gyr_anchor_S = imu[k]->gyr_S;
    const Eigen::Vector3d w_W =
        q_WB[k] * q_BS_[k] * (gyr_anchor_S.allFinite() ? gyr_anchor_S : Eigen::Vector3d::Zero());
    din.anchor_roll_rate_radps = std::hypot(w_W.x(), w_W.y());
  }
  // A turn of the headings is a gap for the slide too: the strapdowns' velocities were integrated in the old ones.
  for (Side s : kSides) {
    if (headings_turned || in_gap[index(foot(s))] || !imu[index(foot(s))]->gyr_S.allFinite()) {
      gap_at_s_[index(s)] = time_s;
    }
  }
  din.support_slide_W = support_slide(time_s, dt, q_WB, imu);
  if (headings_turned) disp_.rebase(out_.pose);
  out_.p_W_root = disp_.update(din);
  out_.p_W_root_int = int_.update(time_s, (clipped ? (q_WS * acc_read_S).eval() : f_W) + kGravity_W);

  // The feet's own paths, and where the chain puts the same points.
  std::array<displacement::FootObservation, 2> feet;
  for (Side s : kSides) {
    const std::size_t i = index(s);
    const Eigen::Quaterniond& q_WB_foot = q_WB[index(foot(s))];
    const ImuSample& f = *imu[index(foot(s))];
    feet[i].p_W_chain = out_.p_W_root + kinematics::calc_segment_point(out_.pose, q_WB, foot(s), p_B_foot_sensor_[i]);
    foot_ins_[i].update_with_chain(time_s, q_WB_foot * q_BS_[index(foot(s))], f.acc_S, f.gyr_S, feet[i].p_W_chain);
    // A foot without data is not standing where its strapdown last stood (the anchoring would hold the root to it).
    feet[i].standing = foot_ins_[i].standing() && !in_gap[index(foot(s))];
    if (foot_ins_[i].standing()) {
      if (stood_at_s_[i] < t_prev_ || !started_) rest_began_s_[i] = time_s;  // a new rest (not the last frame's)
      stood_at_s_[i] = time_s;
    }
    // A misread false flight in this foot's swing (the root in free fall, the feet down), and no flight: its
    // strapdown re-bases at the next stance. A swing through a flight lands as an ordinary stance.
    SwingFlags& w = swing_[i];
    if (misread && w.airborne) w.false_flight = true;
    w.flew = w.flew || gait_.in_flight();
    // So does a swing whose accelerometer clipped and whose end velocity error is large (FootIns).
    feet[i].rebase = feet[i].standing && ((w.false_flight && !w.flew) || foot_ins_[i].swing_untrusted());
    if (feet[i].standing) {
      w = {};
    } else if (gait_.airborne()) {
      w.airborne = true;
    }
    feet[i].p_W_ins = foot_ins_[i].position();
    feet[i].epoch = foot_ins_[i].epoch();
  }
  const Eigen::Vector3d x_W_pelvis = q_WB[index(Segment::pelvis)] * Eigen::Vector3d::UnitX();
  // A thigh, shank or the pelvis in a gap, and for a while after it (the realignment, gap_bridge.hpp): the chain's
  // middle is guessed, the feet's strapdowns are not. So is a chain whose headings the joints' check has just
  // turned: the legs were swung the wrong way round until now, and the feet's strapdowns (whose anchoring the
  // chain's gate would otherwise refuse) carry the root.
  bool degrade = headings_turned;
  for (Segment seg : kSegments) degrade = degrade || (!is_foot(seg) && in_gap[index(seg)]);
  if (degrade) {
    chain_degraded_until_ = time_s + kDegradedAfter_s;
    chain_degraded_ = true;
  }
  if (chain_degraded_ && time_s > chain_degraded_until_) chain_degraded_ = false;
  out_.p_W_root_zupt = anchoring_.update(time_s, out_.p_W_root, std::atan2(x_W_pelvis.y(), x_W_pelvis.x()), feet,
                                         chain_degraded_);

  prev_phase_ = out_.phase;
  prev_pose_ = out_.pose;
  started_ = true;
  t_prev_ = time_s;
  return out_;
}

}  // namespace mmocap::pipeline
