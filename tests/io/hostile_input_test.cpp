// The hostile inputs of issue 14, reader by reader: each is refused with a message that names the file and the
// field, before any large allocation, deep recursion or long loop (docs/RELIABILITY.md).

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "input_error.hpp"
#include "mmocap/io/body_json.hpp"
#include "mmocap/io/broad_hdf5.hpp"
#include "mmocap/io/bvh.hpp"
#include "mmocap/io/data_quality.hpp"
#include "mmocap/io/foot_datasets.hpp"
#include "mmocap/io/mapped_csv.hpp"
#include "mmocap/io/output_file.hpp"
#include "mmocap/io/recording_input.hpp"
#include "mmocap/io/recording_csv.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/io/vicon_csv.hpp"
#include "mmocap/io/xsens_mt.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

using test::input_error_of;
using ::testing::HasSubstr;
using ::testing::Not;

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

const std::string kBodySegments =
    R"("pelvis": {"hip_width": 0.22}, "thigh_l": {"length": 0.45}, "thigh_r": {"length": 0.45},
       "shank_l": {"length": 0.43}, "shank_r": {"length": 0.43},
       "foot_l": {"ankle_height": 0.08, "length": 0.25}, "foot_r": {"ankle_height": 0.08, "length": 0.25})";

// A minimal BVH: one root with six channels, `frames` frames of zeros.
std::string bvh_text(const std::string& frames_line, const std::string& frame_time, int frames) {
  std::string s = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation "
                  "Xrotation Yrotation\n  End Site\n  {\n    OFFSET 0 10 0\n  }\n}\nMOTION\nFrames: " +
                  frames_line + "\nFrame Time: " + frame_time + "\n";
  for (int i = 0; i < frames; ++i) s += "0 0 0 0 0 0\n";
  return s;
}

TEST(HostileJson, DeepNestingIsRefusedAtParseTimeWithoutExhaustingTheStack) {
  const std::string deep(100000, '[');
  const std::string as_sensors = R"({"format": "xsens-mt", "sensors": )" + deep;
  EXPECT_THAT(input_error_of([&] { parse_sensor_map_json(as_sensors, "SENSORS.json"); }),
              HasSubstr("SENSORS.json: JSON nested deeper than 32 levels"));
  const std::string as_rate = R"({"sensors": {"00B40B91": "pelvis"}, "rate_hz": )" + deep;
  EXPECT_THAT(input_error_of([&] { parse_sensor_map_json(as_rate, "SENSORS.json"); }),
              HasSubstr("nested deeper than 32 levels"));
  EXPECT_THAT(input_error_of([&] { parse_body_json("{\"segments\": " + deep, "b.json"); }),
              HasSubstr("b.json: JSON nested deeper"));
  // The project's files nest three levels: far inside the limit.
  EXPECT_EQ(input_error_of([&] { parse_body_json("{\"segments\": {" + kBodySegments + "}}", "b.json"); }), "no error");
}

TEST(HostileJson, NumberOverflowNamesTheFileAndTheNumber) {
  const std::string msg = input_error_of([&] {
    parse_body_json(R"({"segments": {"pelvis": {"hip_width": 1e400}}})", "body.json");
  });
  EXPECT_THAT(msg, HasSubstr("body.json: invalid JSON: number '1e400'"));
  EXPECT_THAT(msg, ::testing::Not(HasSubstr("json.exception")));
}

TEST(HostileJson, DuplicateKeyIsAnError) {
  EXPECT_THAT(input_error_of([&] {
                parse_body_json("{\"segments\": {" + kBodySegments + R"(, "pelvis": {"hip_width": 0.3}}})", "b.json");
              }),
              HasSubstr("b.json: key 'pelvis' given twice in one object"));
  EXPECT_THAT(input_error_of([&] {
                parse_sensor_map_json(R"({"sensors": {"00B40B91": "pelvis"}, "sensors": {}})", "S.json");
              }),
              HasSubstr("S.json: key 'sensors' given twice"));
}

