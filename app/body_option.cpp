#include "body_option.hpp"

namespace mmocap::cli {

void add_allow_any_body_flag(CLI::App* cmd, bool& allow_any_body) {
  cmd->add_flag("--allow-any-body", allow_any_body,
                "Accept body lengths outside a human's range (a thigh of 0.20-0.75 m, ...; docs/RELIABILITY.md)");
}

}  // namespace mmocap::cli
