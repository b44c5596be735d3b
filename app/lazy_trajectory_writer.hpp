#pragma once
// A streamed trajectory's output: the CSV file opened (not yet committed) at the first chunk of rows, whose
// columns it takes, then each chunk appended. The caller commits the writer at the end, or drops it (nothing left).

#include <functional>
#include <memory>
#include <string>

#include "mmocap/core/trajectory.hpp"
#include "mmocap/io/output_file.hpp"
#include "mmocap/io/trajectory_csv.hpp"

namespace mmocap::cli {

// `path` and `writer` must outlive the returned function.
inline std::function<void(const Trajectory&)> write_lazily(const std::string& path, bool force,
                                                           std::unique_ptr<TrajectoryCsvWriter>& writer) {
  return [&path, force, &writer](const Trajectory& rows) {
    if (!writer) writer = std::make_unique<TrajectoryCsvWriter>(path, TrajectoryColumns::of(rows), WriteOptions{force});
    writer->write(rows);
  };
}

}  // namespace mmocap::cli