TEST(HostileBody, AFootSensorUnderTheSoleOrOffTheFootIsRefusedUnlessAllowed) {
  // Its height above the sole is a rolling foot's lever arm (feet alone): a sign or unit slip must not pass.
  const std::string segments = R"({"segments": {"pelvis": {"hip_width": 0.22}, "thigh_l": {"length": 0.45},
      "thigh_r": {"length": 0.45}, "shank_l": {"length": 0.43}, "shank_r": {"length": 0.43},
      "foot_l": {"ankle_height": 0.08, "length": 0.25}, "foot_r": {"ankle_height": 0.08, "length": 0.25}},
      "sensors": {"foot_l": {"position": [0.05, 0.0, Z]}}})";
  const auto body_with_z = [&](const std::string& z) {
    std::string b = segments;
    b.replace(b.find('Z'), 1, z);
    return b;
  };
  EXPECT_NO_THROW(parse_body_json(body_with_z("0.02"), "b.json"));
  EXPECT_NO_THROW(parse_body_json(body_with_z("-0.05"), "b.json"));  // behind the heel's top, still above the sole
  EXPECT_THAT(input_error_of([&] { parse_body_json(body_with_z("-0.12"), "b.json"); }),
              HasSubstr("b.json: 'sensors.foot_l.position': -0.04 m above the sole"));
  EXPECT_THAT(input_error_of([&] { parse_body_json(body_with_z("0.5"), "b.json"); }),
              HasSubstr("expected 0 to 0.3 m, a sensor on the foot"));
  EXPECT_NO_THROW(parse_body_json(body_with_z("0.5"), "b.json", {.allow_any_lengths = true}));
}

TEST(HostileBody, LengthsOutsideAHumansAreRefusedUnlessAllowed) {
  const std::string body_100m_thigh = R"({"segments": {"pelvis": {"hip_width": 0.22}, "thigh_l": {"length": 100},
      "thigh_r": {"length": 0.45}, "shank_l": {"length": 0.43}, "shank_r": {"length": 0.43},
      "foot_l": {"ankle_height": 0.08, "length": 0.25}, "foot_r": {"ankle_height": 0.08, "length": 0.25}}})";
  EXPECT_THAT(input_error_of([&] { parse_body_json(body_100m_thigh, "b.json"); }),
              HasSubstr("b.json: 'segments.thigh_l.length': 100 m is outside a human's 0.2 to 0.75 m"));
  const Body allowed = parse_body_json(body_100m_thigh, "b.json", {.allow_any_lengths = true});
  EXPECT_DOUBLE_EQ(allowed.leg(Side::left).thigh_length_m, 100.0);

  std::string huge = body_100m_thigh;
  huge.replace(huge.find("100"), 3, "1e308");
  EXPECT_THAT(input_error_of([&] { parse_body_json(huge, "b.json"); }), HasSubstr("'segments.thigh_l.length'"));
  // Centimetres where metres are expected: the usual mistake.
  std::string cm = body_100m_thigh;
  cm.replace(cm.find("100"), 3, "45");
  EXPECT_THAT(input_error_of([&] { parse_body_json(cm, "b.json"); }), HasSubstr("metres expected"));
}

TEST(HostileBvh, FrameTimeOutsideOneHertzToTenKilohertzIsRefused) {
  for (const char* t : {"1e-9", "1e5", "0", "-0.01", "nan"}) {
    SCOPED_TRACE(t);
    EXPECT_THAT(input_error_of([&] { parse_bvh(bvh_text("2", t, 2), "c.bvh"); }),
                HasSubstr("c.bvh:13: expected the frame time in seconds after 'Frame Time:', from 0.0001 to 1 s"));
  }
  EXPECT_EQ(parse_bvh(bvh_text("2", "0.0083333", 2), "c.bvh").frame_count(), 2u);
}

TEST(HostileBvh, AFrameCountTheFileCannotHoldIsRefusedBeforeAllocating) {
  EXPECT_THAT(input_error_of([&] { parse_bvh(bvh_text("999999999", "0.01", 3), "c.bvh"); }),
              HasSubstr("c.bvh:12: expected a frame count that the file can hold"));
  // One frame short of what is announced is still the truncation message, not the size one.
  EXPECT_THAT(input_error_of([&] { parse_bvh(bvh_text("4", "0.01", 3), "c.bvh"); }),
              HasSubstr("the file ends after 3 of the 4 frames"));
}

