#include "mmocap/simulation/foot_contact.hpp"

#include <cmath>

namespace mmocap::sim {

SoleProfile make_sole(const FootGeometry& foot) {
  SoleProfile s;
  s.ankle_height_m = foot.ankle_height_m;
  s.heel_x_m = -foot.heel_to_ankle_m;
  s.toe_x_m = foot.length_m - foot.heel_to_ankle_m;
  s.heel_radius_m = 0.035;
  s.heel_tangent_x_m = s.heel_x_m + 0.015 + 0.35 * s.heel_radius_m;
  s.toe_radius_m = 0.05;
  s.toe_tangent_x_m = s.heel_x_m + 0.75 * foot.length_m;
  return s;
}

FootTurn foot_turn(double heading_rad, double roll_rad) {
  // Rz(h) * Ry(-r) with (ch, sh) and (cr, sr) the half angles' cosines and sines.
  const double ch = std::cos(0.5 * heading_rad), sh = std::sin(0.5 * heading_rad);
  const double cr = std::cos(0.5 * roll_rad), sr = std::sin(0.5 * roll_rad);
  FootTurn out;
  out.q_W_foot = Eigen::Quaterniond(ch * cr, sh * sr, -ch * sr, sh * cr);
  out.forward_W = {1.0 - 2.0 * sh * sh, 2.0 * sh * ch};
  out.cos_roll = 1.0 - 2.0 * sr * sr;
  out.sin_roll = 2.0 * sr * cr;
  return out;
}

Eigen::Quaterniond foot_orientation(double heading_rad, double roll_rad) {
  return foot_turn(heading_rad, roll_rad).q_W_foot;
}

FootOnGround foot_on_ground(const Footprint& fp, double roll, const SoleProfile& sole) {
  // Sagittal plane of the footprint: xi forward along the heading, zeta up, origin below the flat ankle.
  const bool heel = roll > 0.0;
  const double r = heel ? sole.heel_radius_m : sole.toe_radius_m;
  const double xc = heel ? sole.heel_tangent_x_m : sole.toe_tangent_x_m;
  // Arc centre: starts above its tangent point and rolls without slipping, so it moves by -r * roll.
  const double cxi = xc - r * roll;
  const double czeta = roll == 0.0 ? 0.0 : r;
  // The ankle relative to the arc centre in the foot frame, turned toe-up by roll.
  const double ox = -xc;
  const double oz = sole.ankle_height_m - (roll == 0.0 ? 0.0 : r);
  const FootTurn turn = foot_turn(fp.heading_rad, roll);
  const double c = turn.cos_roll, s = turn.sin_roll;
  const double axi = cxi + ox * c - oz * s;
  const double azeta = czeta + ox * s + oz * c;

  const Eigen::Vector2d fwd = turn.forward_W;
  FootOnGround out;
  const Eigen::Vector2d ankle_xy = fp.ground_W + axi * fwd;
  out.p_W_ankle = {ankle_xy.x(), ankle_xy.y(), azeta};
  out.q_W_foot = turn.q_W_foot;
  out.forward_W = fwd;
  const Eigen::Vector2d contact_xy = fp.ground_W + (roll == 0.0 ? 0.0 : cxi) * fwd;
  out.p_W_contact = {contact_xy.x(), contact_xy.y(), 0.0};
  return out;
}

}  // namespace mmocap::sim
