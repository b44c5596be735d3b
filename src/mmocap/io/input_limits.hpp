#pragma once
// The bounds every reader checks before it does any work, so that a hostile or broken file is refused with a
// message naming the file and the field instead of exhausting memory, the stack or time (docs/RELIABILITY.md).
//
// Sizes a file declares (BVH frame counts, HDF5 dataset shapes) are checked against the file's real size; text
// lines and whole text files have a ceiling; sample rates and frame times lie in [kMinRateHz, kMaxRateHz].

#include <cstddef>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace mmocap {

inline constexpr double kMinRateHz = 1.0;       // slowest sample rate any reader accepts (frame time 1 s)
inline constexpr double kMaxRateHz = 10000.0;   // fastest (frame time 0.1 ms)
inline constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;        // one CSV line (1 MiB)
inline constexpr std::size_t kMaxJsonBytes = std::size_t{16} << 20;       // a body file or SENSORS.json (16 MiB)
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{1} << 30;    // a BVH file read whole (1 GiB)
inline constexpr int kMaxJsonDepth = 32;  // nesting of objects and arrays; the project's files use 3

// Throws InputError "FILE: FIELD: expected a sample rate from 1 to 10000 Hz, found X" unless rate_hz lies in
// [kMinRateHz, kMaxRateHz] (NaN and inf are outside).
void check_rate_hz(double rate_hz, const std::string& file, std::size_t line, const std::string& field);

// The whole file as text. Throws InputError naming the file when it cannot be opened, is not a regular file
// (a device, a FIFO, a folder) or is longer than max_bytes.
std::string read_text_file(const std::string& path, std::size_t max_bytes);

// JSON text parsed with the project's limits: nesting deeper than kMaxJsonDepth, a key given twice in one object
// and a number beyond double's range are InputErrors naming `source` (and the line and column, or the key), as
// is any syntax error. Nothing deeper than the limit is ever built, so the stack stays small.
nlohmann::json parse_json_limited(const std::string& text, const std::string& source);

// The value as JSON text for a message, cut to 60 characters.
std::string brief_json(const nlohmann::json& value);

}  // namespace mmocap
