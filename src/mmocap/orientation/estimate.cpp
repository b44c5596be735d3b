#include "mmocap/orientation/estimate.hpp"

#include <array>
#include <stdexcept>
#include <utility>

#include "mmocap/core/error.hpp"
#include "mmocap/core/rotation_math.hpp"

namespace mmocap {

namespace {

const Eigen::Quaterniond kNaNQuat(kNaN, kNaN, kNaN, kNaN);

// Sample i seen backwards in time. Forward, the rate of sample i+1 turns the sensor from t_i to t_(i+1); the
// backward step from t_(i+1) to t_i must use that same rate, negated (using sample i's own rate would shift
// the gyroscope by one sample, degrees at fast rotation).
ImuSample reversed(const std::vector<ImuSample>& samples, std::size_t i) {
  ImuSample r = samples[i];
  r.gyr_S = -(i + 1 < samples.size() ? samples[i + 1].gyr_S : samples[i].gyr_S);
  return r;
}

struct Pass {
  std::vector<Eigen::Quaterniond> q_ES;
  std::vector<Eigen::Matrix3d> P_E;  // empty for filters without a covariance
};

template <class Filter>
void record(const Filter& f, Pass& pass, std::size_t i) {
  pass.q_ES[i] = f.initialised() ? f.q_ES() : kNaNQuat;
  if constexpr (std::is_same_v<Filter, CkfFilter>) pass.P_E[i] = f.attitude_covariance_E();
}

template <class Filter>
void run_forward(Filter& f, const std::vector<double>& t, const std::vector<ImuSample>& samples, Pass& pass) {
  for (std::size_t i = 0; i < samples.size(); ++i) {
    f.update(samples[i], i == 0 ? 0.0 : t[i] - t[i - 1]);
    record(f, pass, i);
  }
}

template <class Filter>
void run_backward(Filter& f, const std::vector<double>& t, const std::vector<ImuSample>& samples, Pass& pass) {
  const std::size_t n = samples.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = n - 1 - k;
    f.update(reversed(samples, i), k == 0 ? 0.0 : t[i + 1] - t[i]);
    record(f, pass, i);
  }
}

Pass make_pass(std::size_t n, bool with_cov) {
  Pass p;
  p.q_ES.assign(n, kNaNQuat);
  if (with_cov) p.P_E.assign(n, Eigen::Matrix3d::Zero());
  return p;
}

std::vector<Eigen::Quaterniond> combine(const Pass& fwd, const Pass& bwd) {
  std::vector<Eigen::Quaterniond> out(fwd.q_ES.size(), kNaNQuat);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Eigen::Quaterniond& qf = fwd.q_ES[i];
    const Eigen::Quaterniond& qb = bwd.q_ES[i];
    const bool f_ok = qf.coeffs().allFinite(), b_ok = qb.coeffs().allFinite();
    if (!f_ok || !b_ok) {
      out[i] = f_ok ? qf : qb;
      continue;
    }
    const Eigen::Vector3d delta_E = rotation::log_map(qb * qf.conjugate());
    Eigen::Vector3d step_E = 0.5 * delta_E;
    if (!fwd.P_E.empty()) {
      const Eigen::Matrix3d sum = fwd.P_E[i] + bwd.P_E[i];
      step_E = fwd.P_E[i] * sum.ldlt().solve(delta_E);
    }
    out[i] = (rotation::exp_map(step_E) * qf).normalized();
  }
  return out;
}

}  // namespace

OrientationConfig body_worn_orientation_config() {
  OrientationConfig c;
  c.ckf = body_worn_ckf_params();
  return c;
}

std::vector<Eigen::Quaterniond> estimate_orientation(const std::vector<double>& time_s,
                                                     const std::vector<ImuSample>& samples,
                                                     const OrientationConfig& config) {
  const std::size_t n = samples.size();
  if (time_s.size() != n) throw std::invalid_argument("estimate_orientation: time stamps and samples differ in number");
  if (config.filter == FilterKind::ckf) {
    Pass fwd = make_pass(n, true);
    CkfFilter f(config.ckf, config.earth, config.use_mag);
    run_forward(f, time_s, samples, fwd);
    if (!config.offline || !f.initialised()) return std::move(fwd.q_ES);
    Pass bwd = make_pass(n, true);
    CkfFilter b(config.ckf, config.earth, config.use_mag);
    b.start_reversed(f);
    run_backward(b, time_s, samples, bwd);
    return combine(fwd, bwd);
  }
  Pass fwd = make_pass(n, false);
  MadgwickFilter f(config.madgwick, config.earth, config.use_mag);
  run_forward(f, time_s, samples, fwd);
  if (!config.offline || !f.initialised()) return std::move(fwd.q_ES);
  Pass bwd = make_pass(n, false);
  MadgwickFilter b(config.madgwick, config.earth, config.use_mag);
  b.set_state(f.q_ES());
  run_backward(b, time_s, samples, bwd);
  return combine(fwd, bwd);
}

