// Write -> read returns the same values, for every reader (issue 14): the project's writers where there is one
// (recording, trajectory, body, BROAD HDF5, BVH export), else the format written here with every digit a double
// has (SENSORS.json, Xsens MT text, Vicon CSV, BVH text, x-io and gaitmap CSV, a column map and its CSV). Values
// are seeded random draws, not hand-picked.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <string>

#include "mmocap/io/body_json.hpp"
#include "mmocap/io/broad_hdf5.hpp"
#include "mmocap/io/bvh.hpp"
#include "mmocap/io/bvh_export.hpp"
#include "mmocap/io/foot_datasets.hpp"
#include "mmocap/io/mapped_csv.hpp"
#include "mmocap/io/recording_csv.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/io/vicon_csv.hpp"
#include "mmocap/io/xsens_mt.hpp"
#include "temp_dir.hpp"

namespace mmocap {
namespace {

constexpr int kRounds = 5;

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

Eigen::Quaterniond random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;
  return q;
}

// |a - b| within the relative precision of `digits` significant digits.
void expect_digits(double a, double b, int digits, const char* what) {
  EXPECT_NEAR(a, b, 0.5 * std::pow(10.0, 1 - digits) * std::max(std::abs(b), 1e-300) + 1e-300) << what;
}

TEST(RoundTrip, RecordingCsv) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> acc(-150.0, 150.0), gyr(-30.0, 30.0), mag(-60.0, 60.0);
  for (int round = 0; round < kRounds; ++round) {
    test::TempDir dir;
    Recording rec;
    const std::size_t n = 50 + 10 * static_cast<std::size_t>(round);
    for (std::size_t i = 0; i < n; ++i) rec.time_s.push_back(0.01 * static_cast<double>(i));
    for (const char* name : {"pelvis", "foot_r"}) {
      SensorSeries s{name, round % 2 == 0, {}};
      for (std::size_t i = 0; i < n; ++i) {
        ImuSample x;
        x.acc_S = {acc(rng), acc(rng), acc(rng)};
        x.gyr_S = {gyr(rng), gyr(rng), gyr(rng)};
        if (s.has_mag_channels) x.mag_S = {mag(rng), mag(rng), mag(rng)};
        if (i % 17 == 5) x = ImuSample{};  // a dropped sample stays dropped
        s.samples.push_back(x);
      }
      rec.sensors.push_back(s);
    }
    write_recording_csv(rec, dir.file("r.csv"));
    const Recording back = read_recording_csv(dir.file("r.csv"));
    ASSERT_EQ(back.size(), n);
    ASSERT_EQ(back.sensors.size(), rec.sensors.size());
    for (std::size_t k = 0; k < rec.sensors.size(); ++k) {
      EXPECT_EQ(back.sensors[k].has_mag_channels, rec.sensors[k].has_mag_channels);
      for (std::size_t i = 0; i < n; ++i) {
        EXPECT_DOUBLE_EQ(back.time_s[i], rec.time_s[i]);
        const ImuSample& a = back.sensors[k].samples[i];
        const ImuSample& b = rec.sensors[k].samples[i];
        ASSERT_EQ(a.has_inertial(), b.has_inertial()) << i;
        if (!b.has_inertial()) continue;
        for (int j = 0; j < 3; ++j) {
          expect_digits(a.acc_S[j], b.acc_S[j], 9, "acc");  // the writer's {:.9g}
          expect_digits(a.gyr_S[j], b.gyr_S[j], 9, "gyr");
          if (b.has_mag()) expect_digits(a.mag_S[j], b.mag_S[j], 9, "mag");
        }
      }
    }
  }
}

