#include "mmocap/pipeline/estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <string>

#include "mmocap/core/error.hpp"
#include "mmocap/pipeline/heading_fallback.hpp"
#include "mmocap/core/progress.hpp"
#include "mmocap/pipeline/streaming_estimator.hpp"

namespace mmocap::pipeline {

namespace {

// Three trajectories on the recording's time axis, holding the start (displacement 0, phase stand) until filled,
// each saying at every sample how many sensors had no valid sample there.
EstimatePair make_pair_for(const Recording& rec, const std::array<const SensorSeries*, kSegmentCount>& series,
                           const EstimateOptions& options) {
  std::vector<std::uint8_t> missing(rec.size(), 0);
  for (const SensorSeries* s : series) {
    for (std::size_t i = 0; i < rec.size(); ++i) if (!s->samples[i].has_inertial()) ++missing[i];
  }
  EstimatePair out;
  for (Trajectory* t : {&out.paper, &out.int_baseline, &out.zupt}) {
    t->sensors_missing = missing;
    t->time_s = rec.time_s;
    t->p_W_root.assign(rec.size(), Eigen::Vector3d::Zero());
    t->phase.assign(rec.size(), Phase::stand);
    t->support.assign(rec.size(), Support::both);
    if (options.write_orientations) {
      for (auto& q : t->q_WB) q.assign(rec.size(), Eigen::Quaterniond::Identity());
    }
  }
  return out;
}

void put_frame(EstimatePair& out, std::size_t i, const FrameOutput& f, const kinematics::Orientations& q_WB,
               const EstimateOptions& options) {
  out.paper.p_W_root[i] = f.p_W_root;
  out.int_baseline.p_W_root[i] = f.p_W_root_int;
  out.zupt.p_W_root[i] = f.p_W_root_zupt;
  for (Trajectory* t : {&out.paper, &out.int_baseline, &out.zupt}) {
    t->phase[i] = f.phase;
    t->support[i] = f.support;
    if (options.write_orientations) {
      for (std::size_t s = 0; s < kSegmentCount; ++s) t->q_WB[s][i] = q_WB[s];
    }
  }
}

void relabel_offline(EstimatePair& out, const std::vector<double>& depth_m, const EstimateOptions& options) {
  relabel_phases(out.paper.time_s, depth_m, options.params, out.paper.phase);
  out.int_baseline.phase = out.zupt.phase = out.paper.phase;
}

// A result is finite or it is an error: no NaN or inf leaves the estimator as if it were a position.
void require_finite(const EstimatePair& out, const Recording& rec) {
  for (const Trajectory* t : {&out.paper, &out.int_baseline, &out.zupt}) require_finite_positions(*t, rec.source);
}

// The joints' check of the calibration-pose headings (kinematics::JointHeadingCheck) over the whole recording;
// offline, a segment it turns round is turned from the first frame on.
void check_headings(const Recording& rec, const Body& body, const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS,
                    const kinematics::JointHeadingParams& params, std::vector<kinematics::Orientations>& q_WB) {
  const auto series = require_body_sensors(rec);
  kinematics::JointHeadingCheck check(body, q_BS, params);
  std::array<Eigen::Quaterniond, kSegmentCount> q_WS;
  std::array<const ImuSample*, kSegmentCount> imu{};
  bool turned = false;
  for (std::size_t i = 0; i < q_WB.size(); ++i) {
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
      q_WS[s] = q_WB[i][s] * q_BS[s];
      imu[s] = &series[s]->samples[i];
    }
    turned = check.update(i > 0 ? rec.time_s[i] - rec.time_s[i - 1] : 0.0, q_WS, imu) || turned;
  }
  if (!turned) return;
  for (auto& frame : q_WB) {
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
      frame[s] = Eigen::Quaterniond(Eigen::AngleAxisd(check.correction_rad()[s], Eigen::Vector3d::UnitZ())) * frame[s];
    }
  }
}

}  // namespace

double depth_below_standing(const FrameOutput& f, const gait::GaitPatternDetector& gait) {
  return gait.stand_height_m() + std::min(f.pose.leg(Side::left).contact.z(), f.pose.leg(Side::right).contact.z());
}

