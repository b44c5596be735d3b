#include "mmocap/io/input_limits.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "mmocap/core/error.hpp"

namespace mmocap {

void check_rate_hz(double rate_hz, const std::string& file, std::size_t line, const std::string& field) {
  if (rate_hz >= kMinRateHz && rate_hz <= kMaxRateHz) return;
  fail_input(file, line,
             fmt::format("{}: expected a sample rate from {:g} to {:g} Hz, found {:.6g} Hz", field, kMinRateHz,
                         kMaxRateHz, rate_hz));
}

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) fail_input(path, 0, "cannot open: no such file");
  if (!std::filesystem::is_regular_file(status)) {
    fail_input(path, 0, "not a regular file (a folder, device or pipe cannot be read as one)");
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes) {
    fail_input(path, 0, fmt::format("{} bytes, more than the {} that a file of this kind may have", size, max_bytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_input(path, 0, "cannot open");
  std::string text;
  text.resize(ec ? 0 : static_cast<std::size_t>(size));
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) fail_input(path, 0, "read error");
  return text;
}

nlohmann::json parse_json_limited(const std::string& text, const std::string& source) {
  using nlohmann::json;
  if (text.size() > kMaxJsonBytes) {
    fail_input(source, 0, fmt::format("{} bytes of JSON, more than the {} allowed", text.size(), kMaxJsonBytes));
  }
  // The keys seen so far in each open object (an array level holds an empty set).
  std::vector<std::set<std::string>> keys;
  const json::parser_callback_t limit = [&](int depth, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (depth >= kMaxJsonDepth) {
          fail_input(source, 0, fmt::format("JSON nested deeper than {} levels", kMaxJsonDepth));
        }
        keys.emplace_back();
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!keys.empty()) keys.pop_back();
        break;
      case json::parse_event_t::key:
        if (!keys.empty() && !keys.back().insert(parsed.get<std::string>()).second) {
          fail_input(source, 0, "key '" + parsed.get<std::string>() + "' given twice in one object");
        }
        break;
      case json::parse_event_t::value:
        break;
    }
    return true;
  };
  try {
    return json::parse(text, limit);
  } catch (const json::parse_error& e) {
    // nlohmann's message already says "at line L, column C".
    const std::string what = e.what();
    const auto pos = what.find("parse error");
    throw InputError(source + ": invalid JSON: " + (pos == std::string::npos ? what : what.substr(pos)));
  } catch (const json::out_of_range& e) {
    // "number overflow parsing '1e400'": say which number, without the library's prefix.
    const std::string what = e.what();
    const auto pos = what.find('\'');
    throw InputError(source + ": invalid JSON: number " + (pos == std::string::npos ? std::string() : what.substr(pos) + " ") +
                     "is beyond the range of a double (about 1.8e308)");
  } catch (const json::exception& e) {
    throw InputError(source + ": invalid JSON: " + std::string(e.what()));
  }
}

std::string brief_json(const nlohmann::json& value) {
  constexpr std::size_t kMax = 60;
  std::string text = value.dump();
  if (text.size() > kMax) text = text.substr(0, kMax) + "...";
  return text;
}

}  // namespace mmocap
