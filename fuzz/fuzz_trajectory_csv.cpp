// The project's trajectory and truth CSV (docs/FORMATS.md).
#include "fuzz_input.hpp"
#include "mmocap/io/trajectory_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mmocap::fuzz::write_input(data, size, "traj.csv");
  mmocap::fuzz::expect_input_error_at_most([&] { (void)mmocap::read_trajectory_csv(path); });
  return 0;
}
