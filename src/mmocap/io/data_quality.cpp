#include "mmocap/io/data_quality.hpp"

#include <fmt/format.h>

#include <cmath>

#include "mmocap/core/error.hpp"

namespace mmocap {

namespace {

constexpr double kGapWarning_s = 0.1;           // a stretch without data longer than this is worth a warning
constexpr double kDroppedWarningFraction = 0.01;

bool within(const Eigen::Vector3d& v, double limit) { return (v.array().abs() <= limit).all(); }

}  // namespace

RecordingQuality screen_recording(Recording& rec, const PlausibleRanges& ranges) {
  RecordingQuality q;
  const double step = median_time_step(rec.time_s);
  for (SensorSeries& s : rec.sensors) {
    SensorQuality sq;
    sq.sensor = s.name;
    bool any_mag = false;
    for (ImuSample& sample : s.samples) {
      // NaN is a lost sample already; anything else beyond the range (inf included) is dropped here.
      const bool lost = sample.acc_S.hasNaN() || sample.gyr_S.hasNaN();
      if (!lost && !(within(sample.acc_S, ranges.acc_mps2) && within(sample.gyr_S, ranges.gyr_radps))) {
        sample = ImuSample{};
        ++sq.out_of_range;
        continue;
      }
      if (!sample.mag_S.hasNaN() && !within(sample.mag_S, ranges.mag)) sample.mag_S.setConstant(kNaN);
      any_mag = any_mag || sample.has_mag();
    }
    sq.mag_missing = s.has_mag_channels && !any_mag;
    sq.dropped = count_dropped(rec, s);
    if (rec.size() >= 2 && step > 0) {
      const double expected = (rec.time_s.back() - rec.time_s.front()) / step + 1.0;
      sq.dropped_fraction = static_cast<double>(sq.dropped) / expected;
    }
    // The longest stretch without a valid sample: between two valid ones, or from the start or to the end (as if
    // a valid sample sat one step outside the recording there). Missing time = distance - one step.
    if (rec.size() > 0) {
      const double h = step > 0 ? step : 0.0;
      double prev = rec.time_s.front() - h;
      bool seen = false;
      const auto consider = [&](double t) {
        const double gap = t - prev - h;
        if (gap > sq.longest_gap_s) {
          sq.longest_gap_s = gap;
          sq.longest_gap_start_s = seen ? prev : rec.time_s.front();
        }
      };
      for (std::size_t i = 0; i < rec.size(); ++i) {
        if (!s.samples[i].has_inertial()) continue;
        consider(rec.time_s[i]);
        prev = rec.time_s[i];
        seen = true;
      }
      consider(rec.time_s.back() + h);
    }
    q.sensors.push_back(std::move(sq));
  }
  return q;
}

std::vector<std::string> quality_warnings(const RecordingQuality& quality) {
  std::vector<std::string> out;
  for (const SensorQuality& s : quality.sensors) {
    if (s.out_of_range > 0) {
      out.push_back(fmt::format("{}: {} samples beyond the plausible range (saturated or corrupt), dropped",
                                s.sensor, s.out_of_range));
    }
    if (s.longest_gap_s > kGapWarning_s) {
      out.push_back(fmt::format("{}: no data for {:.2f} s from t = {:.2f} s", s.sensor, s.longest_gap_s,
                                s.longest_gap_start_s));
    }
    if (s.dropped > 0 && (s.dropped_fraction >= kDroppedWarningFraction || s.longest_gap_s > kGapWarning_s)) {
      out.push_back(fmt::format("{}: {} samples missing in all ({:.1f} %)", s.sensor, s.dropped,
                                100.0 * s.dropped_fraction));
    }
    if (s.mag_missing) out.push_back(fmt::format("{}: the magnetometer gives no value at all", s.sensor));
  }
  return out;
}

void set_plausible_range(PlausibleRanges& ranges, const std::string& text, const std::string& option) {
  const auto eq = text.find('=');
  const std::string name = text.substr(0, eq);
  double* field = name == "acc" ? &ranges.acc_mps2 : name == "gyr" ? &ranges.gyr_radps : name == "mag" ? &ranges.mag : nullptr;
  if (eq == std::string::npos || field == nullptr) {
    throw InputError(option + " " + text + ": expected acc=M/S2, gyr=RAD/S or mag=VALUE");
  }
  std::size_t used = 0;
  double value = kNaN;
  try {
    value = std::stod(text.substr(eq + 1), &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() - eq - 1 || !(value > 0) || !std::isfinite(value)) {
    throw InputError(option + " " + text + ": expected a positive number after '='");
  }
  *field = value;
}

}  // namespace mmocap
