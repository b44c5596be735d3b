#pragma once
// The simulator's sampling: how each accelerometer and gyroscope reading relates to the motion around its instant
// (SimulationConfig::sampling; `simulate --sampling`, `reproduce --sampling`; docs/SIMULATOR.md "Sampling").

#include <optional>
#include <string_view>

namespace mmocap::sim {

// How an accelerometer or gyroscope reading relates to the motion around its instant t_i (period T = 1 / rate):
//   mean   the motion's mean over [t_i - T/2, t_i + T/2]: f_S = R_SW(t_i) (dv_W / T - g_W) with dv_W the sensor
//          point's velocity change across the interval, omega_S = R_SB(t_i) theta_B / T with theta_B the
//          segment's orientation change across it as a rotation vector. What a sensor that band-limits before it
//          samples outputs (an anti-aliasing filter, or strapdown integration at a high internal rate: Xsens' SDI
//          output is the interval's velocity and orientation increment); the readings' sum keeps every velocity
//          change of the motion, also content above the sampling rate (a mocap marker's spike at a push-off).
//   point  the motion's value at t_i: content above half the rate aliases (CMU 83_45's push-off: summed point
//          samples miss the pelvis' velocity change by 3.3 m/s). Kept to compare with earlier numbers and for
//          tests that need the spikes themselves.
// Truth, positions and the magnetometer are point values either way.
enum class Sampling { mean, point };
std::optional<Sampling> find_sampling(std::string_view name);  // "mean" or "point"
std::string_view name(Sampling s);
std::string_view description(Sampling s);  // "interval means" or "point samples", for tables' headers

}  // namespace mmocap::sim
