// BVH mode (mmocap simulate --bvh): the root path is the clip's, segment lengths are constant, contacts and
// phases follow from the clip's kinematics (docs/SIMULATOR.md), and the segment frames do not spin.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "mmocap/core/physics.hpp"
#include "mmocap/io/bvh.hpp"
#include "mmocap/io/bvh_legs.hpp"
#include "mmocap/simulation/bvh_motion.hpp"
#include "mmocap/simulation/track.hpp"
#include "mmocap/simulation/simulate.hpp"
#include "test_paths.hpp"

namespace mmocap::sim {
namespace {

// BVH mode: the root path is the clip's (hip midpoint) to 1 mm; lengths are constant; the signals are sane.
// The CMU cgspeed clips (ASF units, a T-pose in frame 0, starting in motion) as well as the walks; 09_03's
// last four frames are a capture glitch and are cut with --bvh-end's option.
TEST(BvhModeSharedData, ReproducesTheClipsRootPath) {
  MMOCAP_NEEDS_SHARED_DATA();
  struct Clip {
    const char* file;
    std::optional<std::size_t> end_frame;
    double min_travel_m;  // horizontal distance from start to end, at least
    // The pelvis' specific force stays below this, m/s^2: the walks' is that of walking; the runs and jumps
    // keep the spikes of their markers at push-offs and landings (the root keeps to the clip's within 0.8 mm),
    // up to 210 m/s^2 for a sample (docs/SIMULATOR.md).
    double max_pelvis_f;
    std::size_t max_glitches;
  };
  for (const Clip& c : {Clip{"cmu_16_15_walk.bvh", {}, 2.0, 40.0, 0},
                        Clip{"cmu_131_01_start_walk_stop_meters.bvh", {}, 2.0, 40.0, 1},
                        Clip{"cmu_16_35_run.bvh", {}, 3.0, 250.0, 0}, Clip{"cmu_09_03_run.bvh", 125, 2.5, 250.0, 1},
                        Clip{"cmu_16_06_forward_jump.bvh", {}, 1.0, 250.0, 2},
                        Clip{"cmu_83_45_hop_forward.bvh", {}, 0.3, 250.0, 10}}) {
    const std::string path = test::shared_data("bvh/") + c.file;
    const BvhClip raw = read_bvh(path);
    const auto legs = find_bvh_legs(raw);
    const double mpu = infer_metres_per_unit(raw, legs);
    const std::size_t first = first_frame_is_tpose(raw, legs, mpu) ? 1 : 0;
    const BvhClip clip = bvh_frames(raw, first, c.end_frame.value_or(raw.frame_count()));
    SimulationConfig cfg;
    cfg.bvh_path = path;
    cfg.bvh.end_frame = c.end_frame;
    cfg.rate_hz = 1.0 / clip.frame_time_s;  // samples fall on frames once the clip runs at its own speed
    const Simulation sim = simulate(cfg);
    // The clip's root (hip midpoint) in W axes and metres, from its first position; the simulator turns W about
    // Z so that the subject faces X at the first frame: undo that with the first frame's hip line.
    const BvhAxes axes{q_zup_from_yup(), mpu};
    std::vector<Eigen::Vector3d> ref;
    Eigen::Vector3d left = Eigen::Vector3d::Zero();
    for (std::size_t f = 0; f < clip.frame_count(); ++f) {
      const auto w = to_world(calc_global_poses(clip, f), axes);
      ref.push_back(0.5 * (w[legs[0].hip].p_W + w[legs[1].hip].p_W));
      if (f == 0) left = w[legs[0].hip].p_W - w[legs[1].hip].p_W;
    }
    // Single-frame glitches (one in 09_03 and in 131_01, a few in the jumps) are replaced by their neighbours'
    // mean.
    const auto glitches = bvh_glitch_frames(ref, clip.frame_time_s);
    for (std::size_t f : glitches) ref[f] = 0.5 * (ref[f - 1] + ref[f + 1]);
    EXPECT_LE(glitches.size(), c.max_glitches) << c.file;
    for (std::size_t f : glitches) std::printf("%s: glitch at frame %zu (of the clip used)\n", c.file, f);
    const double heading = std::atan2(left.y(), left.x()) - 0.5 * std::numbers::pi;
    const Eigen::AngleAxisd yaw(-heading, Eigen::Vector3d::UnitZ());
    // The clock holds and eases where a foot is down (BvhClock): the truth starts at its first held frame.
    const BvhClock& clock = *bvh_clock(sim.plan);
    const double f_begin = clock.begin_s / clip.frame_time_s;
    ASSERT_NEAR(f_begin, std::round(f_begin), 1e-9) << c.file;
    const Eigen::Vector3d ref0 = ref[static_cast<std::size_t>(std::lround(f_begin))];
    const double offset = kBvhHold_s + 0.5 * clock.ease_in_s - clock.begin_s;  // clip time = t - offset in the middle
    double worst = 0.0, sum_sq = 0.0;
    std::size_t compared = 0;
    for (std::size_t i = 0; i < sim.truth.size(); ++i) {
      const double t = sim.truth.time_s[i];
      const double tc = t - offset;
      if (t < kBvhHold_s + clock.ease_in_s || t > clock.end_of_clip_s() - clock.ease_out_s) continue;
      // The clip's root at the clip time (between frames: linear, far below a millimetre at 120 Hz).
      const double tcl = clock.clip_time(t);
      const auto f = std::min(static_cast<std::size_t>(tcl / clip.frame_time_s), clip.frame_count() - 2);
      const double w = tcl / clip.frame_time_s - static_cast<double>(f);
      const Eigen::Vector3d expected = (1.0 - w) * (ref[f] - ref0) + w * (ref[f + 1] - ref0);
      ASSERT_NEAR(tcl, tc, 1e-9);
      const double e = (sim.truth.p_W_root[i] - yaw * expected).norm();
      worst = std::max(worst, e);
      sum_sq += e * e;
      ++compared;
    }
    EXPECT_GT(compared, 60u) << c.file;
    // The other joints are low-passed at 10 Hz against the markers' millimetre jitter; the root is kept within
    // kBvhRootTolerance_m (0.8 mm) of the clip at every frame, so 1 mm holds at worst.
    const double rms = std::sqrt(sum_sq / static_cast<double>(compared));
    EXPECT_LT(rms, 1e-3) << c.file;
    EXPECT_LT(worst, 1e-3) << c.file;
    // Still and upright-facing at the start, a plausible motion after.
    const auto& acc = sim.recording.sensors[0].samples;
    double f_max = 0.0;
    for (const auto& s : acc) {
      ASSERT_TRUE(s.has_inertial());
      f_max = std::max(f_max, s.acc_S.norm());
    }
    EXPECT_LT(f_max, c.max_pelvis_f) << c.file;
    EXPECT_GT(f_max, 10.5) << c.file;
    const Eigen::Vector3d travelled = sim.truth.p_W_root.back();
    EXPECT_GT(travelled.head<2>().norm(), c.min_travel_m) << c.file;
    EXPECT_GT(travelled.x(), 0.8 * travelled.head<2>().norm()) << c.file << ": moves along X";
    std::printf("%s: root path off the clip's by %.2e m RMS, %.2e m at worst over %zu samples; moved %.2f m, "
                "pelvis specific force up to %.1f m/s^2\n",
                c.file, rms, worst, compared, travelled.head<2>().norm(), f_max);
  }
}

TEST(BvhModeSharedData, SegmentLengthsConstant) {
  MMOCAP_NEEDS_SHARED_DATA();
  SimulationConfig cfg;
  cfg.bvh_path = test::shared_data("bvh/cmu_16_15_walk.bvh");
  const Simulation sim = simulate(cfg);
  for (double t = 0.0; t < sim.plan.duration_s; t += 0.05) {
    const BodyState st = evaluate(sim.plan, sim.true_body, t);
    for (Side side : kSides) {
      const double th = (st.p_W_origin[index(thigh(side))] - st.p_W_origin[index(shank(side))]).norm();
      const double sh = (st.p_W_origin[index(shank(side))] - st.p_W_origin[index(foot(side))]).norm();
      ASSERT_NEAR(th, sim.true_body.leg(side).thigh_length_m, 1e-6);
      ASSERT_NEAR(sh, sim.true_body.leg(side).shank_length_m, 1e-6);
      // The thigh vector hip -> knee is [0, 0, -L] in B.
      const Eigen::Vector3d v_B = st.q_WB[index(thigh(side))].conjugate() *
                                  (st.p_W_origin[index(shank(side))] - st.p_W_origin[index(thigh(side))]);
      ASSERT_LT((v_B - Eigen::Vector3d(0, 0, -th)).norm(), 1e-9);
    }
  }
}

}  // namespace
}  // namespace mmocap::sim


