#pragma once
// The still period at the start of a recording: the calibration pose (standing upright, not moving) that
// sensor-to-segment calibration and filter initialisation rely on. A sample is still when, for every sensor,
// the angular rate and the deviation of |specific force| from g, each averaged over a short window, stay below
// their thresholds. Thresholds are physical (rad/s, m/s^2, s), so they mean the same at any sample rate.

#include <cstddef>
#include <optional>

#include "mmocap/core/physics.hpp"
#include "mmocap/core/recording.hpp"

namespace mmocap {

struct StillPeriodParams {
  double max_gyro_rad_s = 0.15;        // windowed mean |omega| above this is motion
  double max_acc_deviation_m_s2 = 0.6; // windowed mean ||f| - gravity| above this is motion
  double window_s = 0.1;               // averaging window that keeps sensor noise from ending the period
  double min_duration_s = 0.5;         // a shorter still start is not a usable calibration pose
  double gravity_m_s2 = kGravity_mps2;
};

struct StillPeriod {
  std::size_t begin = 0;  // first sample (index into Recording::time_s)
  std::size_t end = 0;    // one past the last still sample
  double duration_s = 0.0;
};

// The still period that starts at the first sample, or nullopt when the recording does not start still for at
// least min_duration_s. Dropped samples neither end nor extend it.
std::optional<StillPeriod> find_initial_still_period(const Recording& rec, const StillPeriodParams& params = {});

}  // namespace mmocap
