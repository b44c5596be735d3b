// The two public foot-IMU formats (io/foot_datasets.hpp): the format sniffed from the first line, then the file read
// as x-io Gait-Tracking (a time column, repeated rows dropped) and as gaitmap (two header rows, rate by row index).
#include "fuzz_input.hpp"
#include "mmocap/io/foot_datasets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mmocap::fuzz::write_input(data, size, "feet.csv");
  (void)mmocap::sniff_foot_dataset(path);
  for (const mmocap::ColumnMap& map : {mmocap::xio_gait_tracking_map(), mmocap::gaitmap_map()}) {
    mmocap::fuzz::expect_input_error_at_most([&] { mmocap::fuzz::screen(mmocap::read_mapped_csv(path, map)); });
  }
  return 0;
}
