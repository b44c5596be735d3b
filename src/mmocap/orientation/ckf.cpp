#include "mmocap/orientation/ckf.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "mmocap/core/rotation_math.hpp"
#include "mmocap/orientation/estimate.hpp"

namespace mmocap {

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// atan2(y, x) in (-pi, pi]; near north (|y| < 0.1 x, a converged heading) by the series of atan(y / x), which
// spares the atan2 and is within 1e-12 rad there (the next term is t^11 / 11).
double azimuth(double x, double y) {
  if (x > 0 && std::abs(y) < 0.1 * x) {
    const double t = y / x;
    const double t2 = t * t;
    return t * (1.0 - t2 * (1.0 / 3.0 - t2 * (1.0 / 5.0 - t2 * (1.0 / 7.0 - t2 * (1.0 / 9.0)))));
  }
  return std::atan2(y, x);
}

}  // namespace

CkfParams body_worn_ckf_params() {
  CkfParams p;
  p.mag_noise = 5.0;
  return p;
}

CkfFilter::CkfFilter(const CkfParams& params, EarthFrame frame, bool use_mag)
    : params_(params), q_EN_(q_frame_nwu(frame)), use_mag_(use_mag) {
  validate(params, "CkfParams");
}

Eigen::Matrix3d CkfFilter::attitude_covariance_E() const {
  const Eigen::Matrix3d R_EN = q_EN_.toRotationMatrix();
  return R_EN * state_.P.topLeftCorner<3, 3>() * R_EN.transpose();
}

void CkfFilter::set_state(const Eigen::Quaterniond& q_ES, const Eigen::Vector3d& b_S, const Eigen::Matrix3d& P_att_E,
                          double bias_sigma) {
  const Eigen::Matrix3d R_NE = q_EN_.conjugate().toRotationMatrix();
  state_ = CkfState{};
  state_.q_NS = (q_EN_.conjugate() * q_ES).normalized();
  state_.b_S = b_S;
  state_.P.topLeftCorner<3, 3>() = R_NE * P_att_E * R_NE.transpose();
  state_.P.bottomRightCorner<3, 3>() = bias_sigma * bias_sigma * Eigen::Matrix3d::Identity();
  state_.initialised = true;
  state_.init_still = false;
  restart_lowpass();
}

void CkfFilter::restart_attitude(const Eigen::Quaterniond& q_ES, double sigma_rad) {
  CkfState& st = state_;
  if (!st.initialised) return;
  st.q_NS = (q_EN_.conjugate() * q_ES).normalized();
  st.P.topLeftCorner<3, 3>() = sigma_rad * sigma_rad * Eigen::Matrix3d::Identity();
  st.P.topRightCorner<3, 3>().setZero();
  st.P.bottomLeftCorner<3, 3>().setZero();
  st.pending_dt = 0.0;
  restart_lowpass();
  st.init_still = false;
}

void CkfFilter::restart_lowpass() {
  CkfState& st = state_;
  // The low-passed specific force restarts at gravity as the attitude sees it (no tilt error), not at the next
  // sample: a segment moving after a gap (a swinging shank reads 30 m/s^2) would seed a tilt far from the true
  // one that the 3 s low-pass holds for seconds, and the inclination update would pull the attitude onto it
  // (docs/RELIABILITY.md, "Bridging a gap": 20-50 degrees, metres of end error).
  st.f_lp_N = Eigen::Vector3d(0.0, 0.0, params_.gravity);
  st.lag_D.setZero();
  st.rest_time = 0.0;
  st.rest = false;
}

void CkfFilter::start_reversed(const CkfFilter& forward) {
  const CkfState& f = forward.state_;
  state_ = CkfState{};
  if (!f.initialised) return;
  // Same earth frame internally (N); the bias error flips sign with the rate.
  state_.q_NS = f.q_NS;
  state_.b_S = -f.b_S;
  state_.P = f.P;
  state_.P.topRightCorner<3, 3>() *= -1.0;
  state_.P.bottomLeftCorner<3, 3>() *= -1.0;
  state_.initialised = true;
  state_.init_still = false;
  state_.rest_gyr_lp_S = -f.rest_gyr_lp_S;
  state_.rest_acc_lp_S = f.rest_acc_lp_S;
  state_.mag_ref_norm = state_.mag_cand_norm = f.mag_ref_norm;
  state_.mag_ref_dip = state_.mag_cand_dip = f.mag_ref_dip;
  state_.mag_norm = f.mag_norm;
  state_.mag_dip = f.mag_dip;
}

