#include "mmocap/io/recording_csv.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>

#include "mmocap/core/error.hpp"
#include "mmocap/io/csv_reader.hpp"
#include "mmocap/io/input_limits.hpp"
#include "mmocap/io/output_file.hpp"

namespace mmocap {

namespace {

constexpr std::array<std::string_view, 3> kChannels = {"acc", "gyr", "mag"};
constexpr std::array<std::string_view, 3> kAxes = {"x", "y", "z"};

bool parse_channel_name(std::string_view name, std::string_view& sensor, std::size_t& channel, std::size_t& axis) {
  // The shortest sensor column is "s_acc_x": a one-letter prefix and the six-character suffix.
  if (name.size() < 7 || name[name.size() - 6] != '_' || name[name.size() - 2] != '_') return false;
  const std::string_view ch = name.substr(name.size() - 5, 3);
  const std::string_view ax = name.substr(name.size() - 1);
  for (channel = 0; channel < kChannels.size() && kChannels[channel] != ch; ++channel) {
  }
  for (axis = 0; axis < kAxes.size() && kAxes[axis] != ax; ++axis) {
  }
  if (channel == kChannels.size() || axis == kAxes.size()) return false;
  sensor = name.substr(0, name.size() - 6);
  return true;
}

std::string column_name(std::string_view sensor, std::size_t channel, std::size_t axis) {
  return std::string(sensor) + "_" + std::string(kChannels[channel]) + "_" + std::string(kAxes[axis]);
}

const Eigen::Vector3d& channel_of(const ImuSample& s, std::size_t channel) {
  return channel == 0 ? s.acc_S : (channel == 1 ? s.gyr_S : s.mag_S);
}

}  // namespace

RecordingCsvStream::RecordingCsvStream(const std::string& path) : csv_(std::make_unique<CsvReader>(path)) {
  CsvReader& csv = *csv_;
  Recording& rec = header_;
  rec.source = path;
  rec.metadata = csv.comments();
  time_col_ = csv.require_column("time");

  std::vector<std::array<std::array<bool, 3>, 3>> present;  // per sensor, channel, axis
  for (std::size_t c = 0; c < csv.header().size(); ++c) {
    if (c == time_col_) continue;
    std::string_view sensor;
    std::size_t channel = 0, axis = 0;
    if (!parse_channel_name(csv.header()[c], sensor, channel, axis)) {
      extra_cols_.push_back(c);
      rec.extra.push_back({csv.header()[c], {}});
      continue;
    }
    SensorSeries* s = rec.find(sensor);
    if (s == nullptr) {
      rec.sensors.push_back({std::string(sensor), false, {}});
      present.push_back({});
      s = &rec.sensors.back();
    }
    const auto si = static_cast<std::size_t>(s - rec.sensors.data());
    present[si][channel][axis] = true;
    if (si == columns_.size()) columns_.emplace_back().fill(CsvReader::npos);
    columns_[si][3 * channel + axis] = c;
  }
  for (std::size_t si = 0; si < rec.sensors.size(); ++si) {
    const std::string& sensor = rec.sensors[si].name;
    for (std::size_t ch = 0; ch < kChannels.size(); ++ch) {
      const bool any = present[si][ch][0] || present[si][ch][1] || present[si][ch][2];
      if (ch == 2 && !any) continue;  // the magnetometer is optional, as a whole
      for (std::size_t ax = 0; ax < kAxes.size(); ++ax) {
        if (!present[si][ch][ax]) {
          fail_input(path, 0,
                     "missing column '" + column_name(sensor, ch, ax) + "' (sensor '" + sensor + "' needs " +
                         std::string(kChannels[ch]) + "_x, _y and _z)");
        }
      }
    }
    rec.sensors[si].has_mag_channels = present[si][2][0];
  }
}

RecordingCsvStream::~RecordingCsvStream() = default;

bool RecordingCsvStream::next(Recording& chunk, std::size_t max_rows) {
  CsvReader& csv = *csv_;
  if (chunk.sensors.size() != header_.sensors.size() || chunk.extra.size() != header_.extra.size()) {
    chunk = header_;
  }
  chunk.time_s.clear();
  for (auto& s : chunk.sensors) s.samples.clear();
  for (auto& e : chunk.extra) e.values.clear();
  row_.resize(csv.header().size());
  while (chunk.size() < max_rows && csv.next_numbers(row_)) {
    const double t = row_[time_col_];
    if (std::isnan(t)) csv.fail("column 'time': expected a number, found an empty or NaN value");
    if (!std::isfinite(t)) csv.fail("column 'time': expected a finite time in seconds");
    if (steps_.samples() > 0 && !(t > last_time_s_)) {
      csv.fail("time " + std::string(csv.field(time_col_)) +
               " s is not after the previous sample's: time must be strictly increasing");
    }
    if (chunk.time_s.empty()) {
      const std::size_t rows = std::min(max_rows, csv.estimate_remaining_rows() + 1);
      chunk.time_s.reserve(rows);
      for (auto& s : chunk.sensors) s.samples.reserve(rows);
    }
    last_time_s_ = t;
    steps_.add(t);
    chunk.time_s.push_back(t);
    for (std::size_t si = 0; si < columns_.size(); ++si) {
      const std::array<std::size_t, 9>& c = columns_[si];
      ImuSample& sample = chunk.sensors[si].samples.emplace_back();
      sample.acc_S = {row_[c[0]], row_[c[1]], row_[c[2]]};
      sample.gyr_S = {row_[c[3]], row_[c[4]], row_[c[5]]};
      if (c[6] != CsvReader::npos) sample.mag_S = {row_[c[6]], row_[c[7]], row_[c[8]]};
      // A sample with any NaN in acc or gyr is a dropped sample as a whole: no filter sees half a sample.
      if (!sample.has_inertial()) sample = ImuSample{};
    }
    for (std::size_t e = 0; e < extra_cols_.size(); ++e) chunk.extra[e].values.push_back(row_[extra_cols_[e]]);
  }
  if (chunk.time_s.empty()) {
    if (steps_.samples() == 0) fail_input(header_.source, csv.line(), "no samples after the header");
    if (steps_.samples() >= 2) {
      check_rate_hz(1.0 / steps_.median(), header_.source, 0, "column 'time' (median step)");
    }
    return false;
  }
  return true;
}

Recording read_recording_csv(const std::string& path) {
  RecordingCsvStream stream(path);
  Recording rec = stream.header();
  Recording empty;
  if (!stream.next(rec, static_cast<std::size_t>(-1))) return rec;  // not reached: next() throws for no samples
  stream.next(empty, 1);  // the checks of the whole file
  return rec;
}

void write_recording_csv(const Recording& rec, const std::string& path, const WriteOptions& options) {
  OutputFile out(path, options.overwrite);
  auto it = std::back_inserter(out.buffer());
  for (const auto& m : rec.metadata) fmt::format_to(it, "# {}\n", m);
  out.write("time");
  for (const auto& s : rec.sensors) {
    const std::size_t n_channels = s.has_mag_channels ? 3 : 2;
    for (std::size_t ch = 0; ch < n_channels; ++ch) {
      for (std::size_t ax = 0; ax < 3; ++ax) fmt::format_to(it, ",{}", column_name(s.name, ch, ax));
    }
  }
  for (const auto& e : rec.extra) fmt::format_to(it, ",{}", e.name);
  out.write("\n");

  for (std::size_t i = 0; i < rec.size(); ++i) {
    fmt::format_to(it, "{:.9f}", rec.time_s[i]);
    for (const auto& s : rec.sensors) {
      const std::size_t n_channels = s.has_mag_channels ? 3 : 2;
      for (std::size_t ch = 0; ch < n_channels; ++ch) {
        const Eigen::Vector3d& v = channel_of(s.samples[i], ch);
        for (Eigen::Index ax = 0; ax < 3; ++ax) {
          if (std::isnan(v[ax])) {
            out.write(",");
          } else {
            fmt::format_to(it, ",{:.9g}", v[ax]);
          }
        }
      }
    }
    for (const auto& e : rec.extra) {
      if (std::isnan(e.values[i])) {
        out.write(",");
      } else {
        fmt::format_to(it, ",{:.9g}", e.values[i]);
      }
    }
    out.write("\n");
    out.flush_if_full();
  }
  out.commit();
}

}  // namespace mmocap
