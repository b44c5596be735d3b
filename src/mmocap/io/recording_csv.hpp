#pragma once
// The project's recording format (docs/FORMATS.md, "Recording"): one row per sample, `time` then
// <sensor>_{acc,gyr,mag}_{x,y,z} columns in any order. Any sensor name is accepted; unknown columns are kept.
// The file is streamed: its text is never held in memory whole.

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "mmocap/core/recording.hpp"

namespace mmocap {

class CsvReader;  // io/csv_reader.hpp

// Throws InputError naming the file, the line and what was expected.
Recording read_recording_csv(const std::string& path);

// The same file read in chunks of rows, so that a recording of any length is never in memory whole (`mmocap
// estimate` streams it, pipeline/estimate_stream.hpp). read_recording_csv() is this stream read to its end, so
// both give the same samples and the same errors.
class RecordingCsvStream {
 public:
  // Opens the file and reads comments and the header (InputError for a missing column, as read_recording_csv).
  explicit RecordingCsvStream(const std::string& path);
  ~RecordingCsvStream();
  RecordingCsvStream(const RecordingCsvStream&) = delete;
  RecordingCsvStream& operator=(const RecordingCsvStream&) = delete;

  // What every chunk holds: source, metadata, the sensors and extra columns by name, no samples.
  const Recording& header() const { return header_; }
  // Replaces the chunk's rows by the next ones, at most max_rows (the chunk keeps header()'s sensors and
  // columns). False when no row was left: then the checks of the whole file have run (a file without samples,
  // the median step's rate), and the chunk is empty.
  bool next(Recording& chunk, std::size_t max_rows);

 private:
  std::unique_ptr<CsvReader> csv_;
  Recording header_;
  std::size_t time_col_ = 0;
  // Per sensor of header(), the columns of acc x, y, z, gyr x, y, z, mag x, y, z (CsvReader::npos: no magnetometer).
  std::vector<std::array<std::size_t, 9>> columns_;
  std::vector<std::size_t> extra_cols_;
  std::vector<double> row_;  // the current row's fields as numbers
  TimeStepCounter steps_;
  double last_time_s_ = kNaN;
};

struct WriteOptions {
  bool overwrite = false;  // replace an existing file; otherwise an existing file is an error
};

// Writes atomically: the file appears complete or not at all. Time with 1e-9 s resolution, channels with nine
// significant digits; NaN samples are written as empty fields.
void write_recording_csv(const Recording& rec, const std::string& path, const WriteOptions& options = {});

}  // namespace mmocap