void CkfFilter::initialise(const ImuSample& s) {
  CkfState& st = state_;
  const bool mag = use_mag_ && s.has_mag();
  st.init_acc_sum_S += s.acc_S;
  st.init_count += 1.0;
  if (mag) {
    st.init_mag_sum_S += s.mag_S;
    st.init_mag_count += 1.0;
  }
  const Eigen::Vector3d acc_S = st.init_acc_sum_S / st.init_count;
  const Eigen::Vector3d mag_S =
      st.init_mag_count > 0 ? Eigen::Vector3d(st.init_mag_sum_S / st.init_mag_count) : Eigen::Vector3d(kNaN, kNaN, kNaN);
  st.q_NS = rotation::q_NS_from_acc_mag(acc_S, mag_S, use_mag_);
  st.P.setZero();
  const double tilt_var = params_.init_tilt_sigma * params_.init_tilt_sigma;
  const double heading_sigma = st.init_mag_count > 0 ? params_.init_heading_sigma : 1e-3;
  st.P.diagonal() << tilt_var, tilt_var, heading_sigma * heading_sigma, Eigen::Vector3d::Constant(
                                                                            params_.bias_sigma_init * params_.bias_sigma_init);
  st.f_lp_N = st.q_NS * acc_S;
  st.lag_D.setZero();
  if (!st.initialised) {
    st.rest_gyr_lp_S = s.gyr_S;
    st.rest_acc_lp_S = s.acc_S;
  }
  if (st.init_mag_count > 0) {
    const Eigen::Vector3d m_N = st.q_NS * mag_S;
    st.mag_ref_norm = m_N.norm();
    st.mag_ref_dip = std::atan2(-m_N.z(), m_N.head<2>().norm());
    st.mag_norm = st.mag_cand_norm = st.mag_ref_norm;
    st.mag_dip = st.mag_cand_dip = st.mag_ref_dip;
    st.mag_undisturbed_time = params_.mag_min_undisturbed_time;
  }
  st.initialised = true;
}

void CkfFilter::update_gains(double h) {
  CkfState& st = state_;
  if (st.gains().h == h) return;
  for (std::size_t i = 0; i < CkfState::kGainSteps; ++i) {
    if (st.gains_seen[i].h == h) {
      st.gains_in_use = i;
      return;
    }
  }
  st.gains_in_use = st.gains_next;
  st.gains_next = (st.gains_next + 1) % CkfState::kGainSteps;
  CkfState::Gains& g = st.gains_seen[st.gains_in_use];
  g.h = h;
  g.k_rest = rotation::lowpass_gain(params_.rest_filter_tau, h);
  g.k_acc = rotation::lowpass_gain(params_.tau_acc, h);
  g.k_mag_cur = rotation::lowpass_gain(params_.mag_current_tau, h);
  g.k_mag_ref = rotation::lowpass_gain(params_.mag_ref_tau, h);
}

