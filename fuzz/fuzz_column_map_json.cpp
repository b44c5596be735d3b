// A column map (io/mapped_csv.hpp, docs/FORMATS-REAL.md "Column maps"): the JSON naming a logger's columns.
#include "fuzz_input.hpp"
#include "mmocap/io/mapped_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(mmocap::fuzz::as_text(data, size));
  mmocap::fuzz::expect_input_error_at_most([&] { (void)mmocap::parse_column_map_json(text, "map.json"); });
  return 0;
}