void relabel_phases(const std::vector<double>& time_s, const std::vector<double>& depth_m,
                    const PipelineParams& params, std::vector<Phase>& phase) {
  gait::label_short_flights(time_s, phase, params.gait.min_flight_s);
  gait::label_squats(depth_m, phase);
  gait::label_countermovements(time_s, depth_m, phase);
}

std::array<Eigen::Quaterniond, kSegmentCount> require_mountings(const Body& body, const std::string& source) {
  std::array<Eigen::Quaterniond, kSegmentCount> q_BS;
  for (Segment seg : kSegments) {
    const auto& m = body.sensor(seg).q_BS;
    if (!m) {
      throw InputError(source + ": sensors." + std::string(name(seg)) +
                       ".q_segment_sensor: missing; the estimate needs every sensor's mounting q_BS (w, x, y, z)");
    }
    q_BS[index(seg)] = m->normalized();
  }
  return q_BS;
}

EstimatePair estimate_both_with_orientations(const Recording& rec, const Body& body,
                                             const std::vector<kinematics::Orientations>& q_WB,
                                             const EstimateOptions& options) {
  const auto series = require_body_sensors(rec);
  if (q_WB.size() != rec.size()) {
    throw InputError(rec.source + ": " + std::to_string(rec.size()) + " samples but " +
                     std::to_string(q_WB.size()) + " orientations");
  }
  const auto q_BS = require_mountings(body, "body");
  auto pipe = std::make_unique<Pipeline>(body, q_BS, options.params);
  EstimatePair out = make_pair_for(rec, series, options);
  std::array<const ImuSample*, kSegmentCount> imu{};
  std::array<bool, kSegmentCount> measured{};
  GapTracker gaps(options.orientation.ckf);  // offline the orientations are not bridged: only the pipeline's support and anchoring read it
  std::vector<double> depth(rec.size(), kNaN);
  if (options.progress != nullptr) options.progress->begin("estimating", rec.size());
  for (std::size_t i = 0; i < rec.size(); ++i) {
    if (options.progress != nullptr) options.progress->advance();
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
      imu[s] = &series[s]->samples[i];
      measured[s] = imu[s]->has_inertial();
    }
    gaps.update(rec.time_s[i], measured);
    const FrameOutput& f = pipe->update(rec.time_s[i], q_WB[i], imu, gaps);
    depth[i] = depth_below_standing(f, pipe->gait_detector());
    put_frame(out, i, f, q_WB[i], options);
  }
  relabel_offline(out, depth, options);
  require_finite(out, rec);
  return out;
}

Trajectory estimate_with_orientations(const Recording& rec, const Body& body,
                                      const std::vector<kinematics::Orientations>& q_WB,
                                      const EstimateOptions& options) {
  EstimatePair both = estimate_both_with_orientations(rec, body, q_WB, options);
  return std::move(both.of(options.method));
}

std::vector<kinematics::Orientations> calc_orientations_W(
    const std::array<std::vector<Eigen::Quaterniond>, kSegmentCount>& q_ES,
    const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS, kinematics::HeadingReference heading) {
  const std::size_t n = q_ES[0].size();
  std::vector<kinematics::Orientations> out(n);
  std::size_t first = n;
  for (std::size_t i = 0; i < n && first == n; ++i) {
    bool all = true;
    for (const auto& q : q_ES) all = all && q[i].coeffs().allFinite();
    if (all) first = i;
  }
  if (first == n) return {};
  std::array<Eigen::Quaterniond, kSegmentCount> q_ES_first;
  for (std::size_t s = 0; s < kSegmentCount; ++s) q_ES_first[s] = q_ES[s][first];
  const auto q_WE = kinematics::calc_headings_W_from_E(q_ES_first, q_BS, heading);
  std::array<Eigen::Quaterniond, kSegmentCount> frame;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
      const Eigen::Quaterniond& q = q_ES[s][i < first ? first : i];
      if (q.coeffs().allFinite()) frame[s] = q;  // else the last one is held
    }
    kinematics::calc_segment_orientations(frame, q_BS, q_WE, out[i]);
  }
  return out;
}

