#include "mmocap/io/recording_hdf5.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>

#include "mmocap/core/error.hpp"
#include "mmocap/io/hdf5_file.hpp"
#include "mmocap/io/input_limits.hpp"
#include "mmocap/io/output_file.hpp"

namespace mmocap {

namespace {

using hdf5::Handle;

constexpr int kFormatVersion = 1;
constexpr const char* kMark = "mmocap_recording";
constexpr const char* kExpected = "an mmocap recording has time and <sensor>/acc, <sensor>/gyr for each sensor named "
                                  "in the attribute 'sensors'";
constexpr std::size_t kMaxTextBytes = std::size_t{1} << 20;  // an attribute of names or comments
constexpr std::array<const char*, 3> kChannelNames = {"acc", "gyr", "mag"};
constexpr std::array<const char*, 3> kChannelUnits = {"m/s^2", "rad/s", "any (direction only)"};

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t next = text.find(sep, pos);
    out.push_back(text.substr(pos, next == std::string::npos ? std::string::npos : next - pos));
    if (next == std::string::npos) return out;
    pos = next + 1;
  }
}

std::string join(const std::vector<std::string>& parts, char sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i > 0 ? std::string(1, sep) : std::string()) + parts[i];
  return out;
}

std::string read_text_attribute(const std::string& path, hid_t object, const char* name, const char* where) {
  if (H5Aexists(object, name) <= 0) fail_input(path, 0, std::string("no attribute '") + name + "' " + where);
  Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  const std::string what = std::string("attribute '") + name + "' " + where;
  if (!attr.ok() || H5Tget_class(type.get()) != H5T_STRING) fail_input(path, 0, what + ": expected a string");
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) fail_input(path, 0, what + ": expected one string");
  if (H5Tis_variable_str(type.get()) > 0) {  // as h5py writes them
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    char* text = nullptr;
    if (H5Aread(attr.get(), mem.get(), &text) < 0 || text == nullptr) fail_input(path, 0, what + ": unreadable");
    std::string out(text, strnlen(text, kMaxTextBytes + 1));
    H5free_memory(text);
    if (out.size() > kMaxTextBytes) fail_input(path, 0, what + ": longer than 1 MiB");
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  if (size > kMaxTextBytes) fail_input(path, 0, what + ": longer than 1 MiB");
  std::string out(size, '\0');
  if (size > 0 && H5Aread(attr.get(), type.get(), out.data()) < 0) fail_input(path, 0, what + ": unreadable");
  out.resize(strnlen(out.data(), out.size()));
  return out;
}

void write_text_attribute(const std::string& path, hid_t object, const char* name, const std::string& text) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), std::max<std::size_t>(text.size(), 1));
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const std::string stored = text.empty() ? std::string(1, '\0') : text;
  if (!attr.ok() || H5Awrite(attr.get(), type.get(), stored.data()) < 0) {
    fail_input(path, 0, std::string("cannot write attribute '") + name + "'");
  }
}

void write_doubles(const std::string& path, hid_t file, const std::string& name, std::size_t rows, std::size_t cols,
                   const double* data, const char* units) {
  hdf5::write_dataset(path, file, name.c_str(), H5T_NATIVE_DOUBLE, rows, cols, data);
  Handle dset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  write_text_attribute(path, dset.get(), "units", units);
}

// A name HDF5 can hold as one link, and the CSV as one column prefix.
void check_name(const std::string& path, const std::string& name, const char* what) {
  if (name.empty() || name.find_first_of("/.,") != std::string::npos) {
    fail_input(path, 0, std::string(what) + " '" + name + "': cannot be a name in the HDF5 recording (no '/', '.' or ',')");
  }
}

}  // namespace

bool is_recording_hdf5(const std::string& path) {
  hdf5::QuietHdf5 quiet;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) || H5Fis_hdf5(path.c_str()) <= 0) return false;
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  return file.ok() && H5Aexists(file.get(), kMark) > 0;
}

struct RecordingHdf5Stream::Impl {
  struct Channel {
    std::size_t sensor = 0;
    std::size_t channel = 0;  // acc, gyr, mag
    hid_t dset = -1;
  };

  std::string path;
  std::uint64_t file_bytes = 0;
  std::deque<Handle> handles;  // the file and every dataset, closed in reverse
  hid_t file = -1;
  Recording header;
  std::size_t rows = 0;  // time's rows: every dataset has them
  std::size_t next_row = 0;
  hid_t time = -1;
  std::vector<Channel> channels;
  std::vector<hid_t> extra;
  TimeStepCounter steps;
  double last_time_s = 0.0;
  std::vector<double> buffer;  // one dataset's rows of a chunk

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {  // also where the stream's constructor threw
    hdf5::QuietHdf5 quiet;
    while (!handles.empty()) handles.pop_back();  // datasets before their file
  }

