// Xsens MT Manager exports: the neura-s02 walk (checked row by row against the toolbox's imu/*.csv crops) and
// small written fixtures for packet gaps, counter wrap-around, SampleTimeFine, missing optional columns and every
// kind of bad input, each message pinned.

#include "mmocap/io/xsens_mt.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "mmocap/core/error.hpp"
#include "mmocap/io/csv_reader.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kNeura = test::shared_data("neura-s02");
const std::string kExampleSensors = test::examples("neura-s02/SENSORS.json");

// A fresh folder per test, removed at the end.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    path_ = fs::temp_directory_path() /
            ("mmocap_xsens_" + tag + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string file(const std::string& name, const std::string& text) const {
    const auto p = (path_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  std::string str() const { return path_.string(); }

 private:
  fs::path path_;
};

const std::string kComments = "// Start Time: Unknown\n// Update Rate: 100.0Hz\n";
const std::string kHeader = "PacketCounter,SampleTimeFine,Acc_X,Acc_Y,Acc_Z,Gyr_X,Gyr_Y,Gyr_Z,Mag_X,Mag_Y,Mag_Z\n";

std::string row(int pc, const std::string& stf, double v) {
  return std::to_string(pc) + "," + stf + "," + std::to_string(v) + ",0,9.8,0.1,0.2,0.3,1,0,0.5\n";
}

SensorMap two_sensor_map() {
  return parse_sensor_map_json(R"({"format":"xsens-mt","sensors":{"00B40B91":"pelvis","00B40C45":"thigh_l"}})",
                               "SENSORS.json");
}

SensorMap one_sensor_map() {
  return parse_sensor_map_json(R"({"format":"xsens-mt","sensors":{"00B40B91":"pelvis"}})", "SENSORS.json");
}

std::string error_of(const std::vector<std::string>& paths, const SensorMap& map) {
  try {
    read_xsens_mt(paths, map);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// ---- the real export ------------------------------------------------------------------------------------------

TEST(XsensMtRealSharedData, NeuraS02AgreesWithTheToolboxCrops) {
  MMOCAP_NEEDS_SHARED_DATA();
  const auto map = read_sensor_map_json(kExampleSensors);
  const auto x = read_xsens_mt({kNeura + "/rawimu-mt"}, map);
  const auto& rec = x.recording;
  ASSERT_EQ(rec.size(), 2503u);
  ASSERT_EQ(rec.sensors.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(rec.sensors[i].name, name(kSegments[i]));
  EXPECT_FALSE(x.time_from_sample_time_fine);  // the column is there but empty in every row
  EXPECT_EQ(x.rate_hz, 100.0);
  EXPECT_EQ(rec.time_s.front(), 0.0);
  EXPECT_NEAR(rec.time_s.back(), 25.02, 1e-12);
  EXPECT_EQ(x.packet.back(), 2502);
  EXPECT_EQ(x.onboard.size(), 7u);
  for (const auto& s : rec.sensors) {
    EXPECT_TRUE(s.has_mag_channels);
    EXPECT_EQ(count_dropped(rec, s), 0u) << s.name;
  }
  EXPECT_THAT(rec.metadata.front(), HasSubstr("S02-Trial-Walk-1-000_00B40B91.txt: Start Time: Unknown"));

  // imu/*.csv rows are rawimu-mt rows 1119..2073 (0-based), with the same printed digits.
  const std::map<Segment, std::string> crop = {
      {Segment::pelvis, "Pelvis"},   {Segment::thigh_l, "L_UpLeg"}, {Segment::shank_l, "L_LowLeg"},
      {Segment::foot_l, "L_Foot"},   {Segment::thigh_r, "R_UpLeg"}, {Segment::shank_r, "R_LowLeg"},
      {Segment::foot_r, "R_Foot"}};
  for (const auto& [seg, file] : crop) {
    CsvReader r(kNeura + "/imu/S02-Trial-Walk-1-" + file + ".csv", "//");
    const auto* s = rec.find(name(seg));
    ASSERT_NE(s, nullptr);
    const auto& q = std::find_if(x.onboard.begin(), x.onboard.end(), [&](const auto& o) { return o.segment == seg; })->q_ES;
    std::size_t k = 1119, n = 0;
    while (r.next_row()) {
      const auto& smp = s->samples[k];
      for (int a = 0; a < 3; ++a) {
        ASSERT_EQ(smp.acc_S[a], r.number(r.require_column("acc_" + std::to_string(a + 1)))) << file << " row " << k;
        ASSERT_EQ(smp.gyr_S[a], r.number(r.require_column("gyr_" + std::to_string(a + 1)))) << file << " row " << k;
        ASSERT_EQ(smp.mag_S[a], r.number(r.require_column("mag_" + std::to_string(a + 1)))) << file << " row " << k;
      }
      const Eigen::Quaterniond q_csv(r.number(r.require_column("ori_1")), r.number(r.require_column("ori_2")),
                                     r.number(r.require_column("ori_3")), r.number(r.require_column("ori_4")));
      ASSERT_LT(q[k].angularDistance(q_csv), 1e-5) << file << " row " << k;
      ++k;
      ++n;
    }
    EXPECT_EQ(n, 955u) << file;
  }
}

TEST(XsensMtRealSharedData, ListOfFilesMappedByFileName) {
  MMOCAP_NEEDS_SHARED_DATA();
  const auto map = parse_sensor_map_json(
      R"({"format":"xsens-mt","sensors":{"S02-Trial-Walk-1-000_00B40B91.txt":"pelvis"}})", "map.json");
  const auto x = read_xsens_mt({kNeura + "/rawimu-mt/S02-Trial-Walk-1-000_00B40B91.txt"}, map);
  ASSERT_EQ(x.recording.sensors.size(), 1u);
  EXPECT_EQ(x.recording.sensors[0].name, "pelvis");
  EXPECT_EQ(x.recording.size(), 2503u);
}

TEST(XsensMt, DeviceIdFromFileName) {
  EXPECT_EQ(xsens_device_id_from_filename("/a/S02-Trial-Walk-1-000_00b40b91.txt"), "00B40B91");
  EXPECT_EQ(xsens_device_id_from_filename("walk.txt"), std::nullopt);
  EXPECT_EQ(xsens_device_id_from_filename("walk_00B40B9.txt"), std::nullopt);
}

// ---- time axis ---------------------------------------------------------------------------------------------

TEST(XsensMt, PacketGapsBecomeDroppedSamplesAndTimeGaps) {
  TempDir dir("gaps");
  // Pelvis misses packet 65535; both miss packet 1 (after the wrap); thigh starts one packet late.
  std::string a = kComments + kHeader, b = kComments + kHeader;
  for (int pc : {65533, 65534, 0, 2}) a += row(pc, "", 1.0);
  for (int pc : {65534, 65535, 0, 2, 3}) b += row(pc, "", 2.0);
  dir.file("t-000_00B40B91.txt", a);
  dir.file("t-000_00B40C45.txt", b);
  const auto x = read_xsens_mt({dir.str()}, two_sensor_map());
  const auto& rec = x.recording;
  EXPECT_EQ(x.packet, (std::vector<std::int64_t>{0, 1, 2, 3, 5, 6}));
  ASSERT_EQ(rec.size(), 6u);
  EXPECT_NEAR(rec.time_s[4], 0.05, 1e-12);  // from the packet counter and the 100 Hz of the comment
  const auto& pelvis = rec.find("pelvis")->samples;
  const auto& thigh = rec.find("thigh_l")->samples;
  EXPECT_TRUE(pelvis[0].has_inertial());
  EXPECT_FALSE(thigh[0].has_inertial());   // thigh starts late
  EXPECT_FALSE(pelvis[2].has_inertial());  // 65535 lost on the pelvis
  EXPECT_TRUE(thigh[2].has_inertial());
  EXPECT_FALSE(pelvis[5].has_inertial());  // pelvis ends early
  EXPECT_EQ(thigh[5].acc_S.x(), 2.0);
  EXPECT_EQ(count_dropped(rec, *rec.find("pelvis")), 3u);  // two NaN rows + the row 4 that nobody delivered
}

TEST(XsensMt, SampleTimeFineGivesTimeAndWraps) {
  TempDir dir("stf");
  std::string a = kHeader;  // no rate comment: the time must come from SampleTimeFine
  a += row(10, "4294967000", 1.0);
  a += row(11, "4294967196", 1.0);  // +196 ticks
  a += row(12, "100", 1.0);         // +200 ticks across the 2^32 wrap
  a += row(14, "500", 1.0);
  dir.file("t-000_00B40B91.txt", a);
  const auto map = one_sensor_map();
  const auto x = read_xsens_mt({dir.str()}, map);
  EXPECT_TRUE(x.time_from_sample_time_fine);
  EXPECT_EQ(x.recording.time_s, (std::vector<double>{0.0, 0.0196, 0.0396, 0.0796}));
}

TEST(XsensMt, OptionalColumnsMayBeMissing) {
  TempDir dir("optional");
  dir.file("t-000_00B40B91.txt", kComments + "PacketCounter,Acc_X,Acc_Y,Acc_Z,Gyr_X,Gyr_Y,Gyr_Z\n1,0,0,9.8,0,0,0\n"
                                             "2,0,0,9.8,,0,0\n");
  const auto map = one_sensor_map();
  const auto x = read_xsens_mt({dir.str()}, map);
  EXPECT_FALSE(x.recording.sensors[0].has_mag_channels);
  EXPECT_FALSE(x.recording.sensors[0].samples[0].has_mag());
  EXPECT_TRUE(x.onboard.empty());
  EXPECT_FALSE(x.recording.sensors[0].samples[1].has_inertial());  // an empty field: dropped sample
}

// ---- bad input -------------------------------------------------------------------------------------------

TEST(XsensMtBad, MissingColumn) {
  TempDir dir("missing");
  const auto p = dir.file("t-000_00B40B91.txt", kComments + "PacketCounter,Acc_X,Acc_Y,Acc_Z,Gyr_X,Gyr_Z\n1,0,0,9.8,0,0\n");
  dir.file("t-000_00B40C45.txt", kComments + kHeader + row(1, "", 0));
  EXPECT_EQ(error_of({dir.str()}, two_sensor_map()), p + ": missing column 'Gyr_Y' in the header");
  const auto q = dir.file("u-000_00B40B91.txt", kComments + "Acc_X,Acc_Y,Acc_Z,Gyr_X,Gyr_Y,Gyr_Z\n0,0,9.8,0,0,0\n");
  EXPECT_EQ(error_of({q}, one_sensor_map()),
            q + ": missing column 'PacketCounter' in the header (it aligns the sensors; enable the packet counter "
                "in MT Manager's export settings)");
  const auto m = dir.file("v-000_00B40B91.txt",
                          kComments + "PacketCounter,Acc_X,Acc_Y,Acc_Z,Gyr_X,Gyr_Y,Gyr_Z,Mag_X,Mag_Y\n1,0,0,9.8,0,0,0,1,0\n");
  EXPECT_EQ(error_of({m}, one_sensor_map()),
            m + ": missing column 'Mag_Z' in the header (the file has Mag_X..., and that group must be complete "
                "or absent)");
}

TEST(XsensMtBad, NonNumericField) {
  TempDir dir("nonnum");
  dir.file("t-000_00B40B91.txt", kComments + kHeader + row(1, "", 0) + "2,,0.1,0,9.8,0.1,abc,0.3,1,0,0.5\n");
  dir.file("t-000_00B40C45.txt", kComments + kHeader + row(1, "", 0));
  EXPECT_EQ(error_of({dir.str()}, two_sensor_map()),
            dir.str() + "/t-000_00B40B91.txt:5: column 'Gyr_Y': expected a number, found 'abc'");
}

TEST(XsensMtBad, UnknownSensorId) {
  TempDir dir("unknown");
  dir.file("t-000_00B40B91.txt", kComments + kHeader + row(1, "", 0));
  dir.file("t-000_00B40C45.txt", kComments + kHeader + row(1, "", 0));
  dir.file("t-000_00B40CFF.txt", kComments + kHeader + row(1, "", 0));
  dir.file("notes.txt", "not an export: ignored\n");
  EXPECT_EQ(error_of({dir.str()}, two_sensor_map()),
            dir.str() + "/t-000_00B40CFF.txt: unknown sensor ID 00B40CFF: SENSORS.json maps 00B40B91 (pelvis), "
                        "00B40C45 (thigh_l) (add it there, or move the file out of the folder)");
}

TEST(XsensMtBad, MappedSensorWithoutFile) {
  TempDir dir("nofile");
  dir.file("t-000_00B40B91.txt", kComments + kHeader + row(1, "", 0));
  EXPECT_EQ(error_of({dir.str()}, two_sensor_map()),
            "SENSORS.json: sensor '00B40C45' (thigh_l) has no export file in " + dir.str());
}

TEST(XsensMtBad, TruncatedFile) {
  TempDir dir("trunc");
  dir.file("t-000_00B40B91.txt", kComments + kHeader + row(1, "", 0) + "2,,0.1,0,9.8,0.1");
  dir.file("t-000_00B40C45.txt", kComments + kHeader + row(1, "", 0));
  EXPECT_EQ(error_of({dir.str()}, two_sensor_map()),
            dir.str() + "/t-000_00B40B91.txt:5: expected 11 fields as in the header, found 6 (truncated last line)");
}

TEST(XsensMtBad, CounterRepeatsOrRunsBackwards) {
  TempDir dir("counter");
  const auto p = dir.file("a-000_00B40B91.txt", kComments + kHeader + row(7, "", 0) + row(7, "", 0));
  EXPECT_EQ(error_of({p}, one_sensor_map()).substr(p.size()), ":5: PacketCounter 7 repeats the previous row's");
  const auto q = dir.file("b-000_00B40B91.txt", kComments + kHeader + row(7, "", 0) + row(5, "", 0));
  EXPECT_EQ(error_of({q}, one_sensor_map()).substr(q.size()), ":5: PacketCounter runs backwards, from 7 to 5");
  const auto r = dir.file("c-000_00B40B91.txt", kComments + kHeader + row(7, "", 0) + "1.5" + row(7, "", 0).substr(1));
  EXPECT_EQ(error_of({r}, one_sensor_map()).substr(r.size()),
            ":5: column 'PacketCounter': expected a whole number from 0 to 65535, found '1.5'");
}

TEST(XsensMtBad, NoRate) {
  TempDir dir("norate");
  const auto p = dir.file("t-000_00B40B91.txt", kHeader + row(1, "", 0));
  const auto map = one_sensor_map();
  EXPECT_EQ(error_of({p}, map),
            p + ": no SampleTimeFine in every row and no '// Update Rate: ...Hz' comment: cannot time the samples "
                "(give \"rate_hz\" in SENSORS.json)");
  const auto with_rate = parse_sensor_map_json(
      R"({"format":"xsens-mt","rate_hz":60,"sensors":{"00B40B91":"pelvis"}})", "SENSORS.json");
  EXPECT_EQ(read_xsens_mt({p}, with_rate).rate_hz, 60.0);
}

std::string map_error(const std::string& text) {
  try {
    parse_sensor_map_json(text, "S.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(XsensMtBad, SensorMapJson) {
  EXPECT_EQ(map_error(R"({"format":"xsens-mt","sensors":{"00B40B91":"pelvix"}})"),
            "S.json: key 'sensors.00B40B91': expected one of pelvis, thigh_l, shank_l, foot_l, thigh_r, shank_r, "
            "foot_r, found \"pelvix\"");
  EXPECT_EQ(map_error(R"({"format":"xsens-mt","sensors":{"00B40B91":"pelvis","00B40C45":"pelvis"}})"),
            "S.json: key 'sensors.00B40C45': segment pelvis is already given to '00B40B91'");
  EXPECT_EQ(map_error(R"({"format":"csv","sensors":{}})"), "S.json: key 'format': expected \"xsens-mt\", found \"csv\"");
  EXPECT_EQ(map_error(R"({"format":"xsens-mt","sensor":{}})"),
            "S.json: unknown key 'sensor' (expected format, sensors, rate_hz)");
  EXPECT_EQ(map_error(R"({"format":"xsens-mt"})"), "S.json: missing key 'sensors'");
  EXPECT_THAT(map_error("{"), HasSubstr("S.json: invalid JSON: parse error"));
}

}  // namespace
}  // namespace mmocap