EstimateOptions resolve_heading(const Recording& rec, const EstimateOptions& options, std::string* warning) {
  if (options.params.heading != kinematics::HeadingReference::pelvis || !options.orientation.use_mag) return options;
  std::string silent;
  for (const SensorSeries* s : require_body_sensors(rec)) {
    const bool any = std::any_of(s->samples.begin(), s->samples.end(), [](const ImuSample& x) { return x.has_mag(); });
    if (!any) silent += (silent.empty() ? "" : ", ") + s->name;
  }
  if (silent.empty()) return options;
  EstimateOptions out = options;
  out.params.heading = kinematics::HeadingReference::per_sensor;
  if (warning != nullptr) {
    *warning = "--heading pelvis needs every magnetometer, and " + silent +
               " gives no value: each sensor's own heading is used instead (--heading per-sensor)";
  }
  return out;
}

EstimatePair estimate_both(const Recording& rec, const Body& body, const EstimateOptions& requested) {
  const EstimateOptions options = resolve_heading(rec, requested);
  const auto series = require_body_sensors(rec);
  const auto q_BS = require_mountings(body, "body");
  if (options.smooth_orientation || options.orientation.filter != FilterKind::ckf) {
    std::array<std::vector<Eigen::Quaterniond>, kSegmentCount> q_ES;
    OrientationConfig cfg = options.orientation;
    cfg.offline = options.smooth_orientation;
    if (options.progress != nullptr) options.progress->begin("orienting", kSegmentCount);
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
      q_ES[s] = estimate_orientation(rec.time_s, series[s]->samples, cfg);
      if (options.progress != nullptr) options.progress->advance();
    }
    auto q_WB = calc_orientations_W(q_ES, q_BS, options.params.heading);
    if (q_WB.empty()) throw InputError(rec.source + ": no sample gives every sensor an orientation");
    check_headings(rec, body, q_BS, options.params.joint_heading, q_WB);
    return estimate_both_with_orientations(rec, body, q_WB, options);
  }
  auto est = std::make_unique<StreamingEstimator>(body, q_BS, options.params, options.orientation.ckf,
                                                  options.orientation.use_mag);
  EstimatePair out = make_pair_for(rec, series, options);
  std::array<const ImuSample*, kSegmentCount> imu{};
  std::vector<double> depth(rec.size(), kNaN);
  std::size_t first = rec.size();
  if (options.progress != nullptr) options.progress->begin("estimating", rec.size());
  for (std::size_t i = 0; i < rec.size(); ++i) {
    if (options.progress != nullptr) options.progress->advance();
    for (std::size_t s = 0; s < kSegmentCount; ++s) imu[s] = &series[s]->samples[i];
    const FrameOutput* f = est->update(rec.time_s[i], imu);
    if (!f) continue;
    depth[i] = depth_below_standing(*f, est->pipeline().gait_detector());
    first = std::min(first, i);
    put_frame(out, i, *f, est->q_WB(), options);
  }
  if (first == rec.size()) throw InputError(rec.source + ": no sample gives every sensor an orientation");
  relabel_offline(out, depth, options);
  if (options.write_orientations) {
    for (Trajectory* t : {&out.paper, &out.int_baseline, &out.zupt}) {
      for (auto& q : t->q_WB) std::fill(q.begin(), q.begin() + static_cast<std::ptrdiff_t>(first), q[first]);
    }
  }
  require_finite(out, rec);
  return out;
}

Trajectory estimate(const Recording& rec, const Body& body, const EstimateOptions& options) {
  EstimatePair both = estimate_both(rec, body, options);
  return std::move(both.of(options.method));
}

void fail_not_finite(const std::string& source, std::size_t sample, double time_s) {
  throw InputError(fmt::format("{}: the root position at sample {} (t = {:.3f} s) is not finite: the estimate "
                               "diverged (check the parameters and the samples near that time)",
                               source, sample + 1, time_s));
}

void require_finite_positions(const Trajectory& traj, const std::string& source) {
  for (std::size_t i = 0; i < traj.size(); ++i) {
    if (!traj.p_W_root[i].allFinite()) fail_not_finite(source, i, traj.time_s[i]);
  }
}

}  // namespace mmocap::pipeline
