#include "mmocap/io/vicon_csv.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "mmocap/core/error.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/io/csv_reader.hpp"
#include "mmocap/io/input_limits.hpp"

namespace mmocap {

namespace {

// "key=value" inside a comment line that may hold several ("fs=100  nSamples=955").
std::optional<std::string> comment_value(const std::string& comment, const std::string& key) {
  std::size_t pos = 0;
  while ((pos = comment.find(key + "=", pos)) != std::string::npos) {
    if (pos == 0 || comment[pos - 1] == ' ' || comment[pos - 1] == '\t') {
      const std::size_t start = pos + key.size() + 1;
      std::size_t end = start;
      while (end < comment.size() && comment[end] != ' ' && comment[end] != '\t') ++end;
      return comment.substr(start, end - start);
    }
    pos += key.size();
  }
  return std::nullopt;
}

// Splits "LFEP_2" into ("LFEP", 2); component 0 when the name has no "_<digit>" suffix.
std::pair<std::string, int> split_component(const std::string& column) {
  const auto us = column.rfind('_');
  if (us == std::string::npos || us + 2 != column.size() || column[us + 1] < '1' || column[us + 1] > '9') {
    return {column, 0};
  }
  return {column.substr(0, us), column[us + 1] - '0'};
}

bool is_rotation_name(const std::string& base) { return base.size() > 1 && base[0] == 'q'; }

struct Mapping {
  Segment segment;
  const char* column;
};
constexpr std::array<Mapping, kSegmentCount> kSegmentColumns = {{{Segment::pelvis, "qRPV"},
                                                                 {Segment::thigh_l, "qLTH"},
                                                                 {Segment::shank_l, "qLSK"},
                                                                 {Segment::foot_l, "qLFT"},
                                                                 {Segment::thigh_r, "qRTH"},
                                                                 {Segment::shank_r, "qRSK"},
                                                                 {Segment::foot_r, "qRFT"}}};

}  // namespace

const std::vector<Eigen::Vector3d>& ViconCsv::require_point(const std::string& point) const {
  auto it = points.find(point);
  if (it == points.end()) {
    std::string have;
    for (const auto& [k, v] : points) have += (have.empty() ? "" : ", ") + k;
    fail_input(source, 0, "no point '" + point + "' (columns " + point + "_1.." + point + "_3); the file has " + have);
  }
  return it->second;
}

ViconCsv read_vicon_csv(const std::string& path) {
  CsvReader r(path, "//");
  ViconCsv v;
  v.source = path;
  v.metadata = r.comments();
  double unit = 1.0;
  for (const auto& c : v.metadata) {
    if (auto fs = comment_value(c, "fs")) {
      try {
        v.rate_hz = std::stod(*fs);
      } catch (const std::exception&) {
        v.rate_hz = kNaN;
      }
      check_rate_hz(v.rate_hz, path, 0, "comment 'fs=" + *fs + "'");
    }
    if (auto u = comment_value(c, "posUnit")) {
      if (*u == "m") {
        unit = 1.0;
      } else if (*u == "mm") {
        unit = 0.001;
      } else {
        fail_input(path, 0, "comment 'posUnit=" + *u + "': expected m or mm");
      }
    }
    if (auto idx = comment_value(c, "idx")) {
      const auto comma = idx->find(',');
      try {
        if (comma != std::string::npos) {
          v.idx = std::make_pair(static_cast<std::size_t>(std::stoul(idx->substr(0, comma))),
                                 static_cast<std::size_t>(std::stoul(idx->substr(comma + 1))));
        }
      } catch (const std::exception&) {
        fail_input(path, 0, "comment 'idx=" + *idx + "': expected first,last frame numbers");
      }
    }
  }
  if (!(v.rate_hz > 0)) fail_input(path, 0, "no '// fs=<rate in Hz>' comment: the file's rows cannot be timed");

  // Group the columns: NAME_1..3 (point) or qNAME_1..4 (rotation). Other columns are ignored.
  struct Group {
    std::string name;
    bool rotation = false;
    std::array<std::size_t, 4> col{CsvReader::npos, CsvReader::npos, CsvReader::npos, CsvReader::npos};
  };
  std::vector<Group> groups;
  for (std::size_t i = 0; i < r.header().size(); ++i) {
    const auto [base, k] = split_component(r.header()[i]);
    if (k == 0) continue;
    const bool rot = is_rotation_name(base);
    if (k > (rot ? 4 : 3)) fail_input(path, 0, "column '" + r.header()[i] + "': a component number above " + (rot ? "4" : "3"));
    // (clang 14, Debian's for the fuzzers, cannot capture a structured binding)
    auto it = std::find_if(groups.begin(), groups.end(), [&wanted = base](const Group& g) { return g.name == wanted; });
    if (it == groups.end()) {
      groups.push_back({base, rot, {}});
      groups.back().col.fill(CsvReader::npos);
      it = groups.end() - 1;
    }
    it->col[static_cast<std::size_t>(k - 1)] = i;
  }
  for (const auto& g : groups) {
    for (std::size_t k = 0; k < (g.rotation ? 4u : 3u); ++k) {
      if (g.col[k] == CsvReader::npos) {
        fail_input(path, 0,
                   "missing column '" + g.name + "_" + std::to_string(k + 1) + "' in the header (the file has " +
                       g.name + "_1...; a " + (g.rotation ? "quaternion needs 4" : "point needs 3") + " columns)");
      }
    }
  }

  while (r.next_row()) {
    v.time_s.push_back(static_cast<double>(v.time_s.size()) / v.rate_hz);
    for (const auto& g : groups) {
      if (g.rotation) {
        Eigen::Quaterniond q(r.number(g.col[0]), r.number(g.col[1]), r.number(g.col[2]), r.number(g.col[3]));
        if (q.coeffs().allFinite()) {
          if (std::abs(q.norm() - 1.0) > 1e-3) {
            r.fail("columns " + g.name + "_1..4: expected a unit quaternion (w, x, y, z), its norm is " +
                   std::to_string(q.norm()));
          }
          q.normalize();
        } else {
          q.coeffs().setConstant(kNaN);
        }
        v.rotations[g.name].push_back(q);
      } else {
        Eigen::Vector3d p(r.number(g.col[0]), r.number(g.col[1]), r.number(g.col[2]));
        if (!p.allFinite()) p.setConstant(kNaN);
        v.points[g.name].push_back(unit * p);
      }
    }
  }
  if (v.time_s.empty()) fail_input(path, r.line(), "no data rows after the header");
  return v;
}

Trajectory vicon_truth(const ViconCsv& vicon, const ViconTruthOptions& options) {
  const auto& lhip = vicon.require_point("LFEP");
  const auto& rhip = vicon.require_point("RFEP");
  Trajectory t;
  t.time_s = vicon.time_s;
  if (options.time_from_crop_index && vicon.idx && vicon.idx->first >= 1) {
    const double first = static_cast<double>(vicon.idx->first - 1);
    for (std::size_t i = 0; i < t.time_s.size(); ++i) t.time_s[i] = (first + static_cast<double>(i)) / vicon.rate_hz;
  }
  t.p_W_root.resize(vicon.size());
  Eigen::Vector3d origin = Eigen::Vector3d::Constant(kNaN);
  for (std::size_t i = 0; i < vicon.size(); ++i) {
    const Eigen::Vector3d root = 0.5 * (lhip[i] + rhip[i]);
    if (!origin.allFinite() && root.allFinite()) origin = root;
    t.p_W_root[i] = root;
  }
  if (!origin.allFinite()) fail_input(vicon.source, 0, "LFEP and RFEP have no frame where both are present");
  for (auto& p : t.p_W_root) p -= origin;

  // mmocap's foot frame from the toolbox's: x = its z (ankle -> toe), z = -its x (up): q_viconfoot_B = Ry(-90 deg).
  const Eigen::Quaterniond q_viconfoot_B(Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitY()));
  for (const auto& m : kSegmentColumns) {
    auto it = vicon.rotations.find(m.column);
    if (it == vicon.rotations.end()) continue;
    auto& out = t.q_WB[index(m.segment)];
    out.reserve(it->second.size());
    Eigen::Quaterniond q_level = Eigen::Quaterniond::Identity();
    if (is_foot(m.segment)) {
      if (options.level_feet_at_first_frame) {
        // The pitch that turns the first frame's x axis into the horizontal plane, about the foot's own y.
        for (const auto& q : it->second) {
          if (!q.coeffs().allFinite()) continue;
          // Ry(a) * x_B = cos(a) x_B - sin(a) z_B: its height is zero for tan(a) = x_W.z / z_W.z.
          const Eigen::Matrix3d R_WB = (q * q_viconfoot_B).toRotationMatrix();
          const double a = std::atan2(R_WB(2, 0), R_WB(2, 2));
          q_level = Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()));
          break;
        }
      }
    }
    for (const auto& q : it->second) {
      if (!q.coeffs().allFinite()) {
        out.push_back(q);
      } else if (is_foot(m.segment)) {
        out.push_back((q * q_viconfoot_B * q_level).normalized());
      } else {
        out.push_back(q);
      }
    }
  }
  return t;
}

