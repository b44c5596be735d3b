#pragma once
// --allow-any-body, for every command that reads a body file: lengths outside a human's range are refused
// unless it is given (io/body_json.hpp, BodyReadOptions).

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "mmocap/core/body.hpp"

namespace mmocap::cli {

void add_allow_any_body_flag(CLI::App* cmd, bool& allow_any_body);

// The body file of an optional --body (none for an empty path), read with --allow-any-body's choice.
std::optional<Body> read_optional_body(const std::string& path, bool allow_any_body);

}  // namespace mmocap::cli