TEST(RoundTrip, TrajectoryCsv) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> pos(-20.0, 20.0);
  std::uniform_int_distribution<int> label(0, 3), missing(0, 7);
  for (int round = 0; round < kRounds; ++round) {
    test::TempDir dir;
    Trajectory t;
    for (int i = 0; i < 40; ++i) {
      t.time_s.push_back(0.01 * i);
      t.p_W_root.emplace_back(pos(rng), pos(rng), pos(rng));
      t.phase.push_back(static_cast<Phase>(label(rng)));
      t.support.push_back(static_cast<Support>(label(rng)));
      t.sensors_missing.push_back(static_cast<std::uint8_t>(missing(rng)));
      for (Side s : kSides) t.contact[index(s)].push_back(static_cast<std::uint8_t>(label(rng) % 2));
      for (auto& q : t.q_WB) q.push_back(random_unit(rng));
    }
    write_trajectory_csv(t, dir.file("t.csv"));
    const Trajectory back = read_trajectory_csv(dir.file("t.csv"));
    ASSERT_EQ(back.size(), t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      EXPECT_NEAR(back.time_s[i], t.time_s[i], 1e-9);
      EXPECT_LE((back.p_W_root[i] - t.p_W_root[i]).lpNorm<Eigen::Infinity>(), 0.5e-6 + 1e-12);  // {:.6f} m
      EXPECT_EQ(back.phase[i], t.phase[i]);
      EXPECT_EQ(back.support[i], t.support[i]);
      EXPECT_EQ(back.sensors_missing[i], t.sensors_missing[i]);
      for (Side s : kSides) EXPECT_EQ(back.contact[index(s)][i], t.contact[index(s)][i]);
      for (std::size_t s = 0; s < kSegmentCount; ++s) {
        EXPECT_LE((back.q_WB[s][i].coeffs() - t.q_WB[s][i].coeffs()).lpNorm<Eigen::Infinity>(), 1e-8);
      }
    }
  }
}

TEST(RoundTrip, BodyJsonIsExact) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u(0.0, 1.0), pos(-0.2, 0.2);
  for (int round = 0; round < kRounds; ++round) {
    test::TempDir dir;
    Body b;
    b.hip_width_m = 0.15 + 0.2 * u(rng);
    for (Side s : kSides) {
      b.leg(s).thigh_length_m = 0.3 + 0.3 * u(rng);
      b.leg(s).shank_length_m = 0.3 + 0.3 * u(rng);
      b.leg(s).foot.ankle_height_m = 0.05 + 0.1 * u(rng);
      b.leg(s).foot.length_m = 0.2 + 0.1 * u(rng);
      b.leg(s).foot.heel_to_ankle_m = 0.05 + 0.05 * u(rng);
      b.leg(s).foot.toe_yaw_rad = 0.5 * (u(rng) - 0.5);
    }
    for (Segment seg : kSegments) {
      b.sensor(seg).q_BS = random_unit(rng);
      b.sensor(seg).p_B_sensor = Eigen::Vector3d(pos(rng), pos(rng), pos(rng));
    }
    for (Side s : kSides) {  // a foot sensor on the foot: above the sole, below 0.3 m (the reader refuses others)
      b.sensor(foot(s)).p_B_sensor->z() = -0.04 + 0.18 * u(rng);
    }
    write_body_json(b, dir.file("b.json"));
    const Body back = read_body_json(dir.file("b.json"));
    EXPECT_EQ(back.hip_width_m, b.hip_width_m);
    for (Side s : kSides) {
      EXPECT_EQ(back.leg(s).thigh_length_m, b.leg(s).thigh_length_m);
      EXPECT_EQ(back.leg(s).shank_length_m, b.leg(s).shank_length_m);
      EXPECT_EQ(back.leg(s).foot.ankle_height_m, b.leg(s).foot.ankle_height_m);
      EXPECT_EQ(back.leg(s).foot.length_m, b.leg(s).foot.length_m);
      EXPECT_EQ(back.leg(s).foot.heel_to_ankle_m, b.leg(s).foot.heel_to_ankle_m);
      EXPECT_NEAR(back.leg(s).foot.toe_yaw_rad, b.leg(s).foot.toe_yaw_rad, 1e-15);  // through degrees
    }
    for (Segment seg : kSegments) {
      EXPECT_LE((back.sensor(seg).q_BS->coeffs() - b.sensor(seg).q_BS->coeffs()).lpNorm<Eigen::Infinity>(), 1e-15);
      EXPECT_EQ(*back.sensor(seg).p_B_sensor, *b.sensor(seg).p_B_sensor);
    }
  }
}

