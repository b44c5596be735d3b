// Estimates a person standing still for three seconds from seven simulated resting IMUs, with nothing but the
// installed mmocap::estimator: the root must stay where it started. Exit 0 when it does.

#include <mmocap/mmocap.hpp>

#include <cmath>
#include <cstdio>

int main() {
  mmocap::Body body;  // default segment lengths
  for (auto& sensor : body.sensors) sensor.q_BS = Eigen::Quaterniond::Identity();

  mmocap::Recording rec;
  rec.source = "resting sensors";
  const std::size_t n = 300;  // 3 s at 100 Hz
  for (std::size_t i = 0; i < n; ++i) rec.time_s.push_back(0.01 * static_cast<double>(i));
  for (const mmocap::Segment seg : mmocap::kSegments) {
    mmocap::SensorSeries series;
    series.name = std::string(mmocap::name(seg));
    mmocap::ImuSample rest;
    rest.acc_S = -mmocap::kGravity_W;  // a resting sensor, z up, measures +g
    rest.gyr_S.setZero();
    series.samples.assign(n, rest);
    rec.sensors.push_back(series);
  }

  const mmocap::Trajectory traj = mmocap::pipeline::estimate(rec, body);
  double moved_m = 0;
  for (const auto& p : traj.p_W_root) moved_m = std::isfinite(p.norm()) ? std::fmax(moved_m, p.norm()) : INFINITY;
  std::printf("mmocap %s: %zu samples, root moved at most %.6f m\n", MMOCAP_VERSION, traj.size(), moved_m);
  return traj.size() == n && moved_m < 0.01 ? 0 : 1;
}