  // Opens a dataset and checks it (hdf5::numeric_shape) and (but for time) its rows against time's.
  hid_t open(const std::string& name, std::size_t cols) {
    hid_t dset = handles.emplace_back(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose).get();
    const hdf5::Shape shape = hdf5::numeric_shape(path, dset, name, file_bytes, cols, kExpected);
    if (time >= 0 && shape.rows != rows) {
      fail_input(path, 0, "dataset '" + name + "': expected " + std::to_string(rows) + " rows (as time), found " +
                              std::to_string(shape.rows));
    }
    if (time < 0) rows = shape.rows;
    return dset;
  }

  // Rows [next_row, next_row + m) of a dataset of cols columns into buffer.
  void read(hid_t dset, std::size_t m, std::size_t cols, const char* what) {
    buffer.resize(m * cols);
    Handle file_space(H5Dget_space(dset), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(file_space.get());
    const hsize_t start[2] = {next_row, 0}, count[2] = {m, cols};
    Handle memory_space(H5Screate_simple(rank, count, nullptr), H5Sclose);
    if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
        H5Dread(dset, H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(), H5P_DEFAULT, buffer.data()) < 0) {
      fail_input(path, 0, fmt::format("dataset '{}': rows {}-{} could not be read", what, next_row, next_row + m - 1));
    }
  }
};

RecordingHdf5Stream::RecordingHdf5Stream(const std::string& path) : impl_(std::make_unique<Impl>()) {
  Impl& f = *impl_;
  hdf5::QuietHdf5 quiet;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail_input(path, 0, "not a regular file (expected a recording)");
  if (H5Fis_hdf5(path.c_str()) <= 0) fail_input(path, 0, "not an HDF5 file (expected an mmocap recording)");
  f.path = path;
  f.file_bytes = std::filesystem::file_size(path, ec);
  f.file = f.handles.emplace_back(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose).get();
  if (f.file < 0) fail_input(path, 0, "cannot open the HDF5 file");
  if (H5Aexists(f.file, kMark) <= 0) {
    fail_input(path, 0, std::string("no attribute '") + kMark + "' at the root: not an mmocap recording (a BROAD "
                        "trial is read by `mmocap orient --broad`)");
  }
  {
    Handle attr(H5Aopen(f.file, kMark, H5P_DEFAULT), H5Aclose);
    int version = 0;
    if (!attr.ok() || H5Aread(attr.get(), H5T_NATIVE_INT, &version) < 0 || version != kFormatVersion) {
      fail_input(path, 0, std::string("attribute '") + kMark + "': expected format version " +
                              std::to_string(kFormatVersion));
    }
  }
  Recording& rec = f.header;
  rec.source = path;
  rec.metadata = split(read_text_attribute(path, f.file, "metadata", "at the root"), '\n');
  f.time = f.open("time", 1);
  if (f.rows == 0) fail_input(path, 0, "dataset 'time': no samples");
  for (const std::string& name : split(read_text_attribute(path, f.file, "sensors", "at the root"), ',')) {
    check_name(path, name, "attribute 'sensors': sensor");
    if (rec.find(name) != nullptr) fail_input(path, 0, "attribute 'sensors': '" + name + "' twice");
    SensorSeries s;
    s.name = name;
    s.has_mag_channels = H5Lexists(f.file, (name + "/mag").c_str(), H5P_DEFAULT) > 0;
    for (std::size_t ch = 0; ch < (s.has_mag_channels ? 3 : 2); ++ch) {
      f.channels.push_back({rec.sensors.size(), ch, f.open(name + "/" + kChannelNames[ch], 3)});
    }
    rec.sensors.push_back(std::move(s));
  }
  for (const std::string& name : split(read_text_attribute(path, f.file, "extra", "at the root"), ',')) {
    check_name(path, name, "attribute 'extra': column");
    f.extra.push_back(f.open("extra/" + name, 1));
    rec.extra.push_back({name, {}});
  }
}

RecordingHdf5Stream::~RecordingHdf5Stream() = default;

const Recording& RecordingHdf5Stream::header() const { return impl_->header; }

