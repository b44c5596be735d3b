#include "mmocap/pipeline/feet_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "mmocap/core/error.hpp"
#include "mmocap/core/physics.hpp"
#include "mmocap/displacement/rolling_rest.hpp"
#include "mmocap/displacement/swing_smoother.hpp"
#include "mmocap/displacement/zupt_smoother.hpp"
#include "mmocap/pipeline/feet_steps.hpp"

namespace mmocap::pipeline {

namespace {

struct FootRun {
  std::vector<Eigen::Vector3d> p_E;
  std::vector<Eigen::Quaterniond> q_ES;
  std::vector<std::uint8_t> standing;
};

// Where the still test misses a gait cycle's stance (displacement/rolling_rest.hpp): the least-motion instants
// inside a swing that the strapdown could not close otherwise (longer than foot_ins.max_swing_s, or running to
// the end of the recording) get a zero-velocity update (`zupt`); inside a swing that two stances close, the
// integration goes on through them (a zero-velocity update at an instant where the foot still moves a little
// costs more than the swing's integration error) and they only end a stride (`stride_ends`).
struct RestPlan {
  std::vector<std::uint8_t> zupt;
  std::vector<std::size_t> stride_ends;
};

// One pass of the strapdown over the whole series, in the filter's frame E, with each swing's landing correction
// spread over its samples (the per-stride smoother's, or linear in time), and the velocity at rest taken as the
// rolling foot's (displacement::rolling_velocity) at the samples `zupt` marks (none: the still test alone).
struct FootPass {
  FootRun run;
  std::vector<Eigen::Vector3d> v;  // the corrected velocity in E, m/s
  double g_mps2 = kGravity_mps2;   // the foot's mean |f| while standing
  std::size_t landings = 0, swings = 0;
  bool started = false;
};

// The whole series' rows, for correct_landing().
struct SeriesRows {
  const Recording& rec;
  const SensorSeries& series;
  const std::vector<Eigen::Quaterniond>& q_ES;
  const std::vector<double>& weight;
  const std::vector<Eigen::Quaterniond>& q_strapdown;
  std::vector<Eigen::Vector3d>& p_E;
  std::vector<Eigen::Vector3d>& v_E;
  double t(std::size_t j) const { return rec.time_s[j]; }
  const ImuSample& imu(std::size_t j) const { return series.samples[j]; }
  bool measured(std::size_t j) const { return series.samples[j].has_inertial() && q_ES[j].coeffs().allFinite(); }
  const Eigen::Quaterniond& q_nom(std::size_t j) const { return q_strapdown[j]; }
  double w(std::size_t j) const { return weight[j]; }
  Eigen::Vector3d& p(std::size_t j) { return p_E[j]; }
  Eigen::Vector3d& v(std::size_t j) { return v_E[j]; }
};

FootPass integrate(const Recording& rec, const SensorSeries& series, const std::vector<Eigen::Quaterniond>& q_ES,
                   const std::vector<std::uint8_t>* zupt, double sensor_height_m, const FeetOptions& options) {
  const std::size_t n = rec.size();
  FootPass out;
  out.run.q_ES = q_ES;
  out.run.p_E.assign(n, Eigen::Vector3d::Zero());
  out.run.standing.assign(n, 1);
  out.v.assign(n, Eigen::Vector3d::Zero());
  std::vector<double> w(n, 0.0);  // FootIns::swing_weight
  std::vector<Eigen::Quaterniond> q_nom(n, Eigen::Quaterniond::Identity());  // FootIns::strapdown_orientation
  const auto& fp = options.foot_ins;
  // Its buffers only where it runs (a swing's steps at the recording's rate: ~1 MB at 100 Hz, 100 MB at 10 kHz).
  const double t_first = n > 0 ? rec.time_s.front() : 0.0, t_last = n > 0 ? rec.time_s.back() : 0.0;
  displacement::SwingSmoother smoother(options.swing_smoother, swing_smoother_steps(options, n, t_first, t_last));
  displacement::FootIns ins(fp);
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // where the smoother put the landings, beyond the strapdown's
  std::size_t last_stand = 0;                        // the last standing sample
  StanceGravity g;
  for (std::size_t i = 0; i < n; ++i) {
    const ImuSample& s = series.samples[i];
    const Eigen::Quaterniond& q = q_ES[i];
    if (s.has_inertial() && q.coeffs().allFinite()) {
      const FootStep step = step_foot(ins, rec.time_s[i], q, s, zupt != nullptr && (*zupt)[i], sensor_height_m);
      g.add(ins, s);
      if (out.started && step.landed) {
        ++out.swings;
        SeriesRows rows{rec, series, q_ES, w, q_nom, out.run.p_E, out.v};
        if (correct_landing(rows, last_stand, i - 1, step.epoch, ins, step.v_rest, smoother, options, shift)) {
          ++out.landings;
        }
      }
      out.started = true;
    } else if (i > 0) {
      out.run.p_E[i] = out.run.p_E[i - 1];
      out.run.standing[i] = out.run.standing[i - 1];
      out.v[i] = out.v[i - 1];
      w[i] = w[i - 1];
      q_nom[i] = q_nom[i - 1];
      continue;
    }
    out.run.p_E[i] = ins.position() + shift;
    out.v[i] = ins.velocity();
    w[i] = ins.swing_weight();
    q_nom[i] = ins.strapdown_orientation();
    out.run.standing[i] = ins.standing() ? 1 : 0;
    if (ins.standing()) last_stand = i;
  }
  out.g_mps2 = g.g_mps2();
  return out;
}

RestPlan plan_rest(const Recording& rec, const SensorSeries& series, const std::vector<std::uint8_t>& standing,
                   double g_mps2, const FeetOptions& options) {
  const std::size_t n = rec.size();
  RestPlan plan;
  plan.zupt.assign(n, 0);
  if (!options.rolling_rest) return plan;
  const auto instants = displacement::find_rolling_rest(rec.time_s, series.samples, standing, g_mps2, *options.rolling_rest);
  const auto time = [&](std::size_t j) { return rec.time_s[j]; };
  for (std::size_t i : instants) {
    if (swing_closed(standing, i, n, time, options.foot_ins.max_swing_s)) {
      plan.stride_ends.push_back(i);
    } else {
      plan.zupt[i] = 1;
    }
  }
  return plan;
}

// The stance-long zero-velocity filter (displacement/zupt_smoother.hpp) over the whole series, in the
// orientation filter's frame E (it starts from its orientation): its positions and velocities replace the pass'.
// Zero velocity where the pass stands (the still test's stances), the rolling foot's velocity at the rolling
// instants that took an update (`zupt`).
void filter_foot(const Recording& rec, const SensorSeries& series, const std::vector<Eigen::Quaterniond>& q_ES,
                 const std::vector<std::uint8_t>& zupt, double sensor_height_m, FootPass& pass,
                 const FeetOptions& options) {
  const std::size_t n = rec.size();
  const auto valid = [&](std::size_t i) { return series.samples[i].has_inertial() && q_ES[i].coeffs().allFinite(); };
  std::size_t first = 0;
  while (first < n && !valid(first)) ++first;
  if (first == n) return;
  const bool smooth = options.zupt_smoother.smooth;
  const auto per_sample = static_cast<double>(displacement::ZuptSmoother::bytes_per_sample(smooth));
  const double bytes = static_cast<double>(n - first) * per_sample;
  if (bytes > options.max_zupt_smoother_bytes) {
    throw InputError(fmt::format(
        "{}: {}: the zero-velocity filter{} keeps {:.2f} kB a sample: {} samples would take {:.2f} GiB, more than "
        "its {:.2f} GiB; {}",
        rec.source, series.name, smooth ? " with its backward pass (--zupt-filter smoothed)" : "",
        per_sample / 1000.0, n - first, bytes / (1 << 30),
        options.max_zupt_smoother_bytes / (1 << 30),
        smooth ? "use its forward filter alone (--zupt-filter causal) or split the recording" : "split the recording"));
  }
  displacement::ZuptSmoother zs(options.zupt_smoother, n - first);
  const ImuSample& s0 = series.samples[first];
  zs.begin(q_ES[first], s0.acc_S, s0.gyr_S, pass.g_mps2);
  std::vector<std::size_t> at(n, 0);  // the filter's sample for each of the series' (a dropped one: the one before)
  std::size_t prev = first;
  for (std::size_t i = first + 1; i < n; ++i) {
    if (valid(i)) {
      const ImuSample& s = series.samples[i];
      zs.step(rec.time_s[i] - rec.time_s[prev], s.acc_S, s.gyr_S, pass.run.standing[i] != 0,
              displacement::still_sample(options.foot_ins, pass.g_mps2, s.acc_S, s.gyr_S),
              zupt[i] ? sensor_height_m : 0.0);
      prev = i;
    }
    at[i] = zs.size() - 1;
  }
  zs.smooth();
  for (std::size_t i = 0; i < n; ++i) {
    pass.run.p_E[i] = zs.position(at[i]);
    pass.v[i] = zs.velocity(at[i]);
  }
}

// The strapdown of one foot: a pass with the still test alone, whose stances find the rolling instants
// (rolling_rest.hpp); a second pass only where some of them take a zero-velocity update. sensor_height_m: the
// sensor above the sole (FootInsParams::sensor_height_m, or the body file's).
FootRun run_foot(const Recording& rec, const SensorSeries& series, double sensor_height_m, const FeetOptions& options) {
  const std::size_t n = rec.size();
  OrientationConfig cfg = options.orientation;
  cfg.use_mag = cfg.use_mag && series.has_mag_channels;
  std::vector<Eigen::Quaterniond> q_ES = estimate_orientation(rec.time_s, series.samples, cfg);
  FootPass pass = integrate(rec, series, q_ES, nullptr, sensor_height_m, options);
  if (options.acc_compensation > 0.0) {
    // The filter's tilt reference less the foot's own acceleration (FeetAloneParams::acc_compensation): a_E the
    // central difference of the landing-corrected velocity in the swings (zero where the foot stands), turned to S.
    // A sample whose compensated force is still more than acc_compensation_gate_mps2 off g keeps its reading: there
    // the first pass' acceleration is not the readings' (the central difference across a landing's velocity reset,
    // the impact's correction; docs/GAIT.md, "x-io's loops against x-io's own method").
    std::vector<ImuSample> compensated = series.samples;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      if (pass.run.standing[i]) continue;
      const Eigen::Vector3d a_E = (pass.v[i + 1] - pass.v[i - 1]) / (rec.time_s[i + 1] - rec.time_s[i - 1]);
      if (a_E.allFinite() && q_ES[i].coeffs().allFinite()) {
        const Eigen::Vector3d f_S = series.samples[i].acc_S - options.acc_compensation * (q_ES[i].conjugate() * a_E);
        if (std::abs(f_S.norm() - pass.g_mps2) <= options.acc_compensation_gate_mps2) compensated[i].acc_S = f_S;
      }
    }
    q_ES = estimate_orientation(rec.time_s, compensated, cfg);
    pass = FootPass{};
    pass = integrate(rec, series, q_ES, nullptr, sensor_height_m, options);
  }
  const RestPlan plan = plan_rest(rec, series, pass.run.standing, pass.g_mps2, options);
  if (std::find(plan.zupt.begin(), plan.zupt.end(), 1) != plan.zupt.end()) {
    pass = FootPass{};  // not held beside the second pass (~120 bytes a sample)
    pass = integrate(rec, series, q_ES, &plan.zupt, sensor_height_m, options);
  }
  if (!pass.started) check_foot_ran(rec.source, series.name, false, false, 0, 0, options);
  if (options.zupt_smoother.enabled) filter_foot(rec, series, q_ES, plan.zupt, sensor_height_m, pass, options);
  FootRun out = std::move(pass.run);
  // An instant that only ends a stride moves to the least speed of the corrected strapdown near it.
  struct Rows {
    const Recording& rec;
    FootRun& run;
    const std::vector<Eigen::Vector3d>& v_E;
    double t(std::size_t j) const { return rec.time_s[j]; }
    std::uint8_t& standing(std::size_t j) { return run.standing[j]; }
    const Eigen::Vector3d& v(std::size_t j) const { return v_E[j]; }
  } rows{rec, out, pass.v};
  for (std::size_t i : plan.stride_ends) move_stride_end(rows, i, n, *options.rolling_rest);  // they come from it
  const bool moved = std::find(out.standing.begin(), out.standing.end(), 0) != out.standing.end();
  check_foot_ran(rec.source, series.name, true, moved, pass.landings, pass.swings, options);
  return out;
}

// The heading of the foot's first stride in E (rad), or of its forward axis at the start.
double start_heading_E(const FootRun& run, const Eigen::Quaterniond& q_SB, double min_stride_m) {
  const std::size_t n = run.standing.size();
  for (std::size_t i = 1; i < n; ++i) {
    if (!run.standing[i]) continue;
    if (const auto psi = stride_heading_E(run.p_E[i] - run.p_E[0], min_stride_m)) return *psi;
  }
  for (const Eigen::Quaterniond& q : run.q_ES) {
    if (const auto psi = forward_heading_E(q, q_SB)) return *psi;
  }
  return 0.0;
}

}  // namespace

