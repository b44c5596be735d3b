#include "body_option.hpp"

#include "mmocap/io/body_json.hpp"

namespace mmocap::cli {

void add_allow_any_body_flag(CLI::App* cmd, bool& allow_any_body) {
  cmd->add_flag("--allow-any-body", allow_any_body,
                "Accept body lengths outside a human's range (a thigh of 0.20-0.75 m, ...; docs/RELIABILITY.md)");
}

std::optional<Body> read_optional_body(const std::string& path, bool allow_any_body) {
  if (path.empty()) return std::nullopt;
  return read_body_json(path, {.allow_any_lengths = allow_any_body});
}

}  // namespace mmocap::cli
