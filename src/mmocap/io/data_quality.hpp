#pragma once
// Degraded data found, counted and said, never hidden (docs/RELIABILITY.md): every reader of a recording ends with
// screen_recording(), which drops samples beyond a sensor's plausible range (so that no filter integrates a value
// no body-worn sensor can measure) and reports, per sensor, what is missing: samples out of range, dropped
// samples, the longest gap and where it is, and a magnetometer that gives nothing.
//
// Units as in the recording (docs/CONVENTIONS.md): specific force m/s^2, angular rate rad/s, the magnetic field in
// the file's own unit (only its direction is used), times in s on the recording's axis.

#include <cstddef>
#include <string>
#include <vector>

#include "mmocap/core/recording.hpp"

namespace mmocap {

// The largest absolute value of any one axis that a sample may have and still be a measurement. A sample with a
// larger (or non-finite) value on any axis of acc or gyr is dropped as a whole (it is saturated or corrupt); an
// out-of-range magnetometer drops only the magnetometer.
struct PlausibleRanges {
  double acc_mps2 = 160.0;  // 16 g: the full scale of Xsens MTw and most body-worn MEMS accelerometers
  double gyr_radps = 35.0;  // about 2000 deg/s, the same sensors' gyroscope full scale
  double mag = 1.0e6;       // any unit: the Earth's field is 0.25-0.65 G, 25-65 uT, 25,000-65,000 nT
};

struct SensorQuality {
  std::string sensor;
  std::size_t out_of_range = 0;     // samples dropped by screen_recording (beyond PlausibleRanges, or inf)
  std::size_t dropped = 0;          // samples missing in all (count_dropped: NaN samples, out-of-range ones
                                    // included, and rows absent from the time axis)
  double dropped_fraction = 0.0;    // dropped / the samples that the time span holds at the median rate
  double longest_gap_s = 0.0;       // the longest stretch without a valid sample of this sensor, s
  double longest_gap_start_s = kNaN;  // where it starts (time of its last valid sample before), s
  bool mag_missing = false;         // the file has magnetometer columns and none holds a value
};

struct RecordingQuality {
  std::vector<SensorQuality> sensors;  // in the recording's order
};

// Drops out-of-range samples in place (they become NaN, as a lost packet is) and measures what every sensor is
// missing.
RecordingQuality screen_recording(Recording& rec, const PlausibleRanges& ranges = {});

// screen_recording() over a recording that arrives in chunks of rows (same sensors in each, in order): screen()
// drops each chunk's out-of-range samples in place, quality() measures the whole. The memory is per sensor, not
// per sample (and the distinct time steps, core/recording.hpp TimeStepCounter). screen_recording() is this on one
// chunk.
class RecordingScreen {
 public:
  RecordingScreen(const Recording& header, const PlausibleRanges& ranges = {});
  void screen(Recording& chunk);
  RecordingQuality quality() const;

 private:
  struct Sensor {
    std::string name;
    bool has_mag_channels = false;
    bool any_mag = false;
    std::size_t out_of_range = 0;
    std::size_t lost = 0;           // samples without acc or gyr (after screening)
    double first_valid_s = kNaN;    // the first and last valid sample's times
    double last_valid_s = kNaN;
    double widest_s = -1.0;         // the widest distance between two consecutive valid samples (first of equals)
    double widest_start_s = kNaN;   // ... and where it starts
  };
  PlausibleRanges ranges_;
  std::vector<Sensor> sensors_;
  TimeStepCounter steps_;
  double first_s_ = kNaN;
  double last_s_ = kNaN;
};

// One line per finding, naming the sensor, how much and where: "foot_r: no data for 2.00 s from t = 10.00 s
// (200 samples)". Empty when nothing is degraded (a missing sample here and there, under 1 %, is not worth a
// warning; a gap over 0.1 s is).
std::vector<std::string> quality_warnings(const RecordingQuality& quality);

// The ranges with one override applied: "acc=200" (m/s^2), "gyr=50" (rad/s) or "mag=1e5". Throws InputError naming
// `option` for anything else or a value that is not positive.
void set_plausible_range(PlausibleRanges& ranges, const std::string& text, const std::string& option);

}  // namespace mmocap
