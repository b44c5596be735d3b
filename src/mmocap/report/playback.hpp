#pragma once
// The report's 3D playback (docs/REPORTS.md, "3D playback"): the estimated lower body walking along its path,
// the truth's root path (and its skeleton where the truth has segment orientations) beside it, drawn in the page
// by three.js, inlined so that the page stays self-contained.
//
// What the page animates is computed here, not in the browser: per frame the joint positions of the body model
// (kinematics::calc_body_pose, paper eqs. 1-3) at the root's position, in W (Z up, X forward at the start, Y
// left), in integer millimetres, with the phase and support labels. Frames are decimated to `frame_rate_hz`
// (the sample nearest each frame's time, no interpolation across a label change), so that a one-minute
// recording adds about 0.2 MB at 25 frames a second.
//
// The library never reads argv or prints; find_three_js() is the one function here that reads a file.

#include <optional>
#include <string>

#include "mmocap/core/body.hpp"
#include "mmocap/core/trajectory.hpp"

namespace mmocap::report {

struct PlaybackInput {
  const Trajectory* estimate = nullptr;  // with q_WB of all seven segments (estimate --orientations); not owned
  const Body* body = nullptr;            // the lengths; not owned
  // On the estimate's axes (evaluation::unaligned); its skeleton is drawn where it has all q_WB. Not owned.
  const Trajectory* truth = nullptr;
};

struct PlaybackOptions {
  double frame_rate_hz = 25.0;  // frames of the animation per second of recording, Hz (> 0)
};

// The points of one body per frame, in this order (each x, y, z in mm): root, then per leg (left first) hip,
// knee, ankle, heel, toe tip. Heel and toe lie on the sole, ankle_height below the ankle.
inline constexpr int kPlaybackPoints = 11;

// The animation's data as a JSON object (see playback.cpp for its fields). Throws InputError naming the
// estimate when it has no orientations for all seven segments or fewer than two samples.
std::string make_playback_data(const PlaybackInput& input, const PlaybackOptions& options = {});

// The page's script that draws and plays the data: it needs THREE and THREE.OrbitControls loaded before it, and
// the markup of make_playback_html on the page; it moves the time plots' cursors (svg::Chart::time_cursor).
const char* playback_script();

// The markup of the player: canvas container, controls (play/pause, speed, timeline) and the data block.
std::string make_playback_html(const std::string& data_json);

// three.js (the non-module build three.min.js) and its OrbitControls, as script text: from $MMOCAP_THREE_JS
// (the folder holding three.min.js and examples/js/controls/OrbitControls.js), else Debian's libjs-three
// (/usr/share/javascript/three), else npm's three package in ./node_modules/three. nullopt when none has both.
struct ThreeJs {
  std::string three;     // three.min.js
  std::string controls;  // OrbitControls.js
  std::string folder;    // where they were found
};
std::optional<ThreeJs> find_three_js();

}  // namespace mmocap::report
