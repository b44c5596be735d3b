#pragma once
// One way in for every command that takes a recording: the project's CSV, or a vendor export with its sensor
// map (docs/FORMATS-REAL.md). `--format xsens-mt --sensors SENSORS.json` on the command line fills this.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mmocap/core/recording.hpp"
#include "mmocap/io/data_quality.hpp"

namespace mmocap {

enum class RecordingFormat : std::uint8_t {
  csv,       // docs/FORMATS.md, one file
  xsens_mt,  // MT Manager text exports: a folder, or one file per sensor, and a SENSORS.json
  csv_map,   // any CSV with a column map (--sensors MAP.json, io/mapped_csv.hpp)
  xio,       // x-io Gait-Tracking CSV (io/foot_datasets.hpp)
  gaitmap,   // gaitmap's two-header-row CSV (io/foot_datasets.hpp)
  hdf5,      // the project's HDF5 recording (io/recording_hdf5.hpp), one file
};

struct RecordingInput {
  std::vector<std::string> paths;   // csv: exactly one file; xsens-mt: a folder or the export files
  RecordingFormat format = RecordingFormat::csv;
  std::string sensors_json;         // xsens-mt: the sensor map; csv-map: the column map (required there, refused
                                    // for the others)
  PlausibleRanges ranges;           // samples beyond these are dropped and counted (io/data_quality.hpp)
};

// "csv", "xsens-mt", "csv-map", "xio", "gaitmap", "hdf5"; none for anything else.
std::optional<RecordingFormat> find_recording_format(std::string_view text);

// What "--format auto" means: xsens-mt for a folder or .txt files; for one file, xio or gaitmap when its first
// line is theirs (io/foot_datasets.hpp); hdf5 for one file named *.h5 or *.hdf5; csv-map with a sensor map that is a column map ("format":
// "csv-columns"); csv for anything else.
RecordingFormat guess_recording_format(const std::vector<std::string>& paths, const std::string& sensors_json = "");

// Throws InputError for a wrong combination (csv with several paths or a sensor map, xsens-mt without one) and
// for anything the format's reader refuses. The recording is screened (screen_recording with input.ranges) and
// its warnings say what is degraded.
Recording read_recording_input(const RecordingInput& input);

class RecordingCsvStream;   // io/recording_csv.hpp
class RecordingHdf5Stream;  // io/recording_hdf5.hpp

// read_recording_input() in chunks of rows, for a recording that should not be held whole (`mmocap estimate`,
// pipeline/estimate_stream.hpp). The project's CSV and HDF5 recordings stream (can_stream_input()); the vendor
// formats are read whole. Samples, screening and warnings are read_recording_input()'s.
bool can_stream_input(const RecordingInput& input);

class RecordingInputStream {
 public:
  explicit RecordingInputStream(const RecordingInput& input);  // requires can_stream_input(input)
  ~RecordingInputStream();
  RecordingInputStream(const RecordingInputStream&) = delete;
  RecordingInputStream& operator=(const RecordingInputStream&) = delete;

  const Recording& header() const;  // source, metadata, sensors and columns by name, no samples
  // The next rows, at most max_rows, screened (io/data_quality.hpp); false at the end (RecordingCsvStream::next).
  bool next(Recording& chunk, std::size_t max_rows);
  bool finished() const { return finished_; }  // next() has returned false
  // What is degraded in the whole recording (read_recording_input()'s warnings); once finished().
  std::vector<std::string> warnings() const;

 private:
  std::unique_ptr<RecordingCsvStream> csv_;    // one of these two
  std::unique_ptr<RecordingHdf5Stream> hdf5_;
  std::unique_ptr<RecordingScreen> screen_;
  bool finished_ = false;
};

}  // namespace mmocap
