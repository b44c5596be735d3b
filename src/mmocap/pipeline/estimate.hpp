#pragma once
// Offline drivers: the streaming pipeline run frame by frame over a whole recording.

#include <string>
#include <vector>

#include "mmocap/core/body.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/core/trajectory.hpp"
#include "mmocap/orientation/estimate.hpp"
#include "mmocap/pipeline/pipeline.hpp"

namespace mmocap {
class Progress;  // core/progress.hpp
}  // namespace mmocap

namespace mmocap::pipeline {

struct EstimateOptions {
  Method method = Method::paper;
  PipelineParams params;
  bool write_orientations = false;  // put each segment's q_WB into the trajectory
  // Orientation filters: the CKF run causally inside the streaming step (the default, as in the paper), or,
  // with smooth_orientation, the orientation module's offline forward-backward smoother run first. The CKF's
  // parameters are those for body-worn sensors (body_worn_ckf_params()).
  OrientationConfig orientation = body_worn_orientation_config();
  bool smooth_orientation = false;
  // Not owned, may be null: the offline drivers begin a stage "estimating" of one unit per sample (and
  // "orienting", one unit per sensor, before it with smooth_orientation) and advance it per sample, at the cost
  // of an increment and a compare. A caller that runs several jobs at once (batch) gives each its own Progress.
  Progress* progress = nullptr;
};

// How far the root is below its standing height (m): the gait detector's standing height minus the root's height
// above the lower contact point.
double depth_below_standing(const FrameOutput& f, const gait::GaitPatternDetector& gait);

// The offline part of the gait labels, over a whole run of frames: a flight too short to be one is taken back
// (gait::label_short_flights), a squat is the whole way down and up (gait::label_squats), each flight's
// countermovement is push-off (gait::label_countermovements). depth_m: depth_below_standing() per frame (NaN
// where there is no estimate).
void relabel_phases(const std::vector<double>& time_s, const std::vector<double>& depth_m,
                    const PipelineParams& params, std::vector<Phase>& phase);

// The mountings q_BS of the body's seven sensors; throws InputError naming the first sensor without one
// (`source` names the body file).
std::array<Eigen::Quaterniond, kSegmentCount> require_mountings(const Body& body, const std::string& source);

// Runs the pipeline on given segment orientations q_WB (one per recording sample, e.g. a truth's, or the
// orientation filters' turned into W). The recording's seven body sensors give the accelerations.
Trajectory estimate_with_orientations(const Recording& rec, const Body& body,
                                      const std::vector<kinematics::Orientations>& q_WB,
                                      const EstimateOptions& options = {});

// Every method from one run: the pattern-aware estimate, INT and the re-anchored one share orientations, phases,
// support and time axis.
struct EstimatePair {
  Trajectory paper;
  Trajectory int_baseline;
  Trajectory zupt;
  Trajectory& of(Method m) { return m == Method::paper ? paper : m == Method::int_baseline ? int_baseline : zupt; }
};
EstimatePair estimate_both_with_orientations(const Recording& rec, const Body& body,
                                             const std::vector<kinematics::Orientations>& q_WB,
                                             const EstimateOptions& options = {});

// The whole method on a recording: orientation filters, then the streaming pipeline frame by frame. Samples
// before every filter has an orientation hold the start (displacement 0, phase stand).
Trajectory estimate(const Recording& rec, const Body& body, const EstimateOptions& options = {});

// Throws InputError naming `source` and the first sample (number and time) whose root position is not finite:
// estimate() and estimate_both() run it on what they return, and evaluate on the trajectory it scores, so that no
// command exits 0 with NaN in its output.
void require_finite_positions(const Trajectory& traj, const std::string& source);
// The same error for sample `sample` (0-based) at time_s.
[[noreturn]] void fail_not_finite(const std::string& source, std::size_t sample, double time_s);
EstimatePair estimate_both(const Recording& rec, const Body& body, const EstimateOptions& options = {});

// Segment orientations q_WB per sample from the sensors' q_ES (NaN before a filter's first estimate: those
// samples take the first complete one), each sensor's heading turned so that its segment faces +X at that
// first complete sample (the calibration pose; kinematics::calc_headings_W_from_E).
std::vector<kinematics::Orientations> calc_orientations_W(
    const std::array<std::vector<Eigen::Quaterniond>, kSegmentCount>& q_ES,
    const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS,
    kinematics::HeadingReference heading = kinematics::HeadingReference::per_sensor);

}  // namespace mmocap::pipeline
