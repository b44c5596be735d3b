// A BROAD trial (HDF5): read, then as a recording.
#include "fuzz_input.hpp"
#include "mmocap/io/broad_hdf5.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mmocap::fuzz::write_input(data, size, "trial.hdf5");
  mmocap::fuzz::expect_input_error_at_most([&] { (void)mmocap::to_recording(mmocap::read_broad_hdf5(path)); });
  return 0;
}
