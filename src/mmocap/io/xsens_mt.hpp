#pragma once
// Xsens MT Manager text exports (one file per sensor, "<trial>-000_<DEVICEID>.txt") read into one Recording
// whose sensor names are segment names. docs/FORMATS-REAL.md describes the export and SENSORS.json.
//
// What is read from each file:
//  - '//' comment lines (kept in Recording::metadata as "<file>: <text>"); "// Update Rate: 100.0Hz" gives the
//    rate where the time comes from the packet counter;
//  - PacketCounter (required: it aligns the sensors; 16 bit, wraps at 65536);
//  - SampleTimeFine (optional: 10 kHz ticks, 32 bit, wraps at 2^32);
//  - Acc_X..Z (specific force in S, m/s^2) and Gyr_X..Z (rad/s in S), required; Mag_X..Z (normalised units, in
//    S), optional; Quat_q0..q3 (the sensor's onboard orientation, w x y z), optional. Other columns are ignored.
// Empty fields are missing values (that sample of that sensor is dropped, NaN); a field that is not a number is
// an error.
//
// Time axis. The sensors of one Awinda/MTw session share their packet counter, so rows are aligned by it: the
// recording has one row for every counter value that at least one sensor delivered, and a sensor that missed a
// packet has a NaN sample there; a counter value that no sensor delivered is a gap in time_s. Time counts from 0
// at the first row: from SampleTimeFine where every file has it in every row, else (PacketCounter - first) / rate.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mmocap/core/recording.hpp"
#include "mmocap/core/segment.hpp"

namespace mmocap {

// SENSORS.json: which sensor sits on which segment.
//   {"format": "xsens-mt", "sensors": {"00B40B91": "pelvis", "00B40C45": "thigh_l", ...}, "rate_hz": 100}
// A key is an Xsens device ID (8 hex digits, case-insensitive, as in the export's file name) or a file name
// (with or without ".txt"). "rate_hz" is optional: it overrides the files' "Update Rate" comment.
struct SensorMapEntry {
  std::string key;   // device ID (upper case) or file name, as written
  Segment segment = Segment::pelvis;
};

struct SensorMap {
  std::string source;                  // the JSON file, for messages
  std::string format = "xsens-mt";
  std::vector<SensorMapEntry> sensors; // in the JSON's order
  std::optional<double> rate_hz;       // override of the export's update rate, Hz
};

// Throws InputError naming the file and the JSON key for: an unknown key, a format other than "xsens-mt", a
// segment name that is not one of the seven, one segment given twice, a key given twice, a rate outside 1 Hz to
// 10 kHz, JSON nested deeper than kMaxJsonDepth (io/input_limits.hpp).
SensorMap read_sensor_map_json(const std::string& path);
SensorMap parse_sensor_map_json(const std::string& text, const std::string& source);

// The Xsens device ID in an export's file name: the 8 hex digits after the last '_' before the extension
// ("S02-Trial-Walk-1-000_00B40B91.txt" -> "00B40B91"), in upper case; none if the name has no such part.
std::optional<std::string> xsens_device_id_from_filename(const std::string& path);

// The sensors' own orientation estimates (Xsens' onboard filter), kept for comparisons only: mmocap's pipeline
// runs its own filter. q_ES takes a vector from S to the Xsens global frame E (for the neura exports X north,
// Y west, Z up); a row without a quaternion has all four coefficients NaN.
struct OnboardOrientation {
  Segment segment = Segment::pelvis;
  std::vector<Eigen::Quaterniond> q_ES;  // one per Recording::time_s entry
};

struct XsensMtRecording {
  Recording recording;                     // sensor names = segment names, in kSegments order
  std::vector<OnboardOrientation> onboard; // sensors whose export has Quat_q0..q3, in kSegments order
  std::vector<std::int64_t> packet;        // per row: packet counter, unwrapped, the first row is 0
  double rate_hz = 0;                      // from the files or SENSORS.json (0 when time came from SampleTimeFine
                                           // and no rate was given)
  bool time_from_sample_time_fine = false; // which clock gave time_s
  std::vector<std::string> files;          // per sensor in `recording.sensors` order: the file it came from
};

// Reads the given export files (each must be mapped by device ID or file name), or, when `paths` is a single
// directory, every *.txt in it whose name carries a device ID or is mapped by name (other files are ignored).
// Throws InputError naming file, line and column: an unknown device ID, a mapped sensor without a file, a
// missing required column, a value that is not a number, a truncated line, a packet counter that repeats or
// runs backwards, rates that disagree, no rate where one is needed.
XsensMtRecording read_xsens_mt(const std::vector<std::string>& paths, const SensorMap& map);

// An onboard orientation sample is there where all four coefficients are finite.
inline bool has_value(const Eigen::Quaterniond& q) { return q.coeffs().allFinite(); }

}  // namespace mmocap