TEST(RoundTrip, SensorMapJson) {
  std::mt19937_64 rng(17);
  for (int round = 0; round < kRounds; ++round) {
    nlohmann::json sensors = nlohmann::json::object();
    std::vector<std::pair<std::string, Segment>> want;
    for (Segment seg : kSegments) {
      const std::string id = fmt::format("{:08X}", static_cast<std::uint32_t>(rng()));
      sensors[id] = std::string(name(seg));
      want.emplace_back(id, seg);
    }
    const double rate = 1.0 + static_cast<double>(rng() % 9999);
    const nlohmann::json root = {{"format", "xsens-mt"}, {"sensors", sensors}, {"rate_hz", rate}};
    const SensorMap map = parse_sensor_map_json(root.dump(), "S.json");
    ASSERT_EQ(map.sensors.size(), want.size());
    ASSERT_TRUE(map.rate_hz);
    EXPECT_EQ(*map.rate_hz, rate);
    for (const auto& [id, seg] : want) {
      bool found = false;
      for (const auto& e : map.sensors) found = found || (e.key == id && e.segment == seg);
      EXPECT_TRUE(found) << id;
    }
  }
}

TEST(RoundTrip, XsensMtTextIsExact) {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> acc(-150.0, 150.0), gyr(-30.0, 30.0), mag(-2.0, 2.0);
  for (int round = 0; round < kRounds; ++round) {
    test::TempDir dir;
    const std::string path = dir.file("t-000_00B40B91.txt");
    std::string text = "// Update Rate: 100.0Hz\nPacketCounter,SampleTimeFine,Acc_X,Acc_Y,Acc_Z,Gyr_X,Gyr_Y,Gyr_Z,"
                       "Mag_X,Mag_Y,Mag_Z,Quat_q0,Quat_q1,Quat_q2,Quat_q3\n";
    std::vector<ImuSample> want;
    std::vector<Eigen::Quaterniond> want_q;
    const auto first = static_cast<std::uint32_t>(rng() % 65536);
    for (std::uint32_t i = 0; i < 60; ++i) {
      ImuSample s;
      s.acc_S = {acc(rng), acc(rng), acc(rng)};
      s.gyr_S = {gyr(rng), gyr(rng), gyr(rng)};
      s.mag_S = {mag(rng), mag(rng), mag(rng)};
      const Eigen::Quaterniond q = random_unit(rng);
      text += fmt::format("{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
                          "{:.17g},{:.17g}\n",
                          (first + i) % 65536, 1000000 + 100 * i, s.acc_S.x(), s.acc_S.y(), s.acc_S.z(), s.gyr_S.x(),
                          s.gyr_S.y(), s.gyr_S.z(), s.mag_S.x(), s.mag_S.y(), s.mag_S.z(), q.w(), q.x(), q.y(), q.z());
      want.push_back(s);
      want_q.push_back(q);
    }
    write_text(path, text);
    SensorMap map;
    map.source = "S.json";
    map.sensors.push_back({"00B40B91", Segment::pelvis});
    const XsensMtRecording x = read_xsens_mt({path}, map);
    ASSERT_EQ(x.recording.size(), want.size());
    ASSERT_EQ(x.onboard.size(), 1u);
    EXPECT_TRUE(x.time_from_sample_time_fine);
    for (std::size_t i = 0; i < want.size(); ++i) {
      EXPECT_NEAR(x.recording.time_s[i], 0.01 * static_cast<double>(i), 1e-12);
      const ImuSample& a = x.recording.sensors[0].samples[i];
      EXPECT_EQ(a.acc_S, want[i].acc_S);
      EXPECT_EQ(a.gyr_S, want[i].gyr_S);
      EXPECT_EQ(a.mag_S, want[i].mag_S);
      EXPECT_LE((x.onboard[0].q_ES[i].coeffs() - want_q[i].coeffs()).lpNorm<Eigen::Infinity>(), 1e-15);
    }
  }
}

TEST(RoundTrip, ViconCsvIsExact) {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> pos(-5.0, 5.0);
  for (int round = 0; round < kRounds; ++round) {
    test::TempDir dir;
    std::string text = "// fs=100  nSamples=30\n// posUnit=m\nLFEP_1,LFEP_2,LFEP_3,qRPV_1,qRPV_2,qRPV_3,qRPV_4\n";
    std::vector<Eigen::Vector3d> want_p;
    std::vector<Eigen::Quaterniond> want_q;
    for (int i = 0; i < 30; ++i) {
      const Eigen::Vector3d p(pos(rng), pos(rng), pos(rng));
      const Eigen::Quaterniond q = random_unit(rng);
      text += fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", p.x(), p.y(), p.z(), q.w(),
                          q.x(), q.y(), q.z());
      want_p.push_back(p);
      want_q.push_back(q);
    }
    write_text(dir.file("v.csv"), text);
    const ViconCsv v = read_vicon_csv(dir.file("v.csv"));
    ASSERT_EQ(v.size(), want_p.size());
    EXPECT_EQ(v.rate_hz, 100.0);
    for (std::size_t i = 0; i < want_p.size(); ++i) {
      EXPECT_EQ(v.points.at("LFEP")[i], want_p[i]);
      EXPECT_LE((v.rotations.at("qRPV")[i].coeffs() - want_q[i].coeffs()).lpNorm<Eigen::Infinity>(), 1e-15);
    }
  }
}

