// One Xsens MT Manager text export (docs/FORMATS-REAL.md), mapped to the pelvis, read as a recording: both the
// packet-counter and the SampleTimeFine clocks, with and without a rate override.
#include "fuzz_input.hpp"
#include "mmocap/io/xsens_mt.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mmocap::fuzz::write_input(data, size, "trial-000_00B40B91.txt");
  mmocap::SensorMap map;
  map.source = "SENSORS.json";
  map.sensors.push_back({"00B40B91", mmocap::Segment::pelvis});
  mmocap::fuzz::expect_input_error_at_most([&] { mmocap::fuzz::screen(mmocap::read_xsens_mt({path}, map).recording); });
  map.rate_hz = 100.0;
  mmocap::fuzz::expect_input_error_at_most([&] { (void)mmocap::read_xsens_mt({path}, map); });
  return 0;
}
