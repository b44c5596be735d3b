// The HDF5 recording (io/recording_hdf5.hpp): what is written is read back as it was, for random recordings; a
// file of the wrong shape is refused with the file and dataset named, before anything is allocated for it.

#include "mmocap/io/recording_hdf5.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "input_error.hpp"
#include "mmocap/io/recording_input.hpp"
#include "temp_dir.hpp"

namespace mmocap {
namespace {

using ::testing::HasSubstr;

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

Recording random_recording(std::mt19937& rng) {
  std::uniform_int_distribution<int> count(1, 9), rows(1, 400), coin(0, 3);
  std::normal_distribution<double> value(0.0, 50.0);
  Recording rec;
  rec.source = "random";
  for (int m = coin(rng); m > 0; --m) rec.metadata.push_back("note " + std::to_string(value(rng)));
  const int n = rows(rng);
  double t = value(rng);
  for (int i = 0; i < n; ++i) rec.time_s.push_back(t += 0.001 + std::abs(value(rng)) * 1e-4);
  for (int s = count(rng); s > 0; --s) {
    SensorSeries series{"sensor_" + std::to_string(s), coin(rng) > 0, {}};
    for (int i = 0; i < n; ++i) {
      ImuSample x;
      if (coin(rng) > 0) {  // else a lost sample (NaN)
        x.acc_S = Eigen::Vector3d(value(rng), value(rng), value(rng));
        x.gyr_S = Eigen::Vector3d(value(rng), value(rng), value(rng));
        if (series.has_mag_channels && coin(rng) > 0) x.mag_S = Eigen::Vector3d(value(rng), value(rng), value(rng));
      }
      series.samples.push_back(x);
    }
    rec.sensors.push_back(std::move(series));
  }
  if (coin(rng) == 0) {
    rec.extra.push_back({"temperature", {}});
    for (int i = 0; i < n; ++i) rec.extra[0].values.push_back(coin(rng) > 0 ? value(rng) : kNaN);
  }
  return rec;
}

// Every value, NaN where a was NaN (a lost sample).
void expect_same_samples(const Recording& b, const Recording& a) {
  EXPECT_EQ(b.metadata, a.metadata);
  EXPECT_EQ(b.time_s, a.time_s);
  ASSERT_EQ(b.sensors.size(), a.sensors.size());
  for (std::size_t s = 0; s < a.sensors.size(); ++s) {
    const SensorSeries& x = a.sensors[s];
    const SensorSeries& y = b.sensors[s];
    EXPECT_EQ(y.name, x.name);
    EXPECT_EQ(y.has_mag_channels, x.has_mag_channels);
    ASSERT_EQ(y.samples.size(), x.samples.size());
    for (std::size_t i = 0; i < x.samples.size(); ++i) {
      for (Eigen::Index k = 0; k < 3; ++k) {
        ASSERT_TRUE(same(y.samples[i].acc_S[k], x.samples[i].acc_S[k])) << s << " " << i;
        ASSERT_TRUE(same(y.samples[i].gyr_S[k], x.samples[i].gyr_S[k])) << s << " " << i;
        ASSERT_TRUE(same(y.samples[i].mag_S[k], x.samples[i].mag_S[k])) << s << " " << i;
      }
    }
  }
  ASSERT_EQ(b.extra.size(), a.extra.size());
  for (std::size_t e = 0; e < a.extra.size(); ++e) {
    EXPECT_EQ(b.extra[e].name, a.extra[e].name);
    ASSERT_EQ(b.extra[e].values.size(), a.size());
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(same(b.extra[e].values[i], a.extra[e].values[i]));
  }
}

TEST(RecordingHdf5, WhatIsWrittenIsReadBackBitForBit) {
  test::TempDir dir;
  std::mt19937 rng(17);
  for (int trial = 0; trial < 25; ++trial) {
    SCOPED_TRACE(trial);
    const Recording rec = random_recording(rng);
    const std::string path = dir.file("rec.h5");
    write_recording_hdf5(rec, path, {.overwrite = true});
    ASSERT_TRUE(is_recording_hdf5(path));
    const Recording back = read_recording_hdf5(path);
    EXPECT_EQ(back.source, path);
    expect_same_samples(back, rec);
    // The command line's way in finds it by its name and screens it as it screens a CSV.
    RecordingInput in;
    in.paths = {path};
    in.format = guess_recording_format(in.paths);
    EXPECT_EQ(in.format, RecordingFormat::hdf5);
    EXPECT_EQ(read_recording_input(in).size(), rec.size());
  }
}

// `estimate` streams an HDF5 recording in chunks (an 8-hour file is never whole in memory): the chunks joined are
// the whole file's samples, screened alike, with the same warnings.
TEST(RecordingHdf5, StreamedInChunksIsTheWholeFile) {
  test::TempDir dir;
  std::mt19937 rng(29);
  for (int trial = 0; trial < 25; ++trial) {
    SCOPED_TRACE(trial);
    Recording rec = random_recording(rng);
    rec.sensors[0].samples.back().acc_S.x() = 1e6;  // beyond the plausible range: screened out, with a warning
    const std::string path = dir.file("rec.h5");
    write_recording_hdf5(rec, path, {.overwrite = true});
    RecordingInput in;
    in.paths = {path};
    in.format = RecordingFormat::hdf5;
    ASSERT_TRUE(can_stream_input(in));
    const Recording whole = read_recording_input(in);
    RecordingInputStream stream(in);
    Recording joined = stream.header();
    Recording chunk;
    const std::size_t rows = std::uniform_int_distribution<std::size_t>(1, 60)(rng);
    while (stream.next(chunk, rows)) {
      EXPECT_LE(chunk.size(), rows);
      joined.time_s.insert(joined.time_s.end(), chunk.time_s.begin(), chunk.time_s.end());
      for (std::size_t k = 0; k < chunk.sensors.size(); ++k) {
        auto& to = joined.sensors[k].samples;
        to.insert(to.end(), chunk.sensors[k].samples.begin(), chunk.sensors[k].samples.end());
      }
      for (std::size_t e = 0; e < chunk.extra.size(); ++e) {
        auto& to = joined.extra[e].values;
        to.insert(to.end(), chunk.extra[e].values.begin(), chunk.extra[e].values.end());
      }
    }
    EXPECT_TRUE(chunk.time_s.empty());
    expect_same_samples(joined, whole);
    EXPECT_FALSE(whole.warnings.empty());
    EXPECT_EQ(stream.warnings(), whole.warnings);
  }
}

TEST(RecordingHdf5, ExistingFilesAndBadNamesAreRefused) {
  test::TempDir dir;
  std::mt19937 rng(3);
  Recording rec = random_recording(rng);
  const std::string path = dir.file("rec.h5");
  write_recording_hdf5(rec, path);
  EXPECT_THAT(test::input_error_of([&] { write_recording_hdf5(rec, path); }), HasSubstr("--force"));
  rec.sensors[0].name = "a/b";
  EXPECT_THAT(test::input_error_of([&] { write_recording_hdf5(rec, dir.file("bad.h5")); }), HasSubstr("'a/b'"));
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.h5")));
}

// Edits a written recording with the HDF5 library itself.
void replace_dataset(const std::string& path, const std::string& name, hsize_t rows, hsize_t cols) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  H5Ldelete(file, name.c_str(), H5P_DEFAULT);
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  const hsize_t chunk[2] = {std::min<hsize_t>(rows, 1024), cols};
  H5Pset_chunk(dcpl, cols == 1 ? 1 : 2, chunk);
  const hid_t dset = H5Dcreate2(file, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  ASSERT_GE(dset, 0);
  H5Dclose(dset);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Fclose(file);
}

TEST(RecordingHdf5, BadShapesAreRefusedNamingTheFileAndDataset) {
  test::TempDir dir;
  Recording rec;
  rec.time_s = {0.0, 0.01, 0.02};
  rec.sensors.push_back({"pelvis", false, std::vector<ImuSample>(3)});
  for (auto& x : rec.sensors[0].samples) x.acc_S = x.gyr_S = Eigen::Vector3d(1, 2, 3);
  const std::string path = dir.file("rec.h5");
  const auto error_after = [&](const std::string& name, hsize_t rows, hsize_t cols) {
    write_recording_hdf5(rec, path, {.overwrite = true});
    replace_dataset(path, name, rows, cols);
    return test::input_error_of([&] { read_recording_hdf5(path); });
  };
  EXPECT_THAT(error_after("pelvis/gyr", 4, 3), HasSubstr(path + ": dataset 'pelvis/gyr': expected 3 rows (as time), found 4"));
  EXPECT_THAT(error_after("pelvis/acc", 3, 4), HasSubstr("dataset 'pelvis/acc': expected 3 columns, found 4"));
  // A shape that promises far more than the file holds (chunked, nothing written): refused before allocating.
  EXPECT_THAT(error_after("time", hsize_t{1} << 40, 1), HasSubstr("dataset 'time': its shape"));
  write_recording_hdf5(rec, path, {.overwrite = true});
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(file, "pelvis/gyr", H5P_DEFAULT);
  H5Fclose(file);
  EXPECT_THAT(test::input_error_of([&] { read_recording_hdf5(path); }), HasSubstr("no dataset 'pelvis/gyr'"));
  rec.time_s[2] = 0.005;
  write_recording_hdf5(rec, path, {.overwrite = true});
  EXPECT_THAT(test::input_error_of([&] { read_recording_hdf5(path); }), HasSubstr("dataset 'time', row 2"));
  // Not this format: a plain text file, and an HDF5 file without the mark.
  std::ofstream(dir.file("text.h5")) << "time\n";
  EXPECT_THAT(test::input_error_of([&] { read_recording_hdf5(dir.file("text.h5")); }), HasSubstr("not an HDF5 file"));
  H5Fclose(H5Fcreate(dir.file("other.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  EXPECT_FALSE(is_recording_hdf5(dir.file("other.h5")));
  EXPECT_THAT(test::input_error_of([&] { read_recording_hdf5(dir.file("other.h5")); }),
              HasSubstr("not an mmocap recording"));
}

}  // namespace
}  // namespace mmocap
