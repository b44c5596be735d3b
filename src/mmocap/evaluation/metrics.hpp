#pragma once
// How far an estimated root trajectory is from the truth (the paper's Tables I-III report per-axis RMSE).
//
// The estimate is compared at its own time stamps with the truth interpolated linearly in time; estimate
// samples outside the truth's time span are left out. Before comparing, the estimate is aligned:
//  - start:      shifted so that its first compared position is the truth's there (both W frames start at
//                the root, so this only matters for truths that do not start at 0);
//  - start+yaw:  then also turned about Z through that start point by the one constant yaw that minimises the
//                horizontal squared error (closed form). The yaw found is reported with the numbers.
// Labels (phase, support) are compared with the truth's nearest sample.

#include <Eigen/Core>
#include <optional>
#include <string_view>

#include "mmocap/core/trajectory.hpp"

namespace mmocap::evaluation {

enum class Alignment { none, start, start_yaw };

std::string_view name(Alignment a);                       // "none", "start", "start+yaw"
std::optional<Alignment> find_alignment(std::string_view text);

struct AlignmentUsed {
  Alignment kind = Alignment::start;
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();  // added to the estimate (after the turn)
  double yaw_rad = 0.0;                                // turn about Z through the start point
};

struct Metrics {
  AlignmentUsed alignment;
  std::size_t samples = 0;                                 // estimate samples compared
  Eigen::Vector3d rmse_m = Eigen::Vector3d::Zero();        // per axis x, y, z
  double rmse_horizontal_m = 0.0;                          // sqrt(mean(dx^2 + dy^2))
  double rmse_3d_m = 0.0;
  double end_error_m = 0.0;                                // |p_est - p_true| at the last compared sample
  double end_error_horizontal_m = 0.0;
  double distance_m = 0.0;                                 // path length of the truth, horizontal
  double end_error_percent = 0.0;                          // end error (3D) as % of distance_m (0 if no distance)
  // Fraction of samples whose phase equals the truth's; empty where either side has no phase.
  std::optional<double> phase_agreement;
  // Over the truth's walking samples (phase walk, or all samples where the truth has no phase): the estimated
  // support leg is a foot the truth has on the ground. Truth single support needs that foot; truth double
  // support accepts left, right or double. Empty where either side has no support/contact.
  std::optional<double> support_agreement;
  std::optional<double> support_agreement_strict;          // label equal to the truth's label
  std::size_t support_samples = 0;
};

// Throws InputError where the two do not overlap in time or a trajectory is empty.
Metrics evaluate(const Trajectory& estimate, const Trajectory& truth, Alignment alignment = Alignment::start);

// The trajectory as evaluate laid it over the truth: every root position turned and shifted by `a`
// (p -> R_z(yaw) p + offset), for drawing several estimates on the truth's axes.
// Segment orientations q_WB, where the trajectory has them, are turned by the same yaw.
Trajectory aligned(const Trajectory& t, const AlignmentUsed& a);
// The inverse: a truth moved into the estimate's frame W (p -> R_z(yaw)^T (p - offset)), for drawing the truth
// on the estimate's axes (x forward at the start) with the alignment an evaluation found.
Trajectory unaligned(const Trajectory& truth, const AlignmentUsed& a);

// The truth's support label at sample i: from its support column, else from contact_l/contact_r.
std::optional<Support> truth_support(const Trajectory& truth, std::size_t i);

}  // namespace mmocap::evaluation
