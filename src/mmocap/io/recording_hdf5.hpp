#pragma once
// The project's binary recording format (docs/FORMATS.md, "Recording in HDF5"): the same recording as the CSV
// (io/recording_csv.hpp) -- sensors by name, accelerometer, gyroscope and optional magnetometer, extra columns,
// the comment lines -- as HDF5 datasets of doubles, so that it is read at the speed of the disk, not of a number
// parser. Units as in the CSV (docs/CONVENTIONS.md): s, m/s^2, rad/s, the magnetometer in any unit; each dataset
// says its unit in an attribute `units`. NaN is a lost sample, as an empty CSV field is.

#include <cstddef>
#include <memory>
#include <string>

#include "mmocap/core/recording.hpp"
#include "mmocap/io/recording_csv.hpp"

namespace mmocap {

// Whether the file is an HDF5 file with this format's mark (the root attribute mmocap_recording); false for
// anything else, a BROAD trial included.
bool is_recording_hdf5(const std::string& path);

// Throws InputError naming the file and the dataset or attribute, and what was expected: a missing dataset, a
// shape that does not match `time`'s rows (checked against the file's size before anything is allocated), a time
// that is not finite or not increasing (naming the row), a rate outside 1-10000 Hz.
Recording read_recording_hdf5(const std::string& path);

// The same file read in chunks of rows (as io/recording_csv.hpp's RecordingCsvStream), so that an 8-hour
// recording is never in memory whole (`mmocap estimate` streams it). read_recording_hdf5() is this stream read to
// its end: the same samples and the same errors. Every dataset's shape is checked when the stream opens.
class RecordingHdf5Stream {
 public:
  explicit RecordingHdf5Stream(const std::string& path);
  ~RecordingHdf5Stream();
  RecordingHdf5Stream(const RecordingHdf5Stream&) = delete;
  RecordingHdf5Stream& operator=(const RecordingHdf5Stream&) = delete;

  // Source, metadata, the sensors and extra columns by name, no samples.
  const Recording& header() const;
  // Replaces the chunk's rows by the next ones, at most max_rows. False when no row was left: then the checks of
  // the whole file have run (the median step's rate) and the chunk is empty.
  bool next(Recording& chunk, std::size_t max_rows);

 private:
  struct Impl;  // the open file and datasets (HDF5 stays inside io)
  std::unique_ptr<Impl> impl_;
};

// Writes atomically (the file appears complete or not at all); InputError for a sensor or column name that HDF5
// cannot hold as a name ('/' or '.'; a ',' is refused as the CSV refuses it).
void write_recording_hdf5(const Recording& rec, const std::string& path, const WriteOptions& options = {});

}  // namespace mmocap
