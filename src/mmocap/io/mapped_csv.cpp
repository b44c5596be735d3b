#include "mmocap/io/mapped_csv.hpp"

#include <fmt/format.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mmocap/core/error.hpp"
#include "mmocap/io/csv_reader.hpp"
#include <nlohmann/json.hpp>

#include "mmocap/io/input_limits.hpp"

namespace mmocap {

namespace {

using nlohmann::json;

constexpr double kStandardGravity = 9.80665;
constexpr double kRateTolerance = 0.01;

[[noreturn]] void fail_key(const std::string& source, const std::string& key, const std::string& what) {
  fail_input(source, 0, "key '" + key + "': " + what);
}

std::string text_of(const json& v, const std::string& source, const std::string& key, const std::string& what) {
  if (!v.is_string()) fail_key(source, key, "expected " + what + ", found " + brief_json(v));
  return v.get<std::string>();
}

double unit_scale(const json& v, const std::string& source, const std::string& key,
                  const std::vector<std::pair<std::string, double>>& units) {
  std::string allowed;
  for (const auto& [n, s] : units) allowed += (allowed.empty() ? "" : ", ") + n;
  const std::string u = text_of(v, source, key, "one of " + allowed);
  for (const auto& [n, s] : units) {
    if (u == n) return s;
  }
  fail_key(source, key, "expected one of " + allowed + ", found \"" + u + "\"");
}

MappedChannel parse_channel(const json& obj, const std::string& kind, const std::string& source,
                            const std::string& prefix, const std::vector<std::pair<std::string, double>>& units) {
  MappedChannel c;
  const std::string key = prefix + "." + kind;
  const json& cols = obj.at(kind);
  if (!cols.is_array() || cols.size() != 3) fail_key(source, key, "expected three column names (x, y, z), found " + brief_json(cols));
  for (std::size_t k = 0; k < 3; ++k) {
    c.columns[k] = text_of(cols[k], source, fmt::format("{}[{}]", key, k), "a column name");
  }
  if (!obj.contains(kind + "_unit")) fail_key(source, prefix + "." + kind + "_unit", "missing");
  c.scale = unit_scale(obj.at(kind + "_unit"), source, prefix + "." + kind + "_unit", units);
  return c;
}

Eigen::Matrix3d parse_axes(const json& v, const std::string& source, const std::string& key) {
  if (!v.is_array() || v.size() != 3) fail_key(source, key, "expected three signed axes such as [\"x\", \"-z\", \"y\"], found " + brief_json(v));
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < 3; ++k) {
    std::string a = text_of(v[k], source, key, "an axis x, y, z, -x, -y or -z");
    double sign = 1.0;
    if (!a.empty() && (a[0] == '-' || a[0] == '+')) {
      sign = a[0] == '-' ? -1.0 : 1.0;
      a = a.substr(1);
    }
    if (a != "x" && a != "y" && a != "z") {
      fail_key(source, fmt::format("{}[{}]", key, k), "expected x, y, z, -x, -y or -z, found " + brief_json(v[k]));
    }
    R(static_cast<Eigen::Index>(k), a[0] - 'x') = sign;
  }
  if (std::abs(std::abs(R.determinant()) - 1.0) > 1e-9) fail_key(source, key, "each file axis must be used once, found " + brief_json(v));
  if (R.determinant() < 0) fail_key(source, key, "a mirror, not a rotation (swap a sign): " + brief_json(v));
  return R;
}

std::size_t column_of(const CsvReader& csv, const ColumnMap& map, const std::string& column, const std::string& key) {
  const std::size_t i = csv.find_column(column);
  if (i != CsvReader::npos) return i;
  std::string header;
  for (const auto& h : csv.header()) {
    if (header.size() > 200) {
      header += ", ...";
      break;
    }
    header += (header.empty() ? "" : ", ") + h;
  }
  fail_input(map.source, 0,
             "key '" + key + "': column '" + column + "' is not in " + csv.path() + "'s header (" + header + ")");
}

}  // namespace

