#include "mmocap/io/opensim.hpp"

#include <fast_float/fast_float.h>
#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <string_view>

#include "mmocap/core/error.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/io/bvh_export.hpp"
#include "mmocap/io/csv_reader.hpp"
#include "mmocap/io/fixed_decimal.hpp"

namespace mmocap {

namespace {

constexpr std::array<Segment, kSegmentCount> kColumnOrder = {Segment::pelvis, Segment::thigh_r, Segment::shank_r,
                                                              Segment::foot_r, Segment::thigh_l, Segment::shank_l,
                                                              Segment::foot_l};

// Holds the last finite value (the first finite one before any): OpenSim's solvers must not read a NaN.
template <class T, class Finite>
std::vector<T> held(const std::vector<T>& v, Finite finite, const T& fallback) {
  std::vector<T> out(v.size(), fallback);
  std::size_t first = 0;
  while (first < v.size() && !finite(v[first])) ++first;
  T last = first < v.size() ? v[first] : fallback;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (finite(v[i])) last = v[i];
    out[i] = last;
  }
  return out;
}

double data_rate_hz(const Trajectory& t) {
  const double dt = median_time_step(t.time_s);
  return std::isfinite(dt) && dt > 0 ? 1.0 / dt : 0.0;
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> parts;
  std::size_t b = 0;
  while (true) {
    const std::size_t e = line.find(sep, b);
    parts.push_back(line.substr(b, e == std::string_view::npos ? std::string_view::npos : e - b));
    if (e == std::string_view::npos) break;
    b = e + 1;
  }
  return parts;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

double number(std::string_view s, const std::string& path, std::size_t line, std::string_view what) {
  s = trim(s);
  double v = 0;
  const auto r = fast_float::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
    fail_input(path, line, fmt::format("{}: expected a number, got '{}'", what, s));
  }
  return v;
}

// The header (key=value lines up to endheader) and the labels line of an OpenSim table; `line` is left at the
// labels line's number.
struct Header {
  std::vector<std::pair<std::string, std::string>> keys;
  std::vector<std::string> labels;
  std::string find(std::string_view key) const {
    for (const auto& [k, v] : keys) {
      if (k == key) return v;
    }
    return "";
  }
};

Header read_header(CsvReader& in, const std::string& path, std::size_t& line) {
  Header h;
  std::string_view text;
  bool ended = false;
  while (in.next_line(text)) {
    const std::string_view t = trim(text);
    if (t == "endheader") {
      ended = true;
      break;
    }
    const std::size_t eq = t.find('=');
    if (eq != std::string_view::npos) h.keys.emplace_back(std::string(trim(t.substr(0, eq))), std::string(trim(t.substr(eq + 1))));
  }
  line = in.line();
  if (!ended) fail_input(path, line, "expected a line 'endheader' closing the header");
  while (h.labels.empty() && in.next_line(text)) {
    for (std::string_view l : split(trim(text), '\t')) {
      if (!trim(l).empty()) h.labels.emplace_back(trim(l));
    }
  }
  line = in.line();
  if (h.labels.empty() || h.labels.front() != "time") {
    fail_input(path, line, fmt::format("expected the column labels, 'time' first, got '{}'", h.labels.empty() ? "" : h.labels.front()));
  }
  h.labels.erase(h.labels.begin());
  return h;
}

// Calls `row` with the tab-separated fields of every non-empty data line (time and one per label), `line` at
// its number.
template <class Row>
void for_each_row(CsvReader& in, const std::string& path, std::size_t& line, const Header& h, Row row) {
  std::string_view text;
  while (in.next_line(text)) {
    line = in.line();
    if (trim(text).empty()) continue;
    const auto fields = split(trim(text), '\t');
    if (fields.size() != h.labels.size() + 1) {
      fail_input(path, line, fmt::format("expected {} tab-separated fields (time and one per column label), got {}",
                                         h.labels.size() + 1, fields.size()));
    }
    row(fields);
  }
}

}  // namespace

std::string opensense_imu_name(Segment s) {
  switch (s) {
    case Segment::pelvis: return "pelvis_imu";
    case Segment::thigh_l: return "femur_l_imu";
    case Segment::shank_l: return "tibia_l_imu";
    case Segment::foot_l: return "calcn_l_imu";
    case Segment::thigh_r: return "femur_r_imu";
    case Segment::shank_r: return "tibia_r_imu";
    case Segment::foot_r: return "calcn_r_imu";
  }
  return "";
}

Eigen::Quaterniond q_opensim_ground_from_w() {
  // Columns: W's axes in G. W_x = G_x, W_y = -G_z, W_z = G_y.
  Eigen::Matrix3d R_GW;
  R_GW << 1, 0, 0,  //
      0, 0, 1,      //
      0, -1, 0;
  return Eigen::Quaterniond(R_GW);
}

