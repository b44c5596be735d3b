#pragma once
// Exact IMU samples of a sensor turning at a constant body rate (analytic truth for the filter tests).

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "mmocap/core/physics.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/core/rotation_math.hpp"

namespace mmocap::test {

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;
inline constexpr double kG = mmocap::kGravity_mps2;

// The earth field in NWU: 50 uT, dip 60 degrees (pointing down and north).
inline Eigen::Vector3d field_N() { return 50.0 * Eigen::Vector3d(std::cos(60 * kDeg), 0.0, -std::sin(60 * kDeg)); }

struct Scenario {
  Eigen::Quaterniond q0_NS = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_S = Eigen::Vector3d::Zero();  // true body rate, rad/s
  Eigen::Vector3d bias_S = Eigen::Vector3d::Zero();   // added to the gyroscope, rad/s

  Eigen::Quaterniond q_NS(double t) const { return (q0_NS * rotation::exp_map(omega_S * t)).normalized(); }
  ImuSample sample(double t) const {
    const Eigen::Quaterniond q = q_NS(t);
    ImuSample s;
    s.acc_S = q.conjugate() * Eigen::Vector3d(0, 0, kG);
    s.gyr_S = omega_S + bias_S;
    s.mag_S = q.conjugate() * field_N();
    return s;
  }
};

// Angle of the rotation between two orientations (rad).
inline double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

// Inclination error only: the angle between the two estimates of "up" seen from the sensor.
inline double tilt_error(const Eigen::Quaterniond& q_NS_est, const Eigen::Quaterniond& q_NS_true) {
  const Eigen::Vector3d up_est = q_NS_est.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up_true = q_NS_true.conjugate() * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(up_est.dot(up_true), -1.0, 1.0));
}

}  // namespace mmocap::test
