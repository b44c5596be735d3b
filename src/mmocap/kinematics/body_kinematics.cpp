#include "mmocap/kinematics/body_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace mmocap::kinematics {

namespace {

// Samples one arc of the sole: tangent to the flat sole (z = -ankle_height) at x_tangent, of radius r, turning
// towards `direction` (-1 heel side, +1 toe side), from 0 to max_rad every step_rad.
void add_arc(std::array<Eigen::Vector3d, kMaxSolePoints>& pts, std::size_t& n, double x_tangent, double r,
             double ankle_height, double direction, double max_rad, double step_rad) {
  const auto steps = static_cast<std::size_t>(std::floor(max_rad / step_rad + 1e-9));
  for (std::size_t k = 0; k <= steps && n < kMaxSolePoints; ++k) {
    const double phi = static_cast<double>(k) * step_rad;
    pts[n++] = {x_tangent + direction * r * std::sin(phi), 0.0, -ankle_height + r * (1.0 - std::cos(phi))};
  }
}

}  // namespace

KinematicModel make_kinematic_model(const Body& body, const SoleParams& sole) {
  KinematicModel m;
  for (Side s : kSides) {
    const std::size_t i = index(s);
    const Leg& leg = body.leg(s);
    m.p_pelvis_hip[i] = hip_in_pelvis(body, s);
    m.v_thigh_knee[i] = {0.0, 0.0, -leg.thigh_length_m};
    m.v_shank_ankle[i] = {0.0, 0.0, -leg.shank_length_m};
    const FootGeometry& f = leg.foot;
    const double heel_x = -f.heel_to_ankle_m;
    const double toe_x = f.length_m - f.heel_to_ankle_m;
    const double step = std::max(sole.step_rad, 1e-3);
    std::size_t n = 0;
    if (sole.heel_radius_m > 0) {
      add_arc(m.p_foot_sole[i], n, heel_x + sole.heel_flat_offset_m, sole.heel_radius_m, f.ankle_height_m, -1.0,
              sole.heel_arc_max_rad, step);
    } else {
      m.p_foot_sole[i][n++] = {heel_x, 0.0, -f.ankle_height_m};
    }
    if (sole.forefoot_radius_m > 0) {
      add_arc(m.p_foot_sole[i], n, heel_x + sole.ball_fraction * f.length_m, sole.forefoot_radius_m,
              f.ankle_height_m, 1.0, sole.forefoot_arc_max_rad, step);
    } else if (n < kMaxSolePoints) {
      m.p_foot_sole[i][n++] = {toe_x, 0.0, -f.ankle_height_m};
    }
    const Eigen::Matrix3d R_toe = Eigen::AngleAxisd(f.toe_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (std::size_t k = 0; k < n; ++k) m.p_foot_sole[i][k] = R_toe * m.p_foot_sole[i][k];
    m.sole_points = n;  // the same for both feet: the count does not depend on the lengths
  }
  return m;
}

Eigen::Quaterniond calc_heading_W_from_E(const Eigen::Quaterniond& q_EB_pelvis) {
  const Eigen::Vector3d x_E = q_EB_pelvis * Eigen::Vector3d::UnitX();
  const double heading = std::atan2(x_E.y(), x_E.x());
  return Eigen::Quaterniond(Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitZ()));
}

std::array<Eigen::Quaterniond, kSegmentCount> calc_headings_W_from_E(
    const std::array<Eigen::Quaterniond, kSegmentCount>& q_ES_calibration_pose,
    const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS, HeadingReference reference) {
  std::array<Eigen::Quaterniond, kSegmentCount> q_WE;
  for (std::size_t i = 0; i < kSegmentCount; ++i) {
    const std::size_t k = reference == HeadingReference::per_sensor ? i : index(Segment::pelvis);
    q_WE[i] = calc_heading_W_from_E(q_ES_calibration_pose[k] * q_BS[k].conjugate());
  }
  return q_WE;
}

void calc_segment_orientations(const std::array<Eigen::Quaterniond, kSegmentCount>& q_ES,
                               const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS,
                               const std::array<Eigen::Quaterniond, kSegmentCount>& q_WE, Orientations& q_WB) {
  for (std::size_t i = 0; i < kSegmentCount; ++i) {
    q_WB[i] = (q_WE[i] * q_ES[i] * q_BS[i].conjugate()).normalized();
  }
}

BodyPose calc_body_pose(const KinematicModel& model, const Orientations& q_WB) {
  BodyPose pose;
  const Eigen::Matrix3d R_W_pelvis = q_WB[index(Segment::pelvis)].toRotationMatrix();
  for (Side s : kSides) {
    const std::size_t i = index(s);
    LegPose& leg = pose.legs[i];
    leg.hip = R_W_pelvis * model.p_pelvis_hip[i];
    leg.knee = leg.hip + q_WB[index(thigh(s))] * model.v_thigh_knee[i];            // eq. 1
    leg.ankle = leg.knee + q_WB[index(shank(s))] * model.v_shank_ankle[i];          // eqs. 2-3
    const Eigen::Matrix3d R_W_foot = q_WB[index(foot(s))].toRotationMatrix();
    // Only the height decides which sole point is lowest: the third row of R_W_foot suffices.
    const Eigen::RowVector3d z_row = R_W_foot.row(2);
    // A point must be lower by 1e-12 m than the best so far. The bar changes only when a point wins (rarely, in
    // a run of neighbours): a predicted branch instead of a select keeps the comparisons off one dependency chain.
    std::size_t best = 0;
    double bar = z_row.dot(model.p_foot_sole[i][0]) - 1e-12;
    for (std::size_t k = 1; k < model.sole_points; ++k) {
      const double z = z_row.dot(model.p_foot_sole[i][k]);
      if (__builtin_expect(z < bar, 0)) {
        bar = z - 1e-12;
        best = k;
      }
    }
    leg.lowest_sole_point = best;
    leg.contact = leg.ankle + R_W_foot * model.p_foot_sole[i][best];
  }
  return pose;
}

Eigen::Vector3d calc_sole_point(const KinematicModel& model, const Orientations& q_WB, const LegPose& leg,
                                Side side, std::size_t point) {
  return leg.ankle + q_WB[index(foot(side))] * model.p_foot_sole[index(side)][point];
}

Eigen::Vector3d calc_segment_point(const BodyPose& pose, const Orientations& q_WB, Segment seg,
                                   const Eigen::Vector3d& p_B) {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // the pelvis frame's origin is the root
  for (Side side : kSides) {
    const LegPose& leg = pose.leg(side);
    if (seg == thigh(side)) origin = leg.hip;
    if (seg == shank(side)) origin = leg.knee;
    if (seg == foot(side)) origin = leg.ankle;
  }
  return origin + q_WB[index(seg)] * p_B;
}

}  // namespace mmocap::kinematics