namespace mmocap::sim {
namespace {

const char* const kWalk = "cmu_16_15_walk.bvh";
const char* const kStartWalkStop = "cmu_131_01_start_walk_stop_meters.bvh";

Simulation simulate_clip(const char* file) {
  SimulationConfig cfg;
  cfg.bvh_path = test::shared_data("bvh/") + file;
  return simulate(cfg);
}

struct SupportRun {
  Support support;
  std::size_t begin, end;  // samples [begin, end)
};

std::vector<SupportRun> support_runs(const Trajectory& tr, std::size_t from, std::size_t to) {
  std::vector<SupportRun> runs;
  for (std::size_t i = from; i < to; ++i) {
    if (runs.empty() || runs.back().support != tr.support[i]) runs.push_back({tr.support[i], i, i});
    runs.back().end = i + 1;
  }
  return runs;
}

// A synthetic clip at 120 Hz: straight legs hanging from the hips (ankle 7 cm above the toe tip, ball 2 cm),
// the root `lift(t)` metres above its standing height.
std::string write_clip(const std::string& name, double duration_s, const std::function<double(double)>& lift) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream o(path);
  o << std::setprecision(10);
  o << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
       "Yrotation\n";
  for (const char* side : {"Left", "Right"}) {
    const std::string s = side;
    const char* rot = "CHANNELS 3 Zrotation Xrotation Yrotation\n";
    o << "JOINT " << s << "Hip\n{\nOFFSET " << (s == "Left" ? 0.1 : -0.1) << " 0 0\n" << rot;
    o << "JOINT " << s << "Knee\n{\nOFFSET 0 -0.45 0\n" << rot;
    o << "JOINT " << s << "Ankle\n{\nOFFSET 0 -0.43 0\n" << rot;
    o << "JOINT " << s << "Toe\n{\nOFFSET 0 -0.05 0.13\n" << rot;
    o << "End Site\n{\nOFFSET 0 -0.02 0.05\n}\n}\n}\n}\n}\n";
  }
  o << "}\nMOTION\n";
  const double dt = 1.0 / 120.0;
  const auto n = static_cast<std::size_t>(std::lround(duration_s / dt)) + 1;
  o << "Frames: " << n << "\nFrame Time: " << dt << "\n";
  for (std::size_t i = 0; i < n; ++i) {
    o << "0 " << 0.95 + lift(static_cast<double>(i) * dt) << " 0 0 0 0";
    for (int j = 0; j < 8; ++j) o << " 0 0 0";
    o << "\n";
  }
  return path;
}

// A jump (a 0.1 s push-off to 2.2 m/s, 0.45 s in the air, a 0.1 s landing; the legs stay straight, so the feet
// leave the floor with the root) is a flight while the feet are off the floor; a body lifted slowly off the floor
// and held there (markers drifting up, not a jump) is carried, not flying.
TEST(BvhMode, FlightOnlyWhenTheRootFallsFreely) {
  constexpr double kT0 = 1.0, kV0 = 2.2, kG = 9.81, kT = 2.0 * kV0 / kG, kPush = 0.1, kH0 = 0.08;
  Track lift;  // C2: still, push-off, the parabola itself between the take-off and landing states, still
  lift.add(kT0 - kPush, 0.0, 0.0, 0.0);
  lift.add(kT0, kH0, kV0, -kG);
  lift.add(kT0 + kT, kH0, -kV0, -kG);
  lift.add(kT0 + kT + kPush, 0.0, 0.0, 0.0);
  const std::string jump = write_clip("mmocap_sim_jump.bvh", 2.5, [&lift](double t) { return lift.value(t); });
  const std::string hover = write_clip("mmocap_sim_hover.bvh", 2.5, [](double t) {
    return 0.08 * (smoothstep5((t - 0.8) / 0.3) - smoothstep5((t - 1.5) / 0.3));
  });
  const double offset = kBvhHold_s + 0.5 * bvh_ease_s(2.5);  // simulation time = clip time + offset
  for (const std::string& path : {jump, hover}) {
    SimulationConfig cfg;
    cfg.bvh_path = path;
    const Simulation sim = simulate(cfg);
    const Trajectory& tr = sim.truth;
    double first = 1e9, last = -1e9;
    std::size_t flight = 0;
    for (std::size_t i = 0; i < tr.size(); ++i) {
      const bool in_flight = tr.phase[i] == Phase::flight;
      // In flight exactly when no foot is down.
      ASSERT_EQ(in_flight, tr.support[i] == Support::none) << path << " t " << tr.time_s[i];
      if (!in_flight) continue;
      ++flight;
      first = std::min(first, tr.time_s[i] - offset);
      last = std::max(last, tr.time_s[i] - offset);
      // Free fall: the pelvis sensor reads (nearly) nothing once the 10 Hz low-pass has settled (0.1 s).
      const double tc = tr.time_s[i] - offset;
      if (tc > kT0 + 0.1 && tc < kT0 + kT - 0.1) {
        EXPECT_LT(sim.recording.sensors[0].samples[i].acc_S.norm(), 1.0) << path << " t " << tr.time_s[i];
      }
    }
    std::filesystem::remove(path);
    if (path == hover) {
      EXPECT_EQ(flight, 0u);
      continue;
    }
    // The feet leave the floor during the push-off (they rise with the root), at the latest when it is ballistic.
    std::printf("jump: flight from %.3f to %.3f s of the clip (ballistic from %.3f to %.3f)\n", first, last, kT0,
                kT0 + kT);
    EXPECT_GT(first, kT0 - kPush);
    EXPECT_LT(first, kT0 + 0.02);
    EXPECT_GT(last, kT0 + kT - 0.02);
    EXPECT_LT(last, kT0 + kT + kPush);
  }
}

// A changing clock scales the clip's accelerations and adds to them (BvhClock), which no flight can have: the
// clips that start or end in motion (the runs, the jump and the hop) ease in and out only while a foot is down,
// so every sample without a foot down runs at the clip's own pace and the pelvis falls freely in it.
TEST(BvhModeSharedData, TheClockChangesOnlyWhileAFootIsDown) {
  MMOCAP_NEEDS_SHARED_DATA();
  struct Clip {
    const char* file;
    std::optional<std::size_t> end_frame;
  };
  for (const Clip& c : {Clip{"cmu_16_35_run.bvh", {}}, Clip{"cmu_09_03_run.bvh", 125},
                        Clip{"cmu_16_06_forward_jump.bvh", {}}, Clip{"cmu_83_45_hop_forward.bvh", {}}}) {
    SimulationConfig cfg;
    cfg.bvh_path = test::shared_data("bvh/") + c.file;
    cfg.bvh.end_frame = c.end_frame;
    const Simulation sim = simulate(cfg);
    const BvhClock* clock = bvh_clock(sim.plan);
    ASSERT_NE(clock, nullptr);
    std::size_t airborne = 0;
    double slowest = 1.0;
    for (std::size_t i = 0; i < sim.truth.size(); ++i) {
      if (sim.truth.support[i] != Support::none) continue;
      ++airborne;
      slowest = std::min(slowest, clock->rate(sim.truth.time_s[i]));
    }
    std::printf("%s: clip %.3f-%.3f s, ease in %.3f s, out %.3f s; %zu samples airborne, clock rate >= %.6f\n",
                c.file, clock->begin_s, clock->end_s, clock->ease_in_s, clock->ease_out_s, airborne, slowest);
    EXPECT_GT(airborne, 10u) << c.file;
    EXPECT_EQ(slowest, 1.0) << c.file;
    EXPECT_GE(clock->ease_in_s, 0.1) << c.file;
    EXPECT_GE(clock->ease_out_s, 0.1) << c.file;
  }
}

// Neither clip has a jump in it: no flight, and a foot is always down.
TEST(BvhModeSharedData, WalksHaveNoFlightAndAFootIsAlwaysDown) {
  MMOCAP_NEEDS_SHARED_DATA();
  for (const char* file : {kWalk, kStartWalkStop}) {
    const Simulation sim = simulate_clip(file);
    std::size_t flight = 0, none = 0, walk = 0;
    for (std::size_t i = 0; i < sim.truth.size(); ++i) {
      flight += sim.truth.phase[i] == Phase::flight ? 1 : 0;
      none += sim.truth.support[i] == Support::none ? 1 : 0;
      walk += sim.truth.phase[i] == Phase::walk ? 1 : 0;
    }
    EXPECT_EQ(flight, 0u) << file;
    EXPECT_EQ(none, 0u) << file;
    EXPECT_GT(static_cast<double>(walk), 0.3 * static_cast<double>(sim.truth.size())) << file;
  }
}

// The plain walk: single support alternates left, right, left, ... with a short double support between steps.
TEST(BvhModeSharedData, StepsAlternateWithDoubleSupportBetween) {
  MMOCAP_NEEDS_SHARED_DATA();
  const Simulation sim = simulate_clip(kWalk);
  const Trajectory& tr = sim.truth;
  std::size_t first = tr.size(), last = 0;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    if (tr.phase[i] != Phase::walk) continue;
    first = std::min(first, i);
    last = i + 1;
  }
  ASSERT_LT(first, last);
  const std::vector<SupportRun> runs = support_runs(tr, first, last);
  std::vector<SupportRun> single;
  for (const SupportRun& r : runs) {
    if (r.support == Support::left || r.support == Support::right) single.push_back(r);
  }
  // 4.3 m at about 0.65 m a step.
  EXPECT_GE(single.size(), 6u);
  const double dt = tr.time_s[1] - tr.time_s[0];
  for (std::size_t k = 1; k < single.size(); ++k) {
    EXPECT_NE(single[k].support, single[k - 1].support) << "step " << k << " at " << tr.time_s[single[k].begin];
    // Between two steps: only double support, for a real but short time (normal gait: about 0.1 s).
    const double gap = static_cast<double>(single[k].begin - single[k - 1].end) * dt;
    for (std::size_t i = single[k - 1].end; i < single[k].begin; ++i) ASSERT_EQ(tr.support[i], Support::both);
    EXPECT_GE(gap, 0.02) << "step " << k;
    EXPECT_LE(gap, 0.3) << "step " << k;
    // A single support is the other foot's swing: 0.3 to 0.7 s in walking (only the last may be cut short).
    const double swing = static_cast<double>(single[k - 1].end - single[k - 1].begin) * dt;
    EXPECT_GE(swing, 0.3) << "step " << k - 1;
    EXPECT_LE(swing, 0.7) << "step " << k - 1;
  }
}