void CkfFilter::update(const ImuSample& s, double dt) {
  CkfState& st = state_;
  if (std::isfinite(dt) && dt > 0 && st.initialised) st.pending_dt += dt;
  if (!s.gyr_S.allFinite()) return;  // dropped: its time is carried to the next sample
  const bool acc_ok = s.acc_S.allFinite() && s.acc_S.squaredNorm() > 1e-12;
  if (!st.initialised) {
    if (acc_ok) initialise(s);
    return;
  }
  const double h = st.pending_dt;
  st.pending_dt = 0.0;
  if (!(h > 0)) return;
  update_gains(h);

  bool rest_updated = false;
  if (st.init_still) {
    // Still since the start: keep averaging gravity (and the field) instead of filtering.
    st.init_time += h;
    update_rest(s, h);
    rest_updated = true;
    const bool steady = acc_ok && is_steady(s);
    if (steady && st.init_time <= params_.init_still_time) {
      initialise(s);
      return;
    }
    st.init_still = false;
  }

  const Eigen::Matrix3d R_NS = propagate(s.gyr_S, h);  // the nominal state the corrections linearise at
  if (h > params_.max_step) {  // a gap: the attitude is held, its covariance widened
    // Unlike restart_attitude, the held attitude is not known to be right (the sensor turned unseen during the
    // gap), so the tilt reference restarts at this sample, not at gravity as the held attitude sees it: seeding
    // it at gravity was measured worse for the feet, whose filters hold through gaps in the pipeline
    // (`mmocap reproduce --gaps`, the feet's mean bridged end error 0.130 -> 0.134 m on seeds 3, 8, 9 and
    // 0.187 -> 0.196 m on the held-out 4, 5, 10, 11).
    // Without a specific force in this sample, the next one that has it starts the reference (update_inclination
    // seeds a zero f_lp_N from its sample), not gravity as the held attitude sees it.
    restart_lowpass();
    st.f_lp_N = acc_ok ? Eigen::Vector3d(st.q_NS * s.acc_S) : Eigen::Vector3d::Zero();
    return;
  }
  // Sequential measurement updates of one error state, reset once (Sola 2017, Section 6.3): each innovation
  // is taken relative to the corrections already found for this sample.
  dx_.setZero();
  if (!rest_updated) update_rest(s, h);
  if (acc_ok) update_inclination(R_NS, s.acc_S, h);
  if (use_mag_ && s.has_mag()) update_heading(R_NS, s.mag_S, s.gyr_S, h);
  if (!dx_.isZero(0.0)) correct(dx_);
  apply_downdate();
}

void CkfFilter::apply_downdate() {
  // P -= U V' for the first rank_ columns, on the upper triangle, mirrored: P stays exactly symmetric. (K H P
  // rounds asymmetrically; over millions of samples the asymmetry grew until P was no covariance and the filter
  // diverged: a 7 h standing recording lost its pelvis at 6.6 h.)
  Mat6& P = state_.P;
  // The upper triangle by columns, in SSE2 pairs of rows (columns 0-1: rows 0-1, 2-3: rows 0-3, 4-5: all), then
  // mirrored: two thirds of the full product.
  const auto apply = [&](auto rank) {
    constexpr int R = decltype(rank)::value;
    const auto U = down_U_.leftCols<R>();
    const auto v = [&](int j) { return down_V_.row(j).template head<R>().transpose(); };
    for (int j = 0; j < 2; ++j) P.col(j).head<2>().noalias() -= U.template topRows<2>() * v(j);
    for (int j = 2; j < 4; ++j) P.col(j).head<4>().noalias() -= U.template topRows<4>() * v(j);
    for (int j = 4; j < 6; ++j) P.col(j).noalias() -= U * v(j);
  };
  switch (rank_) {
    case 1: apply(std::integral_constant<int, 1>{}); break;
    case 2: apply(std::integral_constant<int, 2>{}); break;
    case 3: apply(std::integral_constant<int, 3>{}); break;
    default: return;
  }
  P.triangularView<Eigen::StrictlyLower>() = P.transpose();
  rank_ = 0;
}

Eigen::Matrix3d CkfFilter::propagate(const Eigen::Vector3d& gyr_S, double h) {
  CkfState& st = state_;
  const Eigen::Vector3d omega_S = gyr_S - st.b_S;
  const double step = std::min(h, params_.max_step);
  if (h <= params_.max_step) st.q_NS = rotation::renormalized(st.q_NS * rotation::exp_map(omega_S * step));
  const Eigen::Matrix3d R_NS = st.q_NS.toRotationMatrix();

  // P <- F P F' + Q with F = [I, G; 0, I], G = -R_NS h, written out by blocks. R_NS is the attitude at the end of
  // the step (the one the corrections use: one rotation matrix per sample); at its start it differs by the step's
  // rotation, a second-order change of P (BROAD's figures the same to the printed digit, docs/PERFORMANCE.md).
  const Eigen::Matrix3d G = R_NS * -step;
  // The blocks of P updated in place (copying them out and back was ~40 of the ~485 instructions here).
  auto A = st.P.topLeftCorner<3, 3>();
  auto B = st.P.topRightCorner<3, 3>();
  auto C = st.P.bottomRightCorner<3, 3>();
  const Eigen::Matrix3d GC = G * C;
  // A + G B' + B G' + G C G' = A + (W + W') with W = G (B + G C / 2)': one 3x3 product fewer, and exactly
  // symmetric (P stays symmetric from sample to sample, see apply_downdate).
  const Eigen::Matrix3d W = G * (B + 0.5 * GC).transpose();
  A += W + W.transpose();
  const double rate_noise = params_.gyr_noise * params_.gyr_noise +
                            params_.gyr_scale_noise * params_.gyr_scale_noise * omega_S.squaredNorm();
  A.diagonal().array() += rate_noise * h;
  B += GC;
  st.P.bottomLeftCorner<3, 3>() = B.transpose();
  C.diagonal().array() += params_.bias_noise * params_.bias_noise * h;
  return R_NS;
}