TEST(HostileFiles, DevicesAreNotReadAsFiles) {
  EXPECT_THAT(input_error_of([] { read_bvh("/dev/zero"); }), HasSubstr("/dev/zero: not a regular file"));
  EXPECT_THAT(input_error_of([] { read_body_json("/dev/zero"); }), HasSubstr("/dev/zero: not a regular file"));
  EXPECT_THAT(input_error_of([] { read_broad_hdf5("/dev/zero"); }), HasSubstr("/dev/zero: not a regular file"));
  // The CSV readers stream, so a device is read until its line is too long to be a CSV line.
  EXPECT_THAT(input_error_of([] { read_recording_csv("/dev/zero"); }),
              HasSubstr("/dev/zero:1: a line longer than 1048576 bytes"));
  EXPECT_THAT(input_error_of([] { read_trajectory_csv("/dev/zero"); }), HasSubstr("/dev/zero:1: a line longer"));
}

// Found by checking issue 14's rows with the Release binary: `mmocap info /dev/zero` hung, because guessing the
// format (is it x-io or gaitmap?) read the whole first line, which /dev/zero never ends.
TEST(HostileFiles, GuessingTheFormatReadsOnlyTheStartOfAFile) {
  EXPECT_EQ(sniff_foot_dataset("/dev/zero"), std::nullopt);
  RecordingInput in;
  in.paths = {"/dev/zero"};
  in.format = guess_recording_format(in.paths);
  EXPECT_EQ(in.format, RecordingFormat::csv);
  EXPECT_THAT(input_error_of([&] { read_recording_input(in); }), HasSubstr("/dev/zero:1: a line longer"));
  test::TempDir dir;
  const std::string path = dir.file("x.csv");
  std::ofstream(path, std::ios::binary) << "Time (s),Gyroscope X (deg/s)" << std::string(3 << 20, ',');
  EXPECT_EQ(sniff_foot_dataset(path), FootDataset::xio) << "a first line longer than what is read";
}

std::size_t open_descriptors() {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) ++n;
  return n;
}

// Found by fuzz_trajectory_csv (after 76,000 inputs it could not open its next input): the CSV reader's
// constructor closed its file only in the destructor, which a throwing constructor never runs.
TEST(HostileFiles, ARefusedCsvLeavesNoFileOpen) {
  test::TempDir dir;
  write_text(dir.file("dup.csv"), "time,a,a\n0,1,2\n");
  write_text(dir.file("empty.csv"), "");
  const std::size_t before = open_descriptors();
  for (int i = 0; i < 20; ++i) {
    EXPECT_THAT(input_error_of([&] { read_trajectory_csv(dir.file("dup.csv")); }), HasSubstr("duplicate column 'a'"));
    EXPECT_THAT(input_error_of([&] { read_recording_csv(dir.file("empty.csv")); }), HasSubstr("empty file"));
  }
  EXPECT_EQ(open_descriptors(), before);
}

TEST(HostileCsv, RatesOutsideOneHertzToTenKilohertzAreRefused) {
  test::TempDir dir;
  const std::string fast = dir.file("fast.csv");
  write_text(fast, "time,s_acc_x,s_acc_y,s_acc_z,s_gyr_x,s_gyr_y,s_gyr_z\n0,0,0,9.8,0,0,0\n1e-9,0,0,9.8,0,0,0\n");
  EXPECT_THAT(input_error_of([&] { read_recording_csv(fast); }),
              HasSubstr("fast.csv: column 'time' (median step): expected a sample rate from 1 to 10000 Hz, found 1e+09 Hz"));
  const std::string vicon = dir.file("vicon.csv");
  write_text(vicon, "// fs=1e308\nPELV_1,PELV_2,PELV_3\n0,0,0\n0,0,0\n");
  EXPECT_THAT(input_error_of([&] { read_vicon_csv(vicon); }),
              HasSubstr("vicon.csv: comment 'fs=1e308': expected a sample rate from 1 to 10000 Hz"));
}

