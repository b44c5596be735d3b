#include "mmocap/report/result_report.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <numbers>

#include "mmocap/pipeline/parameters.hpp"

namespace mmocap::report {

namespace {

std::string num(double v) { return fmt::format("{:.6g}", v); }
std::string pct(const std::optional<double>& v) { return v ? fmt::format("{:.1f} %", 100.0 * *v) : "n/a"; }

}  // namespace

std::vector<KeyValue> settings_rows(const pipeline::EstimateOptions& o) {
  std::vector<KeyValue> rows;
  auto add = [&](std::string key, double value, std::string note) { rows.push_back({std::move(key), num(value), std::move(note)}); };
  auto flag = [&](std::string key, bool value, std::string note) {
    rows.push_back({std::move(key), value ? "true" : "false", std::move(note)});
  };
  rows.push_back({"method",
                  o.method == pipeline::Method::paper ? "paper" : o.method == pipeline::Method::zupt ? "zupt" : "int",
                  "the trajectory reported (INT and zupt are drawn beside it)"});
  flag("smooth_orientation", o.smooth_orientation, "offline forward-backward orientation smoother instead of the causal filter");
  rows.push_back({"orientation.filter", o.orientation.filter == FilterKind::ckf ? "ckf" : "madgwick", ""});
  rows.push_back({"orientation.earth", std::string(name(o.orientation.earth)), "the filter's level frame E"});
  flag("orientation.use_mag", o.orientation.use_mag, "false: 6-axis, heading from the gyroscope alone");
  flag("orientation.offline", o.orientation.offline, "forward and backward passes, combined by their covariances");
  flag("params.lever_arm", o.params.lever_arm, "move the pelvis sensor's acceleration to the root");
  rows.push_back({"params.heading", o.params.heading == kinematics::HeadingReference::pelvis ? "pelvis" : "per-sensor",
                  "each sensor's earth frame turned into W by its own segment's heading at the start, or the pelvis'"});
  // Generated from the parameter structs' declarations (their comments give the units).
  add("orientation.ckf.gyr_noise", o.orientation.ckf.gyr_noise, "white rate noise density, rad/s/sqrt(Hz): angle random walk of the attitude");
  add("orientation.ckf.gyr_scale_noise", o.orientation.ckf.gyr_scale_noise, "relative rate error (scale factor, misalignment), 1: adds (k |omega|)^2 to the rate noise density");
  add("orientation.ckf.bias_noise", o.orientation.ckf.bias_noise, "bias random walk density, rad/s/sqrt(s): how fast the bias may drift");
  add("orientation.ckf.bias_sigma_init", o.orientation.ckf.bias_sigma_init, "initial bias standard deviation, rad/s (0.5 deg/s)");
  add("orientation.ckf.bias_clip", o.orientation.ckf.bias_clip, "largest bias magnitude per axis, rad/s (2 deg/s)");
  add("orientation.ckf.max_step", o.orientation.ckf.max_step, "longest step integrated from one gyroscope sample, s; a longer gap only widens the covariance");
  add("orientation.ckf.tau_acc", o.orientation.ckf.tau_acc, "low-pass time constant of the specific force in N, s (0: no low-pass)");
  add("orientation.ckf.acc_noise", o.orientation.ckf.acc_noise, "noise density of the low-passed tilt measurement, rad*sqrt(s)");
  add("orientation.ckf.acc_dev_scale", o.orientation.ckf.acc_dev_scale, "m/s^2: noise variance times (1 + ((|f| - g) / acc_dev_scale)^2), f the instantaneous specific force");
  add("orientation.ckf.acc_gate", o.orientation.ckf.acc_gate, "innovation test: beyond acc_gate standard deviations the noise is raised (outlier down-weighting)");
  add("orientation.ckf.gravity", o.orientation.ckf.gravity, "magnitude of gravity, m/s^2");
  add("orientation.ckf.mag_noise", o.orientation.ckf.mag_noise, "noise density of the heading measurement, rad*sqrt(s)");
  add("orientation.ckf.mag_current_tau", o.orientation.ckf.mag_current_tau, "low-pass of the field norm and dip used for disturbance detection, s");
  add("orientation.ckf.mag_ref_tau", o.orientation.ckf.mag_ref_tau, "low-pass that learns the reference norm and dip, s");
  add("orientation.ckf.mag_norm_th", o.orientation.ckf.mag_norm_th, "disturbed when the norm differs from the reference by this fraction, 1");
  add("orientation.ckf.mag_dip_th", o.orientation.ckf.mag_dip_th, "disturbed when the dip differs from the reference by this much, rad (10 deg)");
  add("orientation.ckf.mag_new_time", o.orientation.ckf.mag_new_time, "a new steady field replaces the reference after this much motion, s");
  add("orientation.ckf.mag_new_first_time", o.orientation.ckf.mag_new_first_time, "the same before any reference was accepted, s");
  add("orientation.ckf.mag_new_min_gyr", o.orientation.ckf.mag_new_min_gyr, "motion that counts for a new field: |omega| above this, rad/s (20 deg/s)");
  add("orientation.ckf.mag_min_undisturbed_time", o.orientation.ckf.mag_min_undisturbed_time, "the field must be undisturbed this long before it is used again, s");
  add("orientation.ckf.rest_min_time", o.orientation.ckf.rest_min_time, "steady this long counts as rest, s");
  add("orientation.ckf.rest_filter_tau", o.orientation.ckf.rest_filter_tau, "low-pass of gyroscope and accelerometer for rest detection, s");
  add("orientation.ckf.rest_th_gyr", o.orientation.ckf.rest_th_gyr, "largest deviation of the rate from its low-pass at rest, rad/s (2 deg/s)");
  add("orientation.ckf.rest_th_acc", o.orientation.ckf.rest_th_acc, "largest deviation of the specific force from its low-pass at rest, m/s^2");
  add("orientation.ckf.bias_sigma_rest", o.orientation.ckf.bias_sigma_rest, "noise of the rest bias measurement, rad/s (0.03 deg/s)");
  add("orientation.ckf.init_still_time", o.orientation.ckf.init_still_time, "at most this long at the start, while still, the orientation is taken from the mean specific force (and field), s");
  add("orientation.ckf.init_tilt_sigma", o.orientation.ckf.init_tilt_sigma, "initial inclination standard deviation, rad");
  add("orientation.ckf.init_heading_sigma", o.orientation.ckf.init_heading_sigma, "initial heading standard deviation with a magnetometer, rad");
  add("orientation.madgwick.beta", o.orientation.madgwick.beta, "gradient step: the gyroscope error it corrects, rad/s");
  add("orientation.madgwick.max_step", o.orientation.madgwick.max_step, "longest step integrated from one gyroscope sample, s");
  // The pipeline's numbers from their one table (pipeline/parameters.hpp): the names estimate --param takes.
  for (const auto& p : pipeline::parameters(o.params)) add("params." + p.name, p.value, p.note);
  return rows;
}

std::vector<KeyValue> calibration_rows(const Body& body, const std::string& body_source,
                                       const MountingCalibration* calibrated) {
  std::vector<KeyValue> rows;
  if (calibrated != nullptr) {
    rows.push_back({"method", "from the recording",
                    fmt::format("still stance {:.2f} s (samples {} to {}), walking window samples {} to {} "
                                "(calibration/mounting.hpp, docs/CALIBRATION.md)",
                                calibrated->still.duration_s, calibrated->still.begin, calibrated->still.end,
                                calibrated->walk_begin, calibrated->walk_end)});
  } else {
    rows.push_back({"method", "from the body file", body_source});
  }
  for (Segment seg : kSegments) {
    const SensorMounting& m = body.sensor(seg);
    std::string q = "unknown";
    if (m.q_BS) q = fmt::format("[{:.4f}, {:.4f}, {:.4f}, {:.4f}]", m.q_BS->w(), m.q_BS->x(), m.q_BS->y(), m.q_BS->z());
    const Eigen::Vector3d p = sensor_position(body, seg);
    std::string note = fmt::format("position [{:.3f}, {:.3f}, {:.3f}] m in B ({})", p.x(), p.y(), p.z(),
                                   m.p_B_sensor ? "body file" : "default");
    if (calibrated != nullptr) {
      const SensorMountingEstimate& e = calibrated->sensors[index(seg)];
      note += fmt::format("; gyro bias [{:.4f}, {:.4f}, {:.4f}] rad/s, travel {:.2f} m", e.gyro_bias_S.x(),
                          e.gyro_bias_S.y(), e.gyro_bias_S.z(), e.travel_m);
      if (seg != Segment::pelvis) note += fmt::format(", flexion axis dominance {:.2f}", e.axis_dominance);
    } else if (!m.q_BS) {
      note += "; q_BS missing (the estimate needs it)";
    }
    rows.push_back({std::string(name(seg)), q, note});
  }
  rows.push_back({"body", fmt::format("hip width {:.3f} m", body.hip_width_m), body_source});
  for (Side s : kSides) {
    const Leg& l = body.leg(s);
    rows.push_back({std::string("leg ") + std::string(name(s)),
                    fmt::format("thigh {:.3f}, shank {:.3f}, foot {:.3f} m", l.thigh_length_m, l.shank_length_m, l.foot.length_m),
                    fmt::format("ankle height {:.3f} m, heel to ankle {:.3f} m", l.foot.ankle_height_m, l.foot.heel_to_ankle_m)});
  }
  return rows;
}

std::vector<double> calc_pelvis_vertical_force(const Recording& rec, const Trajectory& traj, const Body& body) {
  std::vector<double> f;
  const SensorSeries* pelvis = rec.find(name(Segment::pelvis));
  const auto& q_WB = traj.q_WB[index(Segment::pelvis)];
  const auto& q_BS = body.sensor(Segment::pelvis).q_BS;
  if (pelvis == nullptr || !q_BS || q_WB.size() != rec.size() || traj.size() != rec.size()) return f;
  f.reserve(rec.size());
  for (std::size_t i = 0; i < rec.size(); ++i) {
    const Eigen::Quaterniond q_WS = q_WB[i] * *q_BS;
    f.push_back((q_WS * pelvis->samples[i].acc_S).z());  // NaN stays NaN: a dropped sample breaks the line
  }
  return f;
}

std::string recording_title(const RecordingSummary& s) {
  std::filesystem::path p(s.source);
  if (p.filename().empty()) p = p.parent_path();  // "dir/"
  std::string file = p.filename().string();
  // A folder of per-sensor files (an Xsens export) is named with its parent, "neura-s02/rawimu-mt".
  std::error_code ec;
  if (std::filesystem::is_directory(p, ec) && !p.parent_path().filename().empty()) {
    file = (p.parent_path().filename() / p.filename()).string();
  }
  return fmt::format("{}: {:.1f} s at {:.0f} Hz", file.empty() ? s.source : file, s.duration_s, s.rate_hz);
}

std::string alignment_caption(const evaluation::Metrics& est, const evaluation::Metrics& paper,
                              const evaluation::Metrics& int_baseline) {
  const auto deg = [](double rad) { return rad * 180.0 / std::numbers::pi; };
  const auto& a = est.alignment;
  std::string s = fmt::format(
      "Alignment {}, as in the evaluation table: the truth is drawn on the estimate's axes, shifted by "
      "[{:.3f}, {:.3f}, {:.3f}] m",
      evaluation::name(a.kind), -a.offset_m.x(), -a.offset_m.y(), -a.offset_m.z());
  if (a.kind == evaluation::Alignment::start_yaw) s += fmt::format(" and turned by {:.1f}\u00B0 about z", -deg(a.yaw_rad));
  s += fmt::format("; INT and the paper's method are each laid over the truth by their own fit (yaw {:.1f}\u00B0 "
                   "and {:.1f}\u00B0 against the estimate's {:.1f}\u00B0).",
                   deg(int_baseline.alignment.yaw_rad), deg(paper.alignment.yaw_rad), deg(a.yaw_rad));
  return s;
}

Table evaluation_table(const std::vector<MethodMetrics>& rows) {
  Table t;
  t.caption = "Root displacement error (the paper's Tables I-III report RMSE per axis)";
  t.header = {"method", "RMSE x (m)", "RMSE y (m)", "RMSE z (m)", "RMSE horiz. (m)", "RMSE 3D (m)", "end error (m)",
              "end error (% of path)", "phase agree", "support agree"};
  for (const auto& r : rows) {
    const auto& m = r.metrics;
    t.rows.push_back({r.method, fmt::format("{:.3f}", m.rmse_m.x()), fmt::format("{:.3f}", m.rmse_m.y()),
                      fmt::format("{:.3f}", m.rmse_m.z()), fmt::format("{:.3f}", m.rmse_horizontal_m),
                      fmt::format("{:.3f}", m.rmse_3d_m), fmt::format("{:.3f}", m.end_error_m),
                      fmt::format("{:.2f}", m.end_error_percent), pct(m.phase_agreement), pct(m.support_agreement)});
  }
  if (!rows.empty()) {
    const auto& a = rows.front().metrics.alignment;
    t.note = fmt::format("{} samples compared; alignment {}: offset [{:.3f}, {:.3f}, {:.3f}] m, yaw {:.2f} deg; truth "
                         "path {:.2f} m (horizontal).",
                         rows.front().metrics.samples, evaluation::name(a.kind), a.offset_m.x(), a.offset_m.y(),
                         a.offset_m.z(), a.yaw_rad * 180.0 / std::numbers::pi, rows.front().metrics.distance_m);
  }
  return t;
}

}  // namespace mmocap::report
