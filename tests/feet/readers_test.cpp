// The foot-IMU readers: x-io Gait-Tracking, gaitmap, and any CSV with a column map (io/mapped_csv.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "input_error.hpp"
#include "mmocap/io/foot_datasets.hpp"
#include "mmocap/io/mapped_csv.hpp"
#include "mmocap/io/recording_input.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

using test::fixture;
using test::input_error_of;

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

Recording read_auto(const std::string& path, const std::string& map = "") {
  RecordingInput in;
  in.paths = {path};
  in.sensors_json = map;
  in.format = guess_recording_format(in.paths, map);
  return read_recording_input(in);
}

TEST(FootReaders, XioFixtureReadsAsOneFootInSi) {
  const std::string path = fixture("feet/xio_short_walk_cut.csv");
  EXPECT_EQ(guess_recording_format({path}), RecordingFormat::xio);
  const Recording rec = read_auto(path);
  ASSERT_EQ(rec.sensors.size(), 1u);
  EXPECT_EQ(rec.sensors[0].name, "foot_r");
  ASSERT_EQ(rec.size(), 789u);  // 800 rows, 11 of them logged twice (same time, same values)
  EXPECT_NEAR(rec.time_s[0], 14.6, 0.1);  // the file's own time, not restarted
  EXPECT_NEAR(1.0 / median_time_step(rec.time_s), 400.0, 10.0);
  // Standing before the first step: |acc| is g in m/s^2 (the file has g), the rate a few degrees per second.
  const ImuSample* still = &rec.sensors[0].samples[0];
  for (std::size_t i = 0; i < 300; ++i) {
    if (rec.sensors[0].samples[i].gyr_S.norm() < still->gyr_S.norm()) still = &rec.sensors[0].samples[i];
  }
  EXPECT_NEAR(still->acc_S.norm(), 9.81, 0.3);
  EXPECT_LT(still->gyr_S.norm(), 3.0 * std::numbers::pi / 180.0);
  // First row of the cut: Accelerometer X (g) as written, times 9.80665.
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::stringstream fields(row);
  std::string field;
  for (int column = 0; column <= 4; ++column) std::getline(fields, field, ',');  // column 4: Accelerometer X (g)
  const double acc_x_g = std::stod(field);
  EXPECT_NEAR(rec.sensors[0].samples[0].acc_S.x(), acc_x_g * 9.80665, 1e-9);
}

TEST(FootReaders, GaitmapFixtureIsInOurFootFrame) {
  const std::string path = fixture("feet/gaitmap_imu_cut.csv");
  EXPECT_EQ(guess_recording_format({path}), RecordingFormat::gaitmap);
  const Recording rec = read_auto(path);
  ASSERT_EQ(rec.sensors.size(), 2u);
  ASSERT_NE(rec.find("foot_l"), nullptr);
  ASSERT_NE(rec.find("foot_r"), nullptr);
  ASSERT_EQ(rec.size(), 650u);
  EXPECT_DOUBLE_EQ(rec.time_s[1], 1.0 / 204.8);
  EXPECT_DOUBLE_EQ(rec.time_s[649], 649.0 / 204.8);
  for (const char* foot : {"foot_l", "foot_r"}) {
    // At rest, gaitmap's foot sensor frame has z up: gravity's reaction along +z, as in ours.
    const ImuSample& s = rec.find(foot)->samples[5];
    EXPECT_NEAR(s.acc_S.norm(), 9.85, 0.3) << foot;
    EXPECT_GT(s.acc_S.z(), 0.9 * s.acc_S.norm()) << foot;
  }
  // The first row's left gyr_z (deg/s) in rad/s.
  EXPECT_NEAR(rec.find("foot_l")->samples[0].gyr_S.z(), -0.06226105420289057 * std::numbers::pi / 180.0, 1e-12);
}

class ColumnMapTest : public ::testing::Test {
 protected:
  test::TempDir dir;
  std::string data = dir.file("log.csv");
  std::string map = dir.file("log.map.json");
  void SetUp() override {
    std::string text = "t_ms,ax,ay,az,gx,gy,gz\n";
    for (int i = 0; i < 50; ++i) text += std::to_string(10 * i) + ",0,0,1,0,0,90\n";
    write(data, text);
  }
  std::string map_text(const std::string& acc_unit = "g", const std::string& extra = ",\"rate_hz\": 100",
                       const std::string& acc_x = "ax", const std::string& axes = R"(["y", "-x", "z"])") {
    return R"({"format": "csv-columns", "time": {"column": "t_ms", "unit": "ms"})" + extra +
           R"(, "sensors": {"foot_l": {"acc": [")" + acc_x + R"(", "ay", "az"], "acc_unit": ")" + acc_unit +
           R"(", "gyr": ["gx", "gy", "gz"], "gyr_unit": "deg/s", "axes": )" + axes + "}}}";
  }
};

