#include "mmocap/io/foot_datasets.hpp"

#include <algorithm>
#include <fstream>
#include <numbers>

namespace mmocap {

ColumnMap xio_gait_tracking_map() {
  ColumnMap m;
  m.source = "the x-io Gait-Tracking column map (--format xio)";
  m.time_column = "Time (s)";
  m.drop_repeated_rows = true;  // the files log a few hundred packets twice (same time, same values)
  MappedSensor s;
  s.name = "foot_r";
  s.acc = {{"Accelerometer X (g)", "Accelerometer Y (g)", "Accelerometer Z (g)"}, 9.80665};
  s.gyr = {{"Gyroscope X (deg/s)", "Gyroscope Y (deg/s)", "Gyroscope Z (deg/s)"}, std::numbers::pi / 180.0};
  m.sensors.push_back(s);
  m.metadata.push_back("format=x-io Gait-Tracking CSV (one foot; the file does not say which: read as foot_r)");
  return m;
}

ColumnMap gaitmap_map() {
  ColumnMap m;
  m.source = "the gaitmap column map (--format gaitmap)";
  m.header_rows = 2;
  m.rate_hz = 204.8;
  for (const auto& [side, sensor] : {std::pair{"left_sensor", "foot_l"}, std::pair{"right_sensor", "foot_r"}}) {
    MappedSensor s;
    s.name = sensor;
    const std::string p = std::string(side) + "/";
    s.acc = {{p + "acc_x", p + "acc_y", p + "acc_z"}, 1.0};
    s.gyr = {{p + "gyr_x", p + "gyr_y", p + "gyr_z"}, std::numbers::pi / 180.0};
    m.sensors.push_back(s);
  }
  m.metadata.push_back("format=gaitmap CSV (204.8 Hz by row index; gaitmap's foot sensor frame = our foot frame)");
  m.metadata.push_back("rate_hz=204.8");
  return m;
}

std::optional<FootDataset> sniff_foot_dataset(const std::string& path) {
  // Only the start of the first line is read: a file without line ends (or /dev/zero) is not read whole to guess.
  std::ifstream in(path, std::ios::binary);
  std::string line(64, '\0');
  in.read(line.data(), static_cast<std::streamsize>(line.size()));
  line.resize(static_cast<std::size_t>(in.gcount()));
  line.resize(std::min(line.size(), line.find('\n')));
  if (line.starts_with("Time (s),Gyroscope X (deg/s)")) return FootDataset::xio;
  if (line.starts_with("sensor,left_sensor") || line.starts_with("sensor,right_sensor") ||
      line.starts_with(",left_sensor") || line.starts_with(",right_sensor")) {
    return FootDataset::gaitmap;
  }
  return std::nullopt;
}

}  // namespace mmocap
