#pragma once
// The parts of a result report that come from the estimate (app/cmd_report.cpp puts them together): every
// setting of the estimate as rows, the calibration used, the evaluation table of the paper's method and INT.

#include <string>
#include <vector>

#include "mmocap/calibration/mounting.hpp"
#include "mmocap/core/body.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/core/trajectory.hpp"
#include "mmocap/evaluation/metrics.hpp"
#include "mmocap/pipeline/estimate.hpp"
#include "mmocap/report/html_report.hpp"
#include "mmocap/report/recording_summary.hpp"

namespace mmocap::report {

// Every field of the options, named by its path ("params.gait.arm_acc_mps2") with its value and meaning.
std::vector<KeyValue> settings_rows(const pipeline::EstimateOptions& options);

// Each sensor's mounting q_BS and position in B as the estimate used them, and where they came from: the body
// file `body_source`, or the calibration from the recording (`calibrated`, when one was run).
std::vector<KeyValue> calibration_rows(const Body& body, const std::string& body_source,
                                       const MountingCalibration* calibrated = nullptr);

// The pelvis sensor's specific force, vertical component in W, m/s^2, per sample: (q_WB q_BS f_S).z with the
// estimate's pelvis orientation q_WB (the trajectory must have orientations, one per recording sample) and the
// mounting q_BS. What the jump detection looks at (paper Fig. 2), without the lever arm to the root. Empty when
// the trajectory has no pelvis orientations, the sizes differ or the recording has no pelvis sensor.
std::vector<double> calc_pelvis_vertical_force(const Recording& rec, const Trajectory& traj, const Body& body);

struct MethodMetrics {
  std::string method;  // "paper", "INT"
  evaluation::Metrics metrics;
};

// The page's and the figure's title: the recording's file (or folder) name, its duration and its rate,
// "S02-Trial-Walk-1.csv: 62.3 s at 100 Hz".
std::string recording_title(const RecordingSummary& summary);

// What the figure's caption says of the alignment: how the truth was moved onto the estimate's axes (by the
// estimate's alignment) and that the other methods are laid over the truth each by its own, as in the table.
std::string alignment_caption(const evaluation::Metrics& estimate, const evaluation::Metrics& paper,
                              const evaluation::Metrics& int_baseline);

// Per-axis RMSE (m), horizontal and 3D RMSE, end error, phase and support agreement: one row per method.
Table evaluation_table(const std::vector<MethodMetrics>& rows);

}  // namespace mmocap::report
