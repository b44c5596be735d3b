// SENSORS.json, the Xsens sensor map (docs/FORMATS-REAL.md).
#include "fuzz_input.hpp"
#include "mmocap/io/xsens_mt.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(mmocap::fuzz::as_text(data, size));
  mmocap::fuzz::expect_input_error_at_most([&] { (void)mmocap::parse_sensor_map_json(text, "SENSORS.json"); });
  return 0;
}
