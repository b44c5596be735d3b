#include "mmocap/kinematics/joint_heading.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace mmocap::kinematics {

namespace {
// Rates further apart than this do not resolve a segment's angular acceleration (a row gap), s.
constexpr double kMaxDifferenced_s = 0.1;
}  // namespace

JointHeadingCheck::JointHeadingCheck(const Body& body, const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS,
                                     const JointHeadingParams& params)
    : p_(params) {
  // `{}` leaves Eigen's vectors uninitialised (their default constructor is user-provided): the low-passes and the
  // previous rates start at zero here, so that the first frame's k = 1 sets each low-pass to its input exactly.
  // Before, valgrind saw them read uninitialised, and the same walk-backward trial ended 0.114 or 2.21 m off.
  for (auto& joint : lp_) {
    for (Eigen::Vector2d& v : joint) v.setZero();
  }
  for (auto* a : {&gyr_prev_S_, &gyr_prev2_S_, &acc_prev_S_}) {
    for (Eigen::Vector3d& v : *a) v.setZero();
  }
  for (Eigen::Quaterniond& q : q_WS_prev_) q.setIdentity();
  for (Segment seg : kSegments) {
    z_S_[index(seg)] = q_BS[index(seg)].conjugate() * Eigen::Vector3d::UnitZ();
  }
  y_S_pelvis_ = q_BS[index(Segment::pelvis)].conjugate() * Eigen::Vector3d::UnitY();
  // A joint's position in its parent's frame B; the child's origin is the joint itself.
  auto r_S = [&](Segment seg, const Eigen::Vector3d& p_B_joint) -> Eigen::Vector3d {
    return q_BS[index(seg)].conjugate() * (p_B_joint - sensor_position(body, seg));
  };
  std::size_t j = 0;
  for (Side s : kSides) {
    const Leg& leg = body.leg(s);
    joints_[j++] = {Segment::pelvis, thigh(s), r_S(Segment::pelvis, hip_in_pelvis(body, s)),
                    r_S(thigh(s), Eigen::Vector3d::Zero())};
    joints_[j++] = {thigh(s), shank(s), r_S(thigh(s), {0.0, 0.0, -leg.thigh_length_m}),
                    r_S(shank(s), Eigen::Vector3d::Zero())};
    joints_[j++] = {shank(s), foot(s), r_S(shank(s), {0.0, 0.0, -leg.shank_length_m}),
                    r_S(foot(s), Eigen::Vector3d::Zero())};
  }
}

bool JointHeadingCheck::update_hip(std::size_t j, double dt, const std::array<Eigen::Quaterniond, kSegmentCount>& q_WS,
                                   const std::array<bool, kSegmentCount>& ok) {
  const Segment t = joints_[j].child;
  const Segment sh = joints_[j + 1].child;
  // The knee must have told the shank's frame from the thigh's first (its turn, applied_[j + 1]). A frame after a
  // row gap is one look at the knee, not the gap's worth of evidence (weighed by its dt, one frame after a 1 s gap
  // decided a hip on its own): it does not count, as its accelerations do not.
  if (decided_[j] || !decided_[j + 1] || !ok[index(sh)] || !(dt > 0) || dt > kMaxDifferenced_s) return false;
  const Eigen::Vector3d z_W_thigh = q_WS[index(t)] * z_S_[index(t)];
  const Eigen::Vector3d z_W_shank =
      Eigen::AngleAxisd(applied_[j + 1], Eigen::Vector3d::UnitZ()) * (q_WS[index(sh)] * z_S_[index(sh)]);
  const Eigen::Vector3d bend = z_W_thigh.cross(z_W_shank);  // along the knee's axis, |.| = sin(knee angle)
  if (bend.norm() < std::sin(p_.min_knee_rad)) return false;
  // + where the knee flexes backwards, as knees do, in the pelvis' frame; - where the leg is turned round.
  const double b = bend.dot(q_WS[index(Segment::pelvis)] * y_S_pelvis_);
  const std::size_t side = j / 3;
  bend_sum_[side] += b * dt;
  bend_norm_[side] += std::abs(b) * dt;
  if (bend_norm_[side] < p_.min_bend_evidence_s || std::abs(bend_sum_[side]) < p_.min_coherence * bend_norm_[side]) {
    return false;
  }
  decided_[j] = true;
  applied_[j] = bend_sum_[side] < 0 ? std::numbers::pi : 0.0;
  return true;
}

