#pragma once
// Reading a small text file whole, and parsing JSON with an error that names the file (every JSON the project
// reads: SENSORS.json, column maps).

#include <nlohmann/json.hpp>
#include <string>

namespace mmocap {

// The file's bytes; throws InputError naming the file when it cannot be opened.
std::string read_text_file(const std::string& path);

// Throws InputError "<source>: invalid JSON: ..." with the parser's line and column.
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

}  // namespace mmocap
