#include "mmocap/io/recording_csv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "mmocap/core/error.hpp"
#include "mmocap/io/csv_reader.hpp"
#include "input_error.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

using test::fixture;
using ::testing::HasSubstr;

// The message of the InputError that reading fixture `name` throws.
std::string read_error(const std::string& name) {
  return test::input_error_of([&] { read_recording_csv(fixture(name)); });
}

TEST(RecordingCsv, ReadsChannelsCommentsAndExtraColumns) {
  const Recording rec = read_recording_csv(fixture("rec_valid.csv"));
  ASSERT_EQ(rec.size(), 4u);
  EXPECT_EQ(rec.metadata, (std::vector<std::string>{"rate_hz=100", "device=test"}));
  ASSERT_EQ(rec.sensors.size(), 1u);
  const SensorSeries& s = rec.sensors[0];
  EXPECT_EQ(s.name, "pelvis");
  EXPECT_TRUE(s.has_mag_channels);
  EXPECT_DOUBLE_EQ(s.samples[1].acc_S.z(), 9.80);
  EXPECT_DOUBLE_EQ(s.samples[0].gyr_S.y(), 0.02);
  EXPECT_DOUBLE_EQ(s.samples[0].mag_S.z(), -40.0);
  ASSERT_EQ(rec.extra.size(), 1u);
  EXPECT_EQ(rec.extra[0].name, "temperature");
  EXPECT_DOUBLE_EQ(rec.extra[0].values[3], 21.8);
}

TEST(RecordingCsv, EmptyFieldOrNanIsADroppedSample) {
  const Recording rec = read_recording_csv(fixture("rec_valid.csv"));
  const SensorSeries& s = rec.sensors[0];
  EXPECT_FALSE(s.samples[2].has_inertial()) << "an empty acc field drops the whole inertial sample";
  EXPECT_TRUE(s.samples[3].has_inertial());
  EXPECT_FALSE(s.samples[3].has_mag()) << "empty mag fields leave acc and gyr usable";
  // 0.01 -> 0.03 is one missing row at 100 Hz, plus the NaN sample at 0.03.
  EXPECT_EQ(count_dropped(rec, s), 2u);
}

TEST(RecordingCsv, AcceptsCrlfLineEndings) {
  const Recording rec = read_recording_csv(fixture("rec_crlf.csv"));
  ASSERT_EQ(rec.size(), 2u);
  EXPECT_DOUBLE_EQ(rec.sensors[0].samples[1].gyr_S.z(), 0.03);
  EXPECT_FALSE(rec.sensors[0].has_mag_channels);
}

TEST(RecordingCsv, ErrorMessagesNameFileLineAndExpectation) {
  EXPECT_THAT(read_error("rec_missing_column.csv"),
              HasSubstr("rec_missing_column.csv: missing column 'pelvis_gyr_y' (sensor 'pelvis' needs gyr_x, _y and _z)"));
  EXPECT_THAT(read_error("rec_duplicate_column.csv"),
              HasSubstr("rec_duplicate_column.csv:1: duplicate column 'pelvis_acc_y' (columns 3 and 8)"));
  EXPECT_THAT(read_error("rec_non_numeric.csv"),
              HasSubstr("rec_non_numeric.csv:3: column 'pelvis_acc_y': expected a number, found 'abc'"));
  EXPECT_THAT(read_error("rec_time_not_increasing.csv"),
              HasSubstr("rec_time_not_increasing.csv:4: time 0.02 s is not after the previous sample's: time must be "
                        "strictly increasing"));
  EXPECT_THAT(read_error("rec_empty.csv"), HasSubstr("rec_empty.csv: empty file: expected a header line"));
  EXPECT_THAT(read_error("rec_header_only.csv"), HasSubstr("rec_header_only.csv:2: no samples after the header"));
  EXPECT_THAT(read_error("rec_truncated.csv"),
              HasSubstr("rec_truncated.csv:3: expected 7 fields as in the header, found 4 (truncated last line)"));
  EXPECT_THAT(read_error("does_not_exist.csv"), HasSubstr("does_not_exist.csv: cannot open"));
}

TEST(RecordingCsv, MissingBodySensorIsAnErrorOnlyWhereTheJobNeedsIt) {
  const Recording rec = read_recording_csv(fixture("rec_pelvis_only.csv"));  // reading alone is fine
  try {
    require_body_sensors(rec);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("rec_pelvis_only.csv: no sensor 'thigh_l': this job needs the seven segments"));
    EXPECT_THAT(e.what(), HasSubstr("(the recording has: pelvis)"));
  }
}