TEST_F(ColumnMapTest, MapsColumnsUnitsAndAxes) {
  write(map, map_text());
  const Recording rec = read_auto(data, map);
  ASSERT_EQ(rec.size(), 50u);
  EXPECT_DOUBLE_EQ(rec.time_s[3], 0.03);
  const ImuSample& s = rec.find("foot_l")->samples[0];
  EXPECT_NEAR(s.acc_S.z(), 9.80665, 1e-12);
  EXPECT_NEAR(s.gyr_S.z(), std::numbers::pi / 2, 1e-12);
}

TEST_F(ColumnMapTest, AxisMappingTurnsTheFileAxes) {
  // S.x = file y, S.y = -file x: a file x of 1 g shows as -1 g on S.y.
  std::string text = "t_ms,ax,ay,az,gx,gy,gz\n";
  for (int i = 0; i < 5; ++i) text += std::to_string(10 * i) + ",1,0,0,0,0,0\n";
  write(data, text);
  write(map, map_text());
  const Recording rec = read_auto(data, map);
  const ImuSample& s = rec.find("foot_l")->samples[0];
  EXPECT_NEAR(s.acc_S.y(), -9.80665, 1e-12);
  EXPECT_NEAR(s.acc_S.x(), 0.0, 1e-12);
}

TEST_F(ColumnMapTest, RefusesAMissingColumnWithFileAndKey) {
  write(map, map_text("g", "", "accel_x"));
  const std::string e = input_error_of([&] { read_auto(data, map); });
  EXPECT_NE(e.find(map), std::string::npos) << e;
  EXPECT_NE(e.find("sensors.foot_l.acc[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("'accel_x' is not in " + data), std::string::npos) << e;
}

TEST_F(ColumnMapTest, RefusesAnUnknownUnit) {
  write(map, map_text("G"));
  const std::string e = input_error_of([&] { read_auto(data, map); });
  EXPECT_NE(e.find(map + ": key 'sensors.foot_l.acc_unit': expected one of m/s^2, g, found \"G\""),
            std::string::npos)
      << e;
}

TEST_F(ColumnMapTest, RefusesARateThatDisagreesWithTheTimeColumn) {
  write(map, map_text("g", ",\"rate_hz\": 400"));
  const std::string e = input_error_of([&] { read_auto(data, map); });
  EXPECT_NE(e.find("key 'rate_hz': 400 Hz, but the time column 't_ms'"), std::string::npos) << e;
  EXPECT_NE(e.find("gives 100.00 Hz"), std::string::npos) << e;
}

TEST_F(ColumnMapTest, RefusesAMirrorAndAnUnknownKey) {
  write(map, map_text("g", "", "ax", R"(["x", "y", "-z"])"));
  EXPECT_NE(input_error_of([&] { read_auto(data, map); }).find("a mirror, not a rotation"), std::string::npos);
  write(map, map_text("g", ",\"rate\": 100"));
  EXPECT_NE(input_error_of([&] { read_auto(data, map); }).find("unknown key 'rate'"), std::string::npos);
}

TEST_F(ColumnMapTest, RefusesTimeThatDoesNotIncrease) {
  write(data, "t_ms,ax,ay,az,gx,gy,gz\n0,0,0,1,0,0,0\n10,0,0,1,0,0,0\n10,0,0,1,0,0,0\n");
  write(map, map_text());
  const std::string e = input_error_of([&] { read_auto(data, map); });
  EXPECT_NE(e.find(data + ":4:"), std::string::npos) << e;
  EXPECT_NE(e.find("strictly increasing"), std::string::npos) << e;
}

TEST(FootReadersSharedData, XioFilesReadWhole) {
  MMOCAP_NEEDS_SHARED_DATA();
  // Rows logged twice (same time and values) are dropped: 205 and 252 of them.
  for (const auto& [file, rows] : {std::pair{"short_walk.csv", 16539u - 205u}, std::pair{"long_walk.csv", 28132u - 252u}}) {
    const Recording rec = read_auto(test::shared_data(std::string("feet/xio-gait-tracking/") + file));
    EXPECT_EQ(rec.size(), rows) << file;
    // The time column is irregular: a few steps are longer than 1.5 median steps (counted as dropped), few.
    EXPECT_LT(count_dropped(rec, rec.sensors[0]), rows / 50) << file;
  }
}

TEST(FootReadersSharedData, GaitmapFilesReadWhole) {
  MMOCAP_NEEDS_SHARED_DATA();
  for (const auto& [file, rows] : {std::pair{"imu_sample.csv", 7928u}, std::pair{"imu_sample_healthy_stair_up.csv", 5130u},
                                   std::pair{"imu_sample_healthy_stair_down.csv", 4488u}}) {
    const Recording rec = read_auto(test::shared_data(std::string("feet/gaitmap/") + file));
    EXPECT_EQ(rec.size(), rows) << file;
    EXPECT_EQ(rec.sensors.size(), 2u) << file;
  }
}

}  // namespace
}  // namespace mmocap
