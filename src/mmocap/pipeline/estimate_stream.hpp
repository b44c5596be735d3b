#pragma once
// estimate_recording() (pipeline/estimate_recording.hpp) on a recording that arrives in chunks of rows, its
// trajectory leaving in chunks: what is held is one chunk and the frames whose offline gait labels are not yet
// final, not the recording. The trajectory is estimate_recording()'s to the bit (tested), rows in time order.
// Frames and units as in the trajectory (core/trajectory.hpp): W, metres, seconds.
//
// Why frames wait: estimate() relabels phases over the whole recording after the streaming step
// (gait::label_short_flights, label_squats, label_countermovements). Those look at most up to the end of a flight,
// a squat's run of low standing, and CountermovementParams::max_s back from a take-off. So a frame is final once
// a later frame `a` is neither flight nor squat nor standing low and no flight follows it for longer than max_s:
// the relabelling of everything before `a` is the same with or without what comes after. Walking and standing
// release frames within max_s (1.5 s); only an unbroken series of flights or squats (hours of jump rope) holds
// its frames until it ends (a frame costs ~60 bytes there, ~290 with orientations).
//
// What needs the whole recording and so is not streamed (can_stream() is false; the caller reads the recording
// and calls estimate_recording()): the feet alone (they stream by pipeline/feet_stream.hpp), a body without every
// mounting (calibrated from the recording),
// the offline orientation smoother and the Madgwick filter (run per sensor over the recording first),
// `--heading pelvis` with magnetometers (falls back to per-sensor if any magnetometer is silent anywhere).

#include <Eigen/Core>
#include <cstddef>
#include <functional>

#include "mmocap/core/body.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/core/trajectory.hpp"
#include "mmocap/pipeline/estimate.hpp"

namespace mmocap::pipeline {

// Whether estimate_stream() gives estimate_recording()'s answer for a recording with these sensors (`header`:
// the sensors by name, no samples needed), this body (may be null) and these options.
bool can_stream(const Recording& header, const Body* body, const EstimateOptions& options);

// Fills the chunk (header()'s sensors, in its order) with the next rows; false when there are none.
using ReadChunk = std::function<bool(Recording& chunk)>;
// Takes the next rows of the trajectory (time, the root by options.method, phase, support, sensors_missing, q_WB
// with options.write_orientations); the rows are valid for the call only.
using WriteRows = std::function<void(const Trajectory& rows)>;

struct StreamedEstimate {
  std::size_t samples = 0;
  Eigen::Vector3d p_W_root_end = Eigen::Vector3d::Zero();  // the last row's root, m
  std::size_t flights = 0;                                  // runs of flight frames
};

// The errors are estimate_recording()'s, after the last chunk (so that a bad row later in the file still names
// its line first): no sample with every sensor's orientation, a position that is not finite. Nothing is written
// after a non-finite position. Requires can_stream(header, &body, options). cut_every: how many frames wait
// before a cut is looked for (the cost of a look is a scan back over about max_s of frames; tests take small
// ones to cut often).
StreamedEstimate estimate_stream(const Recording& header, const ReadChunk& read, const Body& body,
                                 const EstimateOptions& options, const WriteRows& write,
                                 std::size_t cut_every = 4096);

}  // namespace mmocap::pipeline
