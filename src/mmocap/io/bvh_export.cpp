#include "mmocap/io/bvh_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <numbers>

#include "mmocap/core/error.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/io/fixed_decimal.hpp"
#include "mmocap/io/output_file.hpp"

namespace mmocap {

namespace {

// F from W: v_F = R_FW v_W with F_x = W_y, F_y = W_z, F_z = W_x (a cyclic permutation, a proper rotation).
Eigen::Matrix3d make_R_FW() {
  Eigen::Matrix3d R;
  R << 0, 1, 0,  //
      0, 0, 1,   //
      1, 0, 0;
  return R;
}

// Euler angles (radians) of q = Rz(a) * Rx(b) * Ry(c), b in [-pi/2, pi/2].
Eigen::Vector3d zxy_angles(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const double sb = std::clamp(R(2, 1), -1.0, 1.0);
  const double b = std::asin(sb);
  double a = 0, c = 0;
  if (std::abs(sb) < 1.0 - 1e-12) {
    a = std::atan2(-R(0, 1), R(1, 1));
    c = std::atan2(-R(2, 0), R(2, 2));
  } else {
    // Gimbal lock: only a + c (or a - c) is defined; put it all in a.
    a = std::atan2(R(1, 0), R(0, 0));
  }
  return {a, b, c};
}

// The angle nearest `previous` that equals `angle` modulo 360 degrees.
double unwrap_deg(double angle, double previous) {
  return angle - 360.0 * std::round((angle - previous) / 360.0);
}

struct JointDef {
  Segment segment;
  int parent;  // index into the joint list, -1 for the root
};

constexpr std::array<JointDef, kSegmentCount> kJoints = {{
    {Segment::pelvis, -1},
    {Segment::thigh_l, 0},
    {Segment::shank_l, 1},
    {Segment::foot_l, 2},
    {Segment::thigh_r, 0},
    {Segment::shank_r, 4},
    {Segment::foot_r, 5},
}};

// Offset of a joint from its parent joint, in the parent's B frame (metres).
Eigen::Vector3d offset_B(const Body& body, Segment seg) {
  switch (seg) {
    case Segment::pelvis: return Eigen::Vector3d::Zero();
    case Segment::thigh_l: return hip_in_pelvis(body, Side::left);
    case Segment::thigh_r: return hip_in_pelvis(body, Side::right);
    case Segment::shank_l: return {0, 0, -body.leg(Side::left).thigh_length_m};
    case Segment::shank_r: return {0, 0, -body.leg(Side::right).thigh_length_m};
    case Segment::foot_l: return {0, 0, -body.leg(Side::left).shank_length_m};
    case Segment::foot_r: return {0, 0, -body.leg(Side::right).shank_length_m};
  }
  return Eigen::Vector3d::Zero();
}

Eigen::Vector3d toe_B(const FootGeometry& f) {
  return Eigen::AngleAxisd(f.toe_yaw_rad, Eigen::Vector3d::UnitZ()) *
         Eigen::Vector3d(f.length_m - f.heel_to_ankle_m, 0, -f.ankle_height_m);
}

// Position and orientation samples, NaNs replaced by the last valid value.
struct Cleaned {
  std::vector<Eigen::Vector3d> p;
  std::array<std::vector<Eigen::Quaterniond>, kSegmentCount> q;
};

Cleaned clean(const Trajectory& t) {
  Cleaned c;
  const std::size_t n = t.size();
  c.p.resize(n);
  Eigen::Vector3d last_p = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    if (t.p_W_root[i].allFinite()) last_p = t.p_W_root[i];
    c.p[i] = last_p;
  }
  for (Segment seg : kSegments) {
    auto& out = c.q[index(seg)];
    out.resize(n);
    Eigen::Quaterniond last = Eigen::Quaterniond::Identity();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Quaterniond& q = t.q_WB[index(seg)][i];
      if (q.coeffs().allFinite() && q.norm() > 0.5) {
        last = q.normalized();
        // Keep consecutive quaternions in one hemisphere so that slerp takes the short way.
        if (i > 0 && last.dot(out[i - 1]) < 0) last.coeffs() = -last.coeffs();
      }
      out[i] = last;
    }
  }
  return c;
}

}  // namespace

double standing_height(const Body& body) {
  double h = 0;
  for (Side s : kSides) {
    const Leg& leg = body.leg(s);
    h += leg.thigh_length_m + leg.shank_length_m + leg.foot.ankle_height_m;
  }
  return h / 2;
}

