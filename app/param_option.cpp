#include "param_option.hpp"

#include <stdexcept>

#include "mmocap/core/error.hpp"

namespace mmocap::cli {

std::pair<std::string, double> parse_param(const std::string& text, const std::string& option) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) fail_input(option, 0, "'" + text + "': expected NAME=VALUE");
  try {
    std::size_t used = 0;
    const double value = std::stod(text.substr(eq + 1), &used);
    if (used != text.size() - eq - 1) throw std::invalid_argument(text);
    return {text.substr(0, eq), value};
  } catch (const std::exception&) {
    fail_input(option, 0, "'" + text + "': expected a number after '='");
  }
}

}  // namespace mmocap::cli
