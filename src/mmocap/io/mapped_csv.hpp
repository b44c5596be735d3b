#pragma once
// Any logger's CSV read with a column map (docs/FORMATS-REAL.md, "Column maps"): a JSON naming, for each sensor,
// its accelerometer, gyroscope and (optionally) magnetometer columns, their units and how the file's axes turn
// into the sensor frame, and the time column or the rate. Same style as SENSORS.json:
//
//   {"format": "csv-columns", "header_rows": 1,
//    "time": {"column": "Time (s)", "unit": "s"},          (or "rate_hz": 204.8 and no time: by row index)
//    "sensors": {"foot_r": {"acc": ["Accelerometer X (g)", "Accelerometer Y (g)", "Accelerometer Z (g)"],
//                           "acc_unit": "g", "gyr": ["Gyroscope X (deg/s)", ...], "gyr_unit": "deg/s",
//                           "axes": ["x", "y", "z"]}}}
//
// Units: acc m/s^2 or g (9.80665 m/s^2); gyr rad/s or deg/s; mag any (only its direction is used); time s, ms,
// us. "axes" gives the sensor frame's x, y, z as signed file axes ("-y"): a rotation (a mirror is refused);
// default ["x", "y", "z"]. "repeated_rows": "drop" skips a row identical to the one before (time and values).
// With "header_rows": 2 a column is named "<first row>/<second row>". Both a time
// column and "rate_hz" may be given: then they must agree within 1 %.
//
// Every error names the map file and the key, or the data file and the line, and what was expected: an unknown
// key, a missing column, an unknown unit, an axis mapping that is not a rotation, a rate that disagrees with the
// time column, a time that does not increase.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mmocap/core/recording.hpp"

namespace mmocap {

struct MappedChannel {
  std::array<std::string, 3> columns;         // file columns of the x, y, z axes as the file has them
  double scale = 1.0;                         // to SI
};

struct MappedSensor {
  std::string name;                           // the recording's sensor name (foot_l, pelvis, ...)
  MappedChannel acc, gyr;
  std::optional<MappedChannel> mag;
  Eigen::Matrix3d R_SF = Eigen::Matrix3d::Identity();  // file axes -> sensor frame S
};

struct ColumnMap {
  std::string source;                         // the map file, for messages ("built-in x-io map" for built-ins)
  std::size_t header_rows = 1;
  std::optional<std::string> time_column;
  double time_scale = 1.0;                    // to s
  std::optional<double> rate_hz;
  std::vector<MappedSensor> sensors;          // in the map's order
  std::vector<std::string> metadata;          // kept as the recording's comments
  // "repeated_rows": "drop": a row with the previous row's time and the same values is a packet logged twice
  // and is skipped (x-io's files have a few hundred); a repeated time with other values stays an error.
  bool drop_repeated_rows = false;
};

ColumnMap read_column_map_json(const std::string& path);
ColumnMap parse_column_map_json(const std::string& text, const std::string& source);

// Throws InputError as described above.
Recording read_mapped_csv(const std::string& path, const ColumnMap& map);

}  // namespace mmocap
