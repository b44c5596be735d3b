#include "mmocap/report/stride_csv.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "mmocap/gait/stride_summary.hpp"
#include "mmocap/io/output_file.hpp"

namespace mmocap {

void write_strides_csv(const std::vector<gait::Stride>& strides, const std::string& path,
                       const WriteOptions& options) {
  OutputFile out(path, options.overwrite);
  auto it = std::back_inserter(out.buffer());
  out.write("foot,start_s,end_s,ic_s,tc_s");
  for (std::string_view c : gait::stride_parameter_columns()) fmt::format_to(it, ",{}", c);
  out.write("\n");
  for (const gait::Stride& s : strides) {
    fmt::format_to(it, "{},{:.6f},{:.6f},{:.6f},{:.6f}", name(s.foot), s.start_s, s.end_s, s.ic_s, s.tc_s);
    for (std::string_view c : gait::stride_parameter_columns()) {
      const double v = gait::stride_value(s, c);
      if (!std::isfinite(v)) {
        out.write(",");
      } else if (c == "turning_deg" || c == "cadence_spm") {
        fmt::format_to(it, ",{:.2f}", v);
      } else if (c.ends_with("_s")) {
        fmt::format_to(it, ",{:.6f}", v);
      } else {
        fmt::format_to(it, ",{:.4f}", v);
      }
    }
    out.write("\n");
    out.flush_if_full();
  }
  out.commit();
}

}  // namespace mmocap
