#include "mmocap/core/recording.hpp"

#include <algorithm>
#include <utility>

#include "mmocap/core/error.hpp"

namespace mmocap {

const SensorSeries* Recording::find(std::string_view sensor_name) const {
  for (const auto& s : sensors) {
    if (s.name == sensor_name) return &s;
  }
  return nullptr;
}

SensorSeries* Recording::find(std::string_view sensor_name) {
  return const_cast<SensorSeries*>(std::as_const(*this).find(sensor_name));
}

std::array<const SensorSeries*, kSegmentCount> require_body_sensors(const Recording& rec) {
  std::array<const SensorSeries*, kSegmentCount> out{};
  for (Segment seg : kSegments) {
    out[index(seg)] = rec.find(name(seg));
    if (out[index(seg)] == nullptr) {
      std::string have;
      for (const auto& s : rec.sensors) have += (have.empty() ? "" : ", ") + s.name;
      fail_input(rec.source, 0,
                 "no sensor '" + std::string(name(seg)) +
                     "': this job needs the seven segments pelvis, thigh_l, shank_l, foot_l, thigh_r, shank_r, "
                     "foot_r (the recording has: " +
                     (have.empty() ? std::string("none") : have) + ")");
    }
  }
  return out;
}

double median_time_step(const std::vector<double>& time_s) {
  if (time_s.size() < 2) return kNaN;
  std::vector<double> dt(time_s.size() - 1);
  for (std::size_t i = 1; i < time_s.size(); ++i) dt[i - 1] = time_s[i] - time_s[i - 1];
  auto mid = dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2);
  std::nth_element(dt.begin(), mid, dt.end());
  return *mid;
}

double TimeStepCounter::median() const {
  if (samples_ < 2) return kNaN;
  // median_time_step() takes the element at index n/2 of the sorted steps.
  const std::size_t target = (samples_ - 1) / 2;
  std::size_t seen = 0;
  for (const auto& [step, count] : steps_) {
    seen += count;
    if (seen > target) return step;
  }
  return kNaN;  // not reached: the counts add up to samples_ - 1
}

std::size_t count_dropped(const Recording& rec, const SensorSeries& sensor) {
  std::size_t dropped = 0;
  for (const auto& s : sensor.samples) dropped += s.has_inertial() ? 0 : 1;
  const double step = median_time_step(rec.time_s);
  if (!(step > 0)) return dropped;
  for (std::size_t i = 1; i < rec.time_s.size(); ++i) {
    const double gap = rec.time_s[i] - rec.time_s[i - 1];
    if (gap > 1.5 * step) dropped += static_cast<std::size_t>(std::lround(gap / step)) - 1;
  }
  return dropped;
}

}  // namespace mmocap
