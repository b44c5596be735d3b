#include "mmocap/io/bvh_legs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mmocap/core/error.hpp"

namespace mmocap {

namespace {

enum class Role : std::uint8_t { hip, knee, ankle, ball };

// Left-side names per role (docs in the header); compared without case.
constexpr std::array<std::array<std::string_view, 6>, 4> kLeftNames = {{
    {"lfemur", "LeftUpLeg", "LeftHip", "UpperLeg_L", "lThigh", "LeftThigh"},
    {"ltibia", "LeftLeg", "LeftKnee", "LowerLeg_L", "lShin", "LeftShin"},
    {"lfoot", "LeftFoot", "LeftAnkle", "Foot_L", "", ""},
    {"ltoes", "LeftToeBase", "LeftToe", "Toes_L", "lToe", ""},
}};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  return out;
}

// A joint's name without a namespace prefix ("mixamorig:LeftUpLeg" -> "leftupleg"), lower case.
std::string plain_name(std::string_view name) {
  const auto colon = name.rfind(':');
  return lower(colon == std::string_view::npos ? name : name.substr(colon + 1));
}

// The right-side twin of a left-side name: Left -> Right, _L -> _R, a leading l -> r.
std::string mirrored(std::string_view left) {
  std::string out;
  if (left.starts_with("Left")) {
    out.append("Right").append(left.substr(4));
  } else if (left.ends_with("_L")) {
    out.append(left.substr(0, left.size() - 2)).append("_R");
  } else {
    out.append("r").append(left.substr(1));
  }
  return out;
}

bool has_role(const BvhJoint& joint, Role role, std::size_t side) {
  if (joint.end_site) return false;
  const std::string n = plain_name(joint.name);
  for (std::string_view left : kLeftNames[static_cast<std::size_t>(role)]) {
    if (!left.empty() && n == lower(side == 0 ? std::string(left) : mirrored(left))) return true;
  }
  return false;
}

std::string tried(Role role, std::size_t side) {
  std::string s;
  for (std::string_view left : kLeftNames[static_cast<std::size_t>(role)]) {
    if (left.empty()) continue;
    s += (s.empty() ? "" : ", ") + (side == 0 ? std::string(left) : mirrored(left));
  }
  return s;
}

std::size_t depth(const BvhClip& clip, std::size_t j) {
  std::size_t d = 0;
  while (clip.joints[j].parent) {
    j = *clip.joints[j].parent;
    ++d;
  }
  return d;
}

bool is_below(const BvhClip& clip, std::size_t j, std::size_t ancestor) {
  while (clip.joints[j].parent) {
    j = *clip.joints[j].parent;
    if (j == ancestor) return true;
  }
  return false;
}

// The nearest joint below `from` (fewest joints between) that has the role; none if absent.
std::optional<std::size_t> find_below(const BvhClip& clip, std::size_t from, Role role, std::size_t side) {
  std::optional<std::size_t> best;
  for (std::size_t j = from + 1; j < clip.joints.size(); ++j) {
    if (!has_role(clip.joints[j], role, side) || !is_below(clip, j, from)) continue;
    if (!best || depth(clip, j) < depth(clip, *best)) best = j;
  }
  return best;
}

std::string where_from(const BvhClip& clip, std::size_t j) {
  return fmt::format("'{}' (line {})", clip.joints[j].name, clip.joints[j].line);
}

BvhLeg find_leg(const BvhClip& clip, std::size_t side) {
  const char* side_name = side == 0 ? "left" : "right";
  // The hip: of the joints that carry a hip name and have a knee below them, the deepest (nearest the knee).
  std::optional<std::size_t> hip;
  bool any_hip = false;
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    if (!has_role(clip.joints[j], Role::hip, side)) continue;
    any_hip = true;
    if (!find_below(clip, j, Role::knee, side)) continue;
    if (!hip || depth(clip, j) > depth(clip, *hip)) hip = j;
  }
  if (!any_hip) {
    std::string have;
    for (const auto& joint : clip.joints) {
      if (!joint.end_site) have += (have.empty() ? "" : ", ") + joint.name;
    }
    fail_input(clip.source, 0,
               fmt::format("no {} hip joint: looked for {} (the file has: {})", side_name, tried(Role::hip, side), have));
  }
  if (!hip) {
    fail_input(clip.source, 0,
               fmt::format("no {} knee joint below the {} hip: looked for {}", side_name, side_name,
                           tried(Role::knee, side)));
  }
  BvhLeg leg;
  leg.hip = *hip;
  leg.knee = *find_below(clip, leg.hip, Role::knee, side);
  const auto ankle = find_below(clip, leg.knee, Role::ankle, side);
  if (!ankle) {
    fail_input(clip.source, clip.joints[leg.knee].line,
               fmt::format("no {} ankle joint below the knee {}: looked for {}", side_name, where_from(clip, leg.knee),
                           tried(Role::ankle, side)));
  }
  leg.ankle = *ankle;
  if (const auto ball = find_below(clip, leg.ankle, Role::ball, side)) {
    leg.ball = *ball;
    return leg;
  }
  // No toe joint: the ankle's first child joint, else its End Site.
  std::optional<std::size_t> child, site;
  for (std::size_t j = leg.ankle + 1; j < clip.joints.size(); ++j) {
    if (clip.joints[j].parent != leg.ankle) continue;
    if (!clip.joints[j].end_site && !child) child = j;
    if (clip.joints[j].end_site && !site) site = j;
  }
  if (!child && !site) {
    fail_input(clip.source, clip.joints[leg.ankle].line,
               fmt::format("no {} ball of the foot below the ankle {}: looked for {}, or any joint or End Site below it",
                           side_name, where_from(clip, leg.ankle), tried(Role::ball, side)));
  }
  leg.ball = child ? *child : *site;
  return leg;
}

}  // namespace

