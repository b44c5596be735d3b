#include "mmocap/calibration/mounting.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>
#include <algorithm>

#include <fmt/format.h>

#include "mmocap/core/error.hpp"
#include "mmocap/core/parameter_range.hpp"
#include "mmocap/core/rotation_math.hpp"

namespace mmocap {

namespace {

bool is_leg(Segment s) { return s != Segment::pelvis; }
bool is_thigh(Segment s) { return s == Segment::thigh_l || s == Segment::thigh_r; }

// The stance: mean specific force and angular rate of one sensor over the still samples.
struct Stance {
  Eigen::Vector3d f_S = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_S = Eigen::Vector3d::Zero();
};

Stance calc_stance(const Recording& rec, const SensorSeries& s, const StillPeriod& still) {
  Stance st;
  std::size_t n = 0;
  for (std::size_t i = still.begin; i < still.end; ++i) {
    const auto& x = s.samples[i];
    if (!x.has_inertial()) continue;
    st.f_S += x.acc_S;
    st.gyro_bias_S += x.gyr_S;
    ++n;
  }
  if (n == 0) fail_input(rec.source, 0, "sensor '" + s.name + "' has no valid sample in the initial still period");
  st.f_S /= static_cast<double>(n);
  st.gyro_bias_S /= static_cast<double>(n);
  return st;
}

// Strapdown over the walking window in the sensor's own level frame E (z up, heading that of S at the start).
struct Strapdown {
  // Sum of w w^T of the angular rate (bias removed) projected onto the plane perpendicular to the stance's up
  // axis: a leg segment's long axis is near that up axis, and rotation about it (hip rotation, soft tissue
  // wobble of a thigh sensor) would otherwise pull the principal axis away from the flexion axis.
  Eigen::Matrix3d gyro_scatter = Eigen::Matrix3d::Zero();
  Eigen::Vector3d p_E = Eigen::Vector3d::Zero();  // net displacement, m
  std::vector<Eigen::Vector3d> w_S;  // bias-corrected angular rate per sample of the window (NaN where dropped)
  Eigen::Quaterniond q_ES0 = Eigen::Quaterniond::Identity();
};

Strapdown run_strapdown(const Recording& rec, const SensorSeries& s, const Stance& st, std::size_t begin,
                        std::size_t end, const MountingCalibrationParams& params, bool zero_velocity_updates) {
  Strapdown r;
  const Eigen::Vector3d up_S = st.f_S.normalized();
  const Eigen::Matrix3d P_S = Eigen::Matrix3d::Identity() - up_S * up_S.transpose();
  const double g = st.f_S.norm();  // the sensor's own gravity reading: cancels its scale error along the vertical
  r.q_ES0 = Eigen::Quaterniond::FromTwoVectors(st.f_S.normalized(), Eigen::Vector3d::UnitZ());
  Eigen::Quaterniond q_ES = r.q_ES0;
  Eigen::Vector3d v_E = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_a_E = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_w_S = Eigen::Vector3d::Zero();
  bool have_prev = false;
  for (std::size_t i = begin; i < end; ++i) {
    const auto& x = s.samples[i];
    const double dt = i > begin ? rec.time_s[i] - rec.time_s[i - 1] : 0.0;
    // A dropped sample: carry the last rate over the gap (the next valid sample integrates it).
    const Eigen::Vector3d w_S = x.has_inertial() ? Eigen::Vector3d(x.gyr_S - st.gyro_bias_S) : prev_w_S;
    if (dt > 0 && have_prev) {
      q_ES = (q_ES * rotation::exp_map(0.5 * (w_S + prev_w_S) * dt)).normalized();
    }
    r.w_S.push_back(x.has_inertial() ? w_S : Eigen::Vector3d::Constant(kNaN));
    if (!x.has_inertial()) continue;
    const Eigen::Vector3d a_E = q_ES * x.acc_S - g * Eigen::Vector3d::UnitZ();
    if (have_prev && dt > 0) {
      const Eigen::Vector3d v_next = v_E + 0.5 * (a_E + prev_a_E) * dt;
      r.p_E += 0.5 * (v_E + v_next) * dt;
      v_E = v_next;
    }
    // A foot standing on the floor does not move: resetting its velocity there keeps the strapdown's drift
    // to one step's worth.
    if (zero_velocity_updates && w_S.norm() < params.zupt_max_gyro_rad_s &&
        std::abs(x.acc_S.norm() - g) < params.zupt_max_acc_deviation_m_s2) {
      v_E.setZero();
    }
    const Eigen::Vector3d w_P = P_S * w_S;
    r.gyro_scatter += w_P * w_P.transpose();
    prev_a_E = a_E;
    prev_w_S = w_S;
    have_prev = true;
  }
  return r;
}

// Principal axis of a scatter matrix and sqrt(lambda1 / lambda2).
template <int N>
std::pair<Eigen::Matrix<double, N, 1>, double> principal_axis(const Eigen::Matrix<double, N, N>& scatter) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> es(scatter);
  const auto& l = es.eigenvalues();  // ascending
  const double dominance = l(N - 2) > 0 ? std::sqrt(l(N - 1) / l(N - 2)) : INFINITY;
  return {es.eigenvectors().col(N - 1), dominance};
}

Eigen::Quaterniond q_BS_from_axes(const Eigen::Vector3d& x_S, const Eigen::Vector3d& y_S, const Eigen::Vector3d& z_S,
                                  double pitch_rad) {
  Eigen::Matrix3d R_SL;  // columns: the level stance frame's axes in S
  R_SL.col(0) = x_S;
  R_SL.col(1) = y_S;
  R_SL.col(2) = z_S;
  const Eigen::Matrix3d R_SB = R_SL * Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Quaterniond q_BS(R_SB.transpose());
  q_BS.normalize();
  if (q_BS.w() < 0) q_BS.coeffs() = -q_BS.coeffs();  // the same rotation; w >= 0 reads easier in a body file
  return q_BS;
}

}  // namespace