void CkfFilter::correct(const Eigen::Matrix<double, 6, 1>& dx) {
  CkfState& st = state_;
  const Eigen::Quaterniond dq = rotation::exp_map(dx.head<3>());
  st.q_NS = rotation::renormalized(dq * st.q_NS);
  // The low-passed specific force lives in the estimated N: it turns with each correction.
  st.f_lp_N = dq * st.f_lp_N;
  st.b_S += dx.tail<3>();
  st.b_S = st.b_S.cwiseMax(-params_.bias_clip).cwiseMin(params_.bias_clip);
}

bool CkfFilter::is_steady(const ImuSample& s) const {
  const CkfState& st = state_;
  const double th_gyr2 = params_.rest_th_gyr * params_.rest_th_gyr;
  return (s.gyr_S - st.rest_gyr_lp_S).squaredNorm() < th_gyr2 &&
         (s.acc_S - st.rest_acc_lp_S).squaredNorm() < params_.rest_th_acc * params_.rest_th_acc &&
         (st.rest_gyr_lp_S - st.b_S).squaredNorm() < th_gyr2;
}

void CkfFilter::update_rest(const ImuSample& s, double h) {
  CkfState& st = state_;
  const double k = st.gains().k_rest;
  st.rest_gyr_lp_S += k * (s.gyr_S - st.rest_gyr_lp_S);
  const bool acc_ok = s.acc_S.allFinite();
  if (acc_ok) st.rest_acc_lp_S += k * (s.acc_S - st.rest_acc_lp_S);
  // Steady rate and specific force, and a rate near the bias: a turntable's constant rotation is no rest.
  const bool steady = acc_ok && is_steady(s);
  st.rest_time = steady ? st.rest_time + h : 0.0;
  st.rest = st.rest_time >= params_.rest_min_time;
  if (!st.rest || st.init_still) return;

  // At rest the low-passed rate is the bias: y = gyr_lp - b, H = [0 I].
  const Eigen::Vector3d y = st.rest_gyr_lp_S - st.b_S - dx_.tail<3>();
  Eigen::Matrix3d S = st.P.bottomRightCorner<3, 3>();
  S.diagonal().array() += params_.bias_sigma_rest * params_.bias_sigma_rest;
  const Eigen::Matrix<double, 6, 3> PHt = st.P.rightCols<3>();
  const Eigen::Matrix<double, 6, 3> K = PHt * S.inverse();
  dx_ += K * y;
  st.P -= K * PHt.transpose();
  st.P.triangularView<Eigen::StrictlyLower>() = st.P.transpose();  // symmetric, as apply_downdate keeps it
}

