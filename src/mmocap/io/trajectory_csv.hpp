#pragma once
// Truth (*.truth.csv) and trajectory (*.traj.csv) files (docs/FORMATS.md): `time`, pelvis_p{x,y,z}, then any of
// phase, support, contact_l, contact_r, <seg>_q{w,x,y,z}, foot_l_p{x,y,z}, foot_r_p{x,y,z} (each foot sensor's
// path, written where the feet were estimated on their own). Both read into a Trajectory; absent columns stay
// empty.

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "mmocap/core/trajectory.hpp"
#include "mmocap/io/recording_csv.hpp"

namespace mmocap {

// What a reader needs: the root (every job that lays a root over a truth), or the root or at least one foot's
// path (the gait parameters, which a feet-only estimate gives).
enum class TrajectoryNeeds : std::uint8_t { root, root_or_feet };

Trajectory read_trajectory_csv(const std::string& path, TrajectoryNeeds needs = TrajectoryNeeds::root);

// Writes the columns that the trajectory has: positions with 1e-6 m resolution, quaternions with nine decimals.
void write_trajectory_csv(const Trajectory& traj, const std::string& path, const WriteOptions& options = {});

// Which columns a trajectory file has besides `time`.
struct TrajectoryColumns {
  bool root = false;
  bool phase = false;
  bool support = false;
  bool sensors_missing = false;
  std::array<bool, 2> contact{};  // by Side
  std::array<bool, kSegmentCount> q_WB{};
  std::array<bool, 2> foot{};  // by Side
  // Those that `traj` has for every sample (none for an empty trajectory).
  static TrajectoryColumns of(const Trajectory& traj);
};

class OutputFile;  // io/output_file.hpp

// The same file written in chunks of rows (`mmocap estimate` streams it, pipeline/estimate_stream.hpp):
// write_trajectory_csv() is one write() and commit(), so both give the same bytes. The file appears on commit()
// only, complete (io/output_file.hpp); a writer destroyed without it leaves nothing.
class TrajectoryCsvWriter {
 public:
  // Writes the header; InputError when the target exists and !options.overwrite.
  TrajectoryCsvWriter(const std::string& path, const TrajectoryColumns& columns, const WriteOptions& options = {});
  ~TrajectoryCsvWriter();
  TrajectoryCsvWriter(const TrajectoryCsvWriter&) = delete;
  TrajectoryCsvWriter& operator=(const TrajectoryCsvWriter&) = delete;

  // Appends the rows (each of the columns' vectors as long as time_s). InputError, naming the time, for a root or
  // foot position that is not finite: a NaN is never written as if it were a result.
  void write(const Trajectory& rows);
  void commit();

 private:
  TrajectoryColumns columns_;
  std::unique_ptr<OutputFile> out_;
};

}  // namespace mmocap
