#include "mmocap/displacement/swing_smoother.hpp"

#include <Eigen/Cholesky>

#include <stdexcept>

#include "mmocap/displacement/strapdown_error.hpp"

namespace mmocap::displacement {

std::optional<Eigen::Vector2d> tilt_of(const Eigen::Vector3d& f_W) {
  const double n = f_W.norm();
  if (!(n > 0)) return std::nullopt;
  return Eigen::Vector2d(-f_W.y() / n, f_W.x() / n);
}

SwingSmoother::SwingSmoother(const SwingSmootherParams& params, std::size_t capacity)
    : params_(params), capacity_(capacity) {
  P_.reserve(capacity + 1);
  Phi_.reserve(capacity);
  x_.reserve(capacity + 1);
}

void SwingSmoother::begin() {
  P_.clear();
  Phi_.clear();
  x_.clear();
  overflow_ = false;
  State d = State::Zero();
  const double tilt2 = params_.tilt_prior_rad * params_.tilt_prior_rad;
  d.head<3>() << tilt2, tilt2, params_.heading_prior_rad * params_.heading_prior_rad;
  d.segment<3>(3).setConstant(params_.start_velocity_mps * params_.start_velocity_mps);
  d.tail<3>().setConstant(params_.gyro_bias_prior_rad_s * params_.gyro_bias_prior_rad_s);
  P_.push_back(d.asDiagonal());
}

void SwingSmoother::propagate(double dt, const Eigen::Quaterniond& q_WS_prev, const Eigen::Vector3d& f_S_prev,
                              const Eigen::Quaterniond& q_WS, const Eigen::Vector3d& f_S) {
  if (P_.empty()) throw std::logic_error("SwingSmoother::propagate before begin");
  if (overflow_ || P_.size() > capacity_) {
    overflow_ = true;
    return;
  }
  const Eigen::Matrix3d R = (q_WS_prev.toRotationMatrix() + q_WS.toRotationMatrix()) * 0.5;
  const Eigen::Vector3d f_W = 0.5 * (q_WS_prev * f_S_prev + q_WS * f_S);
  Cov Phi = Cov::Identity();
  set_strapdown_error_transition(Phi, R, f_W, dt);
  Cov P = Phi * P_.back() * Phi.transpose();
  add_strapdown_error_noise(P, params_.gyro_noise_rad_sqrt_s, params_.acc_noise_mps_sqrt_s, dt);
  Phi_.push_back(Phi);
  P_.push_back(P);
}

bool SwingSmoother::finish(const Eigen::Vector3d& v_end_W, const std::optional<Eigen::Vector2d>& tilt_W) {
  x_.clear();
  if (overflow_ || P_.empty()) return false;
  const std::size_t m = tilt_W ? 5 : 3;
  Eigen::Matrix<double, 5, 12> H = Eigen::Matrix<double, 5, 12>::Zero();
  Eigen::Matrix<double, 5, 1> z = Eigen::Matrix<double, 5, 1>::Zero();
  Eigen::Matrix<double, 5, 1> r = Eigen::Matrix<double, 5, 1>::Zero();
  H.block<3, 3>(0, 3).setIdentity();
  z.head<3>() = v_end_W;
  r.head<3>().setConstant(params_.end_velocity_mps * params_.end_velocity_mps);
  if (tilt_W) {
    H(3, 0) = 1.0;
    H(4, 1) = 1.0;
    z.tail<2>() = *tilt_W;
    r.tail<2>().setConstant(params_.end_tilt_rad * params_.end_tilt_rad);
  }
  const auto Hm = H.topRows(m);
  const Eigen::MatrixXd S = Hm * P_.back() * Hm.transpose() + Eigen::MatrixXd(r.head(m).asDiagonal());
  State lambda = Hm.transpose() * S.ldlt().solve(z.head(m));
  const std::size_t n = P_.size();
  x_.resize(n);
  for (std::size_t k = n; k-- > 0;) {
    x_[k] = P_[k] * lambda;
    if (k > 0) lambda = Phi_[k - 1].transpose() * lambda;
  }
  return true;
}

}  // namespace mmocap::displacement
