// Any logger's CSV read with a column map (io/mapped_csv.hpp): a map with a time column in ms that must agree with
// its rate, a magnetometer, a rotated axis mapping and repeated rows dropped; then screened as every command does.
#include "fuzz_input.hpp"
#include "mmocap/io/mapped_csv.hpp"

namespace {

const mmocap::ColumnMap& column_map() {
  static const mmocap::ColumnMap map = mmocap::parse_column_map_json(
      R"({"format": "csv-columns", "time": {"column": "t_ms", "unit": "ms"}, "rate_hz": 100,
          "repeated_rows": "drop",
          "sensors": {"foot_l": {"acc": ["ax", "ay", "az"], "acc_unit": "g", "gyr": ["gx", "gy", "gz"],
                                 "gyr_unit": "deg/s", "mag": ["mx", "my", "mz"],
                                 "mag_unit": "any", "axes": ["y", "-x", "z"]}}})",
      "map.json");
  return map;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mmocap::fuzz::write_input(data, size, "log.csv");
  mmocap::fuzz::expect_input_error_at_most([&] { mmocap::fuzz::screen(mmocap::read_mapped_csv(path, column_map())); });
  return 0;
}
