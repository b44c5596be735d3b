#pragma once
// A recording: per-sensor time series of accelerometer, gyroscope and (optionally) magnetometer samples on one
// common time axis. Frames and units follow docs/CONVENTIONS.md: everything is in the sensor frame S, specific
// force in m/s^2, angular rate in rad/s, magnetic field in any unit (only its direction is used).
//
// Dropped samples are allowed in two forms, and every stage must handle both:
//  - a gap in time_s (a row that never arrived for any sensor);
//  - a sample whose fields are NaN (one sensor's packet lost, or an empty / "nan" field in a file).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "mmocap/core/segment.hpp"

namespace mmocap {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct ImuSample {
  Eigen::Vector3d acc_S{kNaN, kNaN, kNaN};  // specific force f_S = R_SW (a_W - g_W), m/s^2
  Eigen::Vector3d gyr_S{kNaN, kNaN, kNaN};  // angular rate of S relative to the earth, in S, rad/s
  Eigen::Vector3d mag_S{kNaN, kNaN, kNaN};  // magnetic field in S, any unit; NaN where there is none

  // A sample that can drive an orientation filter: accelerometer and gyroscope all finite.
  bool has_inertial() const { return acc_S.allFinite() && gyr_S.allFinite(); }
  bool has_mag() const { return mag_S.allFinite(); }
};

struct SensorSeries {
  std::string name;                // column prefix in the recording, e.g. "thigh_l" or any user name
  bool has_mag_channels = false;   // the file had <name>_mag_{x,y,z} columns
  std::vector<ImuSample> samples;  // one per entry of Recording::time_s
};

// A column the readers did not recognise, kept as it was read (a user's extra channels).
struct ExtraColumn {
  std::string name;
  std::vector<double> values;
};

struct Recording {
  std::string source;                  // where it was read from, for messages ("walk.csv")
  std::vector<std::string> metadata;   // comment lines, without the leading '#'
  std::vector<double> time_s;          // strictly increasing, seconds
  std::vector<SensorSeries> sensors;   // in the order they first appear in the file
  std::vector<ExtraColumn> extra;
  // Degraded data found on reading (io/data_quality.hpp: out-of-range samples, gaps, a silent magnetometer), one
  // line each naming the sensor, how much and where; commands print them and the results carry them.
  std::vector<std::string> warnings;

  std::size_t size() const { return time_s.size(); }
  const SensorSeries* find(std::string_view sensor_name) const;
  SensorSeries* find(std::string_view sensor_name);
};

// The seven segments' series, in kSegments order. Throws InputError naming the recording and the first
// missing sensor: only jobs that need all seven call it (docs/FORMATS.md).
std::array<const SensorSeries*, kSegmentCount> require_body_sensors(const Recording& rec);

// The typical sample interval: the median of the time steps (s). NaN for fewer than two samples.
double median_time_step(const std::vector<double>& time_s);

// median_time_step() of a time axis that arrives in pieces (a recording read in chunks): the steps are counted
// by value, so the memory is the number of distinct steps (a handful for a steady clock), and value() is the
// same number median_time_step() gives for the whole axis.
class TimeStepCounter {
 public:
  void add(double time_s) {
    if (samples_ > 0) ++steps_[time_s - last_s_];
    last_s_ = time_s;
    ++samples_;
  }
  double median() const;  // NaN for fewer than two samples
  std::size_t samples() const { return samples_; }
  const std::map<double, std::size_t>& steps() const { return steps_; }  // step (s) -> how many

 private:
  std::map<double, std::size_t> steps_;
  double last_s_ = 0.0;
  std::size_t samples_ = 0;
};

// Samples missing from a sensor: rows absent from the time axis (gaps longer than 1.5 median steps, each
// counted as the number of samples that would fit) plus rows whose accelerometer or gyroscope is NaN.
std::size_t count_dropped(const Recording& rec, const SensorSeries& sensor);

}  // namespace mmocap
