#include "mmocap/core/body.hpp"

namespace mmocap {

bool Body::has_all_mountings() const {
  for (const auto& m : sensors) {
    if (!m.q_BS) return false;
  }
  return true;
}

Eigen::Vector3d hip_in_pelvis(const Body& body, Side side) {
  const double half = 0.5 * body.hip_width_m;
  return {0.0, side == Side::left ? half : -half, 0.0};
}

Eigen::Vector3d default_sensor_position(const Body& body, Segment seg) {
  switch (seg) {
    case Segment::pelvis: return Eigen::Vector3d::Zero();
    case Segment::thigh_l: return {0.0, 0.0, -0.5 * body.leg(Side::left).thigh_length_m};
    case Segment::thigh_r: return {0.0, 0.0, -0.5 * body.leg(Side::right).thigh_length_m};
    case Segment::shank_l: return {0.0, 0.0, -0.5 * body.leg(Side::left).shank_length_m};
    case Segment::shank_r: return {0.0, 0.0, -0.5 * body.leg(Side::right).shank_length_m};
    case Segment::foot_l:
    case Segment::foot_r: {
      const FootGeometry& f = body.leg(seg == Segment::foot_l ? Side::left : Side::right).foot;
      // Above the middle of the sole, which runs along the foot's long axis.
      return Eigen::AngleAxisd(f.toe_yaw_rad, Eigen::Vector3d::UnitZ()) *
             Eigen::Vector3d(0.5 * f.length_m - f.heel_to_ankle_m, 0.0, 0.0);
    }
  }
  return Eigen::Vector3d::Zero();
}

Eigen::Vector3d sensor_position(const Body& body, Segment seg) {
  const auto& p = body.sensor(seg).p_B_sensor;
  return p ? *p : default_sensor_position(body, seg);
}

}  // namespace mmocap