namespace {

template <class P>
struct Field {
  std::string_view name;
  double P::*member;
};

constexpr std::array kCkfFields = {
    Field<CkfParams>{"gyr_noise", &CkfParams::gyr_noise},
    Field<CkfParams>{"gyr_scale_noise", &CkfParams::gyr_scale_noise},
    Field<CkfParams>{"bias_noise", &CkfParams::bias_noise},
    Field<CkfParams>{"bias_sigma_init", &CkfParams::bias_sigma_init},
    Field<CkfParams>{"bias_clip", &CkfParams::bias_clip},
    Field<CkfParams>{"max_step", &CkfParams::max_step},
    Field<CkfParams>{"tau_acc", &CkfParams::tau_acc},
    Field<CkfParams>{"acc_noise", &CkfParams::acc_noise},
    Field<CkfParams>{"acc_dev_scale", &CkfParams::acc_dev_scale},
    Field<CkfParams>{"acc_gate", &CkfParams::acc_gate},
    Field<CkfParams>{"gravity", &CkfParams::gravity},
    Field<CkfParams>{"mag_noise", &CkfParams::mag_noise},
    Field<CkfParams>{"mag_current_tau", &CkfParams::mag_current_tau},
    Field<CkfParams>{"mag_ref_tau", &CkfParams::mag_ref_tau},
    Field<CkfParams>{"mag_norm_th", &CkfParams::mag_norm_th},
    Field<CkfParams>{"mag_dip_th", &CkfParams::mag_dip_th},
    Field<CkfParams>{"mag_new_time", &CkfParams::mag_new_time},
    Field<CkfParams>{"mag_new_first_time", &CkfParams::mag_new_first_time},
    Field<CkfParams>{"mag_new_min_gyr", &CkfParams::mag_new_min_gyr},
    Field<CkfParams>{"mag_min_undisturbed_time", &CkfParams::mag_min_undisturbed_time},
    Field<CkfParams>{"rest_min_time", &CkfParams::rest_min_time},
    Field<CkfParams>{"rest_filter_tau", &CkfParams::rest_filter_tau},
    Field<CkfParams>{"rest_th_gyr", &CkfParams::rest_th_gyr},
    Field<CkfParams>{"rest_th_acc", &CkfParams::rest_th_acc},
    Field<CkfParams>{"bias_sigma_rest", &CkfParams::bias_sigma_rest},
    Field<CkfParams>{"init_still_time", &CkfParams::init_still_time},
    Field<CkfParams>{"init_tilt_sigma", &CkfParams::init_tilt_sigma},
    Field<CkfParams>{"init_heading_sigma", &CkfParams::init_heading_sigma},
};

constexpr std::array kMadgwickFields = {
    Field<MadgwickParams>{"beta", &MadgwickParams::beta},
    Field<MadgwickParams>{"max_step", &MadgwickParams::max_step},
};

template <class P, std::size_t N>
void set_field(P& params, const std::array<Field<P>, N>& fields, std::string_view name, double value,
               const std::string& where, std::string_view filter) {
  std::string names;
  for (const auto& f : fields) {
    if (f.name == name) {
      params.*f.member = value;
      return;
    }
    names += (names.empty() ? "" : ", ") + std::string(f.name);
  }
  fail_input(where, 0,
             "unknown " + std::string(filter) + " parameter '" + std::string(name) + "': expected one of " + names);
}

}  // namespace

void set_parameter(OrientationConfig& config, std::string_view name, double value, const std::string& where) {
  if (config.filter == FilterKind::ckf) {
    set_field(config.ckf, kCkfFields, name, value, where, "ckf");
  } else {
    set_field(config.madgwick, kMadgwickFields, name, value, where, "madgwick");
  }
}

FilterKind parse_filter_kind(std::string_view text, const std::string& where) {
  if (text == "ckf") return FilterKind::ckf;
  if (text == "madgwick") return FilterKind::madgwick;
  fail_input(where, 0, "filter '" + std::string(text) + "': expected ckf or madgwick");
}

}  // namespace mmocap