TEST(RoundTrip, BvhTextIsExact) {
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> value(-180.0, 180.0);
  for (int round = 0; round < kRounds; ++round) {
    std::string text =
        "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
        "Yrotation\n  JOINT LeftHip\n  {\n    OFFSET 10 0 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
        "    End Site\n    {\n      OFFSET 0 -40 0\n    }\n  }\n}\nMOTION\nFrames: 20\nFrame Time: 0.008333333\n";
    std::vector<double> want;
    for (int f = 0; f < 20; ++f) {
      for (int c = 0; c < 9; ++c) {
        want.push_back(value(rng));
        text += fmt::format("{}{:.17g}", c == 0 ? "" : " ", want.back());
      }
      text += "\n";
    }
    const BvhClip clip = parse_bvh(text, "r.bvh");
    EXPECT_EQ(clip.frame_count(), 20u);
    EXPECT_EQ(clip.frame_time_s, 0.008333333);
    EXPECT_EQ(clip.values, want);
  }
}

TEST(RoundTrip, BvhExportReadsBackAsTheSameOrientations) {
  std::mt19937_64 rng(21);
  Trajectory t;
  for (int i = 0; i < 20; ++i) {
    t.time_s.push_back(0.01 * i);
    t.p_W_root.emplace_back(0.01 * i, 0.002 * i, 0.0);
    for (auto& q : t.q_WB) q.push_back(random_unit(rng));
  }
  const Body body;
  const BvhClip clip = parse_bvh(make_bvh(t, body, "t.csv"), "t.bvh");
  ASSERT_EQ(clip.frame_count(), t.size());
  const BvhAxes axes = yup_axes(BvhLengthUnit::metre);
  const std::array<std::string, kSegmentCount> joints = {"pelvis", "thigh_l", "shank_l", "foot_l",
                                                         "thigh_r", "shank_r", "foot_r"};
  for (std::size_t f = 0; f < clip.frame_count(); ++f) {
    const auto poses = calc_global_poses(clip, f);
    for (Segment seg : kSegments) {
      const auto q_WJ = to_world(poses[clip.require_joint(joints[index(seg)])], axes).q_WJ;
      // J has F's axes at rest, B has W's: q_WB = q_WJ * q_WF^-1 (the export's convention, io/bvh_export.hpp).
      const Eigen::Quaterniond q_WB = q_WJ * axes.q_WF.conjugate();
      EXPECT_LT(q_WB.angularDistance(t.q_WB[index(seg)][f]), 1e-5) << "frame " << f << " " << joints[index(seg)];
    }
  }
}

TEST(RoundTrip, BroadHdf5IsExact) {
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> v(-20.0, 20.0);
  for (int round = 0; round < kRounds; ++round) {
    test::TempDir dir;
    BroadTrial trial;
    trial.rate_hz = 286.0;
    for (int i = 0; i < 100; ++i) {
      trial.time_s.push_back(i / trial.rate_hz);
      ImuSample s;
      s.acc_S = {v(rng), v(rng), v(rng)};
      s.gyr_S = {v(rng), v(rng), v(rng)};
      s.mag_S = {v(rng), v(rng), v(rng)};
      trial.samples.push_back(s);
      trial.q_ES_opt.push_back(random_unit(rng));
      trial.movement.push_back(static_cast<std::uint8_t>(rng() % 2));
    }
    write_broad_hdf5(trial, dir.file("t.hdf5"));
    const BroadTrial back = read_broad_hdf5(dir.file("t.hdf5"));
    EXPECT_EQ(back.rate_hz, trial.rate_hz);
    ASSERT_EQ(back.samples.size(), trial.samples.size());
    for (std::size_t i = 0; i < trial.samples.size(); ++i) {
      EXPECT_EQ(back.samples[i].acc_S, trial.samples[i].acc_S);
      EXPECT_EQ(back.samples[i].gyr_S, trial.samples[i].gyr_S);
      EXPECT_EQ(back.samples[i].mag_S, trial.samples[i].mag_S);
      EXPECT_LE((back.q_ES_opt[i].coeffs() - trial.q_ES_opt[i].coeffs()).lpNorm<Eigen::Infinity>(), 1e-15);
      EXPECT_EQ(back.movement[i], trial.movement[i]);
    }
  }
}

