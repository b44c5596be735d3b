#include "mmocap/displacement/foot_anchoring.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace mmocap::displacement {

namespace {
Eigen::Matrix2d rot2(double a) {
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R;
}
}  // namespace

FootAnchoring::FootAnchoring(const FootAnchoringParams& params) : params_(params) {
  P_.diagonal().segment<4>(2).setConstant(params_.bias_prior_m * params_.bias_prior_m);
  P_(6, 6) = params_.scale_prior * params_.scale_prior;
  P_(7, 7) = P_(8, 8) = params_.foot_heading_prior_rad * params_.foot_heading_prior_rad;
}

const Eigen::Vector3d& FootAnchoring::update(double time_s, const Eigen::Vector3d& p_W_root_chain, double heading_rad,
                                             const std::array<FootObservation, 2>& feet, bool chain_degraded) {
  if (!started_) {
    started_ = true;
    R_heading0_ = rot2(heading_rad);
    for (std::size_t k = 0; k < 2; ++k) {
      epoch_[k] = feet[k].epoch;
      p_ins0_[k] = feet[k].p_W_ins.head<2>();
      was_standing_[k] = true;  // the start is a stance, not a landing
      stance_t0_[k] = time_s - params_.min_stance_s;
    }
  } else {
    const double dt = time_s - t_prev_;
    // d grows by s times the chain's own step: F = I + [step; 0] e_s', so F P F' is two rank-one updates (rows
    // d gain step times row s, then columns d gain column s times step'), not two 9x9 products.
    const Eigen::Vector2d step = p_W_root_chain.head<2>() - p_chain_prev_;
    x_.head<2>() += x_(6) * step;
    P_.topRows<2>() += step * P_.row(6);
    P_.leftCols<2>() += P_.col(6) * step.transpose();
    if (dt > 0) {
      const double extra = chain_degraded ? params_.degraded_drift_m_per_sqrt_s : 0.0;
      P_.topLeftCorner<2, 2>().diagonal().array() +=
          (params_.drift_m_per_sqrt_s * params_.drift_m_per_sqrt_s + extra * extra) * dt;
      P_(6, 6) += params_.scale_per_sqrt_s * params_.scale_per_sqrt_s * dt;
    }
  }
  t_prev_ = time_s;
  p_chain_prev_ = p_W_root_chain.head<2>();
  const Eigen::Matrix2d dR = R_heading0_ - rot2(heading_rad);
  const double r = params_.observation_m * params_.observation_m;
  for (std::size_t k = 0; k < 2; ++k) {
    const FootObservation& f = feet[k];
    const bool landing = f.standing && !was_standing_[k];
    was_standing_[k] = f.standing;
    if (!f.standing) continue;
    if (landing) stance_t0_[k] = time_s;
    const bool young = !landed_rebased_[k] && time_s - stance_t0_[k] < params_.min_stance_s - 1e-9;
    Eigen::Matrix<double, 2, kN> H = Eigen::Matrix<double, 2, kN>::Zero();
    H.leftCols<2>().setIdentity();
    H.middleCols<2>(2 + 2 * k) = dR;
    const Eigen::Vector2d travelled = f.p_W_ins.head<2>() - p_ins0_[k];
    H.col(7 + static_cast<Eigen::Index>(k)) = Eigen::Vector2d(-travelled.y(), travelled.x());
    const Eigen::Vector2d z_raw = (f.p_W_ins - f.p_W_chain).head<2>();
    if (f.epoch != epoch_[k] || (landing && f.rebase)) {  // re-base the strapdown on what the filter expects
      epoch_[k] = f.epoch;
      rebase_[k] = H * x_ - z_raw;
      landed_rebased_[k] = true;
    } else if (landing) {
      landed_rebased_[k] = false;
    }
    const Eigen::Vector2d innovation = z_raw + rebase_[k] - H * x_;
    // P H' from H's nonzero columns (the identity, this foot's bias, its heading), in the order a dense product
    // sums them: the same values, without a 9x9 general product.
    const auto b = static_cast<Eigen::Index>(2 + 2 * k);
    const auto hd = static_cast<Eigen::Index>(7 + k);
    Eigen::Matrix<double, kN, 2> PHt;
    for (Eigen::Index row = 0; row < 2; ++row) {
      PHt.col(row) = P_.col(row) + P_.col(b) * dR(row, 0) + P_.col(b + 1) * dR(row, 1) + P_.col(hd) * H(row, hd);
    }
    const Eigen::Matrix2d S = H * PHt + r * Eigen::Matrix2d::Identity();
    const Eigen::Matrix2d S_inv = S.inverse();
    if (innovation.dot(S_inv * innovation) > params_.gate_chi2) {
      if (landing) rebase_[k] -= innovation;
      continue;
    }
    Eigen::Matrix<double, kN, 2> K = PHt * S_inv;
    if (young) K.row(6).setZero();
    x_ += K * innovation;
    // Joseph form, as K is not the optimal gain when young: (I - K H) P (I - K H)' + r K K', expanded for a
    // symmetric P into rank-2 terms, P - K PHt' - PHt K' + K S K', instead of three 9x9 products. By columns:
    // entry (i, j) gains (K_i0 T_0j + K_i1 T_1j) - (PHt_i0 K_j0 + PHt_i1 K_j1) with T = S K' - PHt', the sums
    // the lazy 9x9 products formed (the same values), in SSE2 pairs down each column without the 9x9 expression's
    // per-coefficient traversal (callgrind: ~990 instructions a call before).
    const Eigen::Matrix<double, 2, kN> T = S * K.transpose() - PHt.transpose();
    for (Eigen::Index j = 0; j < kN; ++j) {
      P_.col(j) += (K.col(0) * T(0, j) + K.col(1) * T(1, j)) - (PHt.col(0) * K(j, 0) + PHt.col(1) * K(j, 1));
    }
    // Symmetrised in place, pair by pair: the values of 0.5 (P + P') without its 9x9 temporary and copy.
    for (Eigen::Index j = 1; j < kN; ++j) {
      for (Eigen::Index i = 0; i < j; ++i) P_(i, j) = P_(j, i) = 0.5 * (P_(i, j) + P_(j, i));
    }
  }
  pos_ = p_W_root_chain;
  pos_.head<2>() += x_.head<2>();
  return pos_;
}

}  // namespace mmocap::displacement
