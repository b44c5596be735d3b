#include "mmocap/pipeline/estimate_stream.hpp"

#include <algorithm>
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "mmocap/core/error.hpp"
#include "mmocap/core/progress.hpp"
#include "mmocap/core/sensor_configuration.hpp"
#include "mmocap/pipeline/estimate_recording.hpp"
#include "mmocap/pipeline/streaming_estimator.hpp"

namespace mmocap::pipeline {

namespace {

// The first sample whose root is not finite, per method.
struct FirstNonFinite {
  std::optional<std::size_t> sample;
  double time_s = 0.0;
  void see(const Eigen::Vector3d& p, std::size_t i, double t) {
    if (!sample && !p.allFinite()) {
      sample = i;
      time_s = t;
    }
  }
};

// Frames estimated but not yet written: the trajectory's rows and each frame's depth below standing.
class PendingFrames {
 public:
  explicit PendingFrames(const EstimateOptions& options) : options_(options) {}

  Trajectory& rows() { return rows_; }
  std::vector<double>& depth() { return depth_; }
  std::size_t size() const { return rows_.size(); }

  // The latest frame `a` before which every frame's label is final (see the header), or 0. Frames at or below
  // floor_ are never one: a flight follows them, or they were tried when max_s had passed and are squat or low.
  std::size_t find_cut() {
    const double squat_tolerance_m = 0.01;  // gait::label_squats' default, as relabel_phases() calls it
    const double max_s = gait::CountermovementParams{}.max_s;
    const std::size_t m = rows_.size() - 1;
    std::size_t timed = 0;  // the latest frame tried with max_s passed
    for (std::size_t a = m; a > floor_; --a) {
      const Phase p = rows_.phase[a];
      if (p == Phase::flight) {
        floor_ = a;
        return 0;
      }
      if (!(rows_.time_s[m] - rows_.time_s[a] > max_s)) continue;
      if (p != Phase::squat && !(p == Phase::stand && depth_[a] > squat_tolerance_m)) return a;
      timed = std::max(timed, a);
    }
    floor_ = std::max(floor_, timed);
    return 0;
  }

  // Relabels the frames up to a cut (the cut's frame is the context of those before it) or, `last`, all of them,
  // as estimate() relabels the whole recording, and moves the first `count` into `out`.
  void release(std::size_t count, bool last, Trajectory& out) {
    const std::size_t n = last ? rows_.size() : count + 1;
    time_.assign(rows_.time_s.begin(), rows_.time_s.begin() + diff(n));
    depth_part_.assign(depth_.begin(), depth_.begin() + diff(n));
    phase_.assign(rows_.phase.begin(), rows_.phase.begin() + diff(n));
    relabel_phases(time_, depth_part_, options_.params, phase_);
    std::copy(phase_.begin(), phase_.begin() + diff(count), rows_.phase.begin());
    move_front(rows_.time_s, out.time_s, count);
    move_front(rows_.p_W_root, out.p_W_root, count);
    move_front(rows_.phase, out.phase, count);
    move_front(rows_.support, out.support, count);
    move_front(rows_.sensors_missing, out.sensors_missing, count);
    if (options_.write_orientations) {
      for (std::size_t s = 0; s < kSegmentCount; ++s) move_front(rows_.q_WB[s], out.q_WB[s], count);
    }
    depth_.erase(depth_.begin(), depth_.begin() + diff(count));
    floor_ = 0;
  }

 private:
  static std::ptrdiff_t diff(std::size_t n) { return static_cast<std::ptrdiff_t>(n); }
  template <typename T>
  static void move_front(std::vector<T>& from, std::vector<T>& to, std::size_t count) {
    to.assign(from.begin(), from.begin() + diff(count));
    from.erase(from.begin(), from.begin() + diff(count));
  }

