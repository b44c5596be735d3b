#pragma once
// The figures of a result, as the paper shows its evidence (docs/REPORTS.md):
//  - top view of the root's path, the estimate against the truth and against INT or other estimates, equal
//    axes, metres (the paper's Fig. 5);
//  - displacement per axis over time, x, y and z one above the other (Figs. 6-7);
//  - the root's vertical specific force f_z (what an accelerometer on the root reads vertically: +g at rest,
//    0 in free flight) with the begin (BoJ) and end (EoJ) of each jump marked (Fig. 2);
//  - a timeline of the gait phase and the support leg, the estimate's and the truth's.
//
// Frames and units (docs/CONVENTIONS.md): positions p_W_root in W (Z up, X forward, Y left), metres; time in
// seconds as the files stamp it; f_z in m/s^2. The top view looks down on W: x to the right, y up.

#include <optional>
#include <string>
#include <vector>

#include "mmocap/core/trajectory.hpp"
#include "mmocap/report/svg.hpp"

namespace mmocap::report {

// Column of a trajectory file that carries the root's vertical specific force in W, m/s^2 (docs/REPORTS.md).
inline constexpr const char* kVerticalForceColumn = "pelvis_fz";

struct PlotTrajectory {
  std::string label;               // legend text ("estimate", "truth", "INT", a file's name)
  const Trajectory* traj = nullptr;  // not owned; must outlive the call
};

struct PlotInput {
  PlotTrajectory estimate;                // the result shown (required)
  std::optional<PlotTrajectory> truth;    // drawn black and solid
  std::vector<PlotTrajectory> compare;    // INT and other estimates
  // The estimate's root vertical specific force, m/s^2, one value per estimate sample (NaN where unknown).
  // Empty: derived from the root's height by differentiating twice (the truth's height where a truth is
  // given, else the estimate's), and labelled as derived.
  std::vector<double> f_z_mps2;
  std::string f_z_label;  // legend text of f_z_mps2 ("" = "<estimate label>: f_z")
};

struct PlotOptions {
  std::string id = "fig";            // element-id prefix, distinct per figure on one HTML page
  std::string title = "mmocap result";
  bool acceleration_panel = true;    // the Fig. 2 panel
  // Derivation of f_z from heights: central differences over samples this far apart (s), at least one
  // sample; the positions' 1 um resolution then stays below 0.1 m/s^2 of noise at 1 kHz.
  double derive_span_s = 0.01;
  bool time_cursor = false;  // every time panel gets a cursor for a page's playback (svg::Chart::time_cursor)
};

// The four panels as one figure, one journal column wide. Throws std::invalid_argument when the estimate is
// missing or empty.
svg::Figure make_result_figure(const PlotInput& input, const PlotOptions& options = {});

// One panel each (make_result_figure stacks them), for callers that lay them out themselves.
svg::Chart make_top_view(const PlotInput& input);
std::vector<svg::Chart> make_displacement_charts(const PlotInput& input);  // x, y, z
std::optional<svg::Chart> make_vertical_force_chart(const PlotInput& input, const PlotOptions& options);
std::optional<svg::Chart> make_timeline_chart(const PlotInput& input);  // none when no phase/support is known

// Root vertical specific force from the heights, m/s^2: d^2 z / dt^2 + 9.81, by central differences over
// `span_s` on the (possibly uneven) time stamps. NaN at the ends and where a neighbour is NaN.
std::vector<double> derive_vertical_force(const std::vector<double>& time_s, const std::vector<double>& z_m,
                                          double span_s);

// A jump as the labels mark it: begin of jump (first `jump` sample, or the first `flight` sample where no push-off
// was labelled before it) and end of jump (the touch-down: first sample after the flight, where the paper's
// positive edge EoJ is). Times in seconds.
struct JumpEvents {
  double begin_s = 0;
  double end_s = 0;
};
std::vector<JumpEvents> find_jumps(const Trajectory& traj);

// Support label per sample: the trajectory's support column, else from contact_l/contact_r; empty if neither.
std::vector<Support> support_labels(const Trajectory& traj);

// Reads the optional kVerticalForceColumn of a trajectory file: one value per row, empty when the file has no
// such column. Throws InputError (file, line, column) for a field that is not a number.
std::vector<double> read_vertical_force_column(const std::string& path);

}  // namespace mmocap::report