std::vector<Phase> label_feet_phases(const Trajectory& t, const std::vector<gait::Stride>& strides,
                                     const FeetOptions& options) {
  const std::size_t n = t.size();
  std::vector<std::uint8_t> swinging(n, 0);
  for (Side side : kSides) {
    const auto& c = t.contact[index(side)];
    if (c.empty()) continue;
    for (std::size_t i = 0; i < n; ++i) swinging[i] = swinging[i] || !c[i] ? 1 : 0;
  }
  std::vector<std::uint8_t> moving(n, 0);
  double last = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    if (swinging[i]) last = t.time_s[i];
    moving[i] = t.time_s[i] - last <= options.stand_margin_s ? 1 : 0;
  }
  last = 1e300;
  for (std::size_t i = n; i-- > 0;) {
    if (swinging[i]) last = t.time_s[i];
    moving[i] = moving[i] || last - t.time_s[i] <= options.stand_margin_s ? 1 : 0;
  }
  std::vector<Phase> phase(n, Phase::stand);
  for (std::size_t i = 0; i < n; ++i) phase[i] = moving[i] ? Phase::walk : Phase::stand;
  for (const gait::Stride& s : strides) {
    if (!(s.speed_mps >= options.run_min_speed_mps)) continue;
    const auto a = std::lower_bound(t.time_s.begin(), t.time_s.end(), s.start_s) - t.time_s.begin();
    const auto b = std::upper_bound(t.time_s.begin(), t.time_s.end(), s.end_s) - t.time_s.begin();
    for (auto i = a; i < b; ++i) {
      if (moving[static_cast<std::size_t>(i)]) phase[static_cast<std::size_t>(i)] = Phase::run;
    }
  }
  return phase;
}