bool RecordingHdf5Stream::next(Recording& chunk, std::size_t max_rows) {
  Impl& f = *impl_;
  hdf5::QuietHdf5 quiet;
  if (chunk.sensors.size() != f.header.sensors.size() || chunk.extra.size() != f.header.extra.size()) chunk = f.header;
  const std::size_t m = std::min(max_rows, f.rows - f.next_row);
  if (m == 0) {
    chunk.time_s.clear();
    for (auto& s : chunk.sensors) s.samples.clear();
    for (auto& e : chunk.extra) e.values.clear();
    if (f.rows >= 2) check_rate_hz(1.0 / f.steps.median(), f.path, 0, "dataset 'time' (median step)");
    return false;
  }
  f.read(f.time, m, 1, "time");
  chunk.time_s.assign(f.buffer.begin(), f.buffer.end());
  for (std::size_t i = 0; i < m; ++i) {
    const double t = chunk.time_s[i];
    const std::size_t row = f.next_row + i;
    if (!std::isfinite(t)) fail_input(f.path, 0, fmt::format("dataset 'time', row {}: expected a finite time in seconds", row));
    if (row > 0 && !(t > f.last_time_s)) {
      fail_input(f.path, 0, fmt::format("dataset 'time', row {}: {} s is not after the previous sample's: time must "
                                        "be strictly increasing", row, t));
    }
    f.last_time_s = t;
    f.steps.add(t);
  }
  for (auto& s : chunk.sensors) s.samples.assign(m, ImuSample{});
  for (const Impl::Channel& c : f.channels) {
    const std::string& name = f.header.sensors[c.sensor].name;
    f.read(c.dset, m, 3, (name + "/" + kChannelNames[c.channel]).c_str());
    std::vector<ImuSample>& samples = chunk.sensors[c.sensor].samples;
    for (std::size_t i = 0; i < m; ++i) {
      ImuSample& x = samples[i];
      Eigen::Vector3d& to = c.channel == 0 ? x.acc_S : c.channel == 1 ? x.gyr_S : x.mag_S;
      to = Eigen::Vector3d(f.buffer[3 * i], f.buffer[3 * i + 1], f.buffer[3 * i + 2]);
    }
  }
  // A sample with any NaN in acc or gyr is a dropped sample as a whole, as the CSV reader has it.
  for (auto& s : chunk.sensors) {
    for (ImuSample& x : s.samples) {
      if (!x.has_inertial()) x = ImuSample{};
    }
  }
  for (std::size_t e = 0; e < f.extra.size(); ++e) {
    f.read(f.extra[e], m, 1, ("extra/" + f.header.extra[e].name).c_str());
    chunk.extra[e].values.assign(f.buffer.begin(), f.buffer.end());
  }
  f.next_row += m;
  return true;
}

Recording read_recording_hdf5(const std::string& path) {
  RecordingHdf5Stream stream(path);
  Recording rec = stream.header();
  Recording empty;
  stream.next(rec, static_cast<std::size_t>(-1));  // time has rows (the stream refuses a file without)
  stream.next(empty, 1);                           // the checks of the whole file
  return rec;
}

void write_recording_hdf5(const Recording& rec, const std::string& path, const WriteOptions& options) {
  check_can_write(path, options.overwrite);
  std::vector<std::string> sensors, extra;
  for (const SensorSeries& s : rec.sensors) {
    check_name(path, s.name, "sensor");
    sensors.push_back(s.name);
  }
  for (const ExtraColumn& e : rec.extra) {
    check_name(path, e.name, "column");
    extra.push_back(e.name);
  }
  const std::size_t n = rec.size();
  hdf5::QuietHdf5 quiet;
  const std::string temp = create_temporary_beside(path);
  try {
    {
      Handle file(H5Fcreate(temp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
      if (!file.ok()) fail_input(path, 0, "cannot create the HDF5 file");
      {
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        Handle attr(H5Acreate2(file.get(), kMark, H5T_STD_I32LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        if (!attr.ok() || H5Awrite(attr.get(), H5T_NATIVE_INT, &kFormatVersion) < 0) {
          fail_input(path, 0, std::string("cannot write attribute '") + kMark + "'");
        }
      }
      write_text_attribute(path, file.get(), "metadata", join(rec.metadata, '\n'));
      write_text_attribute(path, file.get(), "sensors", join(sensors, ','));
      write_text_attribute(path, file.get(), "extra", join(extra, ','));
      write_doubles(path, file.get(), "time", n, 1, rec.time_s.data(), "s");
      std::vector<double> v(3 * n);
      for (const SensorSeries& s : rec.sensors) {
        Handle group(H5Gcreate2(file.get(), s.name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        if (!group.ok()) fail_input(path, 0, "cannot create group '" + s.name + "'");
        for (std::size_t ch = 0; ch < (s.has_mag_channels ? 3 : 2); ++ch) {
          for (std::size_t i = 0; i < n; ++i) {
            const ImuSample& x = s.samples[i];
            const Eigen::Vector3d& from = ch == 0 ? x.acc_S : ch == 1 ? x.gyr_S : x.mag_S;
            for (std::size_t k = 0; k < 3; ++k) v[3 * i + k] = from[static_cast<Eigen::Index>(k)];
          }
          write_doubles(path, file.get(), s.name + "/" + kChannelNames[ch], n, 3, v.data(), kChannelUnits[ch]);
        }
      }
      if (!rec.extra.empty()) {
        Handle group(H5Gcreate2(file.get(), "extra", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        if (!group.ok()) fail_input(path, 0, "cannot create group 'extra'");
        for (const ExtraColumn& e : rec.extra) {
          write_doubles(path, file.get(), "extra/" + e.name, n, 1, e.values.data(), "as written");
        }
      }
      if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0) fail_input(path, 0, "write failed");
    }
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) fail_input(path, 0, "cannot move the finished file into place: " + ec.message());
  } catch (const InputError&) {
    std::remove(temp.c_str());
    throw;
  }
}

}  // namespace mmocap