ColumnMap parse_column_map_json(const std::string& text, const std::string& source) {
  const json root = parse_json_limited(text, source);
  if (!root.is_object()) fail_input(source, 0, "expected a JSON object with \"format\", \"sensors\" and \"time\" or \"rate_hz\"");
  ColumnMap map;
  map.source = source;
  bool have_format = false;
  for (const auto& [key, value] : root.items()) {
    if (key == "format") {
      if (text_of(value, source, key, "\"csv-columns\"") != "csv-columns") {
        fail_key(source, key, "expected \"csv-columns\", found " + brief_json(value));
      }
      have_format = true;
    } else if (key == "header_rows") {
      if (!value.is_number_integer() || (value.get<int>() != 1 && value.get<int>() != 2)) {
        fail_key(source, key, "expected 1 or 2, found " + brief_json(value));
      }
      map.header_rows = value.get<std::size_t>();
    } else if (key == "repeated_rows") {
      const std::string v = text_of(value, source, key, "\"drop\" or \"error\"");
      if (v != "drop" && v != "error") fail_key(source, key, "expected \"drop\" or \"error\", found " + brief_json(value));
      map.drop_repeated_rows = v == "drop";
    } else if (key == "rate_hz") {
      if (!value.is_number()) fail_key(source, key, "expected a rate in Hz, found " + brief_json(value));
      check_rate_hz(value.get<double>(), source, 0, "key 'rate_hz'");
      map.rate_hz = value.get<double>();
    } else if (key == "time") {
      if (!value.is_object()) fail_key(source, key, "expected {\"column\": NAME, \"unit\": \"s\"}, found " + brief_json(value));
      for (const auto& [k, v] : value.items()) {
        if (k == "column") {
          map.time_column = text_of(v, source, "time.column", "a column name");
        } else if (k == "unit") {
          map.time_scale = unit_scale(v, source, "time.unit", {{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}});
        } else {
          fail_key(source, "time." + k, "unknown key (expected column, unit)");
        }
      }
      if (!map.time_column) fail_key(source, "time.column", "missing");
    } else if (key == "sensors") {
      if (!value.is_object() || value.empty()) fail_key(source, key, "expected an object of sensors, found " + brief_json(value));
      for (const auto& [sensor, obj] : value.items()) {
        const std::string prefix = "sensors." + sensor;
        if (!obj.is_object()) fail_key(source, prefix, "expected an object with acc, acc_unit, gyr, gyr_unit");
        for (const auto& [k, v] : obj.items()) {
          static const std::vector<std::string> known = {"acc", "acc_unit", "gyr", "gyr_unit", "mag", "mag_unit", "axes"};
          if (std::find(known.begin(), known.end(), k) == known.end()) {
            fail_key(source, prefix + "." + k, "unknown key (expected acc, acc_unit, gyr, gyr_unit, mag, mag_unit, axes)");
          }
        }
        MappedSensor s;
        s.name = sensor;
        for (const char* kind : {"acc", "gyr"}) {
          if (!obj.contains(kind)) fail_key(source, prefix + "." + kind, "missing");
        }
        s.acc = parse_channel(obj, "acc", source, prefix, {{"m/s^2", 1.0}, {"g", kStandardGravity}});
        s.gyr = parse_channel(obj, "gyr", source, prefix, {{"rad/s", 1.0}, {"deg/s", std::numbers::pi / 180.0}});
        if (obj.contains("mag")) s.mag = parse_channel(obj, "mag", source, prefix, {{"any", 1.0}});
        if (obj.contains("axes")) s.R_SF = parse_axes(obj.at("axes"), source, prefix + ".axes");
        map.sensors.push_back(std::move(s));
      }
    } else {
      fail_input(source, 0, "unknown key '" + key + "' (expected format, header_rows, time, rate_hz, repeated_rows, sensors)");
    }
  }
  if (!have_format) fail_key(source, "format", "missing (expected \"csv-columns\")");
  if (map.sensors.empty()) fail_key(source, "sensors", "missing");
  if (!map.time_column && !map.rate_hz) fail_input(source, 0, "neither 'time' nor 'rate_hz': expected one or both");
  return map;
}

ColumnMap read_column_map_json(const std::string& path) { return parse_column_map_json(read_text_file(path, kMaxJsonBytes), path); }