std::size_t swing_smoother_steps(const FeetOptions& options, std::size_t n, double t_first_s, double t_last_s) {
  if (!options.swing_smoother.enabled) return 0;
  const double rate_hz = n > 1 ? static_cast<double>(n - 1) / std::max(t_last_s - t_first_s, 1e-9) : 1.0;
  return static_cast<std::size_t>(std::ceil(options.foot_ins.max_swing_s * rate_hz * 1.5)) + 2;
}

Eigen::Quaterniond foot_q_SB(const Body* body, Side side) {
  if (body == nullptr || !body->sensor(foot(side)).q_BS) return Eigen::Quaterniond::Identity();
  return body->sensor(foot(side)).q_BS->normalized().conjugate();
}

Eigen::Vector3d foot_start_W(const Body* body, Side side) {
  const double y0 = body != nullptr ? (side == Side::left ? 0.5 : -0.5) * body->hip_width_m : 0.0;
  return {0.0, y0, 0.0};
}

std::optional<double> stride_heading_E(const Eigen::Vector3d& d_E, double min_stride_m) {
  if (!(std::hypot(d_E.x(), d_E.y()) >= min_stride_m)) return std::nullopt;
  return std::atan2(d_E.y(), d_E.x());
}

std::optional<double> forward_heading_E(const Eigen::Quaterniond& q_ES, const Eigen::Quaterniond& q_SB) {
  if (!q_ES.coeffs().allFinite()) return std::nullopt;
  const Eigen::Vector3d x = q_ES * (q_SB * Eigen::Vector3d::UnitX());
  return std::atan2(x.y(), x.x());
}