// While a foot is flagged down, its contact point (the sole point that carries it) hardly moves; it never moves
// at a swinging foot's speed (2-5 m/s). The clips' markers slide a little (up to ~1 m/s at 131_01's toe-offs).
TEST(BvhModeSharedData, ContactPointIsNearlyStillWhileDown) {
  MMOCAP_NEEDS_SHARED_DATA();
  for (const char* file : {kWalk, kStartWalkStop}) {
    const Simulation sim = simulate_clip(file);
    constexpr double h = 0.005;
    std::vector<double> speeds;
    double fastest = 0.0;
    for (double t = kBvhHold_s + h; t < sim.plan.duration_s - h; t += 0.01) {
      const BodyState a = evaluate(sim.plan, sim.true_body, t - h), c = evaluate(sim.plan, sim.true_body, t),
                      b = evaluate(sim.plan, sim.true_body, t + h);
      for (Side side : kSides) {
        const std::size_t s = index(side);
        if (!c.contact[s]) continue;
        const double step = (b.p_W_contact[s] - a.p_W_contact[s]).norm();
        if (!a.contact[s] || !b.contact[s] || step > 0.02) continue;  // heel -> ball hand-over
        speeds.push_back(step / (2 * h));
        fastest = std::max(fastest, speeds.back());
      }
    }
    ASSERT_GT(speeds.size(), 200u) << file;
    std::sort(speeds.begin(), speeds.end());
    const double median = speeds[speeds.size() / 2], p95 = speeds[speeds.size() * 95 / 100];
    std::printf("%s: contact point speed while down: median %.3f m/s, 95 %% %.3f m/s, at most %.2f m/s\n",
                file, median, p95, fastest);
    EXPECT_LT(median, 0.1) << file;
    EXPECT_LT(p95, 0.5) << file;
    EXPECT_LT(fastest, 1.5) << file;
  }
}

