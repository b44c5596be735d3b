#pragma once
// The column maps (io/mapped_csv.hpp) of the two public foot-IMU sets in ../shared/data/feet (docs/FORMATS-REAL.md):
//  - x-io Gait-Tracking (`--format xio`): "Time (s)", "Gyroscope X (deg/s)" ... "Accelerometer Z (g)", one NGIMU
//    on a foot, ~400 Hz with an irregular time column; rows logged twice (same time, same values: 205 in
//    short_walk, 252 in long_walk) are dropped. The files do not say which foot: the sensor is read as
//    foot_r (a column map with "foot_l" reads it as the left);
//  - gaitmap's example data (`--format gaitmap`): two header rows (left_sensor / right_sensor, then acc_x ...
//    gyr_z), m/s^2 and deg/s, 204.8 Hz by row index. Its sensors are already in gaitmap's foot sensor frame:
//    x to the tip of the shoe, y left, z up, gyroscope right-handed about these axes, for both feet
//    (gaitmap's "Coordinate Systems" guide). That is our foot frame B (docs/CONVENTIONS.md), so the axes
//    map one to one and the mounting is the identity.

#include <cstdint>
#include <optional>
#include <string>

#include "mmocap/io/mapped_csv.hpp"

namespace mmocap {

ColumnMap xio_gait_tracking_map();
ColumnMap gaitmap_map();

enum class FootDataset : std::uint8_t { xio, gaitmap };
// Which of the two a CSV is, by the start of its first line (64 bytes, so a file without line ends is not read
// whole); none for any other file (or one that cannot be read).
std::optional<FootDataset> sniff_foot_dataset(const std::string& path);

}  // namespace mmocap