void validate(const MountingCalibrationParams& p, const std::string& where) {
  constexpr ParameterRange kLean{-std::numbers::pi / 2, std::numbers::pi / 2, true, true};
  check_parameter(where, "still.max_gyro_rad_s", p.still.max_gyro_rad_s, kPositive);
  check_parameter(where, "still.max_acc_deviation_m_s2", p.still.max_acc_deviation_m_s2, kPositive);
  check_parameter(where, "still.window_s", p.still.window_s, kPositive);
  check_parameter(where, "still.min_duration_s", p.still.min_duration_s, kPositive);
  check_parameter(where, "still.gravity_m_s2", p.still.gravity_m_s2, kPositive);
  check_parameter(where, "walk_window_s", p.walk_window_s, kPositive);
  check_parameter(where, "min_walk_s", p.min_walk_s, kPositive);
  check_parameter(where, "min_axis_dominance", p.min_axis_dominance, kNonNegative);
  check_parameter(where, "min_travel_m", p.min_travel_m, kNonNegative);
  check_parameter(where, "thigh_stance_pitch_rad", p.thigh_stance_pitch_rad, kLean);
  check_parameter(where, "shank_stance_pitch_rad", p.shank_stance_pitch_rad, kLean);
  check_parameter(where, "zupt_max_gyro_rad_s", p.zupt_max_gyro_rad_s, kPositive);
  check_parameter(where, "zupt_max_acc_deviation_m_s2", p.zupt_max_acc_deviation_m_s2, kPositive);
}