// Found by rechecking item 1 on the newer column-map reader: "rate_hz": 1e-6 read as a 0 Hz, 18-year recording.
TEST(HostileColumnMap, RatesOutsideOneHertzToTenKilohertzAreRefused) {
  const auto map = [](const std::string& timing) {
    return R"({"format": "csv-columns", )" + timing +
           R"(, "sensors": {"s": {"acc": ["ax", "ay", "az"], "acc_unit": "g", "gyr": ["gx", "gy", "gz"],
               "gyr_unit": "rad/s"}}})";
  };
  EXPECT_THAT(input_error_of([&] { parse_column_map_json(map(R"("rate_hz": 1e-6)"), "m.json"); }),
              HasSubstr("m.json: key 'rate_hz': expected a sample rate from 1 to 10000 Hz, found 1e-06 Hz"));
  EXPECT_THAT(input_error_of([&] { parse_column_map_json(map(R"("rate_hz": 1e9)"), "m.json"); }),
              HasSubstr("found 1e+09 Hz"));
  test::TempDir dir;
  const std::string fast = dir.file("fast.csv");
  write_text(fast, "t,ax,ay,az,gx,gy,gz\n0,0,0,1,0,0,0\n1e-9,0,0,1,0,0,0\n2e-9,0,0,1,0,0,0\n");
  const ColumnMap by_time = parse_column_map_json(map(R"("time": {"column": "t", "unit": "s"})"), "m.json");
  EXPECT_THAT(input_error_of([&] { read_mapped_csv(fast, by_time); }),
              HasSubstr("fast.csv: column 't' (median step): expected a sample rate from 1 to 10000 Hz, found 1e+09 Hz"));
}

TEST(HostileXsens, UpdateRateOfZeroOrTooManyDigitsIsRefused) {
  test::TempDir dir;
  const std::string header = "PacketCounter,Acc_X,Acc_Y,Acc_Z,Gyr_X,Gyr_Y,Gyr_Z\n0,0,0,9.8,0,0,0\n1,0,0,9.8,0,0,0\n";
  SensorMap map;
  map.source = "SENSORS.json";
  map.sensors.push_back({"00B40B91", Segment::pelvis});
  const std::string path = dir.file("t-000_00B40B91.txt");
  for (const std::string& rate : {std::string("0"), std::string(400, '9')}) {
    write_text(path, "// Update Rate: " + rate + "Hz\n" + header);
    EXPECT_THAT(input_error_of([&] { read_xsens_mt({path}, map); }),
                HasSubstr("t-000_00B40B91.txt: comment 'Update Rate': expected a sample rate from 1 to 10000 Hz"));
  }
  map.rate_hz = 100.0;  // SENSORS.json's rate replaces the file's
  EXPECT_EQ(read_xsens_mt({path}, map).recording.size(), 2u);
  EXPECT_THAT(input_error_of([] { parse_sensor_map_json(R"({"sensors": {"a": "pelvis"}, "rate_hz": 0})", "S.json"); }),
              HasSubstr("S.json: key 'rate_hz': expected a sample rate from 1 to 10000 Hz, found 0 Hz"));
}

TEST(HostileXsens, AMissingFolderIsReportedAsMissing) {
  SensorMap map;
  map.source = "SENSORS.json";
  map.sensors.push_back({"00B40B91", Segment::pelvis});
  EXPECT_THAT(input_error_of([&] { read_xsens_mt({"/no/such/folder"}, map); }),
              HasSubstr("/no/such/folder: no such file or folder"));
}

