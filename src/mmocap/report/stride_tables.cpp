#include "mmocap/report/stride_tables.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "mmocap/gait/stride_summary.hpp"

namespace mmocap::report {

namespace {
std::string percent(double fraction) { return std::isfinite(fraction) ? fmt::format("{:.1f}", 100 * fraction) : "-"; }
}  // namespace

std::string stride_value_text(double v, std::string_view column) {
  if (!std::isfinite(v)) return "-";
  if (column == "turning_deg" || column == "cadence_spm") return fmt::format("{:.1f}", v);
  return fmt::format("{:.3f}", v);
}

Table stride_summary_table(const std::vector<gait::Stride>& strides) {
  Table t;
  const auto left = std::count_if(strides.begin(), strides.end(), [](const gait::Stride& s) { return s.foot == Side::left; });
  t.caption = fmt::format("{} strides ({} left, {} right)", strides.size(), left,
                          strides.size() - static_cast<std::size_t>(left));
  t.header = {"parameter", "mean", "SD", "CV %", "left", "right", "asym. %"};
  for (const auto& p : gait::summarize_strides(strides)) {
    t.rows.push_back({std::string(p.name), stride_value_text(p.mean, p.name), stride_value_text(p.sd, p.name),
                      percent(p.cv), stride_value_text(p.mean_left, p.name), stride_value_text(p.mean_right, p.name),
                      percent(p.asymmetry)});
  }
  t.note = "Over all strides of both feet; CV = SD / |mean|; asymmetry = |L - R| / ((L + R) / 2).";
  return t;
}

Table stride_rows_table(const std::vector<gait::Stride>& strides) {
  Table t;
  t.caption = "One row per stride and foot (mid-stance to mid-stance; docs/GAIT.md)";
  t.header = {"foot", "start_s", "ic_s", "tc_s", "end_s"};
  for (std::string_view c : gait::stride_parameter_columns()) t.header.emplace_back(c);
  for (const gait::Stride& s : strides) {
    std::vector<std::string> row = {std::string(name(s.foot)), fmt::format("{:.3f}", s.start_s),
                                    fmt::format("{:.3f}", s.ic_s), fmt::format("{:.3f}", s.tc_s),
                                    fmt::format("{:.3f}", s.end_s)};
    for (std::string_view c : gait::stride_parameter_columns()) row.push_back(stride_value_text(gait::stride_value(s, c), c));
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string table_text(const Table& table) {
  std::vector<std::size_t> width(table.header.size(), 0);
  for (std::size_t i = 0; i < table.header.size(); ++i) width[i] = table.header[i].size();
  for (const auto& row : table.rows) {
    for (std::size_t i = 0; i < row.size() && i < width.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  std::string out;
  auto it = std::back_inserter(out);
  if (!table.caption.empty()) fmt::format_to(it, "{}\n", table.caption);
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size() && i < width.size(); ++i) {
      if (i == 0) {
        fmt::format_to(it, "{:<{}}", cells[i], width[i]);
      } else {
        fmt::format_to(it, " {:>{}}", cells[i], width[i]);
      }
    }
    out += '\n';
  };
  line(table.header);
  for (const auto& row : table.rows) line(row);
  return out;
}

}  // namespace mmocap::report