// Values in the files' units (g, deg/s, ...) written with every digit; read back in SI they are the same values times
// the unit's scale, turned by the map's axes (one rounding of a product: a relative 1e-15).
void expect_scaled(const Eigen::Vector3d& back, const Eigen::Vector3d& want, const char* what) {
  EXPECT_LE((back - want).lpNorm<Eigen::Infinity>(), 1e-15 * std::max(1.0, want.lpNorm<Eigen::Infinity>())) << what;
}

TEST(RoundTrip, XioGaitTrackingCsv) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> acc_g(-15.0, 15.0), gyr_dps(-1900.0, 1900.0), step(0.002, 0.003);
  constexpr double kDeg = std::numbers::pi / 180.0;
  for (int round = 0; round < kRounds; ++round) {
    test::TempDir dir;
    std::string text = "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),"
                       "Accelerometer Y (g),Accelerometer Z (g)\n";
    std::vector<double> want_t;
    std::vector<ImuSample> want;
    double t = 10.0 * static_cast<double>(round);
    for (int i = 0; i < 80; ++i) {
      t += step(rng);
      const Eigen::Vector3d g(gyr_dps(rng), gyr_dps(rng), gyr_dps(rng)), a(acc_g(rng), acc_g(rng), acc_g(rng));
      const std::string row = fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", t, g.x(), g.y(),
                                          g.z(), a.x(), a.y(), a.z());
      text += row;
      if (i % 9 == 4) text += row;  // a packet logged twice: dropped
      ImuSample s;
      s.acc_S = a * 9.80665;
      s.gyr_S = g * kDeg;
      want_t.push_back(t);
      want.push_back(s);
    }
    write_text(dir.file("walk.csv"), text);
    EXPECT_EQ(sniff_foot_dataset(dir.file("walk.csv")), FootDataset::xio);
    const Recording back = read_mapped_csv(dir.file("walk.csv"), xio_gait_tracking_map());
    ASSERT_EQ(back.size(), want.size());
    ASSERT_EQ(back.sensors.size(), 1u);
    EXPECT_EQ(back.sensors[0].name, "foot_r");
    for (std::size_t i = 0; i < want.size(); ++i) {
      EXPECT_EQ(back.time_s[i], want_t[i]);
      expect_scaled(back.sensors[0].samples[i].acc_S, want[i].acc_S, "acc");
      expect_scaled(back.sensors[0].samples[i].gyr_S, want[i].gyr_S, "gyr");
    }
  }
}

TEST(RoundTrip, GaitmapCsv) {
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> acc(-150.0, 150.0), gyr_dps(-1900.0, 1900.0);
  constexpr double kDeg = std::numbers::pi / 180.0;
  for (int round = 0; round < kRounds; ++round) {
    test::TempDir dir;
    // gaitmap's layout: the sides interleaved per column, a row index first.
    std::string text = "sensor,left_sensor,right_sensor,left_sensor,right_sensor,left_sensor,right_sensor,left_sensor,"
                       "right_sensor,left_sensor,right_sensor,left_sensor,right_sensor\n"
                       "axis,acc_x,acc_x,acc_y,acc_y,acc_z,acc_z,gyr_x,gyr_x,gyr_y,gyr_y,gyr_z,gyr_z\n";
    std::array<std::vector<ImuSample>, 2> want;  // left, right
    for (int i = 0; i < 70; ++i) {
      std::array<Eigen::Vector3d, 2> a, g;
      for (int side = 0; side < 2; ++side) {
        a[side] = {acc(rng), acc(rng), acc(rng)};
        g[side] = {gyr_dps(rng), gyr_dps(rng), gyr_dps(rng)};
      }
      text += fmt::format("{}", i);
      for (int k = 0; k < 3; ++k) text += fmt::format(",{:.17g},{:.17g}", a[0][k], a[1][k]);
      for (int k = 0; k < 3; ++k) text += fmt::format(",{:.17g},{:.17g}", g[0][k], g[1][k]);
      text += "\n";
      for (int side = 0; side < 2; ++side) {
        ImuSample s;
        s.acc_S = a[side];
        s.gyr_S = g[side] * kDeg;
        want[side].push_back(s);
      }
    }
    write_text(dir.file("imu.csv"), text);
    EXPECT_EQ(sniff_foot_dataset(dir.file("imu.csv")), FootDataset::gaitmap);
    const Recording back = read_mapped_csv(dir.file("imu.csv"), gaitmap_map());
    ASSERT_EQ(back.size(), want[0].size());
    for (int side = 0; side < 2; ++side) {
      const SensorSeries* s = back.find(side == 0 ? "foot_l" : "foot_r");
      ASSERT_NE(s, nullptr);
      for (std::size_t i = 0; i < want[side].size(); ++i) {
        EXPECT_EQ(back.time_s[i], static_cast<double>(i) / 204.8);
        EXPECT_EQ(s->samples[i].acc_S, want[side][i].acc_S);  // m/s^2 in the file: exact
        expect_scaled(s->samples[i].gyr_S, want[side][i].gyr_S, "gyr");
      }
    }
  }
}

