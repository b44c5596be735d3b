#pragma once
// `--param NAME=VALUE`, as orient and estimate take it: the text split at '=', the value a whole number.

#include <string>
#include <utility>

namespace mmocap::cli {

// Throws InputError naming `option` for a missing '=' or a value that is not a number.
std::pair<std::string, double> parse_param(const std::string& text, const std::string& option);

}  // namespace mmocap::cli
