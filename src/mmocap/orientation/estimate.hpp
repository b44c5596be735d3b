#pragma once
// Orientation of one sensor over a whole series: the causal filter run sample by sample, or the offline mode
// that combines a forward and a backward pass for recordings processed after the fact.

#include <Eigen/Geometry>
#include <string>
#include <string_view>
#include <vector>

#include "mmocap/core/recording.hpp"
#include "mmocap/orientation/ckf.hpp"
#include "mmocap/orientation/earth_frame.hpp"
#include "mmocap/orientation/madgwick.hpp"

namespace mmocap {

enum class FilterKind { ckf, madgwick };

struct OrientationConfig {
  FilterKind filter = FilterKind::ckf;
  CkfParams ckf;
  MadgwickParams madgwick;
  EarthFrame earth = EarthFrame::nwu;
  bool use_mag = true;    // false: 6-axis, heading from the gyroscope alone (arbitrary start)
  bool offline = false;   // forward and backward passes, combined by their covariances
};

// The CKF with body_worn_ckf_params(): the configuration for sensors on the legs and pelvis in gait.
OrientationConfig body_worn_orientation_config();

// q_ES for every sample of `samples` (time stamps in `time_s`, s, increasing). Samples before the filter's first
// usable one are NaN quaternions; a dropped sample holds the last estimate.
//
// Offline mode: the filter runs forward, then backward in time (negated rate, started from the forward pass's
// final state, bias and magnetic reference) and the two estimates are combined per sample in the tangent space,
//   q = Exp(W Log(q_b q_f*)) q_f,  W = P_f (P_f + P_b)^-1,
// with the attitude covariances P_f and P_b of the two passes (equal weights for Madgwick, which has none).
std::vector<Eigen::Quaterniond> estimate_orientation(const std::vector<double>& time_s,
                                                     const std::vector<ImuSample>& samples,
                                                     const OrientationConfig& config);

// Sets one parameter of the chosen filter by its field name in CkfParams / MadgwickParams (SI units, as
// documented there). Throws InputError naming `where`, the name and the valid names, or the parameter and its
// allowed range where `value` is NaN, infinite or outside it.
void set_parameter(OrientationConfig& config, std::string_view name, double value, const std::string& where);

// Throws InputError naming `where`, the first parameter out of its range ("ckf.acc_noise") and the range. The
// filters' constructors run these, so parameters filled in code are checked as `--param` is.
void validate(const CkfParams& params, const std::string& where);
void validate(const MadgwickParams& params, const std::string& where);

// "ckf" / "madgwick".
FilterKind parse_filter_kind(std::string_view text, const std::string& where);

}  // namespace mmocap
