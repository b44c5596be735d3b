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

RecordingScreen::RecordingScreen(const Recording& header, const PlausibleRanges& ranges) : ranges_(ranges) {
  for (const SensorSeries& s : header.sensors) sensors_.push_back({.name = s.name, .has_mag_channels = s.has_mag_channels});
}

void RecordingScreen::screen(Recording& chunk) {
  for (std::size_t k = 0; k < sensors_.size() && k < chunk.sensors.size(); ++k) {
    Sensor& sq = sensors_[k];
    std::vector<ImuSample>& samples = chunk.sensors[k].samples;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      ImuSample& sample = samples[i];
      // NaN is a lost sample already; anything else beyond the range (inf included) is dropped here.
      const bool lost = sample.acc_S.hasNaN() || sample.gyr_S.hasNaN();
      if (!lost && !(within(sample.acc_S, ranges_.acc_mps2) && within(sample.gyr_S, ranges_.gyr_radps))) {
        sample = ImuSample{};
        ++sq.out_of_range;
      } else if (!sample.mag_S.hasNaN() && !within(sample.mag_S, ranges_.mag)) {
        sample.mag_S.setConstant(kNaN);
      }
      sq.any_mag = sq.any_mag || sample.has_mag();
      if (!sample.has_inertial()) {
        ++sq.lost;
        continue;
      }
      const double t = chunk.time_s[i];
      if (std::isnan(sq.first_valid_s)) {
        sq.first_valid_s = t;
      } else if (t - sq.last_valid_s > sq.widest_s) {
        sq.widest_s = t - sq.last_valid_s;
        sq.widest_start_s = sq.last_valid_s;
      }
      sq.last_valid_s = t;
    }
  }
  for (const double t : chunk.time_s) steps_.add(t);
  if (!chunk.time_s.empty()) {
    if (std::isnan(first_s_)) first_s_ = chunk.time_s.front();
    last_s_ = chunk.time_s.back();
  }
}

RecordingQuality RecordingScreen::quality() const {
  RecordingQuality q;
  const double step = steps_.median();
  const std::size_t n = steps_.samples();
  // Rows absent from the time axis (count_dropped's rule): gaps longer than 1.5 steps, each counted as the samples
  // that would fit.
  std::size_t absent = 0;
  if (step > 0) {
    for (const auto& [gap, count] : steps_.steps()) {
      if (gap > 1.5 * step) absent += count * (static_cast<std::size_t>(std::lround(gap / step)) - 1);
    }
  }
  for (const Sensor& s : sensors_) {
    SensorQuality sq;
    sq.sensor = s.name;
    sq.out_of_range = s.out_of_range;
    sq.mag_missing = s.has_mag_channels && !s.any_mag;
    sq.dropped = s.lost + absent;
    if (n >= 2 && step > 0) {
      const double expected = (last_s_ - first_s_) / step + 1.0;
      sq.dropped_fraction = static_cast<double>(sq.dropped) / expected;
    }
    // The longest stretch without a valid sample: between two valid ones, or from the start or to the end (as if
    // a valid sample sat one step outside the recording there). Missing time = distance - one step.
    if (n > 0) {
      const double h = step > 0 ? step : 0.0;
      double prev = first_s_ - h;
      bool seen = false;
      const auto consider = [&](double gap, double start) {
        if (gap > sq.longest_gap_s) {
          sq.longest_gap_s = gap;
          sq.longest_gap_start_s = start;
        }
      };
      if (!std::isnan(s.first_valid_s)) {
        consider(s.first_valid_s - prev - h, first_s_);
        if (s.widest_s >= 0) consider(s.widest_s - h, s.widest_start_s);
        prev = s.last_valid_s;
        seen = true;
      }
      consider(last_s_ + h - prev - h, seen ? prev : first_s_);
    }
    q.sensors.push_back(std::move(sq));
  }
  return q;
}

RecordingQuality screen_recording(Recording& rec, const PlausibleRanges& ranges) {
  RecordingScreen screen(rec, ranges);
  screen.screen(rec);
  return screen.quality();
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