double foot_sensor_height_m(const Body* body, Side side, const FeetOptions& options) {
  if (body == nullptr) return options.foot_ins.sensor_height_m;
  return std::max(0.0, body->leg(side).foot.ankle_height_m + sensor_position(*body, foot(side)).z());
}

void check_foot_ran(const std::string& source, const std::string& foot, bool started, bool moved,
                    std::size_t landings, std::size_t swings, const FeetOptions& options) {
  if (!started) throw InputError(source + ": " + foot + ": no sample with accelerometer and gyroscope");
  if (moved && landings == 0) {
    const auto& p = options.foot_ins;
    throw InputError(fmt::format(
        "{}: {}: the foot moves but never stands still ({} swing{} ended, none within {:.1f} s): there is no stance to "
        "anchor its strapdown on. Still takes |gyr| < {} rad/s and ||acc| - g| < {} m/s^2 for {} s in a row "
        "(foot_ins.max_gyro_rad_s, max_acc_deviation_m_s2, min_still_s), and no gait cycle (a swing, a contact, a "
        "swing) was found in its motion either; check the units (rad/s, m/s^2) and that the sensor is on a foot",
        source, foot, swings, swings == 1 ? "" : "s", p.max_swing_s, p.max_gyro_rad_s,
        p.max_acc_deviation_m_s2, p.min_still_s));
  }
}

