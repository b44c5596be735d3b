#include "mmocap/displacement/zupt_smoother.hpp"

#include <Eigen/Cholesky>

#include <stdexcept>

#include "mmocap/core/rotation_math.hpp"
#include "mmocap/displacement/rolling_rest.hpp"
#include "mmocap/displacement/strapdown_error.hpp"
#include "mmocap/displacement/swing_smoother.hpp"

namespace mmocap::displacement {

namespace {
ZuptSmoother::State unit(int i) { return ZuptSmoother::State::Unit(i); }
}  // namespace

ZuptSmoother::ZuptSmoother(const ZuptSmootherParams& params, std::size_t capacity)
    : params_(params), capacity_(capacity) {
  q_.reserve(capacity);
  v_.reserve(capacity);
  p_.reserve(capacity);
  b_.reserve(capacity);
  a_.reserve(capacity);
  if (params_.smooth) {
    P_post_.reserve(capacity);
    Phi_.reserve(capacity);
    dt_.reserve(capacity);
    u_.reserve(capacity);
  }
}

void ZuptSmoother::begin(const Eigen::Quaterniond& q_WS, const Eigen::Vector3d& f_S, const Eigen::Vector3d& omega_S,
                         double g_mps2) {
  if (capacity_ == 0) throw std::logic_error("ZuptSmoother: no capacity");
  q_.clear();
  v_.clear();
  p_.clear();
  b_.clear();
  a_.clear();
  P_post_.clear();
  Phi_.clear();
  dt_.clear();
  u_.clear();
  g_ = g_mps2;
  f_prev_ = f_S;
  omega_prev_ = omega_S;
  x_.setZero();
  State d;
  const double tilt2 = params_.tilt_prior_rad * params_.tilt_prior_rad;
  const double v2 = params_.zero_velocity_mps * params_.zero_velocity_mps;
  const double b2 = params_.gyro_bias_prior_rad_s * params_.gyro_bias_prior_rad_s;
  const double a2 = params_.acc_bias_prior_mps2 * params_.acc_bias_prior_mps2;
  // The heading is W's (the start's, whatever it is); the position starts at the origin (a small variance keeps
  // the backward pass' predicted covariance invertible).
  d << tilt2, tilt2, 1e-6, v2, v2, v2, 1e-6, 1e-6, 1e-6, b2, b2, b2, a2, a2, a2;
  P_ = d.asDiagonal();
  q_.push_back(q_WS.normalized());
  v_.push_back(Eigen::Vector3d::Zero());
  p_.push_back(Eigen::Vector3d::Zero());
  b_.push_back(Eigen::Vector3d::Zero());
  a_.push_back(Eigen::Vector3d::Zero());
  if (params_.smooth) {
    P_post_.push_back(P_);
    Phi_.push_back(Cov::Identity());
    dt_.push_back(0.0);
    u_.push_back(State::Zero());
  }
}

void ZuptSmoother::add_process_noise(Cov& P, double dt) const {
  const auto& p = params_;
  add_strapdown_error_noise(P, p.gyro_noise_rad_sqrt_s, p.acc_noise_mps_sqrt_s, dt);
  P.diagonal().segment<3>(9).array() += p.gyro_bias_walk_rad_s_sqrt_s * p.gyro_bias_walk_rad_s_sqrt_s * dt;
  P.diagonal().tail<3>().array() += p.acc_bias_walk_mps2_sqrt_s * p.acc_bias_walk_mps2_sqrt_s * dt;
}

void ZuptSmoother::scalar_update(const State& h, double z, double r) {
  const State Ph = P_ * h;
  const double s = h.dot(Ph) + r;
  const State K = Ph / s;
  x_ += K * (z - h.dot(x_));
  // Joseph form: (I - K h^T) P (I - K h^T)^T + K r K^T, stays symmetric and positive.
  const Cov A = Cov::Identity() - K * h.transpose();
  P_ = A * P_ * A.transpose() + r * K * K.transpose();
}

void ZuptSmoother::step(double dt, const Eigen::Vector3d& f_S, const Eigen::Vector3d& omega_S, bool at_rest,
                        bool still, double rolling_height_m) {
  if (q_.empty()) throw std::logic_error("ZuptSmoother::step before begin");
  if (q_.size() >= capacity_) throw std::logic_error("ZuptSmoother: more samples than its capacity");
  const Eigen::Vector3d e_z = Eigen::Vector3d::UnitZ();
  const Eigen::Quaterniond q0 = q_.back();
  const Eigen::Vector3d b = b_.back(), a = a_.back();
  Eigen::Quaterniond q1 = (q0 * rotation::exp_map((0.5 * (omega_prev_ + omega_S) - b) * dt)).normalized();
  const Eigen::Vector3d f0_W = q0 * (f_prev_ - a), f1_W = q1 * (f_S - a);
  Eigen::Vector3d v1 = v_.back() + (0.5 * (f0_W + f1_W) - g_ * e_z) * dt;
  Eigen::Vector3d p1 = p_.back() + v1 * dt;
  f_prev_ = f_S;
  omega_prev_ = omega_S;

  const Eigen::Matrix3d R = (q0.toRotationMatrix() + q1.toRotationMatrix()) * 0.5;
  Cov Phi = Cov::Identity();
  set_strapdown_error_transition(Phi, R, 0.5 * (f0_W + f1_W), dt);
  // The accelerometer's bias, turned to W, into the velocity (and so the position).
  Phi.block<3, 3>(3, 12) = R * dt;
  Phi.block<3, 3>(6, 12) = Phi.block<3, 3>(3, 12) * dt;
  P_ = Phi * P_ * Phi.transpose();
  add_process_noise(P_, dt);

  x_.setZero();
  bool updated = false;
  if (at_rest) {
    const double r = params_.zero_velocity_mps * params_.zero_velocity_mps;
    // The rolling foot's velocity in this filter's own W, from its nominal orientation and bias-corrected rate.
    const Eigen::Vector3d v_rest_W =
        rolling_height_m > 0 ? rolling_velocity(q1, omega_S - b, rolling_height_m) : Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) scalar_update(unit(3 + i), v1(i) - v_rest_W(i), r);
    updated = true;
  }
  if (still && params_.zero_rate_rad_s > 0) {
    const double r = params_.zero_rate_rad_s * params_.zero_rate_rad_s;
    for (int i = 0; i < 3; ++i) scalar_update(unit(9 + i), omega_S(i) - b(i), r);
    updated = true;
  }
  if (still && params_.stance_tilt_rad > 0) {
    if (const auto tilt = tilt_of(f1_W)) {
      const double r = params_.stance_tilt_rad * params_.stance_tilt_rad;
      scalar_update(unit(0), tilt->x(), r);
      scalar_update(unit(1), tilt->y(), r);
      updated = true;
    }
  }
  if (updated) {
    q1 = (rotation::exp_map(-x_.head<3>()) * q1).normalized();
    v1 -= x_.segment<3>(3);
    p1 -= x_.segment<3>(6);
  }
  q_.push_back(q1);
  v_.push_back(v1);
  p_.push_back(p1);
  b_.push_back(updated ? Eigen::Vector3d(b + x_.segment<3>(9)) : b);
  a_.push_back(updated ? Eigen::Vector3d(a + x_.tail<3>()) : a);
  if (params_.smooth) {
    P_post_.push_back(P_);
    Phi_.push_back(Phi);
    dt_.push_back(dt);
    u_.push_back(updated ? x_ : State::Zero());
  }
}

void ZuptSmoother::smooth() {
  if (!params_.smooth || q_.size() < 2) return;
  State e = State::Zero();  // the smoothed error of the corrected nominal at k + 1
  for (std::size_t k = q_.size() - 1; k-- > 0;) {
    const Cov& Phi = Phi_[k + 1];
    Cov Pp = Phi * P_post_[k] * Phi.transpose();
    add_process_noise(Pp, dt_[k + 1]);
    const State d = e + u_[k + 1];
    e = P_post_[k] * (Phi.transpose() * Pp.ldlt().solve(d));
    q_[k] = (rotation::exp_map(-e.head<3>()) * q_[k]).normalized();
    v_[k] -= e.segment<3>(3);
    p_[k] -= e.segment<3>(6);
    b_[k] += e.segment<3>(9);
    a_[k] += e.tail<3>();
  }
}

}  // namespace mmocap::displacement
