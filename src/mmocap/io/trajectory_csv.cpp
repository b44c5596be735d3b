#include "mmocap/io/trajectory_csv.hpp"

#include <cmath>
#include <iterator>
#include <optional>

#include "mmocap/core/error.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/io/csv_reader.hpp"
#include "mmocap/io/fixed_decimal.hpp"
#include "mmocap/io/input_limits.hpp"
#include "mmocap/io/output_file.hpp"

namespace mmocap {

namespace {

constexpr std::array<std::string_view, 4> kQuatSuffix = {"_qw", "_qx", "_qy", "_qz"};
constexpr std::array<std::string_view, 2> kContactNames = {"contact_l", "contact_r"};
constexpr std::array<std::string_view, 3> kPosSuffix = {"_px", "_py", "_pz"};

// The three columns <prefix>_p{x,y,z}: all found, or none (then npos); some of them is an error.
std::optional<std::array<std::size_t, 3>> find_position_columns(const CsvReader& csv, std::string_view prefix) {
  std::array<std::size_t, 3> cols{};
  std::size_t found = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    cols[k] = csv.find_column(std::string(prefix) + std::string(kPosSuffix[k]));
    found += cols[k] != CsvReader::npos ? 1 : 0;
  }
  if (found == 0) return std::nullopt;
  if (found != 3) {
    fail_input(csv.path(), 0,
               "'" + std::string(prefix) + "' has only " + std::to_string(found) + " of the columns _px, _py, _pz");
  }
  return cols;
}
constexpr double kUnitTolerance = 1e-3;

std::string allowed_phases() {
  std::string s;
  for (std::size_t i = 0; i < kPhaseCount; ++i) {
    s += (s.empty() ? "" : ", ") + std::string(name(static_cast<Phase>(i)));
  }
  return s;
}

// Positions in m to the micrometre; the same text as fmt's ",{:.6f}" (fixed_decimal.hpp).
void write_position(fmt::memory_buffer& out, const Eigen::Vector3d& p) {
  for (int k = 0; k < 3; ++k) {
    out.push_back(',');
    append_fixed(out, p[k], 6);
  }
}

void write_count(fmt::memory_buffer& out, std::uint8_t value) {
  const fmt::format_int text(value);
  out.push_back(',');
  out.append(text.data(), text.data() + text.size());
}

// A NaN or inf in a result is never written as if it were one (docs/RELIABILITY.md): the root's position and the
// feet's, whichever the trajectory has.
void require_finite(const Trajectory& traj, const TrajectoryColumns& c, const std::string& path) {
  const auto check = [&](const std::vector<Eigen::Vector3d>& p, std::string_view what) {
    for (std::size_t i = 0; i < traj.size(); ++i) {
      if (p[i].allFinite()) continue;
      fail_input(path, 0, fmt::format("not written: the {} position at t = {:.3f} s is not finite (the estimate "
                                      "failed there)", what, traj.time_s[i]));
    }
  };
  if (c.root) check(traj.p_W_root, "root");
  for (Side side : kSides) {
    if (c.foot[index(side)]) check(traj.p_W_foot[index(side)], name(foot(side)));
  }
}

}  // namespace

