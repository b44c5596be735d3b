#pragma once
// A trajectory: the root's path in the world frame W, with the gait labels and segment orientations that go
// with it, and, where the feet were estimated on their own, each foot sensor's path. The same type holds an estimate (*.traj.csv) and a truth (*.truth.csv): their columns share names so
// that one can be laid over the other (docs/FORMATS.md). Optional columns are empty vectors when absent.
//
// W (docs/CONVENTIONS.md): Z up, X the subject's forward direction at the start, Y left, origin at the root's
// first position. The root is the midpoint of the two hip joint centres.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "mmocap/core/segment.hpp"

namespace mmocap {

// What the body does at a sample (paper II.B.1, with the jump split into its parts).
enum class Phase : std::uint8_t {
  stand,    // both feet on the ground, not walking
  walk,     // walking (forward, backward, sideways, turning)
  squat,    // going down and up with both feet on the ground
  jump,     // push-off: from the begin of jump (BoJ) to take-off
  flight,   // no foot on the ground
  landing,  // from touch-down until the body is back to standing or walking
  run,      // running: single supports alternating with short flights (not a jump: no push-off from both feet)
};
inline constexpr std::size_t kPhaseCount = 7;

// Which leg carries the body (paper II.B.2). "double" in files.
enum class Support : std::uint8_t { none, left, right, both };

// The support from each foot's contact.
constexpr Support support_of(bool left_contact, bool right_contact) {
  if (left_contact && right_contact) return Support::both;
  return left_contact ? Support::left : (right_contact ? Support::right : Support::none);
}

std::string_view name(Phase p);
std::string_view name(Support s);
std::optional<Phase> find_phase(std::string_view text);
std::optional<Support> find_support(std::string_view text);

struct Trajectory {
  std::vector<double> time_s;
  std::vector<Eigen::Vector3d> p_W_root;  // metres; empty when only the feet were estimated (no pelvis)
  std::vector<Phase> phase;               // empty when absent
  std::vector<Support> support;           // empty when absent
  std::array<std::vector<std::uint8_t>, 2> contact;  // contact_l, contact_r (0/1), indexed by Side; empty when absent
  std::array<std::vector<Eigen::Quaterniond>, kSegmentCount> q_WB;  // per segment; empty when absent
  // An estimate's degraded input: how many of the seven sensors had no valid sample at each sample (0 to 7,
  // docs/RELIABILITY.md); empty when absent.
  std::vector<std::uint8_t> sensors_missing;
  // Each foot sensor's origin in W (foot_l_p{x,y,z}, foot_r_p{x,y,z}), metres, indexed by Side; empty when absent.
  std::array<std::vector<Eigen::Vector3d>, 2> p_W_foot;

  std::size_t size() const { return time_s.size(); }
  bool has_orientations() const;  // every segment has q_WB
  bool has_root() const { return !p_W_root.empty(); }
  bool has_foot(Side s) const { return !p_W_foot[index(s)].empty(); }
};

}  // namespace mmocap
