#include "mmocap/io/body_json.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "mmocap/core/error.hpp"
#include "input_error.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

using test::fixture;
using ::testing::HasSubstr;

// The message of the InputError that reading fixture `name` throws.
std::string read_error(const std::string& name) {
  return test::input_error_of([&] { read_body_json(fixture(name)); });
}

TEST(BodyJson, ReadsLengthsAndMountings) {
  const Body body = read_body_json(fixture("body_valid.json"));
  EXPECT_DOUBLE_EQ(body.hip_width_m, 0.22);
  EXPECT_DOUBLE_EQ(body.leg(Side::left).thigh_length_m, 0.45);
  EXPECT_DOUBLE_EQ(body.leg(Side::right).thigh_length_m, 0.46);
  EXPECT_DOUBLE_EQ(body.leg(Side::right).shank_length_m, 0.42);
  EXPECT_DOUBLE_EQ(body.leg(Side::left).foot.heel_to_ankle_m, 0.25 * 0.25) << "default: a quarter of the length";
  EXPECT_DOUBLE_EQ(body.leg(Side::right).foot.heel_to_ankle_m, 0.06);
  ASSERT_TRUE(body.sensor(Segment::pelvis).q_BS.has_value());
  EXPECT_TRUE(body.sensor(Segment::pelvis).p_B_sensor->isApprox(Eigen::Vector3d(-0.10, 0, 0.06)));
  ASSERT_TRUE(body.sensor(Segment::thigh_l).q_BS.has_value());
  EXPECT_NEAR(body.sensor(Segment::thigh_l).q_BS->norm(), 1.0, 1e-12) << "normalised on reading";
  EXPECT_FALSE(body.sensor(Segment::foot_r).q_BS.has_value()) << "left to calibration";
  EXPECT_FALSE(body.has_all_mountings());
  // The default position of a thigh sensor is mid-segment.
  EXPECT_TRUE(sensor_position(body, Segment::thigh_r).isApprox(Eigen::Vector3d(0, 0, -0.23)));
}

TEST(BodyJson, ErrorsNameTheKey) {
  EXPECT_THAT(read_error("body_unknown_key.json"),
              HasSubstr("body_unknown_key.json: 'segments.thigh_l.lenght': unknown key (expected one of: length)"));
  EXPECT_THAT(read_error("body_negative_length.json"),
              HasSubstr("'segments.shank_l.length': expected a positive length in metres, found -0.43"));
  EXPECT_THAT(read_error("body_zero_length.json"),
              HasSubstr("'segments.thigh_r.length': expected a positive length in metres, found 0"));
  EXPECT_THAT(read_error("body_not_unit.json"),
              HasSubstr("'sensors.thigh_l.q_segment_sensor': expected a unit quaternion [w, x, y, z], found norm 1.063"));
  EXPECT_THAT(read_error("body_bad_json.json"), HasSubstr("body_bad_json.json: invalid JSON: parse error at line 4"));
}

TEST(BodyJson, ADefaultFootSensorSitsAboveTheMiddleOfATurnedSole) {
  Body body;
  body.leg(Side::left).foot.toe_yaw_rad = 0.3;
  const double mid = 0.5 * 0.25 - 0.0625;  // from the ankle to the middle of the sole, along the foot
  EXPECT_TRUE(sensor_position(body, Segment::foot_l).isApprox(Eigen::Vector3d(mid * std::cos(0.3), mid * std::sin(0.3), 0)));
  EXPECT_TRUE(sensor_position(body, Segment::foot_r).isApprox(Eigen::Vector3d(mid, 0, 0)));
}

TEST(BodyJson, ToeYawIsInDegreesAndBounded) {
  const std::string seg = R"("pelvis": {"hip_width": 0.2}, "thigh_l": {"length": 0.45}, "shank_l": {"length": 0.43},
      "thigh_r": {"length": 0.45}, "shank_r": {"length": 0.43}, "foot_r": {"ankle_height": 0.08, "length": 0.25},)";
  const Body body = parse_body_json(
      "{\"segments\": {" + seg + R"("foot_l": {"ankle_height": 0.08, "length": 0.25, "toe_yaw_deg": 20}}})", "b.json");
  EXPECT_NEAR(body.leg(Side::left).foot.toe_yaw_rad, 20.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_EQ(body.leg(Side::right).foot.toe_yaw_rad, 0.0);
  try {
    parse_body_json("{\"segments\": {" + seg + R"("foot_l": {"ankle_height": 0.08, "length": 0.25, "toe_yaw_deg": 95}}})",
                    "b.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'segments.foot_l.toe_yaw_deg': expected a number of degrees between -90 and 90"));
  }
}

TEST(BodyJson, RejectsMissingSegmentAndUnknownTopLevelKey) {
  EXPECT_THAT(
      [] {
        try {
          parse_body_json(R"({"segments": {"pelvis": {"hip_width": 0.2}}})", "b.json");
        } catch (const InputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("b.json: 'segments.thigh_l': missing"));
  try {
    parse_body_json(R"({"segment": {}})", "c.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("c.json: 'segment': unknown key"));
  }
}

TEST(BodyJson, RoundTrip) {
  test::TempDir dir;
  Body body = read_body_json(fixture("body_valid.json"));
  body.sensor(Segment::foot_r).q_BS = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  body.leg(Side::right).foot.toe_yaw_rad = -0.35;
  write_body_json(body, dir.file("b.json"));
  const Body back = read_body_json(dir.file("b.json"));
  EXPECT_DOUBLE_EQ(back.hip_width_m, body.hip_width_m);
  for (Side s : kSides) {
    EXPECT_DOUBLE_EQ(back.leg(s).thigh_length_m, body.leg(s).thigh_length_m);
    EXPECT_DOUBLE_EQ(back.leg(s).shank_length_m, body.leg(s).shank_length_m);
    EXPECT_DOUBLE_EQ(back.leg(s).foot.length_m, body.leg(s).foot.length_m);
    EXPECT_DOUBLE_EQ(back.leg(s).foot.heel_to_ankle_m, body.leg(s).foot.heel_to_ankle_m);
    EXPECT_NEAR(back.leg(s).foot.toe_yaw_rad, body.leg(s).foot.toe_yaw_rad, 1e-12);
  }
  for (Segment seg : kSegments) {
    ASSERT_EQ(back.sensor(seg).q_BS.has_value(), body.sensor(seg).q_BS.has_value()) << name(seg);
    if (body.sensor(seg).q_BS) {
      EXPECT_TRUE(back.sensor(seg).q_BS->isApprox(*body.sensor(seg).q_BS, 1e-12));
    }
  }
}

}  // namespace
}  // namespace mmocap