MountingCalibration calibrate_mountings(const Recording& rec, const MountingCalibrationParams& params) {
  validate(params, "MountingCalibrationParams");
  const auto sensors = require_body_sensors(rec);
  const auto still = find_initial_still_period(rec, params.still);
  if (!still) {
    fail_input(rec.source, 0,
               "no still stance at the start (at least " + fmt::format("{:.2f}", params.still.min_duration_s) +
                   " s with every sensor still): calibration needs the subject standing upright first");
  }
  MountingCalibration out;
  out.still = *still;
  out.walk_begin = still->end;
  std::size_t end = still->end;
  while (end < rec.size() && rec.time_s[end] - rec.time_s[still->end] < params.walk_window_s) ++end;
  out.walk_end = end;
  const double walk_s = end > out.walk_begin ? rec.time_s[end - 1] - rec.time_s[out.walk_begin] : 0.0;
  if (walk_s < params.min_walk_s) {
    fail_input(rec.source, 0,
               "only " + fmt::format("{:.2f}", walk_s) + " s of motion after the still stance; calibration needs at least " +
                   fmt::format("{:.2f}", params.min_walk_s) + " s of walking");
  }

  // Stance and strapdown of every sensor first: the thigh's hinge fit needs the shank's rates.
  std::array<Stance, kSegmentCount> stance;
  std::array<Strapdown, kSegmentCount> sd;
  for (Segment seg : kSegments) {
    const SensorSeries& s = *sensors[index(seg)];
    auto& est = out.sensors[index(seg)];
    stance[index(seg)] = calc_stance(rec, s, *still);
    sd[index(seg)] = run_strapdown(rec, s, stance[index(seg)], out.walk_begin, out.walk_end, params,
                                   is_foot(seg) && params.foot_zero_velocity_updates);
    const auto& d = sd[index(seg)];
    est.up_S = stance[index(seg)].f_S.normalized();
    est.gyro_bias_S = stance[index(seg)].gyro_bias_S;
    est.travel_m = d.p_E.head<2>().norm();
    if (est.travel_m < params.min_travel_m) {
      fail_input(rec.source, 0,
                 "sensor '" + s.name + "' moved " + fmt::format("{:.2f}", est.travel_m) + " m in the first " +
                     fmt::format("{:.2f}", params.walk_window_s) +
                     " s after the stance: calibration needs the subject to walk forward there");
    }
    est.travel_S = (d.q_ES0.conjugate() * Eigen::Vector3d(d.p_E.x(), d.p_E.y(), 0.0)).normalized();
    if (is_leg(seg)) {
      auto [axis, dominance] = principal_axis<3>(d.gyro_scatter);
      est.axis_S = axis;
      est.axis_dominance = dominance;
      if (dominance < params.min_axis_dominance) {
        fail_input(rec.source, 0,
                   "sensor '" + s.name + "': no dominant rotation axis in the first steps (sqrt(l1/l2) = " +
                       fmt::format("{:.2f}", dominance) + " < " + fmt::format("{:.2f}", params.min_axis_dominance) +
                       "): is the subject walking, and is the sensor on that segment?");
      }
    }
  }
  for (Segment seg : kSegments) {
    auto& est = out.sensors[index(seg)];
    const Eigen::Vector3d up = est.up_S;
    Eigen::Vector3d x, y, z;
    if (!is_leg(seg) || (is_foot(seg) && params.foot_heading == FootHeading::travel)) {
      // Pelvis, and feet by default: x = the direction of travel, level.
      z = up;
      x = (est.travel_S - est.travel_S.dot(z) * z).normalized();
      y = z.cross(x);
      if (!is_leg(seg)) est.axis_S = x;
    } else {
      Eigen::Vector3d axis = est.axis_S.normalized();
      // y points left: then x = y x up points along the travel.
      if (axis.cross(up).dot(est.travel_S) < 0) axis = -axis;
      est.axis_S = axis;
      // The axis lies in the plane perpendicular to up already (the scatter was projected there).
      z = up;
      y = (axis - axis.dot(z) * z).normalized();
      x = y.cross(z);
    }
    double pitch = 0;
    if (is_leg(seg) && !is_foot(seg)) pitch = is_thigh(seg) ? params.thigh_stance_pitch_rad : params.shank_stance_pitch_rad;
    est.q_BS = q_BS_from_axes(x, y, z, pitch);
  }
  return out;
}

Body with_mountings(const Body& body, const MountingCalibration& calibration) {
  Body b = body;
  for (Segment seg : kSegments) b.sensor(seg).q_BS = calibration.sensors[index(seg)].q_BS;
  return b;
}

Body complete_mountings(const Body& body, const Recording& rec, const MountingCalibrationParams& params) {
  if (body.has_all_mountings()) return body;
  const MountingCalibration cal = calibrate_mountings(rec, params);
  Body b = body;
  for (Segment seg : kSegments) {
    if (!b.sensor(seg).q_BS) b.sensor(seg).q_BS = cal.sensors[index(seg)].q_BS;
  }
  return b;
}

}  // namespace mmocap