// Thigh and shank frames follow their parents without twist: the knee's rotation has no component about the
// shank. A frame built from the pelvis' forward direction spun about the shank when the shank pointed along it
// (131_01's deep crouch, 3.56 s into the clip), which read as 164 m/s^2 at the left shank sensor.
// The calibration pose (the held first frame): every segment frame faces W's X, as docs/CONVENTIONS.md has it
// and as the estimator's per-sensor heading assumes; a foot that stands turned out there has its sole turned in
// its frame instead (131_01 starts with the feet turned out by about 20 degrees), and the sensors are mounted on
// the same frames that the body file states.
TEST(BvhModeSharedData, SegmentsFaceForwardAtTheCalibrationPoseAndTheFeetKeepTheirToeOut) {
  MMOCAP_NEEDS_SHARED_DATA();
  const Simulation sim = simulate_clip(kStartWalkStop);
  for (Segment seg : kSegments) {
    const Eigen::Vector3d x = sim.truth.q_WB[index(seg)][0] * Eigen::Vector3d::UnitX();
    EXPECT_NEAR(std::atan2(x.y(), x.x()), 0.0, 1e-9) << name(seg);
  }
  EXPECT_GT(sim.true_body.leg(Side::left).foot.toe_yaw_rad, 15.0 * std::numbers::pi / 180.0);
  EXPECT_LT(sim.true_body.leg(Side::right).foot.toe_yaw_rad, -15.0 * std::numbers::pi / 180.0);
  EXPECT_EQ(sim.measured_body.leg(Side::left).foot.toe_yaw_rad, sim.true_body.leg(Side::left).foot.toe_yaw_rad);
  // The foot sensors' orientation is the truth's segment frame times the body file's mounting.
  for (Side side : kSides) {
    const Segment seg = foot(side);
    const Eigen::Quaterniond q_WS = sim.truth.q_WB[index(seg)][0] * *sim.measured_body.sensor(seg).q_BS;
    const Eigen::Vector3d g_S = q_WS.conjugate() * Eigen::Vector3d(0, 0, 9.81);
    EXPECT_LT((g_S - sim.recording.sensors[index(seg)].samples[0].acc_S).norm(), 1e-6) << name(seg);
  }
}

