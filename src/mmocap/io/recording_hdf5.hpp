#pragma once
// The project's binary recording format (docs/FORMATS.md, "Recording in HDF5"): the same recording as the CSV
// (io/recording_csv.hpp) -- sensors by name, accelerometer, gyroscope and optional magnetometer, extra columns,
// the comment lines -- as HDF5 datasets of doubles, so that it is read at the speed of the disk, not of a number
// parser. Units as in the CSV (docs/CONVENTIONS.md): s, m/s^2, rad/s, the magnetometer in any unit; each dataset
// says its unit in an attribute `units`. NaN is a lost sample, as an empty CSV field is.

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

// Writes atomically (the file appears complete or not at all); InputError for a sensor or column name that HDF5
// cannot hold as a name ('/' or '.'; a ',' is refused as the CSV refuses it).
void write_recording_hdf5(const Recording& rec, const std::string& path, const WriteOptions& options = {});

}  // namespace mmocap