TEST(HostileXsens, AMissingFolderWithASensorMapIsReportedAsMissingNotAsTheMapsFormat) {
  // What `mmocap info /no/such/folder --sensors SENSORS.json` does: --format auto guesses csv for a path that is
  // no folder, and csv refuses a sensor map; the path is what is wrong.
  test::TempDir dir;
  const std::string sensors = dir.file("SENSORS.json");
  write_text(sensors, R"({"format": "xsens-mt", "sensors": {"00B40B91": "pelvis"}})");
  RecordingInput input;
  input.paths = {"/no/such/folder"};
  input.sensors_json = sensors;
  input.format = guess_recording_format(input.paths, sensors);
  const std::string m = input_error_of([&] { read_recording_input(input); });
  EXPECT_THAT(m, HasSubstr("/no/such/folder: no such file or folder"));
  EXPECT_THAT(m, Not(HasSubstr("SENSORS.json")));
}

TEST(HostileHdf5, ADatasetShapeTheFileCannotHoldIsRefusedBeforeAllocating) {
  test::TempDir dir;
  const std::string path = dir.file("bomb.hdf5");
  {
    // 1e9 rows declared, chunked, nothing written: a file of a few kilobytes.
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t scalar = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(file, "sampling_rate", H5T_IEEE_F64LE, scalar, H5P_DEFAULT, H5P_DEFAULT);
    const double rate = 100.0;
    H5Awrite(attr, H5T_NATIVE_DOUBLE, &rate);
    const hsize_t dims[2] = {1000000000, 3};
    const hsize_t chunk[2] = {1024, 3};
    const hid_t space = H5Screate_simple(2, dims, nullptr);
    const hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(plist, 2, chunk);
    const hid_t dset = H5Dcreate2(file, "imu_gyr", H5T_IEEE_F64LE, space, H5P_DEFAULT, plist, H5P_DEFAULT);
    H5Dclose(dset);
    H5Pclose(plist);
    H5Sclose(space);
    H5Aclose(attr);
    H5Sclose(scalar);
    H5Fclose(file);
  }
  ASSERT_LT(std::filesystem::file_size(path), 100000u);
  EXPECT_THAT(input_error_of([&] { read_broad_hdf5(path); }),
              HasSubstr("bomb.hdf5: dataset 'imu_gyr': its shape 1000000000 x 3 declares 24000000000 bytes"));
}

// Found by fuzz_broad_hdf5 (tests/fixtures/hdf5/README.md): the errors are inside HDF5 1.10.8, which mmocap
// cannot fix; what mmocap can do is refuse the files, naming them, and it does. Under AddressSanitizer the library's
// overread and its terabyte malloc stop the process before HDF5 returns its error, so the test runs only without.
TEST(HostileHdf5, CorruptFilesTheFuzzerFoundAreRefused) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "HDF5 1.10.8's own memory errors on these files are what ASan reports (tests/fixtures/hdf5)";
#else
  EXPECT_THAT(input_error_of([] { read_broad_hdf5(test::fixture("hdf5/corrupt_terabyte_header.hdf5")); }),
              HasSubstr("corrupt_terabyte_header.hdf5: cannot open the HDF5 file"));
  EXPECT_THAT(input_error_of([] { read_broad_hdf5(test::fixture("hdf5/corrupt_attribute_overread.hdf5")); }),
              HasSubstr("corrupt_attribute_overread.hdf5: no dataset 'imu_gyr'"));
#endif
}