void CkfFilter::update_inclination(const Eigen::Matrix3d& R_NS, const Eigen::Vector3d& acc_S, double h) {
  CkfState& st = state_;
  const Eigen::Vector3d f_N = R_NS * acc_S;
  if (st.f_lp_N.squaredNorm() == 0.0) st.f_lp_N = f_N;  // a reversed pass (start_reversed) starts here
  const double k = st.gains().k_acc;
  st.f_lp_N += k * (f_N - st.f_lp_N);
  // D = J - LP(J) with J the running integral of R_NS dt, kept as D <- (1 - k)(D + R_NS h); only its top two rows
  // (the tilt's x and y) enter H, so only they are kept (the third stays 0).
  st.lag_D.topRows<2>() = (1.0 - k) * (st.lag_D.topRows<2>() + R_NS.topRows<2>() * h);
  // Tilt error: the rotation (about the horizontal axis (f x z) / |f x z|) that takes f_lp onto up.
  const Eigen::Vector3d& f = st.f_lp_N;
  const double n2 = f.squaredNorm();
  const double s2 = f.x() * f.x() + f.y() * f.y();  // |f_xy|^2 = |f|^2 sin^2(tilt)
  if (!(n2 > 1e-12) || !(s2 > 1e-24 * n2)) return;
  const Eigen::Vector2d axis(f.y(), -f.x());          // (f x z).xy, length |f_xy|
  const double t2 = s2 / (f.z() * f.z());             // tan^2(tilt)
  Eigen::Vector2d y;
  if (f.z() > 0 && t2 < 0.01) {
    // tilt * unit axis = atan(t) / t * axis / f_z, by the series of atan(t) / t where the tilt is small (the usual
    // case: it spares a square root and an atan2; within 1e-9 rad below t = 0.1).
    y = (1.0 - t2 * (1.0 / 3.0 - t2 * (1.0 / 5.0 - t2 * (1.0 / 7.0)))) / f.z() * axis;
  } else {
    const double s = std::sqrt(s2);
    y = std::atan2(s, f.z()) / s * axis;
  }
  const double n = std::sqrt(n2);

  // The low-pass lags: while the bias drives the tilt error (d/dt dtheta = -R_NS db), the low-passed tilt is
  // dtheta + D db, with D the low-passed integral of R_NS over the filter's memory (see propagate()).
  // H = [I2, 0, D2] (D2 the top rows of D), used by its blocks: P H' = P.cols(0,1) + P.cols(3..5) D2'.
  const auto D2 = st.lag_D.topRows<2>();
  y -= dx_.head<2>() + D2 * dx_.tail<3>();  // relative to the corrections of this sample not yet applied
  const Eigen::Matrix<double, 6, 2> PHt = st.P.leftCols<2>() + st.P.rightCols<3>() * D2.transpose();

  // Acceleration that survives the low-pass (a sustained push) shows as |f_lp| != g: trust the tilt less.
  const double dev = (n - params_.gravity) / params_.acc_dev_scale;
  double r = params_.acc_noise * params_.acc_noise / h * (1.0 + dev * dev);
  const Eigen::Matrix2d P00 = PHt.topRows<2>() + D2 * PHt.bottomRows<3>();  // H P H'
  Eigen::Matrix2d S = P00;
  S.diagonal().array() += r;
  Eigen::Matrix2d S_inv = S.inverse();
  const double d2 = y.dot(S_inv * y);
  const double gate2 = params_.acc_gate * params_.acc_gate;
  if (d2 > gate2) {
    // Raise the noise until the innovation sits at the gate (a robust, Huber-like down-weighting).
    const double trace_p = 0.5 * P00.trace();
    r = std::max(r, (d2 / gate2) * (r + trace_p) - trace_p);
    S = P00;
    S.diagonal().array() += r;
    S_inv = S.inverse();
  }
  const Eigen::Matrix<double, 6, 2> K = PHt * S_inv;
  dx_ += K * y;
  // P -= K PHt', applied with the heading's in apply_downdate.
  down_U_.leftCols<2>() = K;
  down_V_.leftCols<2>() = PHt;
  rank_ = 2;
}

