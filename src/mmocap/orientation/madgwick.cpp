#include "mmocap/orientation/madgwick.hpp"

#include <cmath>

#include "mmocap/core/rotation_math.hpp"

namespace mmocap {

MadgwickFilter::MadgwickFilter(const MadgwickParams& params, EarthFrame frame, bool use_mag)
    : params_(params), q_EN_(q_frame_nwu(frame)), use_mag_(use_mag) {}

void MadgwickFilter::set_state(const Eigen::Quaterniond& q_ES) {
  q_NS_ = (q_EN_.conjugate() * q_ES).normalized();
  initialised_ = true;
  pending_dt_ = 0.0;
}

void MadgwickFilter::update(const ImuSample& s, double dt) {
  if (std::isfinite(dt) && dt > 0 && initialised_) pending_dt_ += dt;
  if (!s.gyr_S.allFinite()) return;
  const bool acc_ok = s.acc_S.allFinite() && s.acc_S.squaredNorm() > 1e-12;
  const bool mag_ok = use_mag_ && s.mag_S.allFinite() && s.mag_S.squaredNorm() > 0;
  if (!initialised_) {
    if (!acc_ok) return;
    q_NS_ = rotation::q_NS_from_acc_mag(s.acc_S, s.mag_S, mag_ok);
    initialised_ = true;
    return;
  }
  const double h = pending_dt_;
  pending_dt_ = 0.0;
  if (!(h > 0) || h > params_.max_step) return;

  const double w = q_NS_.w(), x = q_NS_.x(), y = q_NS_.y(), z = q_NS_.z();
  // Rate of the quaternion from the gyroscope: 0.5 q * (0, omega).
  const Eigen::Quaterniond omega_q(0.0, s.gyr_S.x(), s.gyr_S.y(), s.gyr_S.z());
  Eigen::Vector4d q_dot = 0.5 * (q_NS_ * omega_q).coeffs();  // Eigen order x, y, z, w

  if (acc_ok) {
    const Eigen::Vector3d a = s.acc_S.normalized();
    // Gravity direction: f_g = R_SN e_z - a (the third row of R_NS), Jacobian by q = (w, x, y, z).
    Eigen::Vector3d f(2 * (x * z - w * y) - a.x(), 2 * (w * x + y * z) - a.y(), 1 - 2 * (x * x + y * y) - a.z());
    Eigen::Matrix<double, 3, 4> J;
    J << -2 * y, 2 * z, -2 * w, 2 * x,  //
        2 * x, 2 * w, 2 * z, 2 * y,     //
        0, -4 * x, -4 * y, 0;
    Eigen::Vector4d grad = J.transpose() * f;  // order w, x, y, z
    if (mag_ok) {
      const Eigen::Vector3d m = s.mag_S.normalized();
      const Eigen::Vector3d h_N = q_NS_ * m;
      const double bx = h_N.head<2>().norm(), bz = h_N.z();
      const Eigen::Vector3d r1(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y));
      const Eigen::Vector3d r3(2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y));
      const Eigen::Vector3d fb = bx * r1 + bz * r3 - m;
      Eigen::Matrix<double, 3, 4> Jb;
      Jb.col(0) = bx * Eigen::Vector3d(0, -2 * z, 2 * y) + bz * Eigen::Vector3d(-2 * y, 2 * x, 0);
      Jb.col(1) = bx * Eigen::Vector3d(0, 2 * y, 2 * z) + bz * Eigen::Vector3d(2 * z, 2 * w, -4 * x);
      Jb.col(2) = bx * Eigen::Vector3d(-4 * y, 2 * x, 2 * w) + bz * Eigen::Vector3d(-2 * w, 2 * z, -4 * y);
      Jb.col(3) = bx * Eigen::Vector3d(-4 * z, -2 * w, 2 * x) + bz * Eigen::Vector3d(2 * x, 2 * y, 0);
      grad += Jb.transpose() * fb;
    }
    const double n = grad.norm();
    if (n > 1e-12) {
      grad /= n;
      q_dot.head<3>() -= params_.beta * grad.tail<3>();
      q_dot(3) -= params_.beta * grad(0);
    }
  }
  Eigen::Quaterniond q_new;
  q_new.coeffs() = q_NS_.coeffs() + q_dot * h;
  q_NS_ = q_new.normalized();
}

}  // namespace mmocap
