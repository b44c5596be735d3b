// The gait toolbox's Vicon CSV (docs/FORMATS-REAL.md): read, then as a truth trajectory and as body lengths.
#include "fuzz_input.hpp"
#include "mmocap/io/vicon_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mmocap::fuzz::write_input(data, size, "vicon.csv");
  mmocap::fuzz::expect_input_error_at_most([&] {
    const mmocap::ViconCsv v = mmocap::read_vicon_csv(path);
    (void)mmocap::vicon_truth(v);
    (void)mmocap::measure_vicon_lengths(v, 5);
  });
  return 0;
}