// The knee's twist (of the shank relative to the thigh, about the shank's z: the twist of a swing-twist
// decomposition) is the constant that the calibration frames' turns give it at the first frame.
TEST(BvhModeSharedData, KneeHasNoTwistAndTheShanksDoNotSpin) {
  MMOCAP_NEEDS_SHARED_DATA();
  const Simulation sim = simulate_clip(kStartWalkStop);
  auto twist = [&](Side side, std::size_t i) {
    const Eigen::Quaterniond knee = sim.truth.q_WB[index(thigh(side))][i].conjugate() *
                                    sim.truth.q_WB[index(shank(side))][i];
    return 2.0 * std::atan2(knee.z(), knee.w());
  };
  for (std::size_t i = 0; i < sim.truth.size(); ++i) {
    for (Side side : kSides) ASSERT_NEAR(twist(side, i), twist(side, 0), 1e-6) << "t " << sim.truth.time_s[i];
  }
  double f_max = 0.0, w_max = 0.0;
  for (Segment seg : {Segment::thigh_l, Segment::shank_l, Segment::thigh_r, Segment::shank_r}) {
    for (const ImuSample& s : sim.recording.sensors[index(seg)].samples) {
      f_max = std::max(f_max, s.acc_S.norm());
      w_max = std::max(w_max, s.gyr_S.norm());
    }
  }
  std::printf("%s: thighs and shanks at most %.1f m/s^2 and %.1f rad/s\n", kStartWalkStop, f_max, w_max);
  EXPECT_LT(f_max, 80.0);
  EXPECT_LT(w_max, 25.0);
}

}  // namespace
}  // namespace mmocap::sim

