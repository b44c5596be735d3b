#pragma once
// estimate_feet() (pipeline/feet_estimate.hpp) on a recording read in chunks of rows, its trajectory leaving in
// chunks: held are one chunk, each foot's open swing, the rows before the first stride and a few seconds of rows
// for the phase labels, not the recording. The trajectory is estimate_feet()'s to the bit (tested on a simulated
// walk and a real foot set). Frames and units as there: W of the first stride, metres, seconds.
//
// The recording is read twice (`open` starts a new read from its first row):
//   1. each foot's |f| while it stands (over the still test's stances of the whole series), which the rolling-rest
//      statistic subtracts (displacement/rolling_rest.hpp), so that nothing can be final before the end of this
//      read; kept from it: the still test's stances, 1 byte a sample a foot (an hour at 100 Hz: 0.7 MB for both
//      feet), and the recording's rate (the swing smoother's buffer);
//   2. the rolling-rest plan running ahead of the estimate: each long swing of the still test searched on a window
//      around it once rolling_rest_margin_s has passed its end, the statistic's running sum carried so that the
//      window's means are the whole series' to the bit, its instants a zero-velocity update or the end of a
//      stride; a sample goes on once no swing still to be searched holds it. Then each foot's orientation filter
//      and strapdown sample by sample; a swing's samples leave once it lands (its velocity error spread over it,
//      or the per-stride smoother's correction); the end of a stride at a rolling instant once instant_search_s
//      has passed; the rows wait for the foot's first stride (W's X) and leave rotated into W; the phase labels
//      come from gait::find_strides and label_feet_phases on a sliding window of rows whose margins
//      (max_stride_s, the stances' edges, stand_margin_s) make them final.
// Where a foot swings (or has no samples) longer than max_open_swing_s (no stance: the open swing's rows wait) or
// finds no first stride within max_heading_wait_s, NeedsWholeRecording is thrown, possibly after rows were given
// to `write`: the caller discards them and estimates the recording whole (estimate_feet(); `estimate` commits
// its file only at the end). A recording that changes between the two reads (a file still being written) is
// refused with InputError.
//
// What is not streamed (can_stream_feet() false): the zero-velocity filter's smoother (zupt_smoother, its
// backward pass needs the whole series), the offline orientation smoother and the Madgwick filter, a recording
// that is not the feet alone (one or both feet, with or without the pelvis, which the feet's estimate does not
// use; can_stream_foot_sensors() takes the foot sensors of any recording), and a rolling-rest search whose
// instants of two swings could merge (min_separation_s at least 2 edge_s: the windowed search takes one swing at
// a time).

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <functional>
#include <stdexcept>

#include "mmocap/core/body.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/core/trajectory.hpp"
#include "mmocap/gait/strides.hpp"
#include "mmocap/pipeline/estimate_stream.hpp"
#include "mmocap/pipeline/feet_estimate.hpp"

namespace mmocap::pipeline {

bool can_stream_feet(const Recording& header, const FeetOptions& options);
// The same options, and one or both foot sensors in any recording (the full suit's too, whose other sensors the
// feet's estimate does not read: `mmocap gait`).
bool can_stream_foot_sensors(const Recording& header, const FeetOptions& options);

// A new read of the recording from its first row (each read's chunks in the header's sensors and order).
using OpenRecording = std::function<ReadChunk()>;

struct FeetStreamLimits {
  double max_open_swing_s = 600.0;     // a foot's swing held this long at most before the whole-recording path, s
  double max_heading_wait_s = 1800.0;  // the rows held for the first stride at most this long, s
  std::size_t label_block_rows = 4096; // rows between two labellings of the phase window (tests take small ones)
};

struct NeedsWholeRecording : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct StreamedFeet {
  std::size_t samples = 0;
  bool feet_apart_known = false;
  std::array<bool, 2> measured{};                                 // by Side
  std::array<Eigen::Vector3d, 2> p_W_end{};                       // each measured foot's last position, m
};

// The errors are estimate_feet()'s (at the end, after the last read), and NeedsWholeRecording as above.
// Requires can_stream_foot_sensors(header, options). `write` takes the rows (time, p_W_foot, q_WB of the feet, contact,
// support with both feet, phase), valid for the call only.
StreamedFeet estimate_feet_stream(const Recording& header, const OpenRecording& open, const Body* body,
                                  const FeetOptions& options, const WriteRows& write,
                                  const FeetStreamLimits& limits = {});

struct StreamedGait {
  StreamedFeet feet;
  std::vector<gait::Stride> strides;  // estimate_feet()'s FeetEstimate::strides
  // Each measured foot's sagittal axis in S, signed (gait/strides.hpp: the middle of a swing turns about it the
  // negative way), by Side.
  std::array<Eigen::Vector3d, 2> sagittal_axis_S{};
};

// estimate_feet()'s strides (gait::find_strides() on the whole trajectory, with the stride width where the feet's
// start apart is known) from the recording streamed: estimate_feet_stream() twice, sharing its first read (the
// still test's), so three reads. The first finds each foot's sagittal axis up to its sign (the gyroscope's principal axis over all its swings, summed as
// the rows become final); the second finds the strides on the phase window with that axis, both ways, each
// stride taken from the labelling where its start is final, and signs each foot's axis at the end by all its
// swings' votes. `write` takes the second's rows. Held besides the stream's: the strides found (both ways).
// Where it can differ from the whole trajectory's: a foot off the ground longer than the window's margin (~6 s)
// casts no vote on the sign, and strides of both feet that start at the same instant may come in the other
// order. Errors and NeedsWholeRecording as estimate_feet_stream().
StreamedGait find_strides_stream(const Recording& header, const OpenRecording& open, const Body* body,
                                 const FeetOptions& options, const WriteRows& write,
                                 const FeetStreamLimits& limits = {});

}  // namespace mmocap::pipeline
