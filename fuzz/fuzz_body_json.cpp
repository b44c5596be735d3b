// The body file (docs/FORMATS.md, "Body"), with and without the human length checks.
#include "fuzz_input.hpp"
#include "mmocap/io/body_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(mmocap::fuzz::as_text(data, size));
  mmocap::fuzz::expect_input_error_at_most([&] { (void)mmocap::parse_body_json(text, "body.json"); });
  mmocap::fuzz::expect_input_error_at_most(
      [&] { (void)mmocap::parse_body_json(text, "body.json", {.allow_any_lengths = true}); });
  return 0;
}
