// The real walk, end to end: neura-s02's Xsens exports, calibrated from the recording itself, our own
// orientation filters, the estimate against the Vicon root with the alignment (start + one best constant
// yaw), beside Xsens MVN's own estimate of the same walk read from its BVH and aligned the same way.

#include <gtest/gtest.h>

#include <cstdio>

#include "mmocap/calibration/mounting.hpp"
#include "mmocap/evaluation/metrics.hpp"
#include "mmocap/io/body_json.hpp"
#include "mmocap/io/recording_input.hpp"
#include "mmocap/io/trajectory_input.hpp"
#include "mmocap/pipeline/estimate.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

const std::string kData = test::shared_data("neura-s02");
const std::string kExample = test::examples("neura-s02");

struct Walk {
  Recording rec;
  Body body;
  Trajectory vicon;
};

const Walk& walk() {
  static const Walk w = [] {
    Walk out;
    out.rec = read_recording_input({{kData + "/rawimu-mt"}, RecordingFormat::xsens_mt, kExample + "/SENSORS.json", {}});
    out.body = complete_mountings(read_body_json(kExample + "/BODY.json"), out.rec);
    out.vicon = read_trajectory_input({kData + "/vicon/S02-Trial-Walk-1.csv", TrajectoryFormat::vicon_csv, {}});
    return out;
  }();
  return w;
}

double horizontal_rmse(const Trajectory& t) {
  return evaluation::evaluate(t, walk().vicon, evaluation::Alignment::start_yaw).rmse_horizontal_m;
}

double mvn_rmse() {
  return horizontal_rmse(
      read_trajectory_input({kData + "/xsens/S02-Trial-Walk-1.bvh", TrajectoryFormat::bvh, mvn_neura_s02_options()}));
}

TEST(NeuraS02SharedData, ReanchoredOnTheFeetBeatsXsensMvn) {
  MMOCAP_NEEDS_SHARED_DATA();
  const auto both = pipeline::estimate_both(walk().rec, walk().body);
  const double mvn = mvn_rmse();
  const double paper = horizontal_rmse(both.paper);
  const double zupt = horizontal_rmse(both.zupt);
  const double integration = horizontal_rmse(both.int_baseline);
  RecordProperty("mvn_m", std::to_string(mvn));
  RecordProperty("paper_m", std::to_string(paper));
  RecordProperty("zupt_m", std::to_string(zupt));
  std::printf("horizontal RMSE vs Vicon: zupt %.3f m, paper %.3f m, INT %.3f m, Xsens MVN %.3f m\n", zupt, paper,
              integration, mvn);
  EXPECT_NEAR(mvn, 0.134, 0.001);  // the figure for MVN
  EXPECT_LT(zupt, mvn);            // the target
  EXPECT_LT(zupt, 0.5 * paper);    // the feet's strapdowns take out most of the chain's short steps
  EXPECT_GT(integration, 10 * paper);
}

TEST(NeuraS02SharedData, PerSensorHeadingIsWhatMakesTheChainWork) {
  MMOCAP_NEEDS_SHARED_DATA();
  // The floor turns each leg sensor's magnetometer heading by its own constant: one common earth frame (the
  // pelvis') puts those turns into the legs. The joints' heading check (kinematics/joint_heading.hpp) turns back
  // the one that is more than a quarter turn off (the left shank's, 177 deg), not the feet's 50 deg.
  pipeline::EstimateOptions common;
  common.params.heading = kinematics::HeadingReference::pelvis;
  pipeline::EstimateOptions common_unchecked = common;
  common_unchecked.params.joint_heading.max_agree_rad = 4.0;  // off
  const double per_sensor = horizontal_rmse(pipeline::estimate(walk().rec, walk().body));
  const double pelvis = horizontal_rmse(pipeline::estimate(walk().rec, walk().body, common_unchecked));
  const double pelvis_checked = horizontal_rmse(pipeline::estimate(walk().rec, walk().body, common));
  std::printf("paper method: per-sensor heading %.3f m, pelvis heading for all %.3f m (%.3f m with the joints' check)\n",
              per_sensor, pelvis, pelvis_checked);
  EXPECT_LT(per_sensor, 0.5 * pelvis);
  EXPECT_LT(pelvis_checked, 0.5 * pelvis);
}

}  // namespace
}  // namespace mmocap
