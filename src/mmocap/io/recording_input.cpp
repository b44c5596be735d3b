#include "mmocap/io/recording_input.hpp"

#include <filesystem>

#include "mmocap/core/error.hpp"
#include "mmocap/io/recording_csv.hpp"
#include "mmocap/io/xsens_mt.hpp"

namespace mmocap {

std::optional<RecordingFormat> find_recording_format(std::string_view text) {
  if (text == "csv") return RecordingFormat::csv;
  if (text == "xsens-mt") return RecordingFormat::xsens_mt;
  return std::nullopt;
}

RecordingFormat guess_recording_format(const std::vector<std::string>& paths) {
  for (const std::string& p : paths) {
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec) || std::filesystem::path(p).extension() == ".txt") {
      return RecordingFormat::xsens_mt;
    }
  }
  return RecordingFormat::csv;
}

namespace {

Recording read_unscreened(const RecordingInput& input) {
  if (input.paths.empty()) throw InputError("no recording given");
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
        throw InputError(input.paths[0] +
                         ": --format xsens-mt needs --sensors SENSORS.json (which sensor sits on which segment)");
      }
      return read_xsens_mt(input.paths, read_sensor_map_json(input.sensors_json)).recording;
  }
  throw InputError("unknown recording format");
}

}  // namespace

Recording read_recording_input(const RecordingInput& input) {
  Recording rec = read_unscreened(input);
  for (std::string& w : quality_warnings(screen_recording(rec, input.ranges))) rec.warnings.push_back(std::move(w));
  return rec;
}

}  // namespace mmocap
