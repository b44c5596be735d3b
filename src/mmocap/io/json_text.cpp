#include "mmocap/io/json_text.hpp"

#include <fstream>
#include <sstream>

#include "mmocap/core/error.hpp"

namespace mmocap {

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    const auto pos = what.find("parse error");
    throw InputError(source + ": invalid JSON: " + (pos == std::string::npos ? what : what.substr(pos)));
  }
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_input(path, 0, "cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace mmocap
