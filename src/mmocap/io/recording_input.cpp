#include "mmocap/io/recording_input.hpp"

#include <filesystem>

#include "mmocap/core/error.hpp"
#include "mmocap/io/foot_datasets.hpp"
#include "mmocap/io/mapped_csv.hpp"
#include "mmocap/io/input_limits.hpp"
#include "mmocap/io/recording_csv.hpp"
#include "mmocap/io/recording_hdf5.hpp"
#include "mmocap/io/xsens_mt.hpp"

namespace mmocap {

std::optional<RecordingFormat> find_recording_format(std::string_view text) {
  if (text == "csv") return RecordingFormat::csv;
  if (text == "xsens-mt") return RecordingFormat::xsens_mt;
  if (text == "csv-map") return RecordingFormat::csv_map;
  if (text == "xio") return RecordingFormat::xio;
  if (text == "gaitmap") return RecordingFormat::gaitmap;
  if (text == "hdf5") return RecordingFormat::hdf5;
  return std::nullopt;
}

RecordingFormat guess_recording_format(const std::vector<std::string>& paths, const std::string& sensors_json) {
  for (const std::string& p : paths) {
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec) || std::filesystem::path(p).extension() == ".txt") {
      return RecordingFormat::xsens_mt;
    }
  }
  if (!sensors_json.empty() && read_text_file(sensors_json, kMaxJsonBytes).find("\"csv-columns\"") != std::string::npos) {
    return RecordingFormat::csv_map;
  }
  if (paths.size() == 1) {
    const auto ext = std::filesystem::path(paths[0]).extension();
    if (ext == ".h5" || ext == ".hdf5") return RecordingFormat::hdf5;
    if (const auto d = sniff_foot_dataset(paths[0])) {
      return *d == FootDataset::xio ? RecordingFormat::xio : RecordingFormat::gaitmap;
    }
  }
  return RecordingFormat::csv;
}

namespace {

// The one CSV file a single-file format takes.
const std::string& one_csv_file(const RecordingInput& input, std::string_view format) {
  if (input.paths.size() != 1) {
    throw InputError("a " + std::string(format) + " recording is one file; " + std::to_string(input.paths.size()) +
                     " were given");
  }
  if (std::filesystem::is_directory(input.paths[0])) {
    throw InputError(input.paths[0] + ": is a folder, not a " + std::string(format) + " recording");
  }
  if (!input.sensors_json.empty() && format != "csv-map") {
    throw InputError(input.sensors_json + ": a sensor map is for --format xsens-mt or csv-map, not " +
                     std::string(format));
  }
  return input.paths[0];
}

Recording read_unscreened(const RecordingInput& input) {
  if (input.paths.empty()) throw InputError("no recording given");
  for (const std::string& p : input.paths) {
    // Before the format's own checks: a missing folder guessed as csv was reported as a SENSORS.json problem.
    std::error_code ec;
    if (!std::filesystem::exists(p, ec)) throw InputError(p + ": no such file or folder");
  }
  switch (input.format) {
    case RecordingFormat::csv:
      if (input.paths.size() != 1) {
        throw InputError("a csv recording is one file; " + std::to_string(input.paths.size()) +
                         " were given (for Xsens MT exports use --format xsens-mt --sensors SENSORS.json)");
      }
      if (!input.sensors_json.empty()) {
        throw InputError(input.sensors_json + ": a sensor map is for --format xsens-mt, not csv");
      }
      if (std::filesystem::is_directory(input.paths[0])) {
        throw InputError(input.paths[0] +
                         ": is a folder, not a csv recording (for Xsens MT exports use --format xsens-mt --sensors "
                         "SENSORS.json)");
      }
      return read_recording_csv(input.paths[0]);
    case RecordingFormat::xsens_mt:
      if (input.sensors_json.empty()) {
        // Named as read: a folder given without --format is guessed to be an export and should say so.
        const bool folder = std::filesystem::is_directory(input.paths[0]);
        throw InputError(input.paths[0] + (folder ? ": a folder is read as an Xsens MT export, and" : ":") +
                         " --format xsens-mt needs --sensors SENSORS.json (which sensor sits on which segment)");
      }
      return read_xsens_mt(input.paths, read_sensor_map_json(input.sensors_json)).recording;
    case RecordingFormat::csv_map:
      if (input.sensors_json.empty()) {
        throw InputError(input.paths[0] + ": --format csv-map needs --sensors MAP.json (the column map)");
      }
      return read_mapped_csv(one_csv_file(input, "csv-map"), read_column_map_json(input.sensors_json));
    case RecordingFormat::xio: return read_mapped_csv(one_csv_file(input, "xio"), xio_gait_tracking_map());
    case RecordingFormat::gaitmap: return read_mapped_csv(one_csv_file(input, "gaitmap"), gaitmap_map());
    case RecordingFormat::hdf5: return read_recording_hdf5(one_csv_file(input, "hdf5"));
  }
  throw InputError("unknown recording format");
}

}  // namespace

bool can_stream_input(const RecordingInput& input) {
  std::error_code ec;
  return (input.format == RecordingFormat::csv || input.format == RecordingFormat::hdf5) && input.paths.size() == 1 &&
         input.sensors_json.empty() && !std::filesystem::is_directory(input.paths[0], ec);
}

RecordingInputStream::RecordingInputStream(const RecordingInput& input) {
  if (input.format == RecordingFormat::hdf5) {
    hdf5_ = std::make_unique<RecordingHdf5Stream>(input.paths.at(0));
  } else {
    csv_ = std::make_unique<RecordingCsvStream>(input.paths.at(0));
  }
  screen_ = std::make_unique<RecordingScreen>(header(), input.ranges);
}

RecordingInputStream::~RecordingInputStream() = default;

const Recording& RecordingInputStream::header() const { return hdf5_ ? hdf5_->header() : csv_->header(); }

bool RecordingInputStream::next(Recording& chunk, std::size_t max_rows) {
  if (!(hdf5_ ? hdf5_->next(chunk, max_rows) : csv_->next(chunk, max_rows))) {
    finished_ = true;
    return false;
  }
  screen_->screen(chunk);
  return true;
}

std::vector<std::string> RecordingInputStream::warnings() const { return quality_warnings(screen_->quality()); }

Recording read_recording_input(const RecordingInput& input) {
  Recording rec = read_unscreened(input);
  for (std::string& w : quality_warnings(screen_recording(rec, input.ranges))) rec.warnings.push_back(std::move(w));
  return rec;
}

}  // namespace mmocap
