#pragma once
// Which of the seven sensors a recording holds, and what can be estimated from them (docs/METHOD.md, "Feet
// alone"). A sensor counts when the recording has a series named after its segment (docs/FORMATS.md); sensors
// with other names are ignored here.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "mmocap/core/recording.hpp"
#include "mmocap/core/segment.hpp"

namespace mmocap {

enum class SensorConfiguration : std::uint8_t {
  full_suit,    // all seven: the root by the paper's method (re-anchored on the feet), the feet, the gait
  pelvis_feet,  // pelvis and both feet: each foot's path, the root from the feet and the pelvis, the gait
  feet,         // both feet: each foot's path and orientation, support, phase, both feet's stride parameters
  one_foot,     // one foot: its path and orientation, its contact, its stride parameters (no stride width)
  unsupported,  // anything else (no foot sensor, or some of the thighs and shanks without the rest)
};

struct SensorSet {
  std::array<bool, kSegmentCount> present{};  // by segment, kSegments order
  SensorConfiguration configuration = SensorConfiguration::unsupported;
  bool has(Segment s) const { return present[index(s)]; }
};

SensorSet find_sensor_set(const Recording& rec);

// "full suit", "pelvis + feet", "both feet", "one foot (foot_l)", "unsupported".
std::string describe(const SensorSet& set);
// What can be estimated from it, one line; for `unsupported` what is missing.
std::string what_can_be_estimated(const SensorSet& set);

}  // namespace mmocap