std::string make_bvh(const Trajectory& traj, const Body& body, const std::string& source,
                     const BvhExportOptions& options, Progress* progress) {
  if (traj.size() < 2) fail_input(source, 0, "a BVH export needs at least two samples");
  if (!traj.has_orientations()) {
    std::string missing;
    for (Segment seg : kSegments) {
      if (traj.q_WB[index(seg)].size() != traj.size()) missing += (missing.empty() ? "" : ", ") + std::string(name(seg));
    }
    fail_input(source, 0,
               "has no orientation columns <seg>_q{w,x,y,z} for " + missing +
                   ": a BVH export needs every segment's q_WB (write the trajectory with orientations)");
  }
  const double dt_median = median_time_step(traj.time_s);
  const double rate = options.frame_rate_hz > 0 ? options.frame_rate_hz : 1.0 / dt_median;
  if (!(rate > 0) || !std::isfinite(rate)) fail_input(source, 0, "cannot tell a frame rate from the time stamps");
  const double frame_time = 1.0 / rate;
  const double t0 = traj.time_s.front();
  const double span = traj.time_s.back() - t0;
  const auto frames = static_cast<std::size_t>(std::floor(span / frame_time + 1e-6)) + 1;

  const double scale = options.unit == BvhExportUnit::centimetre ? 100.0 : 1.0;
  const int decimals = options.unit == BvhExportUnit::centimetre ? 4 : 6;  // 1 um either way
  const Eigen::Matrix3d R_FW = make_R_FW();
  const Eigen::Quaterniond q_FW(R_FW);
  const Eigen::Quaterniond q_WF = q_FW.conjugate();
  const Eigen::Vector3d lift_W(0, 0, options.stand_on_floor ? standing_height(body) : 0.0);

  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  // A vector of W in the file's frame and unit, "x y z".
  auto append_vec = [&](fmt::memory_buffer& b, const Eigen::Vector3d& v_W) {
    const Eigen::Vector3d v = scale * (R_FW * v_W);
    for (int a = 0; a < 3; ++a) {
      if (a > 0) b.push_back(' ');
      append_fixed(b, v[a], decimals);
    }
  };
  auto vec = [&](const Eigen::Vector3d& v_W) {
    fmt::memory_buffer b;
    append_vec(b, v_W);
    return fmt::to_string(b);
  };

  // Hierarchy: pelvis { thigh_l { shank_l { foot_l { End Site } } } thigh_r { ... } }.
  fmt::format_to(it, "HIERARCHY\n");
  fmt::format_to(it, "ROOT pelvis\n{{\n  OFFSET {}\n", vec(Eigen::Vector3d::Zero()));
  fmt::format_to(it, "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
  for (Side side : kSides) {
    const Leg& leg = body.leg(side);
    fmt::format_to(it, "  JOINT {}\n  {{\n    OFFSET {}\n    CHANNELS 3 Zrotation Xrotation Yrotation\n",
                   name(thigh(side)), vec(offset_B(body, thigh(side))));
    fmt::format_to(it, "    JOINT {}\n    {{\n      OFFSET {}\n      CHANNELS 3 Zrotation Xrotation Yrotation\n",
                   name(shank(side)), vec(offset_B(body, shank(side))));
    fmt::format_to(it, "      JOINT {}\n      {{\n        OFFSET {}\n        CHANNELS 3 Zrotation Xrotation Yrotation\n",
                   name(foot(side)), vec(offset_B(body, foot(side))));
    fmt::format_to(it, "        End Site\n        {{\n          OFFSET {}\n        }}\n", vec(toe_B(leg.foot)));
    fmt::format_to(it, "      }}\n    }}\n  }}\n");
  }
  fmt::format_to(it, "}}\n");
  fmt::format_to(it, "MOTION\nFrames: {}\nFrame Time: {:.9f}\n", frames, frame_time);

  // The channel order in a frame follows the hierarchy as written: pelvis, then each leg down.
  constexpr std::array<Segment, kSegmentCount> kOrder = {Segment::pelvis,  Segment::thigh_l, Segment::shank_l,
                                                         Segment::foot_l,  Segment::thigh_r, Segment::shank_r,
                                                         Segment::foot_r};
  const Cleaned c = clean(traj);
  std::array<Eigen::Vector3d, kSegmentCount> prev_deg;
  for (auto& p : prev_deg) p.setZero();
  if (progress != nullptr) progress->begin("writing BVH", frames);
  std::size_t k = 0;  // sample at or before the frame's time
  const std::size_t n = traj.size();
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = t0 + static_cast<double>(f) * frame_time;  // from the index, never accumulated
    while (k + 1 < n && traj.time_s[k + 1] <= t) ++k;
    const std::size_t k1 = std::min(k + 1, n - 1);
    const double h = traj.time_s[k1] - traj.time_s[k];
    const double w = k1 == k || !(h > 0) ? 0.0 : std::clamp((t - traj.time_s[k]) / h, 0.0, 1.0);
    const Eigen::Vector3d p_W = (1 - w) * c.p[k] + w * c.p[k1] + lift_W;
    std::array<Eigen::Quaterniond, kSegmentCount> q_FJ;
    for (Segment seg : kSegments) {
      const Eigen::Quaterniond q_WB = c.q[index(seg)][k].slerp(w, c.q[index(seg)][k1]);
      q_FJ[index(seg)] = q_FW * q_WB * q_WF;  // the joint frame: B with F's axis names
    }
    append_vec(out, p_W);
    for (Segment seg : kOrder) {
      const JointDef& j = kJoints[index(seg)];
      const Eigen::Quaterniond q_PJ =
          j.parent < 0 ? q_FJ[index(seg)]
                       : q_FJ[index(kJoints[static_cast<std::size_t>(j.parent)].segment)].conjugate() * q_FJ[index(seg)];
      Eigen::Vector3d deg = zxy_angles(q_PJ) * (180.0 / std::numbers::pi);
      for (int a = 0; a < 3; ++a) deg[a] = unwrap_deg(deg[a], prev_deg[index(seg)][a]);
      prev_deg[index(seg)] = deg;
      for (int a = 0; a < 3; ++a) {
        out.push_back(' ');
        append_fixed(out, deg[a], 6);
      }
    }
    out.push_back('\n');
    if (progress != nullptr) progress->advance();
  }
  return fmt::to_string(out);
}

void write_bvh(const Trajectory& traj, const Body& body, const std::string& source, const std::string& path,
               bool overwrite, const BvhExportOptions& options, Progress* progress) {
  check_can_write(path, overwrite);
  const std::string text = make_bvh(traj, body, source, options, progress);
  OutputFile out(path, overwrite);
  out.write(text);
  out.commit();
}

}  // namespace mmocap
