#include "mmocap/core/sensor_configuration.hpp"

namespace mmocap {

SensorSet find_sensor_set(const Recording& rec) {
  SensorSet set;
  std::size_t count = 0;
  for (Segment seg : kSegments) {
    set.present[index(seg)] = rec.find(name(seg)) != nullptr;
    count += set.present[index(seg)] ? 1 : 0;
  }
  const bool l = set.has(Segment::foot_l), r = set.has(Segment::foot_r), pelvis = set.has(Segment::pelvis);
  const std::size_t feet = (l ? 1 : 0) + (r ? 1 : 0);
  if (count == kSegmentCount) {
    set.configuration = SensorConfiguration::full_suit;
  } else if (pelvis && feet == 2 && count == 3) {
    set.configuration = SensorConfiguration::pelvis_feet;
  } else if (!pelvis && feet == 2 && count == 2) {
    set.configuration = SensorConfiguration::feet;
  } else if (feet == 1 && count == 1) {
    set.configuration = SensorConfiguration::one_foot;
  }
  return set;
}

std::string describe(const SensorSet& set) {
  switch (set.configuration) {
    case SensorConfiguration::full_suit: return "full suit (all seven sensors)";
    case SensorConfiguration::pelvis_feet: return "pelvis + feet";
    case SensorConfiguration::feet: return "both feet (foot_l, foot_r)";
    case SensorConfiguration::one_foot:
      return set.has(Segment::foot_l) ? "one foot (foot_l)" : "one foot (foot_r)";
    case SensorConfiguration::unsupported: break;
  }
  return "unsupported";
}

std::string what_can_be_estimated(const SensorSet& set) {
  switch (set.configuration) {
    case SensorConfiguration::full_suit:
      return "the root's displacement (estimate --body), phase and support, each foot's path, stride parameters (gait)";
    case SensorConfiguration::pelvis_feet:
      return "each foot's path and orientation, the root from the feet and the pelvis, support, phase, stride "
             "parameters of both feet (gait)";
    case SensorConfiguration::feet:
      return "each foot's path and orientation, support, phase, stride parameters of both feet (gait); stride "
             "width needs --body (the feet's start apart)";
    case SensorConfiguration::one_foot:
      return "the foot's path and orientation, its contact, its stride parameters (gait; no stride width)";
    case SensorConfiguration::unsupported: break;
  }
  std::string present, missing;
  for (Segment seg : kSegments) {
    std::string& to = set.has(seg) ? present : missing;
    to += (to.empty() ? "" : ", ") + std::string(name(seg));
  }
  return "nothing: expected all seven sensors, the pelvis and both feet, both feet, or one foot (named as the "
         "segments); found " +
         (present.empty() ? std::string("none of them") : present) + (missing.empty() ? "" : "; missing " + missing);
}

}  // namespace mmocap
