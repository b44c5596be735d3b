#include "mmocap/simulation/motion.hpp"

#include <algorithm>
#include <cmath>

#include "mmocap/simulation/leg_ik.hpp"

namespace mmocap::sim {

namespace {

template <class T>
const T& interval_at(const std::vector<T>& items, double t) {
  // The last item that begins at or before t; the first one holds before its begin.
  auto it = std::upper_bound(items.begin(), items.end(), t,
                             [](double tv, const T& item) { return tv < item.t_begin_s; });
  if (it == items.begin()) return items.front();
  return *(it - 1);
}

double settle_term(const MotionPlan& plan, double t) {
  if (plan.settle_drop_m == 0.0 || t <= plan.settle_begin_s) return 0.0;
  const double s = smoothstep5((t - plan.settle_begin_s) / (plan.settle_end_s - plan.settle_begin_s));
  return -plan.settle_drop_m * s * s;
}

}  // namespace

double upright_root_height(const Body& body) {
  // Both legs straight; the root sits at the mean of the two hips.
  const Leg& l = body.leg(Side::left);
  const Leg& r = body.leg(Side::right);
  return 0.5 * (l.foot.ankle_height_m + l.thigh_length_m + l.shank_length_m + r.foot.ankle_height_m +
                r.thigh_length_m + r.shank_length_m);
}

double root_height(const MotionPlan& plan, double t) { return plan.root_z.value(t) + settle_term(plan, t); }

Eigen::Quaterniond pelvis_orientation(const MotionPlan& plan, double t) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(plan.pelvis_yaw.value(t), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(plan.pelvis_pitch.value(t), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(plan.pelvis_roll.value(t), Eigen::Vector3d::UnitX()));
}

Phase phase_at(const MotionPlan& plan, double t) {
  if (plan.phases.empty()) return Phase::stand;
  return interval_at(plan.phases, t).phase;
}

FootState foot_state(const MotionPlan& plan, const Body& body, Side side, double t) {
  const auto& intervals = plan.feet[index(side)];
  const FootInterval& iv = interval_at(intervals, t);
  const FootGeometry& geom = body.leg(side).foot;
  const SoleProfile sole = make_sole(geom);
  FootState out;
  if (iv.mode == FootInterval::Mode::stance) {
    const double roll = iv.roll.value(t);
    const FootOnGround g = foot_on_ground(iv.footprint, roll, sole);
    out.p_W_ankle = g.p_W_ankle;
    out.q_W_foot = g.q_W_foot;
    out.contact = true;
    out.p_W_contact = g.p_W_contact;
    out.heading_rad = iv.footprint.heading_rad;
    out.forward_W = g.forward_W;
    if (roll == 0.0 && iv.flat_end_s > iv.flat_begin_s) {
      // Centre of pressure from the heel arc's tangent point to the ball while the foot is flat.
      const double s = std::clamp((t - iv.flat_begin_s) / (iv.flat_end_s - iv.flat_begin_s), 0.0, 1.0);
      const double x = sole.heel_tangent_x_m + s * (sole.toe_tangent_x_m - sole.heel_tangent_x_m);
      const Eigen::Vector2d p = iv.footprint.ground_W + x * g.forward_W;
      out.p_W_contact = {p.x(), p.y(), 0.0};
    }
    return out;
  }
  Eigen::Vector3d p(iv.x.value(t), iv.y.value(t), iv.z.value(t));
  if (iv.clearance_m != 0.0 && iv.bump_end_s > iv.t_begin_s) {
    const double s = (t - iv.t_begin_s) / (iv.bump_end_s - iv.t_begin_s);
    if (s > 0.0 && s < 1.0) {
      const double r = 1.0 - s;
      p.z() += iv.bump_early ? iv.clearance_m * 198.8 * s * s * s * r * r * r * r * r
                             : iv.clearance_m * 64.0 * s * s * s * r * r * r;
    }
  }
  if (iv.relative_to_root) {
    p += Eigen::Vector3d(plan.root_x.value(t), plan.root_y.value(t), root_height(plan, t));
  }
  out.p_W_ankle = p;
  out.heading_rad = iv.heading.value(t);
  const FootTurn turn = foot_turn(out.heading_rad, iv.pitch.value(t));
  out.q_W_foot = turn.q_W_foot;
  out.forward_W = turn.forward_W;
  out.contact = false;
  return out;
}

BodyState evaluate(const MotionPlan& plan, const Body& body, double t) {
  if (plan.external) return plan.external->pose(t);
  BodyState st;
  st.p_W_root = {plan.root_x.value(t), plan.root_y.value(t), root_height(plan, t)};
  const Eigen::Quaterniond q_W_pelvis = pelvis_orientation(plan, t);
  st.q_WB[index(Segment::pelvis)] = q_W_pelvis;
  st.p_W_origin[index(Segment::pelvis)] = st.p_W_root;
  for (Side side : kSides) {
    const FootState f = foot_state(plan, body, side, t);
    const Eigen::Vector3d p_W_hip = st.p_W_root + q_W_pelvis * hip_in_pelvis(body, side);
    const Eigen::Vector3d knee_forward(f.forward_W.x(), f.forward_W.y(), 0.0);
    const Leg& leg = body.leg(side);
    const LegSolution s = solve_leg(p_W_hip, f.p_W_ankle, knee_forward, leg.thigh_length_m, leg.shank_length_m);
    st.q_WB[index(thigh(side))] = s.q_W_thigh;
    st.q_WB[index(shank(side))] = s.q_W_shank;
    st.q_WB[index(foot(side))] = f.q_W_foot;
    st.p_W_origin[index(thigh(side))] = p_W_hip;
    st.p_W_origin[index(shank(side))] = s.p_W_knee;
    st.p_W_origin[index(foot(side))] = f.p_W_ankle;
    st.contact[index(side)] = f.contact;
    st.p_W_contact[index(side)] = f.p_W_contact;
    st.knee_flexion_rad[index(side)] = s.knee_flexion_rad;
    st.overstretched = st.overstretched || s.overstretched;
  }
  st.phase = phase_at(plan, t);
  return st;
}

}  // namespace mmocap::sim