std::array<BvhLeg, 2> find_bvh_legs(const BvhClip& clip) {
  return {find_leg(clip, 0), find_leg(clip, 1)};
}

double rest_leg_length(const BvhClip& clip, const BvhLeg& leg) {
  const auto rest = calc_rest_positions(clip);
  return (rest[leg.hip] - rest[leg.knee]).norm() + (rest[leg.knee] - rest[leg.ankle]).norm();
}

std::optional<double> parse_bvh_unit(std::string_view name) {
  if (name == "m") return 1.0;
  if (name == "cm") return 0.01;
  if (name == "mm") return 0.001;
  if (name == "inch") return 0.0254;
  if (name == "asf") return kCmuAsfUnit_m;
  return std::nullopt;
}

double infer_metres_per_unit(const BvhClip& clip, const std::array<BvhLeg, 2>& legs) {
  const double len = 0.5 * (rest_leg_length(clip, legs[0]) + rest_leg_length(clip, legs[1]));
  for (double mpu : {1.0, 0.01, 0.001, 0.0254, kCmuAsfUnit_m}) {
    const double m = len * mpu;
    if (m >= 0.55 && m <= 1.15) return mpu;
  }
  fail_input(clip.source, 0,
             fmt::format("cannot tell the length unit: the rest pose's legs are {:.4g} file units from hip to ankle, "
                         "which is 0.55-1.15 m in none of m, cm, mm, inch or CMU ASF units (pass --bvh-unit)",
                         len));
}

int infer_up_axis(const BvhClip& clip, const std::array<BvhLeg, 2>& legs) {
  const auto rest = calc_rest_positions(clip);
  const Eigen::Vector3d down =
      0.5 * (rest[legs[0].ankle] + rest[legs[1].ankle] - rest[legs[0].hip] - rest[legs[1].hip]);
  int axis = 0;
  down.cwiseAbs().maxCoeff(&axis);
  if ((axis != 1 && axis != 2) || down[axis] >= 0.0) {
    fail_input(clip.source, 0,
               fmt::format("cannot tell the up axis: in the rest pose the legs run along {}{} from hip to ankle, "
                           "expected -Y or -Z (pass --bvh-up)",
                           down[axis] >= 0.0 ? "+" : "-", static_cast<char>('X' + axis)));
  }
  return axis;
}

bool first_frame_is_tpose(const BvhClip& clip, const std::array<BvhLeg, 2>& legs, double mpu) {
  if (clip.frame_count() < 3) return false;
  std::array<std::vector<BvhPose>, 3> p;
  for (std::size_t f = 0; f < 3; ++f) p[f] = calc_global_poses(clip, f);
  double d01 = 0.0, d12 = 0.0;
  for (const BvhLeg& leg : legs) {
    for (std::size_t j : {leg.hip, leg.knee, leg.ankle, leg.ball}) {
      auto rel = [&](std::size_t f) { return Eigen::Vector3d(p[f][j].p_F - p[f][0].p_F); };
      d01 = std::max(d01, (rel(1) - rel(0)).norm() * mpu);
      d12 = std::max(d12, (rel(2) - rel(1)).norm() * mpu);
    }
  }
  return d01 > 0.05 && d01 > 5.0 * d12;
}

BvhClip bvh_frames(const BvhClip& clip, std::size_t first, std::size_t end) {
  end = std::min(end, clip.frame_count());
  if (end < first + 4) {
    fail_input(clip.source, 0,
               fmt::format("frames {} to {} of the {} leave fewer than 4 frames (--bvh-start, --bvh-end)", first,
                           end, clip.frame_count()));
  }
  BvhClip out;
  out.source = clip.source;
  out.joints = clip.joints;
  out.channel_count = clip.channel_count;
  out.frame_time_s = clip.frame_time_s;
  const auto n = static_cast<std::ptrdiff_t>(clip.channel_count);
  out.values.assign(clip.values.begin() + static_cast<std::ptrdiff_t>(first) * n,
                    clip.values.begin() + static_cast<std::ptrdiff_t>(end) * n);
  return out;
}

}  // namespace mmocap