ViconLengths measure_vicon_lengths(const ViconCsv& vicon, std::size_t frames) {
  const std::size_t n = std::min(frames, vicon.size());
  if (n == 0) fail_input(vicon.source, 0, "no frames to measure lengths on");
  auto mean_distance = [&](const char* a, const char* b) {
    const auto& pa = vicon.require_point(a);
    const auto& pb = vicon.require_point(b);
    double s = 0;
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = (pa[i] - pb[i]).norm();
      if (std::isfinite(d)) {
        s += d;
        ++k;
      }
    }
    if (k == 0) fail_input(vicon.source, 0, std::string("no frame with both ") + a + " and " + b);
    return s / static_cast<double>(k);
  };
  auto mean_of = [&](const char* a, auto f) {
    const auto& pa = vicon.require_point(a);
    double s = 0;
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double v = f(i, pa[i]);
      if (std::isfinite(v)) {
        s += v;
        ++k;
      }
    }
    return k == 0 ? kNaN : s / static_cast<double>(k);
  };
  ViconLengths l;
  l.thigh_l_m = mean_distance("LFEP", "LFEO");
  l.thigh_r_m = mean_distance("RFEP", "RFEO");
  l.shank_l_m = mean_distance("LFEO", "LTIO");
  l.shank_r_m = mean_distance("RFEO", "RTIO");
  l.hip_width_m = mean_distance("LFEP", "RFEP");
  l.ankle_height_l_m = mean_of("LTIO", [](std::size_t, const Eigen::Vector3d& p) { return p.z(); });
  l.ankle_height_r_m = mean_of("RTIO", [](std::size_t, const Eigen::Vector3d& p) { return p.z(); });
  const auto& ltoe = vicon.require_point("LTOE");
  const auto& rtoe = vicon.require_point("RTOE");
  l.ankle_to_toe_l_m =
      mean_of("LTIO", [&](std::size_t i, const Eigen::Vector3d& p) { return (ltoe[i] - p).head<2>().norm(); });
  l.ankle_to_toe_r_m =
      mean_of("RTIO", [&](std::size_t i, const Eigen::Vector3d& p) { return (rtoe[i] - p).head<2>().norm(); });
  return l;
}

}  // namespace mmocap