TEST(RecordingCsv, RoundTripKeepsNumbersToPrintedPrecision) {
  test::TempDir dir;
  Recording rec;
  rec.metadata = {"rate_hz=100"};
  for (int i = 0; i < 50; ++i) rec.time_s.push_back(1000.0 + 0.01 * i + 1e-9 * (i % 7));
  for (const char* n : {"pelvis", "foot_r", "my_sensor"}) {
    SensorSeries s{n, std::string(n) != "foot_r", {}};
    for (int i = 0; i < 50; ++i) {
      ImuSample x;
      x.acc_S = {0.123456789 * i, -9.81 + 1e-6 * i, 3.3};
      x.gyr_S = {1e-7 * i, -2.0, 0.5};
      if (s.has_mag_channels) x.mag_S = {4.2e-5, -1.1e-5, 3.3e-5};  // tesla: only nine significant digits count
      s.samples.push_back(x);
    }
    rec.sensors.push_back(s);
  }
  rec.sensors[0].samples[10] = ImuSample{};  // a dropped sample survives as a dropped sample
  rec.extra.push_back({"temperature", std::vector<double>(50, 21.25)});

  const std::string path = dir.file("round.csv");
  write_recording_csv(rec, path);
  const Recording back = read_recording_csv(path);
  ASSERT_EQ(back.size(), rec.size());
  EXPECT_EQ(back.metadata, rec.metadata);
  for (std::size_t i = 0; i < rec.size(); ++i) EXPECT_NEAR(back.time_s[i], rec.time_s[i], 1e-10);
  ASSERT_EQ(back.sensors.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(back.sensors[k].name, rec.sensors[k].name);
    EXPECT_EQ(back.sensors[k].has_mag_channels, rec.sensors[k].has_mag_channels);
    for (std::size_t i = 0; i < rec.size(); ++i) {
      const ImuSample& a = rec.sensors[k].samples[i];
      const ImuSample& b = back.sensors[k].samples[i];
      ASSERT_EQ(a.has_inertial(), b.has_inertial()) << k << " " << i;
      if (!a.has_inertial()) continue;
      EXPECT_LT((a.acc_S - b.acc_S).norm(), 1e-7);
      EXPECT_LT((a.gyr_S - b.gyr_S).norm(), 1e-9);
      if (a.has_mag()) {
        EXPECT_LT((a.mag_S - b.mag_S).norm(), 1e-13);
      }
    }
  }
  EXPECT_EQ(back.extra[0].name, "temperature");
  EXPECT_DOUBLE_EQ(back.extra[0].values[49], 21.25);
}

TEST(RecordingCsv, WriterRefusesToOverwriteAndLeavesNoPartialFile) {
  test::TempDir dir;
  const std::string path = dir.file("exists.csv");
  { std::ofstream(path) << "precious\n"; }
  Recording rec;
  rec.time_s = {0.0};
  try {
    write_recording_csv(rec, path);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("exists.csv: exists already; pass --force to replace it"));
  }
  std::ifstream in(path);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "precious");
  write_recording_csv(rec, path, WriteOptions{.overwrite = true});
  EXPECT_EQ(read_recording_csv(path).size(), 1u);
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path())) {
    EXPECT_FALSE(e.path().filename().string().starts_with(".mmocap-")) << "temporary left behind: " << e.path();
  }
}

TEST(RecordingCsv, LongFileIsReadAcrossBufferBlocks) {
  test::TempDir dir;
  const std::string path = dir.file("long.csv");
  {
    std::ofstream out(path);
    out << "time,s_acc_x,s_acc_y,s_acc_z,s_gyr_x,s_gyr_y,s_gyr_z\n";
    for (int i = 0; i < 60000; ++i) out << i * 0.001 << "," << i << ",2,3,4,5,6\n";  // ~1.5 MB: > one block
  }
  const Recording rec = read_recording_csv(path);
  ASSERT_EQ(rec.size(), 60000u);
  for (int i = 0; i < 60000; i += 997) EXPECT_DOUBLE_EQ(rec.sensors[0].samples[i].acc_S.x(), i);
}

// The recordings' one-pass row parser against the general path (next_row, then number per column), on rows of
// every kind of field: plain numbers, empty, spaces, '+', nan, inf, out of range, text, too few or many fields.
TEST(CsvReader, OnePassNumbersAreTheGeneralPathsValuesAndErrors) {
  const std::vector<std::string> kinds = {"1.5", "-0.25e-3", "7", "", " 2", "3 ", "+4", "nan", "NaN", "inf", "-inf",
                                          "1e400", ".5", "5.", "-", "abc", "1.5x", "0x10", "1,2", "\t9"};
  test::TempDir dir;
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> kind(0, kinds.size() - 1);
  for (int file = 0; file < 400; ++file) {
    const std::string path = dir.file("row" + std::to_string(file) + ".csv");
    {
      std::ofstream out(path);
      out << "time,a,b,c\n";
      // Rows ending in LF or CRLF, comments and blank lines between them, the last line with or without its end
      // (the rows parsed where they lie in the buffer and those that go the general way).
      const std::vector<std::string> between = {"", "", "", "# note\n", "\n", "\r\n", " \n"};
      const int rows = file < 380 ? 3 : 8000;  // the last files span several read blocks
      for (int row = 0; row < rows; ++row) {
        out << between[rng() % between.size()];
        for (int c = 0; c < 4; ++c) {
          // The long files' fields are numbers (a refused one would end the file's reading at its first rows).
          const std::size_t k = rng() % 3 ? kind(rng) % 3 : kind(rng) % (rows > 3 ? 11 : kinds.size());
          out << (c ? "," : "") << kinds[k];
        }
        if (row + 1 < rows || rng() % 2) out << (rng() % 2 ? "\n" : "\r\n");
      }
    }
    // Each path's values or its error, row by row.
    auto general = [&] {
      std::vector<double> all;
      CsvReader csv(path);
      while (csv.next_row()) {
        for (std::size_t c = 0; c < 4; ++c) all.push_back(csv.number(c));
        all.push_back(static_cast<double>(csv.line()));
        all.push_back(static_cast<double>(csv.field(3).size()));
      }
      return all;
    };
    auto one_pass = [&] {
      std::vector<double> all, row(4);
      CsvReader csv(path);
      while (csv.next_numbers(row)) {
        all.insert(all.end(), row.begin(), row.end());
        all.push_back(static_cast<double>(csv.line()));
        all.push_back(static_cast<double>(csv.field(3).size()));
      }
      return all;
    };
    std::vector<double> a, b;
    const std::string error_a = test::input_error_of([&] { a = general(); });
    const std::string error_b = test::input_error_of([&] { b = one_pass(); });
    EXPECT_EQ(error_a, error_b) << path;
    ASSERT_EQ(a.size(), b.size()) << path;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_TRUE(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))) << path << " value " << i;
    }
  }
}

}  // namespace
}  // namespace mmocap
