#pragma once
// Which sensors are in a gap (issue 14 item 3, docs/RELIABILITY.md "Bridging a gap"): the one per-sensor clock
// that the streaming estimator's filter restarts, the gap bridge's realignment (pipeline/gap_bridge.hpp) and the
// pipeline's support and anchoring (pipeline.hpp) all read, so the three never disagree about a gap.
//   in_gap:    no valid inertial sample for longer than hold_s (the last one no longer stands in for the dropped);
//   gap_ended: this frame's valid sample is the first after a stretch longer than the orientation filter's
//              CkfParams::max_step without one (the filter did not integrate through it: its attitude is
//              restarted, the bridge realigns).
// Times in s. The clock starts at the first frame: a sensor without data from then on is in a gap from then on.
// Streaming, no heap allocation.

#include <array>

#include "mmocap/core/segment.hpp"
#include "mmocap/orientation/ckf.hpp"

namespace mmocap::pipeline {

struct GapTrackerParams {
  double hold_s = 0.1;  // a sensor's last sample stands in for dropped ones this long; beyond, it is a gap, s
};

class GapTracker {
 public:
  // filter: the orientation filters' parameters, whose max_step is the longest gap they integrate through.
  explicit GapTracker(const CkfParams& filter = {}, const GapTrackerParams& params = {})
      : params_(params), restart_s_(filter.max_step) {}

  // One frame: measured[s] says whether segment s's sensor gave a valid inertial sample (ImuSample::has_inertial).
  void update(double time_s, const std::array<bool, kSegmentCount>& measured) {
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
      if (!started_) last_t_[s] = time_s;
      gap_ended_[s] = measured[s] && measured_once_[s] && time_s - last_t_[s] > restart_s_;
      if (measured[s]) {
        last_t_[s] = time_s;
        measured_once_[s] = true;
      }
      in_gap_[s] = time_s - last_t_[s] > params_.hold_s;
    }
    measured_ = measured;
    time_s_ = time_s;
    started_ = true;
  }

  double time_s() const { return time_s_; }  // the last frame's
  const std::array<bool, kSegmentCount>& measured() const { return measured_; }
  const std::array<bool, kSegmentCount>& in_gap() const { return in_gap_; }
  const std::array<bool, kSegmentCount>& gap_ended() const { return gap_ended_; }
  const GapTrackerParams& params() const { return params_; }
  double restart_s() const { return restart_s_; }  // CkfParams::max_step, s

 private:
  GapTrackerParams params_;
  double restart_s_;
  bool started_ = false;
  double time_s_ = 0.0;
  std::array<double, kSegmentCount> last_t_{};        // each sensor's last valid sample (or the first frame), s
  std::array<bool, kSegmentCount> measured_once_{};
  std::array<bool, kSegmentCount> measured_{};
  std::array<bool, kSegmentCount> in_gap_{};
  std::array<bool, kSegmentCount> gap_ended_{};
};

}  // namespace mmocap::pipeline