bool JointHeadingCheck::update(double dt, const std::array<Eigen::Quaterniond, kSegmentCount>& q_WS,
                               const std::array<const ImuSample*, kSegmentCount>& imu) {
  if (p_.max_agree_rad >= std::numbers::pi) return false;  // off
  // Once every joint has decided nothing here changes again (the low-passes serve undecided joints only).
  if (std::all_of(decided_.begin(), decided_.end(), [](bool d) { return d; })) return false;
  // This frame follows the previous one (a time step to difference over).
  const bool linked = started_ && dt > 0;
  std::array<bool, kSegmentCount> ok{};
  for (std::size_t i = 0; i < kSegmentCount; ++i) ok[i] = imu[i]->has_inertial() && q_WS[i].coeffs().allFinite();
  bool decided_now = false;
  // The hips' knee-bend test reads this frame's orientations.
  for (std::size_t j = 0; j < kJoints; ++j) {
    const Joint& jt = joints_[j];
    if (jt.parent != Segment::pelvis || decided_[j] || !ok[index(jt.parent)] || !ok[index(jt.child)]) continue;
    decided_now = update_hip(j, dt, q_WS, ok) || decided_now;
  }
  // The accelerations are those of the PREVIOUS frame: its angular acceleration is the central difference of the
  // rates either side of it (this frame's and the one before it). A backward difference lags by half a sample,
  // and where a segment's angular acceleration builds up fast (a shank kicked back as the foot lifts: 80 rad/s^2
  // within 20 ms) alpha x r is then off by several m/s^2 and outweighs the joint's own acceleration: the first
  // lift of the right foot in `skip` read the ankle as turned by 180 degrees at coherence 1.0 on every seed, with
  // exact orientations and noise-free samples. Deciding one frame later costs nothing.
  if (linked) {
    // The horizontal specific force of a point r (in S) fixed to sensor i's segment, in W, at the previous frame.
    struct Point {
      Eigen::Vector2d h_W;  // horizontal specific force, m/s^2
      double unsure = 0.0;  // how far alpha x r may be off, m/s^2: |r| half the two one-sided alphas' difference
    };
    auto horizontal = [&](Segment seg, const Eigen::Vector3d& r_S) -> Point {
      const std::size_t i = index(seg);
      const Eigen::Vector3d& w = gyr_prev_S_[i];
      // Differenced only across rates this sensor had (one missing, dropped or before the first frame, has none:
      // a rate differenced against nothing would read as a spike of angular acceleration) and within a sample or
      // two (across a row gap the difference is no angular acceleration, and the frame after a gap restarts the
      // low-passes from it: a wrong alpha x r there left both of a hip's high-passed accelerations ~1 m/s^2 off,
      // coherent at 145 degrees, and turned a correctly mounted thigh).
      const bool next = ok[i] && dt <= kMaxDifferenced_s;
      const bool before = prev_linked_ && ok_prev2_[i] && dt_prev_ <= kMaxDifferenced_s;
      Eigen::Vector3d alpha = Eigen::Vector3d::Zero();
      // A one-sided difference (a neighbour's rate missing) or rates further apart than a sample or two cannot
      // show how far alpha x r is off, and a one-sided alpha is what turned the right ankle: such a sample feeds
      // the low-passes but not the sums.
      double unsure = std::numeric_limits<double>::infinity();
      if (next && before) {
        alpha = (imu[i]->gyr_S - gyr_prev2_S_[i]) / (dt + dt_prev_);
        const Eigen::Vector3d after_S = (imu[i]->gyr_S - w) / dt, before_S = (w - gyr_prev2_S_[i]) / dt_prev_;
        unsure = 0.5 * (after_S - before_S).norm() * r_S.norm();
      } else if (next) {
        alpha = (imu[i]->gyr_S - w) / dt;
      } else if (before) {
        alpha = (w - gyr_prev2_S_[i]) / dt_prev_;
      }
      const Eigen::Vector3d f = acc_prev_S_[i] + alpha.cross(r_S) + w.cross(w.cross(r_S));
      return {(q_WS_prev_[i] * f).head<2>(), unsure};
    };
    // The previous frame's own step (from the one before it) weighs it and sets its low-pass gain.
    const bool first = !prev_linked_;
    const double step = first ? 0.0 : dt_prev_;
    const double k_run = first ? 1.0 : 1.0 - std::exp(-step / p_.highpass_s);
    for (std::size_t j = 0; j < kJoints; ++j) {
      const Joint& jt = joints_[j];
      if (decided_[j] || !ok_prev_[index(jt.parent)] || !ok_prev_[index(jt.child)]) continue;
      const std::array<Point, 2> pt = {horizontal(jt.parent, jt.r_S_parent), horizontal(jt.child, jt.r_S_child)};
      // A joint's low-passes start at their first input, the first frame both its segments have (k = 1).
      const bool joint_first = first || !lp_started_[j];
      const double k = joint_first ? 1.0 : k_run;
      lp_started_[j] = true;
      std::array<std::complex<double>, 2> z;
      for (std::size_t m = 0; m < 2; ++m) {
        lp_[j][m] += k * (pt[m].h_W - lp_[j][m]);
        const Eigen::Vector2d hp = pt[m].h_W - lp_[j][m];
        z[m] = {hp.x(), hp.y()};
      }
      // Only motion counts: standing's sway and the filters' noise are a few tenths of a m/s^2 and can look
      // coherent for seconds.
      const double w = std::abs(z[0]) * std::abs(z[1]);
      if (joint_first || w < p_.min_product_m2ps4) continue;
      // Nor a sample whose angular acceleration the rates do not resolve (it changes within a sample: a push-off,
      // an impact), where alpha x r may be off by more than the joint's own acceleration (run's push-off: the
      // shank's alpha changes by 100 rad/s^2 within a sample, and the right ankle read 180 degrees on 14 of 20
      // seeds with the central difference alone).
      bool unsure = false;
      for (std::size_t m = 0; m < 2; ++m) unsure = unsure || pt[m].unsure > p_.max_unsure * std::abs(z[m]);
      if (unsure) continue;
      sum_[j] += z[0] * std::conj(z[1]) * step;
      norm_[j] += w * step;
      if (norm_[j] >= p_.min_evidence && joint_coherence(j) >= p_.min_coherence) {
        decided_[j] = true;
        decided_now = true;
        const double delta = joint_delta_rad(j);
        // The calibration pose says which way the segment's frame lies up to its front and back; the joint says
        // which of the two.
        applied_[j] = std::abs(delta) > p_.max_agree_rad ? std::numbers::pi : 0.0;
      }
    }
  }
  for (std::size_t i = 0; i < kSegmentCount; ++i) {
    ok_prev2_[i] = ok_prev_[i];
    gyr_prev2_S_[i] = gyr_prev_S_[i];
    ok_prev_[i] = ok[i];
    if (ok[i]) {
      gyr_prev_S_[i] = imu[i]->gyr_S;
      acc_prev_S_[i] = imu[i]->acc_S;
      q_WS_prev_[i] = q_WS[i];
    }
  }
  prev_linked_ = linked;
  dt_prev_ = dt;
  started_ = true;
  if (!decided_now) return false;
  // Down each leg: a segment whose joint has decided follows its parent's correction and the joint's turn; one
  // whose joint has not keeps its own calibration-pose heading (0).
  bool changed = false;
  for (std::size_t j = 0; j < kJoints; ++j) {
    const double parent = joints_[j].parent == Segment::pelvis ? 0.0 : correction_[index(joints_[j].parent)];
    const double c = decided_[j] ? parent + applied_[j] : 0.0;
    double& out = correction_[index(joints_[j].child)];
    changed = changed || c != out;
    out = c;
  }
  return changed;
}

}  // namespace mmocap::kinematics