TEST(RoundTrip, ColumnMapAndItsCsv) {
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<double> acc_g(-15.0, 15.0), gyr(-30.0, 30.0), mag(-60.0, 60.0);
  // Every rotation the axes key can express, one per round, with its matrix (sensor axis k = sign * file axis).
  const std::array<std::pair<const char*, Eigen::Matrix3d>, kRounds> axes = {{
      {R"(["x", "y", "z"])", Eigen::Matrix3d::Identity()},
      {R"(["y", "-x", "z"])", (Eigen::Matrix3d() << 0, 1, 0, -1, 0, 0, 0, 0, 1).finished()},
      {R"(["-x", "-y", "z"])", (Eigen::Matrix3d() << -1, 0, 0, 0, -1, 0, 0, 0, 1).finished()},
      {R"(["z", "x", "y"])", (Eigen::Matrix3d() << 0, 0, 1, 1, 0, 0, 0, 1, 0).finished()},
      {R"(["x", "-z", "y"])", (Eigen::Matrix3d() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished()},
  }};
  for (int round = 0; round < kRounds; ++round) {
    test::TempDir dir;
    const ColumnMap map = parse_column_map_json(
        std::string(R"({"format": "csv-columns", "time": {"column": "stamp", "unit": "ms"}, "rate_hz": 50,)") +
            R"("sensors": {"shank_l": {"acc": ["a1", "a2", "a3"], "acc_unit": "g", "gyr": ["w1", "w2", "w3"],)" +
            R"("gyr_unit": "rad/s", "mag": ["m1", "m2", "m3"], "mag_unit": "any", "axes": )" + axes[round].first +
            "}}}",
        "map.json");
    std::string text = "# a logger's comment\nstamp,w1,w2,w3,m1,m2,m3,a1,a2,a3\n";
    std::vector<ImuSample> want;
    for (int i = 0; i < 60; ++i) {
      const Eigen::Vector3d a(acc_g(rng), acc_g(rng), acc_g(rng)), g(gyr(rng), gyr(rng), gyr(rng)),
          m(mag(rng), mag(rng), mag(rng));
      text += fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", 20 * i,
                          g.x(), g.y(), g.z(), m.x(), m.y(), m.z(), a.x(), a.y(), a.z());
      ImuSample s;
      s.acc_S = axes[round].second * a * 9.80665;
      s.gyr_S = axes[round].second * g;
      s.mag_S = axes[round].second * m;
      want.push_back(s);
    }
    write_text(dir.file("log.csv"), text);
    const Recording back = read_mapped_csv(dir.file("log.csv"), map);
    ASSERT_EQ(back.size(), want.size());
    const SensorSeries* s = back.find("shank_l");
    ASSERT_NE(s, nullptr);
    EXPECT_TRUE(s->has_mag_channels);
    for (std::size_t i = 0; i < want.size(); ++i) {
      EXPECT_NEAR(back.time_s[i], 0.02 * static_cast<double>(i), 1e-15);
      expect_scaled(s->samples[i].acc_S, want[i].acc_S, "acc");
      EXPECT_EQ(s->samples[i].gyr_S, want[i].gyr_S);  // a signed permutation: exact
      EXPECT_EQ(s->samples[i].mag_S, want[i].mag_S);
    }
  }
}

}  // namespace
}  // namespace mmocap