Trajectory read_trajectory_csv(const std::string& path, TrajectoryNeeds needs) {
  CsvReader csv(path);
  Trajectory traj;
  const std::size_t time_col = csv.require_column("time");
  const auto pos_cols = find_position_columns(csv, "pelvis");
  std::array<std::optional<std::array<std::size_t, 3>>, 2> foot_cols;
  for (Side side : kSides) foot_cols[index(side)] = find_position_columns(csv, name(foot(side)));
  if (!pos_cols && (needs == TrajectoryNeeds::root || (!foot_cols[0] && !foot_cols[1]))) {
    fail_input(path, 0,
               needs == TrajectoryNeeds::root
                   ? "missing columns pelvis_px, pelvis_py, pelvis_pz (the root's path)"
                   : "missing columns pelvis_p{x,y,z}, foot_l_p{x,y,z} or foot_r_p{x,y,z}: expected the root's "
                     "path or at least one foot's");
  }
  const std::size_t phase_col = csv.find_column("phase");
  const std::size_t support_col = csv.find_column("support");
  const std::size_t missing_col = csv.find_column("sensors_missing");
  std::array<std::size_t, 2> contact_cols{};
  for (Side side : kSides) contact_cols[index(side)] = csv.find_column(kContactNames[index(side)]);

  std::array<std::array<std::size_t, 4>, kSegmentCount> quat_cols{};
  std::array<bool, kSegmentCount> has_quat{};
  for (Segment seg : kSegments) {
    std::size_t found = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      quat_cols[index(seg)][k] = csv.find_column(std::string(name(seg)) + std::string(kQuatSuffix[k]));
      found += quat_cols[index(seg)][k] != CsvReader::npos ? 1 : 0;
    }
    if (found != 0 && found != 4) {
      fail_input(path, 0,
                 "segment '" + std::string(name(seg)) + "' has only " + std::to_string(found) +
                     " of the columns _qw, _qx, _qy, _qz");
    }
    has_quat[index(seg)] = found == 4;
  }

  while (csv.next_row()) {
    const double t = csv.required_number(time_col);
    if (!traj.time_s.empty() && !(t > traj.time_s.back())) {
      csv.fail("time " + std::string(csv.field(time_col)) +
               " s is not after the previous sample's: time must be strictly increasing");
    }
    traj.time_s.push_back(t);
    if (pos_cols) {
      const auto& c = *pos_cols;
      traj.p_W_root.emplace_back(csv.number(c[0]), csv.number(c[1]), csv.number(c[2]));
    }
    for (Side side : kSides) {
      if (!foot_cols[index(side)]) continue;
      const auto& c = *foot_cols[index(side)];
      traj.p_W_foot[index(side)].emplace_back(csv.number(c[0]), csv.number(c[1]), csv.number(c[2]));
    }
    if (phase_col != CsvReader::npos) {
      const auto p = find_phase(csv.field(phase_col));
      if (!p) {
        csv.fail("column 'phase': expected one of " + allowed_phases() + ", found '" +
                 std::string(csv.field(phase_col)) + "'");
      }
      traj.phase.push_back(*p);
    }
    if (support_col != CsvReader::npos) {
      const auto s = find_support(csv.field(support_col));
      if (!s) {
        csv.fail("column 'support': expected one of left, right, double, none, found '" +
                 std::string(csv.field(support_col)) + "'");
      }
      traj.support.push_back(*s);
    }
    if (missing_col != CsvReader::npos) {
      const double m = csv.required_number(missing_col);
      if (!(m >= 0 && m <= static_cast<double>(kSegmentCount)) || std::floor(m) != m) {
        csv.fail("column 'sensors_missing': expected a whole number from 0 to 7, found '" +
                 std::string(csv.field(missing_col)) + "'");
      }
      traj.sensors_missing.push_back(static_cast<std::uint8_t>(m));
    }
    for (Side side : kSides) {
      if (contact_cols[index(side)] == CsvReader::npos) continue;
      const double c = csv.required_number(contact_cols[index(side)]);
      if (c != 0.0 && c != 1.0) {
        csv.fail("column '" + std::string(kContactNames[index(side)]) + "': expected 0 or 1, found '" +
                 std::string(csv.field(contact_cols[index(side)])) + "'");
      }
      traj.contact[index(side)].push_back(static_cast<std::uint8_t>(c));
    }
    for (Segment seg : kSegments) {
      if (!has_quat[index(seg)]) continue;
      const auto& qc = quat_cols[index(seg)];
      Eigen::Quaterniond q(csv.number(qc[0]), csv.number(qc[1]), csv.number(qc[2]), csv.number(qc[3]));
      const double norm = q.norm();
      if (std::isfinite(norm)) {
        if (std::abs(norm - 1.0) > kUnitTolerance) {
          csv.fail("columns '" + std::string(name(seg)) + "_q{w,x,y,z}': expected a unit quaternion, found norm " +
                   fmt::format("{:.6g}", norm));
        }
        q.normalize();
      }
      traj.q_WB[index(seg)].push_back(q);
    }
  }
  if (traj.time_s.empty()) fail_input(path, csv.line(), "no samples after the header");
  if (traj.size() >= 2) check_rate_hz(1.0 / median_time_step(traj.time_s), path, 0, "column 'time' (median step)");
  return traj;
}

