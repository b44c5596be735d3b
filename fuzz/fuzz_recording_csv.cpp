// The project's recording CSV (docs/FORMATS.md): read, then what every command asks of a recording (its median
// step, its dropped samples, the screening for implausible values and gaps).
#include "fuzz_input.hpp"
#include "mmocap/io/recording_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mmocap::fuzz::write_input(data, size, "rec.csv");
  mmocap::fuzz::expect_input_error_at_most([&] {
    const mmocap::Recording rec = mmocap::read_recording_csv(path);
    (void)mmocap::median_time_step(rec.time_s);
    for (const auto& s : rec.sensors) (void)mmocap::count_dropped(rec, s);
    mmocap::fuzz::screen(rec);
  });
  return 0;
}
