// BVH (docs/FORMATS-REAL.md): parse, forward kinematics of the first frames, the unit guess and the trajectory.
#include <algorithm>

#include "fuzz_input.hpp"
#include "mmocap/io/bvh.hpp"
#include "mmocap/io/bvh_trajectory.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mmocap::fuzz::expect_input_error_at_most([&] {
    const mmocap::BvhClip clip = mmocap::parse_bvh(mmocap::fuzz::as_text(data, size), "clip.bvh");
    for (std::size_t f = 0; f < std::min<std::size_t>(clip.frame_count(), 4); ++f) {
      (void)mmocap::calc_global_poses(clip, f);
    }
    (void)mmocap::calc_rest_positions(clip);
    (void)mmocap::guess_length_unit(clip);
    mmocap::BvhTrajectoryOptions options;
    options.unit = mmocap::BvhLengthUnit::metre;
    (void)mmocap::bvh_trajectory(clip, options);
  });
  return 0;
}