TrajectoryColumns TrajectoryColumns::of(const Trajectory& traj) {
  const std::size_t n = traj.size();
  TrajectoryColumns c;
  if (n == 0) return c;
  c.root = traj.p_W_root.size() == n;
  c.phase = traj.phase.size() == n;
  c.support = traj.support.size() == n;
  c.sensors_missing = traj.sensors_missing.size() == n;
  for (Side side : kSides) c.contact[index(side)] = traj.contact[index(side)].size() == n;
  for (Segment seg : kSegments) c.q_WB[index(seg)] = traj.q_WB[index(seg)].size() == n;
  for (Side side : kSides) c.foot[index(side)] = traj.p_W_foot[index(side)].size() == n;
  return c;
}

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::string& path, const TrajectoryColumns& columns,
                                         const WriteOptions& options)
    : columns_(columns), out_(std::make_unique<OutputFile>(path, options.overwrite)) {
  OutputFile& out = *out_;
  auto it = std::back_inserter(out.buffer());
  out.write("time");
  if (columns_.root) out.write(",pelvis_px,pelvis_py,pelvis_pz");
  if (columns_.phase) out.write(",phase");
  if (columns_.support) out.write(",support");
  if (columns_.sensors_missing) out.write(",sensors_missing");
  for (Side side : kSides) {
    if (columns_.contact[index(side)]) fmt::format_to(it, ",{}", kContactNames[index(side)]);
  }
  for (Segment seg : kSegments) {
    if (!columns_.q_WB[index(seg)]) continue;
    for (auto suffix : kQuatSuffix) fmt::format_to(it, ",{}{}", name(seg), suffix);
  }
  for (Side side : kSides) {
    if (!columns_.foot[index(side)]) continue;
    for (auto suffix : kPosSuffix) fmt::format_to(it, ",{}{}", name(foot(side)), suffix);
  }
  out.write("\n");
}

TrajectoryCsvWriter::~TrajectoryCsvWriter() = default;

void TrajectoryCsvWriter::write(const Trajectory& traj) {
  const std::size_t n = traj.size();
  const TrajectoryColumns& c = columns_;
  require_finite(traj, c, out_->path());
  OutputFile& out = *out_;
  fmt::memory_buffer& buf = out.buffer();
  for (std::size_t i = 0; i < n; ++i) {
    append_fixed(buf, traj.time_s[i], 9);
    if (c.root) write_position(buf, traj.p_W_root[i]);
    if (c.phase) {
      buf.push_back(',');
      out.write(name(traj.phase[i]));
    }
    if (c.support) {
      buf.push_back(',');
      out.write(name(traj.support[i]));
    }
    if (c.sensors_missing) write_count(buf, traj.sensors_missing[i]);
    for (Side side : kSides) {
      if (c.contact[index(side)]) write_count(buf, traj.contact[index(side)][i]);
    }
    for (Segment seg : kSegments) {
      if (!c.q_WB[index(seg)]) continue;
      const Eigen::Quaterniond& q = traj.q_WB[index(seg)][i];
      for (double v : {q.w(), q.x(), q.y(), q.z()}) {
        buf.push_back(',');
        append_fixed(buf, v, 9);
      }
    }
    for (Side side : kSides) {
      if (c.foot[index(side)]) write_position(buf, traj.p_W_foot[index(side)][i]);
    }
    buf.push_back('\n');
    out.flush_if_full();
  }
}

void TrajectoryCsvWriter::commit() { out_->commit(); }

void write_trajectory_csv(const Trajectory& traj, const std::string& path, const WriteOptions& options) {
  const TrajectoryColumns columns = TrajectoryColumns::of(traj);
  require_finite(traj, columns, path);  // before anything else is said about the target
  TrajectoryCsvWriter writer(path, columns, options);
  writer.write(traj);
  writer.commit();
}

}  // namespace mmocap