FeetOptions feet_options(const EstimateOptions& suit) {
  FeetOptions f;
  f.foot_ins = suit.params.foot_ins;
  f.foot_ins.velocity_walk_m2ps3 = suit.params.feet.velocity_walk_m2ps3;  // the feet alone's, not the chain's
  f.swing_smoother = suit.params.swing_smoother;
  f.zupt_smoother = suit.params.zupt_smoother;
  f.orientation = suit.orientation;
  f.orientation.use_mag = false;
  f.orientation.ckf.bias_noise = suit.params.feet.ckf_bias_noise;  // the feet alone's, not ckf.bias_noise
  f.orientation.offline = suit.smooth_orientation;
  f.acc_compensation = suit.params.feet.acc_compensation;
  f.acc_compensation_gate_mps2 = suit.params.feet.acc_compensation_gate_mps2;
  return f;
}

FeetEstimate estimate_feet(const Recording& rec, const Body* body, const FeetOptions& options) {
  FeetEstimate out;
  Trajectory& t = out.trajectory;
  t.time_s = rec.time_s;
  std::size_t feet = 0;
  for (Side side : kSides) {
    const SensorSeries* series = rec.find(name(foot(side)));
    if (series == nullptr) continue;
    ++feet;
    const FootRun run = run_foot(rec, *series, foot_sensor_height_m(body, side, options), options);
    const Eigen::Quaterniond q_SB = foot_q_SB(body, side);
    const double psi = start_heading_E(run, q_SB, options.min_heading_stride_m);
    const Eigen::Quaterniond q_WE(Eigen::AngleAxisd(-psi, Eigen::Vector3d::UnitZ()));
    const Eigen::Vector3d start = foot_start_W(body, side);
    auto& p = t.p_W_foot[index(side)];
    auto& q = t.q_WB[index(foot(side))];
    p.resize(rec.size());
    q.resize(rec.size());
    std::size_t first_q = rec.size();
    for (std::size_t i = 0; i < rec.size(); ++i) {
      p[i] = q_WE * (run.p_E[i] - run.p_E[0]) + start;
      if (run.q_ES[i].coeffs().allFinite()) {
        q[i] = (q_WE * run.q_ES[i] * q_SB).normalized();
        first_q = std::min(first_q, i);
      } else {
        q[i] = i > 0 ? q[i - 1] : Eigen::Quaterniond::Identity();
      }
    }
    std::fill(q.begin(), q.begin() + static_cast<std::ptrdiff_t>(std::min(first_q, rec.size())),
              first_q < rec.size() ? q[first_q] : Eigen::Quaterniond::Identity());
    t.contact[index(side)] = run.standing;
  }
  if (feet == 0) {
    throw InputError(rec.source + ": no foot sensor: the feet's estimate needs a sensor named foot_l or foot_r");
  }
  if (feet == 2) {
    t.support.resize(rec.size());
    for (std::size_t i = 0; i < rec.size(); ++i) {
      t.support[i] = support_of(t.contact[0][i] != 0, t.contact[1][i] != 0);
    }
    out.feet_apart_known = body != nullptr;
  }
  out.strides = gait::find_strides(t, rec, out.feet_apart_known);
  t.phase = label_feet_phases(t, out.strides, options);
  return out;
}

}  // namespace mmocap::pipeline