Recording read_mapped_csv(const std::string& path, const ColumnMap& map) {
  CsvReader csv(path, "#", map.header_rows);
  Recording rec;
  rec.source = path;
  rec.metadata = map.metadata;
  for (const auto& c : csv.comments()) rec.metadata.push_back(c);
  const std::size_t time_col =
      map.time_column ? column_of(csv, map, *map.time_column, "time.column") : CsvReader::npos;
  struct Cols {
    std::array<std::size_t, 3> acc, gyr, mag;
    bool has_mag = false;
  };
  std::vector<Cols> cols(map.sensors.size());
  for (std::size_t s = 0; s < map.sensors.size(); ++s) {
    const MappedSensor& ms = map.sensors[s];
    const std::string prefix = "sensors." + ms.name;
    for (std::size_t k = 0; k < 3; ++k) {
      cols[s].acc[k] = column_of(csv, map, ms.acc.columns[k], fmt::format("{}.acc[{}]", prefix, k));
      cols[s].gyr[k] = column_of(csv, map, ms.gyr.columns[k], fmt::format("{}.gyr[{}]", prefix, k));
      if (ms.mag) cols[s].mag[k] = column_of(csv, map, ms.mag->columns[k], fmt::format("{}.mag[{}]", prefix, k));
    }
    cols[s].has_mag = ms.mag.has_value();
    rec.sensors.push_back({ms.name, ms.mag.has_value(), {}});
  }
  auto vec = [&](const std::array<std::size_t, 3>& c, double scale, const Eigen::Matrix3d& R) {
    return (R * Eigen::Vector3d(csv.number(c[0]), csv.number(c[1]), csv.number(c[2])) * scale).eval();
  };
  std::size_t row = 0, repeated = 0;
  while (csv.next_row()) {
    double t = 0.0;
    if (time_col != CsvReader::npos) {
      t = csv.required_number(time_col) * map.time_scale;
      if (map.drop_repeated_rows && !rec.time_s.empty() && t == rec.time_s.back()) {
        bool same = true;
        for (std::size_t s = 0; s < map.sensors.size() && same; ++s) {
          const ImuSample& prev = rec.sensors[s].samples.back();
          const MappedSensor& ms = map.sensors[s];
          same = vec(cols[s].acc, ms.acc.scale, ms.R_SF) == prev.acc_S && vec(cols[s].gyr, ms.gyr.scale, ms.R_SF) == prev.gyr_S;
        }
        if (same) {
          ++repeated;
          continue;
        }
      }
      if (!rec.time_s.empty() && !(t > rec.time_s.back())) {
        csv.fail("time " + std::string(csv.field(time_col)) + " is not after the previous row's: time must be strictly increasing");
      }
    } else {
      t = static_cast<double>(row) / *map.rate_hz;
    }
    rec.time_s.push_back(t);
    for (std::size_t s = 0; s < map.sensors.size(); ++s) {
      const MappedSensor& ms = map.sensors[s];
      ImuSample x;
      x.acc_S = vec(cols[s].acc, ms.acc.scale, ms.R_SF);
      x.gyr_S = vec(cols[s].gyr, ms.gyr.scale, ms.R_SF);
      if (cols[s].has_mag) x.mag_S = vec(cols[s].mag, 1.0, ms.R_SF);
      if (!x.has_inertial()) x.acc_S = x.gyr_S = Eigen::Vector3d::Constant(kNaN);
      rec.sensors[s].samples.push_back(x);
    }
    ++row;
  }
  if (rec.time_s.empty()) fail_input(path, csv.line(), "no samples after the header");
  if (repeated > 0) rec.metadata.push_back(fmt::format("repeated_rows_dropped={}", repeated));
  if (time_col != CsvReader::npos && rec.size() > 1) {
    check_rate_hz(1.0 / median_time_step(rec.time_s), path, 0, "column '" + *map.time_column + "' (median step)");
  }
  if (time_col != CsvReader::npos && map.rate_hz && rec.size() > 1) {
    const double from_time = 1.0 / median_time_step(rec.time_s);
    if (std::abs(from_time - *map.rate_hz) > kRateTolerance * *map.rate_hz) {
      fail_input(map.source, 0,
                 fmt::format("key 'rate_hz': {} Hz, but the time column '{}' of {} gives {:.2f} Hz (median step): "
                             "expected them to agree within 1 % (or give only one)",
                             *map.rate_hz, *map.time_column, path, from_time));
    }
  }
  return rec;
}

}  // namespace mmocap