  const EstimateOptions& options_;
  Trajectory rows_;
  std::vector<double> depth_;
  std::vector<double> time_, depth_part_;  // scratch for the relabelling
  std::vector<Phase> phase_;
  std::size_t floor_ = 0;
};

}  // namespace

bool can_stream(const Recording& header, const Body* body, const EstimateOptions& options) {
  return find_sensor_set(header).configuration == SensorConfiguration::full_suit && body != nullptr &&
         body->has_all_mountings() && !options.smooth_orientation &&
         options.orientation.filter == FilterKind::ckf &&
         !(options.params.heading == kinematics::HeadingReference::pelvis && options.orientation.use_mag);
}

StreamedEstimate estimate_stream(const Recording& header, const ReadChunk& read, const Body& body,
                                 const EstimateOptions& options, const WriteRows& write, std::size_t cut_every) {
  check_options_fit(header, options);
  if (!can_stream(header, &body, options)) {
    throw InputError(header.source + ": this estimate needs the whole recording (pipeline::can_stream)");
  }
  std::array<std::size_t, kSegmentCount> column{};  // each segment's sensor in the chunk
  const auto series = require_body_sensors(header);
  for (std::size_t s = 0; s < kSegmentCount; ++s) {
    column[s] = static_cast<std::size_t>(series[s] - header.sensors.data());
  }
  const auto q_BS = require_mountings(body, "body");
  auto est = std::make_unique<StreamingEstimator>(body, q_BS, options.params, options.orientation.ckf,
                                                  options.orientation.use_mag);
  PendingFrames pending(options);
  Trajectory& rows = pending.rows();
  Trajectory ready;
  StreamedEstimate result;
  Phase last_phase = Phase::stand;
  const auto emit = [&](std::size_t count, bool last) {
    pending.release(count, last, ready);
    for (std::size_t i = 0; i < ready.size(); ++i) {
      result.flights += ready.phase[i] == Phase::flight && last_phase != Phase::flight ? 1 : 0;
      last_phase = ready.phase[i];
    }
    if (ready.size() > 0) result.p_W_root_end = ready.p_W_root.back();
    write(ready);
  };

  std::array<FirstNonFinite, 3> non_finite;  // paper, int, zupt: estimate() checks them in this order
  std::optional<std::size_t> first;          // the first sample with an estimate
  Recording chunk = header;
  std::array<const ImuSample*, kSegmentCount> imu{};
  if (options.progress != nullptr) options.progress->begin("estimating", 0);
  std::size_t i = 0;  // the sample's number in the recording
  while (read(chunk)) {
    for (std::size_t k = 0; k < chunk.size(); ++k, ++i) {
      if (options.progress != nullptr) options.progress->advance();
      std::uint8_t missing = 0;
      for (std::size_t s = 0; s < kSegmentCount; ++s) {
        imu[s] = &chunk.sensors[column[s]].samples[k];
        if (!imu[s]->has_inertial()) ++missing;
      }
      const double t = chunk.time_s[k];
      const FrameOutput* f = est->update(t, imu);
      if (f != nullptr) {
        non_finite[0].see(f->p_W_root, i, t);
        non_finite[1].see(f->p_W_root_int, i, t);
        non_finite[2].see(f->p_W_root_zupt, i, t);
      }
      if (non_finite[0].sample || non_finite[1].sample || non_finite[2].sample) continue;  // an error at the end
      rows.time_s.push_back(t);
      rows.sensors_missing.push_back(missing);
      if (f == nullptr) {  // the start held until every filter has an orientation
        rows.p_W_root.emplace_back(Eigen::Vector3d::Zero());
        rows.phase.push_back(Phase::stand);
        rows.support.push_back(Support::both);
        pending.depth().push_back(kNaN);
        if (options.write_orientations) for (auto& q : rows.q_WB) q.emplace_back(Eigen::Quaterniond::Identity());
        continue;
      }
      rows.p_W_root.push_back(options.method == Method::paper          ? f->p_W_root
                              : options.method == Method::int_baseline ? f->p_W_root_int
                                                                        : f->p_W_root_zupt);
      rows.phase.push_back(f->phase);
      rows.support.push_back(f->support);
      pending.depth().push_back(depth_below_standing(*f, est->pipeline().gait_detector()));
      if (options.write_orientations) {
        for (std::size_t s = 0; s < kSegmentCount; ++s) {
          // The samples before the first estimate take its orientations, as estimate() fills them.
          if (!first) std::fill(rows.q_WB[s].begin(), rows.q_WB[s].end(), est->q_WB()[s]);
          rows.q_WB[s].push_back(est->q_WB()[s]);
        }
      }
      if (!first) first = i;
      if (pending.size() >= cut_every) {
        if (const std::size_t cut = pending.find_cut(); cut > 0) emit(cut, false);
      }
    }
  }
  result.samples = i;
  if (!first) throw InputError(header.source + ": no sample gives every sensor an orientation");
  for (const FirstNonFinite& n : non_finite) {
    if (n.sample) fail_not_finite(header.source, *n.sample, n.time_s);
  }
  emit(pending.size(), true);
  return result;
}

}  // namespace mmocap::pipeline
