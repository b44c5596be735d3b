#pragma once
// The body file (docs/FORMATS.md, "Body"): segment lengths in metres and sensor mountings q_BS (w, x, y, z).
// Unknown keys, a key given twice, non-positive lengths, lengths outside a human's range (unless allowed) and
// quaternions whose norm is off 1 by more than 1e-3 are errors that name the JSON key; a valid quaternion is
// normalised on reading. JSON is parsed with the limits of io/input_limits.hpp.

#include <string>

#include "mmocap/core/body.hpp"
#include "mmocap/io/recording_csv.hpp"

namespace mmocap {

struct BodyReadOptions {
  // Accept lengths outside a human's range (io/body_json.cpp lists them: thigh 0.20-0.75 m, shank 0.20-0.70 m,
  // hip width 0.08-0.50 m, ankle height 0.02-0.20 m, foot 0.01-0.40 m, a sensor within 1 m of its segment's
  // origin). Default false: such a length is an error naming the key (usually a unit mistake).
  bool allow_any_lengths = false;
};

Body read_body_json(const std::string& path, const BodyReadOptions& options = {});
// Same, from text (`source` names it in messages).
Body parse_body_json(const std::string& text, const std::string& source, const BodyReadOptions& options = {});

void write_body_json(const Body& body, const std::string& path, const WriteOptions& options = {});

}  // namespace mmocap
