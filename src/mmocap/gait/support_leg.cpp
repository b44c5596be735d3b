#include "mmocap/gait/support_leg.hpp"

#include <algorithm>
#include <cmath>

namespace mmocap::gait {

Side decide_support(double sup_all, Side previous, double tie_band) {
  if (sup_all > 0.5 + tie_band) return Side::left;
  if (sup_all < 0.5 - tie_band) return Side::right;
  return previous;
}

double calc_alpha(double acc_norm_mps2, double gravity_mps2) {
  const double theta = std::sqrt(std::abs(acc_norm_mps2 - gravity_mps2) / gravity_mps2);  // eq. 4
  return (1.0 + theta - std::abs(1.0 - theta)) / 2.0;                                       // eq. 5 = min(theta, 1)
}

void SupportDetector::switch_to(Side s, double t) {
  if (s == out_.anchor) return;
  out_.anchor = s;
  swung_ = {false, false};
  last_switch_ = t;
}

const SupportOutput& SupportDetector::update(const SupportInput& raw) {
  SupportInput in = raw;
  for (std::size_t s = 0; s < 2; ++s) {
    if (!std::isfinite(in.foot_acc_norm_mps2[s])) in.foot_acc_norm_mps2[s] = started_ ? last_.foot_acc_norm_mps2[s] : p_.gravity_mps2;
    if (!std::isfinite(in.foot_gyr_norm_radps[s])) in.foot_gyr_norm_radps[s] = last_.foot_gyr_norm_radps[s];
    if (!std::isfinite(in.contact_z_m[s])) in.contact_z_m[s] = last_.contact_z_m[s];
  }
  if (!in.d_contact_lr_m.allFinite()) in.d_contact_lr_m.setZero();
  const double g = p_.gravity_mps2;
  const double t = in.time_s;

  // Trailing windows.
  std::array<double, 2> inst{}, dev{};
  for (std::size_t s = 0; s < 2; ++s) {
    dev[s] = std::abs(in.foot_acc_norm_mps2[s] - g);
    const double da = (in.foot_acc_norm_mps2[s] - g) / p_.sigma_acc_mps2;
    const double dw = in.foot_gyr_norm_radps[s] / p_.sigma_gyr_radps;
    inst[s] = std::exp(-0.5 * (da * da + dw * dw));
  }
  ring_t_[head_] = t;
  still_v_[0][head_] = inst[0];
  still_v_[1][head_] = inst[1];
  dev_v_[0][head_] = dev[0];
  dev_v_[1][head_] = dev[1];
  rel_d_[head_] = in.d_contact_lr_m;
  head_ = (head_ + 1) % kRing;
  if (n_ < kRing) ++n_;
  std::array<double, 2> still = inst;
  std::array<double, 2> dev_min = dev;  // the smallest | |f| - g | over still_window_s
  Eigen::Vector3d rel = Eigen::Vector3d::Zero();
  double rel_span = 0.0;
  for (std::size_t k = 0; k < n_; ++k) {
    const std::size_t i = (head_ + kRing - 1 - k) % kRing;
    const double age = t - ring_t_[i];
    if (age <= p_.still_window_s + 1e-9) {
      still[0] = std::min(still[0], still_v_[0][i]);
      still[1] = std::min(still[1], still_v_[1][i]);
      dev_min[0] = std::min(dev_min[0], dev_v_[0][i]);
      dev_min[1] = std::min(dev_min[1], dev_v_[1][i]);
    }
    if (age > p_.planted_window_s + 1e-9) break;
    if (k > 0) rel_span = age;
    rel += rel_d_[i];
  }
  const double rel_move = rel.norm();

  // Eqs. 4-7.
  const double sum = still[0] + still[1];
  const double sup_i = sum > p_.still_min ? still[0] / sum : 0.5;
  const double dz = in.contact_z_m[index(Side::right)] - in.contact_z_m[index(Side::left)];  // > 0: left lower
  const double sup_b = dz > p_.height_tie_m ? 1.0 : (dz < -p_.height_tie_m ? 0.0 : 0.5);
  if (!started_) {
    started_ = true;
    out_.anchor = dz < 0 ? Side::right : Side::left;
    planted_since_ = t;
  }
  const double alpha = calc_alpha(in.foot_acc_norm_mps2[index(out_.anchor)], g);
  const double sup_all = alpha * sup_b + (1.0 - alpha) * sup_i;  // eqs. 6-7
  out_.alpha = alpha;
  out_.sup_all = sup_all;
  const Side fused = decide_support(sup_all, out_.anchor, p_.tie_band);

  // The kinematic gate.
  const Side other_side = other(out_.anchor);
  const std::size_t other_i = index(other_side);
  const bool window_full = rel_span >= p_.planted_window_s - 1e-9;
  // Before any foot has swung (the start: a standing body), a short window is enough.
  const bool planted = (window_full || !ever_swung_) && rel_move < p_.planted_move_m;
  if (rel_move > p_.swing_move_m) {
    swung_[other_i] = true;
    ever_swung_ = true;
  }
  // A swung foot that has stopped approaching the support one (the relative motion no longer falls, and is
  // within settle_move_m) has landed too, on a sole that does not roll exactly as the model's: an optical clip's
  // feet (CMU 16_15) keep moving by 0.15-0.25 m/s relative to each other through a double support of 50 ms.
  const bool settled = window_full && rel_move < p_.settle_move_m && rel_move >= last_rel_move_;
  last_rel_move_ = rel_move;
  if (in.airborne) {
    after_flight_ = true;
    landed_ = false;
    swung_ = {false, false};
  } else if (after_flight_ && !landed_ && std::abs(dz) > p_.one_foot_landing_m) {
    // Touch-down on one foot, the other far higher (a runner's is up behind): the lower one has landed.
    landed_ = true;
    switch_to(dz < 0 ? Side::right : Side::left, t);
  } else if (in.contact_z_m[other_i] - in.contact_z_m[index(out_.anchor)] >= p_.strike_height_m) {
    // The other foot is held up (hops on one leg, skipping): it carries nothing, however still it is.
  } else if (settled && !planted && swung_[other_i]) {
    switch_to(other_side, t);  // heel strike
  } else if (planted) {
    if (!out_.other_planted) planted_since_ = t;
    if (swung_[other_i]) {
      switch_to(other_side, t);  // heel strike: the landed foot takes over
    } else if (after_flight_ || t - planted_since_ >= p_.calm_s) {
      if (t - last_switch_ >= p_.calm_s || after_flight_) switch_to(fused, t);
    }
    after_flight_ = false;
  } else {
    const double s_anchor = still[index(out_.anchor)];
    const bool other_lower = other_side == Side::left ? sup_b > 0.5 : sup_b < 0.5;
    const double thrown_dev = dev_min[index(out_.anchor)];
    const bool thrown = thrown_dev > p_.thrown_acc_mps2 &&
                        dev[other_i] < std::max(p_.foot_band_mps2, p_.thrown_ratio * thrown_dev) && other_lower;
    if ((still[other_i] > p_.still_switch && s_anchor < p_.moving_switch) || thrown) {
      switch_to(other_side, t);  // stepping off, or the support foot thrown off the ground
    }
  }
  out_.other_planted = planted && !in.airborne;
  const bool both_still = still[0] > p_.double_still && still[1] > p_.double_still;
  out_.label = out_.other_planted && both_still ? Support::both
                                                : (out_.anchor == Side::left ? Support::left : Support::right);
  last_ = in;
  return out_;
}

}  // namespace mmocap::gait
