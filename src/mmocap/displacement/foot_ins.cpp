#include "mmocap/displacement/foot_ins.hpp"

#include <algorithm>
#include <cmath>

#include "mmocap/core/rotation_math.hpp"

namespace mmocap::displacement {

namespace {
// A gap in the foot sensor's data (no valid sample) longer than this is not integrated through: the strapdown
// restarts at the position the chain gives (p_W_start) and epoch() counts up, so the anchoring bridges the gap with
// the other sensors instead of trusting one acceleration over the whole gap (docs/RELIABILITY.md), s.
constexpr double kMaxGap_s = 0.1;
// How long the foot's velocity stays within stance_end_band_mps to be at rest (FootInsParams), s.
constexpr double kStanceEndWindow_s = 0.1;
}  // namespace

bool still_sample(const FootInsParams& params, double g_mps2, const Eigen::Vector3d& f_S, const Eigen::Vector3d& omega_S) {
  return omega_S.norm() < params.max_gyro_rad_s && std::abs(f_S.norm() - g_mps2) < params.max_acc_deviation_m_s2;
}

double level_stance(const FootInsParams& params, double z_stand_m, double z_m) {
  const bool level = params.level_ground && std::abs(z_m - z_stand_m) <= params.level_ground_max_step_m;
  return level ? z_stand_m : z_m;
}

void FootIns::step(double time_s, const Eigen::Quaterniond& q_WS, const Eigen::Vector3d& f_S,
                   const Eigen::Vector3d& omega_S, const Eigen::Vector3d& p_W_start, bool at_rest, bool with_chain,
                   const Eigen::Vector3d& v_W_rest) {
  if (!f_S.allFinite() || !omega_S.allFinite() || !q_WS.coeffs().allFinite()) return;
  const double f_norm = f_S.norm();
  const bool after_gap = started_ && time_s - t_prev_ > kMaxGap_s;
  if (after_gap) ++epoch_;
  if (!started_ || after_gap) {
    if (!started_) g_ = f_norm;  // after a gap the foot's own g is still the one it had
    started_ = true;
    t_prev_ = time_s;
    p_W_ = p_stand_ = p_W_start;
    standing_ = true;
    swing_t0_ = time_s;
    swing_moment_ = 0.0;
    swing_weight_ = 0.0;
    swing_turn_ = 0.0;
    still_since_ = -1.0;
    v_.setZero();
    a_prev_.setZero();
    f_prev_S_ = f_prev2_S_ = f_S;
    dt_f_prev_ = 0.0;
    chain_valid_ = with_chain;
    p_chain_prev_ = p_W_start;
    dv_chain_.setZero();
    clip_samples_ = 0;
    stance_count_ = 0;
    return;
  }
  const double dt = time_s - t_prev_;
  if (!(dt > 0)) return;
  const double t_last = t_prev_;  // the previous sample: the last of a swing that ends now
  t_prev_ = time_s;
  const bool still_now = still_sample(f_S, omega_S);
  if (!still_now) {
    still_since_ = -1.0;
  } else if (still_since_ < 0) {
    still_since_ = time_s;
  }
  const bool still =
      at_rest || (still_now && (standing_ || time_s - still_since_ >= params_.min_still_s - 1e-9));
  // The orientation the specific force is turned with: the filter's while standing, and in the swing the
  // gyroscope alone from the last standing one (a filter's accelerometer correction is wrong there: the foot's
  // own acceleration pulls its "up").
  if (standing_) {
    q_swing_ = q_WS;
  } else {
    q_swing_ = (q_swing_ * rotation::exp_map(0.5 * (omega_S + omega_prev_) * dt)).normalized();
  }
  omega_prev_ = omega_S;
  const Eigen::Vector3d a_W = q_swing_ * f_S - g_ * Eigen::Vector3d::UnitZ();
  const bool clipped_sample = !still && f_S.cwiseAbs().maxCoeff() >= params_.saturation_mps2;
  if (clipped_sample) clipped_ = true;
  if (still) {
    if (!standing_) {
      // Judged on the end error before the restored impulses: how much the clipping lost, not how well the
      // chain's estimate of it closed the gap.
      swing_untrusted_ = clipped_ && (v_ - v_W_rest - restored_).head<2>().norm() > params_.clipped_max_end_error_mps;
      // Landing: the swing's velocity error (its end velocity less the true one, zero or v_W_rest), taken as
      // growing linearly in time from t0 to its last sample, comes off its path.
      const double T = t_last - swing_t0_;
      if (T > 0 && T <= params_.max_swing_s) {
        p_W_ -= (v_ - v_W_rest) / swing_weight_ * swing_moment_;
        p_W_.z() = level_stance(params_, p_stand_.z(), p_W_.z());
      } else if (T > params_.max_swing_s) {
        p_W_ = p_stand_;
        ++epoch_;
      }
    }
    if (!standing_) stance_count_ = 0;  // a new stance
    if (params_.stance_end_band_mps > 0) {
      stance_[stance_next_] = {a_W, dt};
      stance_next_ = (stance_next_ + 1) % kStanceEndHistory;
      stance_count_ = std::min(stance_count_ + 1, kStanceEndHistory);
    }
    standing_ = true;
    clipped_ = false;
    restored_.setZero();
    v_ = v_W_rest;
    p_stand_ = p_W_;
    swing_t0_ = time_s;
    swing_moment_ = 0.0;
    swing_weight_ = 0.0;
    swing_turn_ = 0.0;
    if (still_now) {
      const double k = std::min(1.0, dt / params_.gravity_time_constant_s);
      g_ += k * (f_norm - g_);
    }
  } else {
    if (standing_ && params_.stance_end_band_mps > 0) {
      Eigen::Vector3d d_W;
      stance_end_motion(v_, d_W);
      p_W_ += d_W;
    }
    standing_ = false;
    v_ += 0.5 * (a_W + a_prev_) * dt;
    p_W_ += v_ * dt;
    // The error's growth over this step (error_growth_per_rad): dt, and more as the foot has turned.
    swing_turn_ += omega_S.norm() * dt;
    swing_weight_ += (1.0 + params_.error_growth_per_rad * swing_turn_) * dt;
    if (params_.velocity_walk_m2ps3 > 0) {
      // The trapezoid's error over the last interval, dt^3 |f''| / 12 with f'' the second difference of the last
      // three samples (f_k - 2 f_k-1 + f_k-2) / dt^2 where they are evenly spaced, its uneven-step form after a lost
      // sample; of unknown sign where the samples do not resolve f (an impact); a third of its square per axis.
      const double h0 = dt_f_prev_ > 0 ? dt_f_prev_ : dt;
      const Eigen::Vector3d d2 = 2.0 * ((f_S - f_prev_S_) - (f_prev_S_ - f_prev2_S_) * (dt / h0)) * (dt / (dt + h0));
      const double miss = d2.norm() * dt / 12.0;  // m/s
      swing_weight_ += miss * miss / (3.0 * params_.velocity_walk_m2ps3);
    }
    swing_moment_ += swing_weight_ * dt;
  }
  if (with_chain && chain_valid_) {
    if (clipped_sample) {
      if (clip_samples_ == 0) {
        clip_dv_before_ = dv_chain_;
        clip_room_up_S_.setZero();
        clip_room_down_S_.setZero();
        clip_q_ = q_swing_;
        clip_time_sum_ = 0.0;
      }
      // The trapezoid takes a sample's reading over dt in all (half a step either side).
      add_clip_room(params_, f_S, dt, clip_room_up_S_, clip_room_down_S_);
      clip_time_sum_ += time_s;
      ++clip_samples_;
    } else if (clip_samples_ > 0) {
      if (!still) restore_clipped_impulse(time_s, dt, p_W_start);
      clip_samples_ = 0;
    }
  }
  if (with_chain) {
    dv_chain_ = (p_W_start - p_chain_prev_) / dt - v_;
    p_chain_prev_ = p_W_start;
    chain_valid_ = true;
  }
  a_prev_ = a_W;
  f_prev2_S_ = f_prev_S_;
  f_prev_S_ = f_S;
  dt_f_prev_ = dt;
}

void FootIns::stance_end_motion(Eigen::Vector3d& v_W, Eigen::Vector3d& d_W) const {
  v_W = v_;
  d_W.setZero();
  // V[k]: the velocity at the stance's sample k less that at its last (k = 0 the last, going back), m/s.
  Eigen::Vector3d V[kStanceEndHistory];
  double age[kStanceEndHistory];  // the time from sample k to the last, s
  const auto at = [&](int k) -> const StanceSample& {
    return stance_[(stance_next_ - 1 - k + 2 * kStanceEndHistory) % kStanceEndHistory];
  };
  V[0].setZero();
  age[0] = 0.0;
  for (int k = 1; k < stance_count_; ++k) {
    V[k] = V[k - 1] - 0.5 * (at(k - 1).a_W + at(k).a_W) * at(k - 1).dt;
    age[k] = age[k - 1] + at(k - 1).dt;
  }
  // The latest sample k that ends kStanceEndWindow_s in which the velocity stayed within the band: at rest.
  for (int k = 0; k < stance_count_; ++k) {
    bool rest = false;
    for (int j = k + 1; j < stance_count_; ++j) {
      if ((V[j] - V[k]).norm() >= params_.stance_end_band_mps) break;
      if (age[j] - age[k] >= kStanceEndWindow_s - 1e-9) {
        rest = true;
        break;
      }
    }
    if (!rest) continue;
    // At rest at k: the velocity at the last sample is -V[k], at each sample i since V[i] - V[k].
    v_W = v_ - V[k];
    for (int i = k - 1; i >= 0; --i) d_W += (V[i] - V[k]) * at(i).dt;
    return;
  }
}

void FootIns::restore_clipped_impulse(double time_s, double dt, const Eigen::Vector3d& p_W_chain) {
  // The strapdown's velocity lost across the run: how much more the chain's velocity changed than the
  // strapdown's, less the chain's own noise, kept only along the clipped axes, only with the signs they clipped
  // with (a clipped reading is the range, the true one was beyond it) and at most what those samples could have
  // hidden (a spike one sample wide cannot have lost more than (peak - range) dt).
  const Eigen::Vector3d dv_after = (p_W_chain - p_chain_prev_) / dt - v_;
  Eigen::Vector3d lost_S = clip_q_.conjugate() * (dv_after - clip_dv_before_);
  for (Eigen::Index j = 0; j < 3; ++j) {
    const double beyond_noise = std::max(0.0, std::abs(lost_S(j)) - params_.clip_chain_noise_mps);
    lost_S(j) = std::clamp(std::copysign(beyond_noise, lost_S(j)), -clip_room_down_S_(j), clip_room_up_S_(j));
  }
  const Eigen::Vector3d lost_W = clip_q_ * lost_S;
  // The impulse entered the trapezoidal velocity half at the clipped sample and half at the next, so the
  // position lacks it from half a step after the run's mean time.
  const double t_clip = clip_time_sum_ / clip_samples_;
  v_ += lost_W;
  restored_ += lost_W;
  p_W_ += lost_W * (time_s - t_clip + 0.5 * dt);
}

}  // namespace mmocap::displacement
