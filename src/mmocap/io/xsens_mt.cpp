#include "mmocap/io/xsens_mt.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mmocap/core/error.hpp"
#include "mmocap/io/csv_reader.hpp"
#include "mmocap/io/json_text.hpp"

namespace mmocap {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::int64_t kPacketModulus = 65536;             // PacketCounter is 16 bit
constexpr std::int64_t kSampleTimeModulus = 4294967296LL;  // SampleTimeFine is 32 bit
constexpr double kSampleTimeTicksPerSecond = 10000.0;      // SampleTimeFine counts 10 kHz ticks

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool is_device_id(std::string_view s) {
  return s.size() == 8 && std::all_of(s.begin(), s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}

std::string base_name(const std::string& path) { return fs::path(path).filename().string(); }
std::string stem_name(const std::string& path) { return fs::path(path).stem().string(); }

// The difference b - a of two counter readings, as the forward step in [0, modulus).
std::int64_t forward_step(std::int64_t a, std::int64_t b, std::int64_t modulus) {
  return ((b - a) % modulus + modulus) % modulus;
}

// b - a as a signed offset in [-modulus/2, modulus/2).
std::int64_t signed_offset(std::int64_t a, std::int64_t b, std::int64_t modulus) {
  std::int64_t d = forward_step(a, b, modulus);
  if (d >= modulus / 2) d -= modulus;
  return d;
}

struct FileData {
  std::string path;
  Segment segment = Segment::pelvis;
  std::vector<std::string> comments;
  std::optional<double> rate_hz;
  std::int64_t first_packet_raw = 0;
  std::int64_t first_stf_raw = 0;
  std::vector<std::int64_t> packet;  // unwrapped, 0 at the file's first row
  std::vector<std::int64_t> stf;     // unwrapped, 0 at the file's first row; empty unless complete
  bool has_stf_column = false;
  bool stf_complete = true;          // every row had a SampleTimeFine value
  bool has_mag = false;
  bool has_quat = false;
  std::vector<ImuSample> samples;
  std::vector<Eigen::Quaterniond> quat;
};

// "Update Rate: 100.0Hz" -> 100.
std::optional<double> parse_update_rate(const std::string& comment) {
  const std::string u = upper(comment);
  const auto pos = u.find("UPDATE RATE");
  if (pos == std::string::npos) return std::nullopt;
  std::size_t i = u.find(':', pos);
  if (i == std::string::npos) return std::nullopt;
  ++i;
  while (i < u.size() && u[i] == ' ') ++i;
  std::size_t j = i;
  while (j < u.size() && (std::isdigit(static_cast<unsigned char>(u[j])) || u[j] == '.')) ++j;
  if (j == i) return std::nullopt;
  try {
    const double r = std::stod(u.substr(i, j - i));
    return r > 0 ? std::optional<double>(r) : std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// A group of columns that is either all there or all absent (Mag_X..Z, Quat_q0..q3).
template <std::size_t N>
std::optional<std::array<std::size_t, N>> optional_group(const CsvReader& r, const std::array<const char*, N>& names) {
  std::array<std::size_t, N> idx{};
  std::size_t found = 0;
  for (std::size_t i = 0; i < N; ++i) {
    idx[i] = r.find_column(names[i]);
    if (idx[i] != CsvReader::npos) ++found;
  }
  if (found == 0) return std::nullopt;
  if (found != N) {
    for (std::size_t i = 0; i < N; ++i) {
      if (idx[i] == CsvReader::npos) {
        fail_input(r.path(), 0,
                   "missing column '" + std::string(names[i]) + "' in the header (the file has " +
                       std::string(names[0]) + "..., and that group must be complete or absent)");
      }
    }
  }
  return idx;
}

std::int64_t whole_number(const CsvReader& r, std::size_t col, std::int64_t modulus, const char* what) {
  const double v = r.number(col);
  if (std::isnan(v)) return -1;
  if (v < 0 || v >= static_cast<double>(modulus) || std::floor(v) != v) {
    r.fail("column '" + std::string(what) + "': expected a whole number from 0 to " + std::to_string(modulus - 1) +
           ", found '" + std::string(r.field(col)) + "'");
  }
  return static_cast<std::int64_t>(v);
}

FileData read_file(const std::string& path, Segment segment) {
  CsvReader r(path, "//");
  FileData d;
  d.path = path;
  d.segment = segment;
  d.comments = r.comments();
  for (const auto& c : d.comments) {
    if (auto rate = parse_update_rate(c)) d.rate_hz = rate;
  }
  if (r.header().size() == 1 && r.header()[0].find_first_of("\t;") != std::string::npos) {
    fail_input(path, 0,
               "expected comma-separated columns, found a header with tabs or semicolons (export from MT Manager "
               "with the comma delimiter)");
  }
  const std::size_t pc = r.find_column("PacketCounter");
  if (pc == CsvReader::npos) {
    fail_input(path, 0,
               "missing column 'PacketCounter' in the header (it aligns the sensors; enable the packet counter in "
               "MT Manager's export settings)");
  }
  const std::size_t stf_col = r.find_column("SampleTimeFine");
  d.has_stf_column = stf_col != CsvReader::npos;
  std::array<std::size_t, 3> acc{}, gyr{};
  for (std::size_t k = 0; k < 3; ++k) {
    acc[k] = r.require_column(std::array{"Acc_X", "Acc_Y", "Acc_Z"}[k]);
    gyr[k] = r.require_column(std::array{"Gyr_X", "Gyr_Y", "Gyr_Z"}[k]);
  }
  const auto mag = optional_group<3>(r, {"Mag_X", "Mag_Y", "Mag_Z"});
  const auto quat = optional_group<4>(r, {"Quat_q0", "Quat_q1", "Quat_q2", "Quat_q3"});
  d.has_mag = mag.has_value();
  d.has_quat = quat.has_value();

  std::int64_t prev_pc = -1, prev_stf = -1;
  while (r.next_row()) {
    const double pc_value = r.required_number(pc);
    if (pc_value < 0 || pc_value >= static_cast<double>(kPacketModulus) || std::floor(pc_value) != pc_value) {
      r.fail("column 'PacketCounter': expected a whole number from 0 to 65535, found '" + std::string(r.field(pc)) +
             "'");
    }
    const auto raw = static_cast<std::int64_t>(pc_value);
    if (prev_pc < 0) {
      d.first_packet_raw = raw;
      d.packet.push_back(0);
    } else {
      const std::int64_t step = forward_step(prev_pc, raw, kPacketModulus);
      if (step == 0) r.fail("PacketCounter " + std::to_string(raw) + " repeats the previous row's");
      if (step >= kPacketModulus / 2) {
        r.fail("PacketCounter runs backwards, from " + std::to_string(prev_pc) + " to " + std::to_string(raw));
      }
      d.packet.push_back(d.packet.back() + step);
    }
    prev_pc = raw;

    if (d.has_stf_column) {
      const std::int64_t stf = whole_number(r, stf_col, kSampleTimeModulus, "SampleTimeFine");
      if (stf < 0) {
        d.stf_complete = false;
      } else if (d.stf_complete) {
        if (prev_stf < 0) {
          d.first_stf_raw = stf;
          d.stf.push_back(0);
        } else {
          const std::int64_t step = forward_step(prev_stf, stf, kSampleTimeModulus);
          if (step == 0 || step >= kSampleTimeModulus / 2) {
            r.fail("SampleTimeFine does not increase, from " + std::to_string(prev_stf) + " to " + std::to_string(stf));
          }
          d.stf.push_back(d.stf.back() + step);
        }
        prev_stf = stf;
      }
    }

    ImuSample s;
    for (int k = 0; k < 3; ++k) {
      s.acc_S[k] = r.number(acc[k]);
      s.gyr_S[k] = r.number(gyr[k]);
      if (mag) s.mag_S[k] = r.number((*mag)[k]);
    }
    // A partly empty vector is a dropped sample as a whole, not a half-valid one.
    if (!s.acc_S.allFinite()) s.acc_S.setConstant(kNaN);
    if (!s.gyr_S.allFinite()) s.gyr_S.setConstant(kNaN);
    if (!s.mag_S.allFinite()) s.mag_S.setConstant(kNaN);
    d.samples.push_back(s);
    if (quat) {
      Eigen::Quaterniond q(r.number((*quat)[0]), r.number((*quat)[1]), r.number((*quat)[2]), r.number((*quat)[3]));
      const double n = q.norm();
      if (!q.coeffs().allFinite() || !(n > 0.5)) {
        q.coeffs().setConstant(kNaN);
      } else {
        q.coeffs() /= n;
      }
      d.quat.push_back(q);
    }
  }
  if (d.packet.empty()) fail_input(path, r.line(), "no data rows after the header");
  if (!d.stf_complete) d.stf.clear();
  return d;
}

std::string segment_list() {
  std::string s;
  for (Segment seg : kSegments) s += (s.empty() ? "" : ", ") + std::string(name(seg));
  return s;
}

// The map entry that names this file: by device ID in its name, else by file name (with or without extension).
const SensorMapEntry* find_entry(const SensorMap& map, const std::string& path) {
  const auto id = xsens_device_id_from_filename(path);
  for (const auto& e : map.sensors) {
    if (id && upper(e.key) == *id) return &e;
  }
  for (const auto& e : map.sensors) {
    if (e.key == base_name(path) || e.key == stem_name(path)) return &e;
  }
  return nullptr;
}

std::string describe_map(const SensorMap& map) {
  std::string s;
  for (const auto& e : map.sensors) s += (s.empty() ? "" : ", ") + e.key + " (" + std::string(name(e.segment)) + ")";
  return s;
}

}  // namespace

SensorMap parse_sensor_map_json(const std::string& text, const std::string& source) {
  const json root = parse_json_text(text, source);
  if (!root.is_object()) fail_input(source, 0, "expected a JSON object with \"format\" and \"sensors\"");
  SensorMap map;
  map.source = source;
  bool have_sensors = false;
  for (const auto& [key, value] : root.items()) {
    if (key == "format") {
      if (!value.is_string() || value.get<std::string>() != "xsens-mt") {
        fail_input(source, 0, "key 'format': expected \"xsens-mt\", found " + value.dump());
      }
      map.format = value.get<std::string>();
    } else if (key == "rate_hz") {
      if (!value.is_number() || !(value.get<double>() > 0)) {
        fail_input(source, 0, "key 'rate_hz': expected a rate in Hz (> 0), found " + value.dump());
      }
      map.rate_hz = value.get<double>();
    } else if (key == "sensors") {
      if (!value.is_object() || value.empty()) {
        fail_input(source, 0,
                   "key 'sensors': expected an object mapping device IDs or file names to segments, found " +
                       value.dump());
      }
      have_sensors = true;
      for (const auto& [sensor_key, seg_value] : value.items()) {
        const std::string where_key = "key 'sensors." + sensor_key + "'";
        if (!seg_value.is_string()) fail_input(source, 0, where_key + ": expected a segment name, found " + seg_value.dump());
        const auto seg = find_segment(seg_value.get<std::string>());
        if (!seg) {
          fail_input(source, 0,
                     where_key + ": expected one of " + segment_list() + ", found \"" + seg_value.get<std::string>() +
                         "\"");
        }
        for (const auto& e : map.sensors) {
          if (e.segment == *seg) {
            fail_input(source, 0,
                       where_key + ": segment " + std::string(name(*seg)) + " is already given to '" + e.key + "'");
          }
          if (upper(e.key) == upper(sensor_key) && is_device_id(sensor_key)) {
            fail_input(source, 0, where_key + ": device ID given twice");
          }
        }
        map.sensors.push_back({is_device_id(sensor_key) ? upper(sensor_key) : sensor_key, *seg});
      }
    } else {
      fail_input(source, 0, "unknown key '" + key + "' (expected format, sensors, rate_hz)");
    }
  }
  if (!have_sensors) fail_input(source, 0, "missing key 'sensors'");
  return map;
}

SensorMap read_sensor_map_json(const std::string& path) { return parse_sensor_map_json(read_text_file(path), path); }

std::optional<std::string> xsens_device_id_from_filename(const std::string& path) {
  const std::string stem = stem_name(path);
  const auto us = stem.rfind('_');
  if (us == std::string::npos) return std::nullopt;
  const std::string id = stem.substr(us + 1);
  if (!is_device_id(id)) return std::nullopt;
  return upper(id);
}

XsensMtRecording read_xsens_mt(const std::vector<std::string>& paths, const SensorMap& map) {
  if (paths.empty()) throw InputError("xsens-mt: no files or folder given");
  if (map.sensors.empty()) fail_input(map.source, 0, "no sensors mapped");

  // Which files, and which segment each one is.
  std::vector<std::pair<std::string, const SensorMapEntry*>> files;
  std::string source;
  std::error_code ec;
  if (paths.size() == 1 && fs::is_directory(paths[0], ec)) {
    source = paths[0];
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(paths[0], ec)) {
      if (!entry.is_regular_file()) continue;
      std::string ext = upper(entry.path().extension().string());
      if (ext != ".TXT") continue;
      names.push_back(entry.path().string());
    }
    if (ec) fail_input(paths[0], 0, "cannot list the folder: " + ec.message());
    std::sort(names.begin(), names.end());
    for (const auto& p : names) {
      const auto* e = find_entry(map, p);
      const auto id = xsens_device_id_from_filename(p);
      if (e == nullptr && id) {
        fail_input(p, 0,
                   "unknown sensor ID " + *id + ": " + map.source + " maps " + describe_map(map) +
                       " (add it there, or move the file out of the folder)");
      }
      if (e != nullptr) files.emplace_back(p, e);
    }
  } else {
    source = paths[0];
    for (const auto& p : paths) {
      const auto* e = find_entry(map, p);
      if (e == nullptr) {
        const auto id = xsens_device_id_from_filename(p);
        fail_input(p, 0,
                   (id ? "unknown sensor ID " + *id : std::string("file name carries no device ID and is not mapped")) +
                       ": " + map.source + " maps " + describe_map(map));
      }
      files.emplace_back(p, e);
    }
  }
  for (const auto& e : map.sensors) {
    std::size_t n = 0;
    std::string first;
    for (const auto& [p, fe] : files) {
      if (fe == &e) {
        if (++n == 1) {
          first = p;
        } else {
          fail_input(p, 0, "a second file for sensor '" + e.key + "' (the first is " + first + ")");
        }
      }
    }
    if (n == 0) {
      fail_input(map.source, 0,
                 "sensor '" + e.key + "' (" + std::string(name(e.segment)) + ") has no export file in " + source);
    }
  }
  std::sort(files.begin(), files.end(),
            [](const auto& a, const auto& b) { return index(a.second->segment) < index(b.second->segment); });

  std::vector<FileData> data;
  data.reserve(files.size());
  for (const auto& [p, e] : files) data.push_back(read_file(p, e->segment));

  // Align by packet counter: each file's first raw value relative to the first file's, modulo 2^16.
  std::int64_t lowest = 0;
  for (auto& d : data) {
    const std::int64_t offset = signed_offset(data[0].first_packet_raw, d.first_packet_raw, kPacketModulus);
    for (auto& c : d.packet) c += offset;
    lowest = std::min(lowest, d.packet.front());
  }
  const bool use_stf = std::all_of(data.begin(), data.end(), [](const FileData& d) {
    return d.has_stf_column && d.stf_complete && d.stf.size() == d.packet.size();
  });
  for (auto& d : data) {
    for (auto& c : d.packet) c -= lowest;
    if (use_stf) {
      const std::int64_t offset = signed_offset(data[0].first_stf_raw, d.first_stf_raw, kSampleTimeModulus);
      for (auto& t : d.stf) t += offset;
    }
  }

  std::vector<std::int64_t> rows;
  for (const auto& d : data) rows.insert(rows.end(), d.packet.begin(), d.packet.end());
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());

  XsensMtRecording out;
  out.packet = rows;
  out.time_from_sample_time_fine = use_stf;
  auto& rec = out.recording;
  rec.source = source;

  // Rate: SENSORS.json's, else the files' (which must agree).
  std::optional<double> rate = map.rate_hz;
  if (!rate) {
    for (const auto& d : data) {
      if (!d.rate_hz) continue;
      if (rate && std::abs(*rate - *d.rate_hz) > 1e-9 * *rate) {
        fail_input(d.path, 0,
                   "update rate " + std::to_string(*d.rate_hz) + " Hz differs from " + data[0].path + "'s " +
                       std::to_string(*rate) + " Hz");
      }
      rate = d.rate_hz;
    }
  }
  out.rate_hz = rate.value_or(0.0);

  rec.time_s.assign(rows.size(), kNaN);
  std::vector<std::vector<std::size_t>> row_of(data.size());  // per file: its rows' index on the common axis
  for (std::size_t f = 0; f < data.size(); ++f) {
    auto& idx = row_of[f];
    idx.reserve(data[f].packet.size());
    std::size_t k = 0;
    for (const auto c : data[f].packet) {
      while (rows[k] != c) ++k;
      idx.push_back(k);
    }
  }
  if (use_stf) {
    std::vector<std::int64_t> stf_row(rows.size(), -1);
    for (std::size_t f = 0; f < data.size(); ++f) {
      for (std::size_t i = 0; i < row_of[f].size(); ++i) {
        if (stf_row[row_of[f][i]] < 0) stf_row[row_of[f][i]] = data[f].stf[i];
      }
    }
    const std::int64_t t0 = stf_row[0];
    for (std::size_t k = 0; k < rows.size(); ++k) {
      rec.time_s[k] = static_cast<double>(stf_row[k] - t0) / kSampleTimeTicksPerSecond;
      if (k > 0 && !(rec.time_s[k] > rec.time_s[k - 1])) {
        throw InputError(source + ": SampleTimeFine does not increase with PacketCounter across the files (at "
                                  "packet " + std::to_string(rows[k]) + " after the first)");
      }
    }
  } else {
    if (!rate) {
      fail_input(data[0].path, 0,
                 "no SampleTimeFine in every row and no '// Update Rate: ...Hz' comment: cannot time the samples "
                 "(give \"rate_hz\" in " + map.source + ")");
    }
    for (std::size_t k = 0; k < rows.size(); ++k) rec.time_s[k] = static_cast<double>(rows[k]) / *rate;
  }

  for (std::size_t f = 0; f < data.size(); ++f) {
    const auto& d = data[f];
    for (const auto& c : d.comments) rec.metadata.push_back(base_name(d.path) + ": " + c);
    SensorSeries s;
    s.name = std::string(name(d.segment));
    s.has_mag_channels = d.has_mag;
    s.samples.assign(rows.size(), ImuSample{});
    for (std::size_t i = 0; i < row_of[f].size(); ++i) s.samples[row_of[f][i]] = d.samples[i];
    rec.sensors.push_back(std::move(s));
    out.files.push_back(d.path);
    if (d.has_quat) {
      OnboardOrientation o;
      o.segment = d.segment;
      Eigen::Quaterniond missing;
      missing.coeffs().setConstant(kNaN);
      o.q_ES.assign(rows.size(), missing);
      for (std::size_t i = 0; i < row_of[f].size(); ++i) o.q_ES[row_of[f][i]] = d.quat[i];
      out.onboard.push_back(std::move(o));
    }
  }
  return out;
}

}  // namespace mmocap