std::string make_opensense_orientations(const Trajectory& traj, const Body& body, const std::string& source,
                                        const OpenSimExportOptions& options) {
  if (traj.size() == 0) fail_input(source, 0, "the trajectory has no samples");
  if (!traj.has_orientations()) {
    fail_input(source, 0, "expected the orientations of all seven segments (columns <segment>_qw..qz: estimate --orientations)");
  }
  const Eigen::Quaterniond q_GW = q_opensim_ground_from_w();
  std::array<std::vector<Eigen::Quaterniond>, kSegmentCount> q_GS;
  for (Segment s : kColumnOrder) {
    const auto& m = body.sensor(s).q_BS;
    if (!m) fail_input(source, 0, fmt::format("the body has no mounting q_BS for {}", name(s)));
    const auto finite = [](const Eigen::Quaterniond& q) { return q.coeffs().allFinite(); };
    const auto q_WB = held(traj.q_WB[index(s)], finite, Eigen::Quaterniond::Identity());
    auto& out = q_GS[index(s)];
    out.reserve(q_WB.size());
    for (const auto& q : q_WB) out.push_back((q_GW * q * *m).normalized());
  }
  fmt::memory_buffer b;
  auto it = std::back_inserter(b);
  fmt::format_to(it, "DataRate={:.6f}\nDataType=Quaternion\nversion=3\nOpenSimVersion={}\nendheader\ntime",
                 data_rate_hz(traj), options.opensim_version);
  for (Segment s : kColumnOrder) fmt::format_to(it, "\t{}", opensense_imu_name(s));
  b.push_back('\n');
  for (std::size_t i = 0; i < traj.size(); ++i) {
    append_fixed(b, traj.time_s[i], 6);
    for (Segment s : kColumnOrder) {
      const Eigen::Quaterniond& q = q_GS[index(s)][i];
      for (int c = 0; c < 4; ++c) {
        b.push_back(c == 0 ? '\t' : ',');
        append_fixed(b, q.coeffs()[(c + 3) % 4], 9);  // w, x, y, z (Eigen keeps x, y, z, w)
      }
    }
    b.push_back('\n');
  }
  return fmt::to_string(b);
}

std::string make_opensim_root_motion(const Trajectory& traj, const Body& body, const std::string& name) {
  const Eigen::Quaterniond q_GW = q_opensim_ground_from_w();
  const Eigen::Vector3d lift_W(0, 0, standing_height(body));
  const auto finite = [](const Eigen::Vector3d& p) { return p.allFinite(); };
  const auto p_W = held(traj.p_W_root, finite, Eigen::Vector3d::Zero().eval());
  fmt::memory_buffer b;
  auto it = std::back_inserter(b);
  fmt::format_to(it, "{}\nversion=1\nnRows={}\nnColumns=4\ninDegrees=no\nendheader\ntime\tpelvis_tx\tpelvis_ty\tpelvis_tz\n",
                 name, traj.size());
  for (std::size_t i = 0; i < traj.size(); ++i) {
    const Eigen::Vector3d p = q_GW * (p_W[i] + lift_W);
    append_fixed(b, traj.time_s[i], 6);
    for (int a = 0; a < 3; ++a) {
      b.push_back('\t');
      append_fixed(b, p[a], 6);
    }
    b.push_back('\n');
  }
  return fmt::to_string(b);
}

OpenSenseOrientations read_opensense_orientations(const std::string& path) {
  CsvReader in(path, CsvReader::Lines{});
  std::size_t line = 0;
  const Header h = read_header(in, path, line);
  OpenSenseOrientations o;
  if (h.find("DataType") != "Quaternion") {
    fail_input(path, 0, fmt::format("expected DataType=Quaternion in the header, got '{}'", h.find("DataType")));
  }
  const std::string rate = h.find("DataRate");
  o.data_rate_hz = rate.empty() ? 0.0 : number(rate, path, 0, "DataRate");
  o.imu_names = h.labels;
  o.q_GS.resize(h.labels.size());
  for_each_row(in, path, line, h, [&](const std::vector<std::string_view>& fields) {
    o.time_s.push_back(number(fields[0], path, line, "time"));
    for (std::size_t c = 0; c < h.labels.size(); ++c) {
      const auto comps = split(fields[c + 1], ',');
      if (comps.size() != 4) {
        fail_input(path, line, fmt::format("{}: expected a quaternion w,x,y,z, got '{}'", h.labels[c], fields[c + 1]));
      }
      o.q_GS[c].emplace_back(number(comps[0], path, line, h.labels[c]), number(comps[1], path, line, h.labels[c]),
                             number(comps[2], path, line, h.labels[c]), number(comps[3], path, line, h.labels[c]));
    }
  });
  return o;
}

OpenSimTable read_opensim_motion(const std::string& path) {
  CsvReader in(path, CsvReader::Lines{});
  std::size_t line = 0;
  const Header h = read_header(in, path, line);
  OpenSimTable t;
  t.labels = h.labels;
  t.in_degrees = h.find("inDegrees") == "yes";
  t.columns.resize(h.labels.size());
  for_each_row(in, path, line, h, [&](const std::vector<std::string_view>& fields) {
    t.time_s.push_back(number(fields[0], path, line, "time"));
    for (std::size_t c = 0; c < h.labels.size(); ++c) t.columns[c].push_back(number(fields[c + 1], path, line, h.labels[c]));
  });
  const std::string rows = h.find("nRows");
  if (!rows.empty() && number(rows, path, 0, "nRows") != static_cast<double>(t.time_s.size())) {
    fail_input(path, line, fmt::format("the header says nRows={}, the file has {} rows", rows, t.time_s.size()));
  }
  return t;
}

}  // namespace mmocap