TEST(HostileRecording, ImplausibleValuesAreDroppedAndCounted) {
  Recording rec;
  rec.source = "r.csv";
  for (int i = 0; i < 100; ++i) rec.time_s.push_back(0.01 * i);
  SensorSeries s;
  s.name = "pelvis";
  ImuSample ok;
  ok.acc_S = {0.0, 0.0, 9.81};
  ok.gyr_S = {0.1, 0.0, 0.0};
  s.samples.assign(100, ok);
  s.samples[10].gyr_S.x() = 1000.0;  // 1000 rad/s: no body-worn gyroscope measures that
  s.samples[20].acc_S.y() = 1e308;
  s.samples[30].acc_S.z() = -std::numeric_limits<double>::infinity();
  rec.sensors.push_back(s);
  const RecordingQuality q = screen_recording(rec);
  ASSERT_EQ(q.sensors.size(), 1u);
  EXPECT_EQ(q.sensors[0].out_of_range, 3u);
  EXPECT_EQ(q.sensors[0].dropped, 3u);
  for (int i : {10, 20, 30}) EXPECT_FALSE(rec.sensors[0].samples[i].has_inertial()) << i;
  EXPECT_TRUE(rec.sensors[0].samples[11].has_inertial());
  const auto w = quality_warnings(q);
  ASSERT_FALSE(w.empty());
  EXPECT_EQ(w[0], "pelvis: 3 samples beyond the plausible range (saturated or corrupt), dropped");

  // Overridable per channel: a 5000 deg/s gyroscope.
  PlausibleRanges wide;
  set_plausible_range(wide, "gyr=2000", "--plausible");
  EXPECT_DOUBLE_EQ(wide.gyr_radps, 2000.0);
  EXPECT_THAT(input_error_of([&] { set_plausible_range(wide, "gyro=1", "--plausible"); }),
              HasSubstr("--plausible gyro=1: expected acc=M/S2, gyr=RAD/S or mag=VALUE"));
  EXPECT_THAT(input_error_of([&] { set_plausible_range(wide, "acc=-1", "--plausible"); }), HasSubstr("positive"));
}

TEST(HostileRecording, GapsAndASilentMagnetometerAreReportedWithWhereAndHowMuch) {
  Recording rec;
  rec.source = "r.csv";
  for (int i = 0; i < 1000; ++i) rec.time_s.push_back(0.01 * i);
  ImuSample ok;
  ok.acc_S = {0.0, 0.0, 9.81};
  ok.gyr_S = {0.0, 0.0, 0.0};
  SensorSeries foot{"foot_r", false, std::vector<ImuSample>(1000, ok)};
  for (int i = 300; i < 500; ++i) foot.samples[i] = ImuSample{};  // 2 s lost, from t = 3 s
  SensorSeries pelvis{"pelvis", true, std::vector<ImuSample>(1000, ok)};  // mag columns, all NaN
  rec.sensors = {foot, pelvis};
  const RecordingQuality q = screen_recording(rec);
  EXPECT_EQ(q.sensors[0].dropped, 200u);
  EXPECT_NEAR(q.sensors[0].longest_gap_s, 2.0, 1e-9);
  EXPECT_NEAR(q.sensors[0].longest_gap_start_s, 2.99, 1e-9);
  EXPECT_TRUE(q.sensors[1].mag_missing);
  EXPECT_FALSE(q.sensors[0].mag_missing) << "no magnetometer columns: nothing was expected";
  const auto w = quality_warnings(q);
  EXPECT_THAT(w, ::testing::Contains("foot_r: no data for 2.00 s from t = 2.99 s"));
  EXPECT_THAT(w, ::testing::Contains("foot_r: 200 samples missing in all (20.0 %)"));
  EXPECT_THAT(w, ::testing::Contains("pelvis: the magnetometer gives no value at all"));
}

TEST(HostileOutput, ADeviceIsNeverReplacedEvenWithForce) {
  EXPECT_THAT(input_error_of([] { OutputFile("/dev/null", true); }),
              HasSubstr("/dev/null: exists and is not a regular file"));
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  test::TempDir dir;
  EXPECT_THAT(input_error_of([&] { check_can_write(dir.path().string(), true); }), HasSubstr("not a regular file"));
}

TEST(HostileOutput, ALegalLongNameIsWritten) {
  test::TempDir dir;
  const std::string path = dir.file(std::string(250, 'n') + ".csv");  // 254 characters: legal (NAME_MAX 255)
  Recording rec;
  rec.time_s = {0.0, 0.01};
  SensorSeries s{"pelvis", false, {}};
  ImuSample ok;
  ok.acc_S = {0.0, 0.0, 9.81};
  ok.gyr_S = {0.0, 0.0, 0.0};
  s.samples = {ok, ok};
  rec.sensors.push_back(s);
  write_recording_csv(rec, path);
  EXPECT_EQ(read_recording_csv(path).size(), 2u);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1u) << "no temporary left behind";
}

}  // namespace
}  // namespace mmocap
