#include "mmocap/core/trajectory.hpp"

namespace mmocap {

namespace {
constexpr std::array<std::string_view, kPhaseCount> kPhaseNames = {"stand", "walk",   "squat", "jump",
                                                                 "flight", "landing", "run"};
constexpr std::array<std::string_view, 4> kSupportNames = {"none", "left", "right", "double"};
}  // namespace

std::string_view name(Phase p) { return kPhaseNames[static_cast<std::size_t>(p)]; }
std::string_view name(Support s) { return kSupportNames[static_cast<std::size_t>(s)]; }

std::optional<Phase> find_phase(std::string_view text) {
  for (std::size_t i = 0; i < kPhaseNames.size(); ++i) {
    if (kPhaseNames[i] == text) return static_cast<Phase>(i);
  }
  return std::nullopt;
}

std::optional<Support> find_support(std::string_view text) {
  for (std::size_t i = 0; i < kSupportNames.size(); ++i) {
    if (kSupportNames[i] == text) return static_cast<Support>(i);
  }
  return std::nullopt;
}

bool Trajectory::has_orientations() const {
  for (const auto& q : q_WB) {
    if (q.size() != time_s.size() || q.empty()) return false;
  }
  return true;
}

}  // namespace mmocap
