#pragma once
// Small rotation kernels shared by calibration, the orientation filters and the foot INS (one place, low in the
// layers: core). Hamilton quaternions, rotation vectors in radians.

#include <Eigen/Geometry>
#include <cmath>

namespace mmocap::rotation {

// exp: rotation vector (axis * angle, rad) -> unit quaternion.
inline Eigen::Quaterniond exp_map(const Eigen::Vector3d& theta) {
  const double a = theta.squaredNorm();
  if (a < 1e-2) {
    // Below 0.1 rad (a filter's step, nearly always) the series of cos(angle/2) and sin(angle/2)/angle in
    // angle^2 to their fifth terms are exact to double precision (the next terms are below 1e-18), and spare a
    // sincos. The coefficients multiply (a division by a constant stays a division without -ffast-math: these
    // seven were most of a filter step's latency); each is a few 1e-20 off, far below the ulp of the sums.
    const double c = 1.0 - a * 0.125 * (1.0 - a * (1.0 / 48) * (1.0 - a * (1.0 / 120) * (1.0 - a * (1.0 / 224))));
    const double s =
        0.5 * (1.0 - a * (1.0 / 24) * (1.0 - a * (1.0 / 80) * (1.0 - a * (1.0 / 168) * (1.0 - a * (1.0 / 288)))));
    return {c, s * theta.x(), s * theta.y(), s * theta.z()};
  }
  const double angle2 = a;
  const double angle = std::sqrt(angle2);
  const double s = std::sin(0.5 * angle) / angle;
  return {std::cos(0.5 * angle), s * theta.x(), s * theta.y(), s * theta.z()};
}

// q / |q| for a product of unit quaternions (|q|^2 = 1 + e, |e| ~ 1e-16): one Newton step of 1 / sqrt(1 + e),
// (3 - |q|^2) / 2, exact to double precision below |e| = 1e-8 (its error is 3 e^2 / 8) and with no square root
// or division; farther from unit length, the full normalisation.
inline Eigen::Quaterniond renormalized(const Eigen::Quaterniond& q) {
  const double n2 = q.squaredNorm();
  if (std::abs(n2 - 1.0) < 1e-8) return Eigen::Quaterniond(q.coeffs() * (0.5 * (3.0 - n2)));
  return q.normalized();
}

// log: unit quaternion -> rotation vector with angle in [0, pi].
inline Eigen::Vector3d log_map(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.w() < 0 ? Eigen::Quaterniond(-q_in.coeffs()) : q_in;
  const double n = q.vec().norm();
  if (n < 1e-12) return 2.0 * q.vec() / q.w();
  return (2.0 * std::atan2(n, q.w()) / n) * q.vec();
}

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// Orientation q_NS (NWU) from a specific-force sample (points up in S at rest) and, where finite, a magnetic
// field sample (its horizontal part points to magnetic north). Without a field the heading is chosen so that the
// rotation from S to N is the smallest that levels the sensor.
inline Eigen::Quaterniond q_NS_from_acc_mag(const Eigen::Vector3d& acc_S, const Eigen::Vector3d& mag_S,
                                            bool use_mag) {
  const Eigen::Vector3d z_S = acc_S.normalized();
  if (use_mag && mag_S.allFinite()) {
    Eigen::Vector3d x_S = mag_S - mag_S.dot(z_S) * z_S;
    if (x_S.norm() > 1e-9 * mag_S.norm()) {
      x_S.normalize();
      Eigen::Matrix3d R_SN;
      R_SN.col(0) = x_S;
      R_SN.col(1) = z_S.cross(x_S);
      R_SN.col(2) = z_S;
      return Eigen::Quaterniond(Eigen::Matrix3d(R_SN.transpose())).normalized();
    }
  }
  return Eigen::Quaterniond::FromTwoVectors(z_S, Eigen::Vector3d::UnitZ());
}

// Gain of a first-order low-pass with time constant tau (s) over a step dt (s): y += k (x - y).
inline double lowpass_gain(double tau, double dt) { return tau > 0 ? 1.0 - std::exp(-dt / tau) : 1.0; }

}  // namespace mmocap::rotation
