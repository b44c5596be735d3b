#pragma once
// The simulator's entry point: seven-IMU recordings with exact truth (issue 3).
//
//   SimulationConfig cfg;  cfg.scenario = Scenario::walk_circle;  cfg.seed = 7;  cfg.noise = NoisePreset::mems;
//   Simulation sim = simulate(cfg);   // sim.recording, sim.truth, sim.true_body, sim.measured_body
//
// Physics (docs/CONVENTIONS.md): each sensor S sits on its segment B at p_B_sensor with rotation q_BS. At an
// instant t the motion gives
//   acc: f_S = R_SW (a_W(sensor point) - g_W), g_W = [0, 0, -9.81]   (lever arm included: the sensor point's own
//        acceleration, not the segment origin's)
//   gyr: omega_S = R_SB omega_B (the segment's angular velocity)
//   mag: m_S = R_SW B_W(sensor point), microtesla
// and a reading is, by config.sampling (sampling.hpp, docs/SIMULATOR.md "Sampling"), either the mean of f_S and
// omega_S over the sample's interval (the default: what an anti-aliased or integrating sensor gives) or their value
// at the sampling instant (point samples, which alias); mag is always a point sample. Then the channel errors of
// SensorErrorModel. Truth positions are in W, whose origin is the root's first
// position (the floor lies at z = -upright root height).
//
// Every random stream has its own seed derived from `seed` (motion variation, mountings, tape measure, field,
// each sensor channel's constants and noise, drops, jitter), so the same config gives the same output, bit for bit,
// and changing the noise does not change the motion.

#include <cstdint>
#include <optional>
#include <string>

#include "mmocap/core/body.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/core/trajectory.hpp"
#include "mmocap/simulation/bvh_motion.hpp"
#include "mmocap/simulation/magnetic_field.hpp"
#include "mmocap/simulation/motion.hpp"
#include "mmocap/simulation/sampling.hpp"
#include "mmocap/simulation/scenarios.hpp"
#include "mmocap/simulation/sensor_model.hpp"

namespace mmocap::sim {

struct SimulationConfig {
  Scenario scenario = Scenario::walk_line;
  std::string bvh_path;          // when set, the motion comes from this BVH file instead of the scenario
  BvhOptions bvh;                // unit, up axis and frames of the BVH file (inferred where unset)
  std::uint64_t seed = 1;
  double rate_hz = 100.0;        // sample rate
  ScenarioOptions options;       // duration, radius, count
  NoisePreset noise = NoisePreset::ideal;
  std::optional<SensorErrorModel> errors;  // overrides the preset when set
  bool random_mountings = true;  // sensors strapped on with seeded offsets and rotations; false: q_BS = identity
                                 // at the default positions
  bool mountings_in_body_file = true;  // false: measured_body carries no sensor mountings (calibration tests)
  double length_error_sd_m = 0.01;     // tape-measure error of every length in measured_body
  bool mag_disturbance = false;        // floor disturbance of the magnetic field
  MagneticFieldParams field;           // its seed is replaced by one derived from `seed`
  double drop_rate = 0.0;              // probability that a sample is lost (half: one sensor, half: a whole row)
  double jitter_s = 0.0;               // standard deviation of the time-stamp error (clamped to +-0.45 samples)
  Sampling sampling = Sampling::mean;  // how each acc/gyr reading relates to the motion (docs/SIMULATOR.md)
};

struct Simulation {
  Recording recording;   // the seven sensors, named as the segments; acc, gyr, mag
  Trajectory truth;      // at the true sampling instants, one row per sample (also those the recording lost)
  Body true_body;        // the body the motion was made with, with the true mountings
  Body measured_body;    // what the body file says: lengths with tape-measure error, mountings or none
  MotionPlan plan;       // the motion itself (evaluate() gives the pose at any time)
};

Simulation simulate(const SimulationConfig& config);

// The body used for the motion: the project's default proportions (Body{}).
Body default_true_body();

// Seeded sensor mountings: each sensor strapped where people put them (pelvis on the sacrum, thighs and shanks on
// the outer side, feet on the instep), with a few centimetres and degrees of spread and any rotation about the
// segment's long axis within +-30 degrees.
void draw_mountings(Body& body, std::uint64_t seed);

// Ideal kinematics of one sensor at time t (no errors).
struct SensorKinematics {
  Eigen::Vector3d p_W;        // sensor point, ground frame (floor at z = 0)
  Eigen::Vector3d v_W;
  Eigen::Vector3d a_W;
  Eigen::Quaterniond q_WS;
  Eigen::Vector3d omega_S;    // rad/s
  Eigen::Vector3d f_S;        // specific force, m/s^2
};
// The sensors of all seven segments at t, by central differences of the pose over +-1 ms.
// `state_out`, when given, receives the pose at t (saves an evaluation for callers that need both).
// `window_s` > 0: f_S and omega_S are the means over [t - window_s/2, t + window_s/2] (the change of the sensor
// point's velocity and of the segment's orientation across it, turned into S at t); p_W, v_W, q_WS stay at t.
std::array<SensorKinematics, kSegmentCount> sensor_kinematics(const MotionPlan& plan, const Body& true_body, double t_s,
                                                              BodyState* state_out = nullptr, double window_s = 0.0);

}  // namespace mmocap::sim