namespace mmocap::sim {
namespace {

// Interval means (Sampling::mean, the default): each reading is its sample interval's mean, so the readings' sum
// telescopes to the sensor point's velocity change over the whole recording, whatever the clip's content above
// the sampling rate; point samples of CMU 83_45's push-off (a marker spike) miss the pelvis' by 3.3 m/s.
TEST(BvhModeSharedData, IntervalMeansKeepEveryVelocityChange) {
  MMOCAP_NEEDS_SHARED_DATA();
  double point_miss = 0.0;
  for (Sampling sampling : {Sampling::mean, Sampling::point}) {
    const bool integrating = sampling == Sampling::mean;
    SimulationConfig cfg;
    cfg.bvh_path = test::shared_data("bvh/cmu_83_45_hop_forward.bvh");
    cfg.sampling = sampling;
    const Simulation sim = simulate(cfg);
    const std::vector<double>& t = sim.recording.time_s;
    const double dt = 1.0 / cfg.rate_hz;
    const auto v_start = sensor_kinematics(sim.plan, sim.true_body, t.front() - 0.5 * dt);
    const auto v_end = sensor_kinematics(sim.plan, sim.true_body, t.back() + 0.5 * dt);
    for (std::size_t k = 0; k < kSegmentCount; ++k) {
      const Eigen::Quaterniond q_BS = *sim.true_body.sensors[k].q_BS;
      Eigen::Vector3d dv = Eigen::Vector3d::Zero();
      for (std::size_t i = 0; i < t.size(); ++i) {
        dv += (sim.truth.q_WB[k][i] * q_BS * sim.recording.sensors[k].samples[i].acc_S + mmocap::kGravity_W) * dt;
      }
      const double miss = (dv - (v_end[k].v_W - v_start[k].v_W)).norm();
      if (integrating) {
        EXPECT_LT(miss, 1e-6) << name(kSegments[k]);
      } else if (k == index(Segment::pelvis)) {
        point_miss = miss;
      }
    }
  }
  EXPECT_GT(point_miss, 0.1);
}

}  // namespace
}  // namespace mmocap::sim
