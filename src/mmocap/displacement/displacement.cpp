#include "mmocap/displacement/displacement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

namespace mmocap::displacement {

namespace {

// The projection onto the span of a sum of axis projections (eigenvalues rounded to 0 or 1): the axes of two
// clipped samples, turned a little between them, as one set.
Eigen::Matrix3d span_of(const Eigen::Matrix3d& sum) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(sum);
  Eigen::Matrix3d out = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    if (eig.eigenvalues()(i) > 0.5) out += eig.eigenvectors().col(i) * eig.eigenvectors().col(i).transpose();
  }
  return out;
}

// Eq. 8 over one step, the acceleration linear from a0 to a1 (exact for a constant one, second order where the
// paper's a_{t-1} alone is first order: a take-off step no longer carries the push-off's force).
void integrate_step(Eigen::Vector3d& p, Eigen::Vector3d& v, const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                    double dt) {
  p += (v + (2.0 * a0 + a1) * (dt / 6.0)) * dt;
  v += 0.5 * (a0 + a1) * dt;
}

}  // namespace

const Eigen::Vector3d& PatternAwareDisplacement::update(const DisplacementInput& in) {
  const kinematics::BodyPose& pose = *in.pose;
  const Eigen::Vector3d a = in.a_W_root.allFinite() && !in.acc_clipped ? in.a_W_root : a_prev_;
  if (!started_) {
    started_ = true;
    pos_.setZero();
    vel_.setZero();
    pos_filt_.setZero();
    floor_z_ = pose.leg(in.anchor).contact.z();
    prev_ = pose;
    t_prev_ = in.time_s;
    a_prev_ = a;
    return pos_;
  }
  const double dt = in.time_s - t_prev_;
  const bool flight = in.airborne;
  if (in.acc_clipped) {  // no measurement along these axes until the next sample (held meanwhile)
    lost_W_ = acc_lost_ ? span_of(lost_W_ + in.clipped_W) : in.clipped_W;  // every axis a clipped run lost
    acc_lost_ = true;
  }
  if (flight) {
    if (!airborne_) {
      airborne_ = true;  // vel_ holds the take-off velocity from the ground filter ...
      if (carry_) {      // ... or the support foot rolled off shortly before: from its state there
        pos_ = carry_pos_;
        vel_ = carry_vel_;
      }
      if (acc_lost_ && clip_chain_known_) {
        // The last ground frame clipped and no measured one followed before the take-off: along the clipped
        // axes the best take-off velocity left is the chain's over that frame.
        vel_ += lost_W_ * (clip_chain_vel_ - vel_);
        acc_lost_ = false;
      }
      clip_chain_known_ = false;
    }
    integrate_step(pos_, vel_, a_prev_, a, dt);
    pos_filt_ = pos_;
    // A confirmed flight has used the roll-off state; an unconfirmed stretch may be a dip of the root's force
    // before the lift (the CMU runs' pelvis reads free fall for a frame, then 5-10 m/s^2 again while the foot
    // leaves): the state goes on being carried, and the take-off that follows starts from it.
    if (in.flight_confirmed || in.acc_clipped) carry_ = false;  // a clipped sample drops it, as on the ground
    if (carry_) {
      carry_pos_ = pos_;
      carry_vel_ = vel_;
    }
  } else {
    airborne_ = false;
    const Eigen::Vector3d pos_before = pos_;
    const Side s = in.anchor;
    const std::size_t k = prev_.leg(s).lowest_sole_point;
    const Eigen::Vector3d c_now = kinematics::calc_sole_point(*model_, *in.q_WB, pose.leg(s), s, k);
    pos_ -= c_now - prev_.leg(s).contact;  // eq. 10 with the contact point in the chain
    if (dt > 0) pos_ += in.support_slide_W * dt;  // ... which slides where the foot's strapdown says so
    const bool on_floor = in.phase == Phase::walk || in.phase == Phase::stand || in.phase == Phase::squat ||
                          in.phase == Phase::landing || in.phase == Phase::run;
    if (on_floor && p_.floor_time_constant_s > 0 && dt > 0) {
      const double gain = std::min(1.0, dt / p_.floor_time_constant_s);
      pos_.z() += gain * (floor_z_ - pose.leg(s).contact.z() - pos_.z());
    }
    // Complementary filter: the chain's position, with the measured acceleration for what is faster.
    if (dt > 0) {
      const double w = 2.0 * std::numbers::pi * p_.velocity_bandwidth_hz;
      const double kp = 2.0 * w;  // critically damped: 2 zeta w with zeta = 1
      const double kv = w * w;
      integrate_step(pos_filt_, vel_, a_prev_, a, dt);
      const Eigen::Vector3d e = pos_ - pos_filt_;
      const double gp = std::min(1.0, kp * dt);
      pos_filt_ += gp * e;
      vel_ += (kv * dt) * e;
    }
    if (dt > 0 && in.acc_clipped) {
      clip_chain_vel_ = (pos_ - pos_before) / dt;
      clip_chain_known_ = true;
    }
    if (dt > 0 && acc_lost_ && !in.acc_clipped) {
      // The first measured sample after a clipped one (on the ground, or after the airborne stretch that had
      // it): along the clipped axes the velocity is the chain's over this frame, past the clipped frame (the
      // clip's pelvis may step there, and the chain's velocity at the step's peak is no take-off velocity);
      // along the axes the sensor measured, the filter's own.
      vel_ += lost_W_ * ((pos_ - pos_before) / dt - vel_);
      pos_filt_ += lost_W_ * (pos_ - pos_filt_);
      acc_lost_ = false;
      clip_chain_known_ = false;
    }
    // The support foot's roll-off: keep its state, carried by the measured acceleration, for a take-off soon
    // after it. A change of support, a clipped sample or the lookback passing drops it.
    if (carry_) {
      integrate_step(carry_pos_, carry_vel_, a_prev_, a, dt);
      const bool expired = in.time_s - carry_since_ > p_.takeoff_lookback_s;
      if (in.anchor != carry_side_ || in.acc_clipped || expired) carry_ = false;
    }
    const bool rolled = p_.takeoff_roll_rate_radps > 0 && in.anchor_roll_rate_radps >= p_.takeoff_roll_rate_radps;
    if (rolled && !rolled_ && !carry_ && !in.acc_clipped) {
      carry_ = true;
      carry_since_ = in.time_s;
      carry_side_ = in.anchor;
      carry_pos_ = pos_;
      carry_vel_ = vel_;
    }
    rolled_ = rolled;
  }
  prev_ = pose;
  t_prev_ = in.time_s;
  a_prev_ = a;
  return pos_;
}

const Eigen::Vector3d& IntegrationBaseline::update(double time_s, const Eigen::Vector3d& a_W) {
  const Eigen::Vector3d a = a_W.allFinite() ? a_W : a_prev_;
  if (!started_) {
    started_ = true;
    t_prev_ = time_s;
    a_prev_ = a;
    return pos_;
  }
  const double dt = time_s - t_prev_;
  pos_ += (vel_ + 0.5 * a_prev_ * dt) * dt;  // eq. 8
  vel_ += a_prev_ * dt;
  t_prev_ = time_s;
  a_prev_ = a;
  return pos_;
}

}  // namespace mmocap::displacement