void CkfFilter::update_heading(const Eigen::Matrix3d& R_NS, const Eigen::Vector3d& mag_S,
                               const Eigen::Vector3d& gyr_S, double h) {
  CkfState& st = state_;
  const CkfParams& p = params_;
  const Eigen::Vector3d m_N = R_NS * mag_S;
  const double norm = m_N.norm();
  const double horizontal = m_N.head<2>().norm();
  if (!(norm > 0) || !(horizontal > 1e-3 * norm)) return;
  // The dip, atan2(-m_z, horizontal), as the last sample's plus the angle between the two (horizontal, -m_z): that
  // angle is small from sample to sample, so azimuth() takes it by its series (one division, no atan2; within
  // 1e-12 rad a step, the low-passed dip within 2e-12 rad of the atan2's over BROAD). Where the angle is not
  // small, or there is no last sample, the atan2 itself.
  double dip;
  const double dot = horizontal * st.mag_last_h - m_N.z() * st.mag_last_v;
  const double cross = st.mag_last_h * -m_N.z() - st.mag_last_v * horizontal;
  if (dot > 0 && std::abs(cross) < 0.1 * dot) {
    dip = st.mag_last_dip + azimuth(dot, cross);
  } else {
    dip = std::atan2(-m_N.z(), horizontal);
  }
  st.mag_last_h = horizontal;
  st.mag_last_v = -m_N.z();
  st.mag_last_dip = dip;

  // Disturbance detection on the low-passed norm and dip.
  const double kc = st.gains().k_mag_cur;
  if (st.mag_norm == 0.0) {
    st.mag_norm = norm;
    st.mag_dip = dip;
  }
  st.mag_norm += kc * (norm - st.mag_norm);
  st.mag_dip += kc * (dip - st.mag_dip);

  const auto matches = [&](double ref_norm, double ref_dip) {
    return ref_norm > 0 && std::abs(st.mag_norm - ref_norm) < p.mag_norm_th * ref_norm &&
           std::abs(st.mag_dip - ref_dip) < p.mag_dip_th;
  };
  const double kr = st.gains().k_mag_ref;
  if (matches(st.mag_ref_norm, st.mag_ref_dip)) {
    st.mag_disturbed = false;
    st.mag_undisturbed_time += h;
    st.mag_ref_norm += kr * (st.mag_norm - st.mag_ref_norm);
    st.mag_ref_dip += kr * (st.mag_dip - st.mag_ref_dip);
  } else {
    st.mag_disturbed = true;
    st.mag_undisturbed_time = 0.0;
  }
  // A candidate for a new reference: a field that stays steady while the sensor moves.
  if (matches(st.mag_cand_norm, st.mag_cand_dip)) {
    st.mag_cand_norm += kr * (st.mag_norm - st.mag_cand_norm);
    st.mag_cand_dip += kr * (st.mag_dip - st.mag_cand_dip);
    if ((gyr_S - st.b_S).norm() >= p.mag_new_min_gyr) st.mag_cand_time += h;
  } else {
    st.mag_cand_norm = st.mag_norm;
    st.mag_cand_dip = st.mag_dip;
    st.mag_cand_time = 0.0;
  }
  const bool first = st.mag_ref_norm == 0.0;
  if (st.mag_disturbed && st.mag_cand_time >= (first ? p.mag_new_first_time : p.mag_new_time)) {
    st.mag_ref_norm = st.mag_cand_norm;
    st.mag_ref_dip = st.mag_cand_dip;
    st.mag_disturbed = false;
    st.mag_undisturbed_time = p.mag_min_undisturbed_time;
  }
  if (st.mag_disturbed || st.mag_undisturbed_time < p.mag_min_undisturbed_time) return;

  // Heading: the horizontal field should point along +x (north); y = -azimuth. A tilt error about north
  // (dtheta_x) tips the field's vertical part into the horizontal plane, so y = dtheta_z + tan(dip) dtheta_x:
  // H = [tan(dip), 0, 1, 0, 0, 0] (the dip of a steep field makes this large: 2.6 at 69 degrees).
  const double r = p.mag_noise * p.mag_noise / h;
  const double t = p.mag_tilt_coupling ? -m_N.z() / horizontal : 0.0;
  const double y = -azimuth(m_N.x(), m_N.y()) - (dx_(2) + t * dx_(0));
  // P H' of the covariance after this sample's inclination (its downdate is pending: P - U V').
  Vec6 PHt = st.P.col(2) + t * st.P.col(0);
  for (int k = 0; k < rank_; ++k) PHt -= down_U_.col(k) * (down_V_(2, k) + t * down_V_(0, k));
  const double S = PHt(2) + t * PHt(0) + r;
  const Vec6 K = PHt * (1.0 / S);
  dx_ += K * y;
  down_U_.col(rank_) = K;
  down_V_.col(rank_) = PHt;
  ++rank_;
}

}  // namespace mmocap
