#include "mmocap/io/bvh.hpp"

#include <fast_float/fast_float.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "mmocap/core/error.hpp"
#include "mmocap/io/input_limits.hpp"

namespace mmocap {

namespace {

constexpr std::array<std::string_view, 6> kChannelNames = {"Xposition", "Yposition", "Zposition",
                                                           "Xrotation", "Yrotation", "Zrotation"};
// Nesting deeper than this is not a skeleton (and would only exhaust the stack).
constexpr int kMaxDepth = 256;

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; };
           return lower(x) == lower(y);
         });
}

std::optional<BvhChannel> find_channel(std::string_view text) {
  for (std::size_t i = 0; i < kChannelNames.size(); ++i) {
    if (iequals(kChannelNames[i], text)) return static_cast<BvhChannel>(i);
  }
  return std::nullopt;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// Whitespace-separated tokens with 1-based line numbers.
class Lexer {
 public:
  Lexer(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  struct Token {
    std::string_view text;  // empty at the end of the text
    std::size_t line = 0;
  };

  Token next() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return {text_.substr(start, pos_ - start), line_};
  }

  // The rest of the current line, trimmed (a joint name may hold spaces).
  Token rest_of_line() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    std::string_view s = text_.substr(start, pos_ - start);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return {s, line_};
  }

  // The next line that is not blank, with its number; empty text at the end. Only whole lines: call it after the
  // last token of a line was taken.
  Token next_line() {
    while (pos_ < text_.size()) {
      // Move to the start of the next line if we are not at one.
      if (pos_ > 0 && text_[pos_ - 1] != '\n') {
        while (pos_ < text_.size() && text_[pos_] != '\n') {
          if (!is_space(text_[pos_])) {
            fail_input(source_, line_, "unexpected '" + std::string(1, text_[pos_]) + "' after the value");
          }
          ++pos_;
        }
        if (pos_ < text_.size()) {
          ++pos_;
          ++line_;
        }
        continue;
      }
      const std::size_t start = pos_;
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      std::string_view s = text_.substr(start, pos_ - start);
      const std::size_t line = line_;
      if (pos_ < text_.size()) {
        ++pos_;
        ++line_;
      }
      if (std::any_of(s.begin(), s.end(), [](char c) { return !is_space(c); })) return {s, line};
    }
    return {{}, line_};
  }

  std::size_t line() const { return line_; }
  std::size_t remaining_bytes() const { return text_.size() - pos_; }

 private:
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

std::optional<double> to_double(std::string_view s) {
  double v = 0;
  const auto r = fast_float::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string quoted(std::string_view s) { return s.empty() ? std::string("the end of the file") : "'" + std::string(s) + "'"; }

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : lex_(text, source), source_(source) {}

  BvhClip parse() {
    BvhClip clip;
    clip.source = source_;
    expect("HIERARCHY", "the keyword HIERARCHY at the start of a BVH file");
    auto root = lex_.next();
    if (root.text != "ROOT") fail(root, "ROOT and the root joint's name");
    parse_joint(clip, std::nullopt, root.line, 0);
    auto kw = lex_.next();
    if (kw.text == "ROOT") fail(kw, "MOTION (mmocap reads files with one ROOT only)");
    if (kw.text != "MOTION") fail(kw, "MOTION after the root joint's closing '}'");
    parse_motion(clip);
    return clip;
  }

 private:
  using Token = Lexer::Token;

  [[noreturn]] void fail(const Token& t, const std::string& expected) {
    fail_input(source_, t.line, "expected " + expected + ", found " + quoted(t.text));
  }

  void expect(std::string_view word, const std::string& expected) {
    auto t = lex_.next();
    if (t.text != word) fail(t, expected);
  }

  double number(const std::string& what) {
    auto t = lex_.next();
    auto v = to_double(t.text);
    if (!v) fail(t, what + " (a finite number)");
    return *v;
  }

  Eigen::Vector3d offset() {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = number("the OFFSET's " + std::string(1, static_cast<char>('x' + i)) + " value");
    return v;
  }

  void parse_joint(BvhClip& clip, std::optional<std::size_t> parent, std::size_t line, int depth) {
    if (depth > kMaxDepth) fail_input(source_, line, "joints nested deeper than " + std::to_string(kMaxDepth));
    auto name_tok = lex_.rest_of_line();
    if (name_tok.text.empty() || name_tok.text == "{") fail(name_tok, "a joint name after ROOT/JOINT");
    for (const auto& j : clip.joints) {
      if (j.name == name_tok.text) {
        fail_input(source_, name_tok.line,
                   "joint name '" + std::string(name_tok.text) + "' is used twice (first on line " +
                       std::to_string(j.line) + "); joint names must be unique");
      }
    }
    const std::size_t me = clip.joints.size();
    clip.joints.push_back({});
    clip.joints[me].name = std::string(name_tok.text);
    clip.joints[me].parent = parent;
    clip.joints[me].line = line;
    expect("{", "'{' after the joint name '" + clip.joints[me].name + "'");
    bool have_offset = false, have_channels = false;
    for (;;) {
      auto t = lex_.next();
      if (t.text == "}") break;
      if (t.text == "OFFSET") {
        if (have_offset) fail_input(source_, t.line, "a second OFFSET in joint '" + clip.joints[me].name + "'");
        clip.joints[me].offset_F = offset();
        have_offset = true;
      } else if (t.text == "CHANNELS") {
        if (have_channels) fail_input(source_, t.line, "a second CHANNELS in joint '" + clip.joints[me].name + "'");
        if (!have_offset) fail(t, "OFFSET before CHANNELS in joint '" + clip.joints[me].name + "'");
        parse_channels(clip, me);
        have_channels = true;
      } else if (t.text == "JOINT") {
        if (!have_offset) fail(t, "OFFSET before the child joints of '" + clip.joints[me].name + "'");
        parse_joint(clip, me, t.line, depth + 1);
      } else if (t.text == "End") {
        if (!have_offset) fail(t, "OFFSET before the End Site of '" + clip.joints[me].name + "'");
        expect("Site", "'Site' after 'End'");
        parse_end_site(clip, me, t.line);
      } else {
        fail(t, "OFFSET, CHANNELS, JOINT, End Site or '}' in joint '" + clip.joints[me].name + "'");
      }
    }
    if (!have_offset) fail_input(source_, line, "joint '" + clip.joints[me].name + "' has no OFFSET");
  }

  void parse_channels(BvhClip& clip, std::size_t me) {
    auto count_tok = lex_.next();
    auto count = to_double(count_tok.text);
    if (!count || *count < 0 || *count > 6 || std::floor(*count) != *count) {
      fail(count_tok, "the number of channels (0 to 6) after CHANNELS");
    }
    auto& joint = clip.joints[me];
    joint.first_channel = clip.channel_count;
    for (int i = 0; i < static_cast<int>(*count); ++i) {
      auto t = lex_.next();
      auto c = find_channel(t.text);
      if (!c) fail(t, "a channel name (Xposition Yposition Zposition Xrotation Yrotation Zrotation)");
      if (std::find(joint.channels.begin(), joint.channels.end(), *c) != joint.channels.end()) {
        fail_input(source_, t.line, "channel " + std::string(t.text) + " listed twice in joint '" + joint.name + "'");
      }
      joint.channels.push_back(*c);
    }
    clip.channel_count += joint.channels.size();
  }

  void parse_end_site(BvhClip& clip, std::size_t parent, std::size_t line) {
    BvhJoint site;
    site.name = clip.joints[parent].name + "_EndSite";
    site.parent = parent;
    site.end_site = true;
    site.line = line;
    site.first_channel = clip.channel_count;
    expect("{", "'{' after End Site");
    expect("OFFSET", "OFFSET in the End Site of '" + clip.joints[parent].name + "'");
    site.offset_F = offset();
    expect("}", "'}' closing the End Site of '" + clip.joints[parent].name + "'");
    for (const auto& j : clip.joints) {
      if (j.name == site.name) fail_input(source_, line, "joint name '" + site.name + "' is used twice");
    }
    clip.joints.push_back(std::move(site));
  }

  void parse_motion(BvhClip& clip) {
    auto frames_kw = lex_.next();
    if (frames_kw.text != "Frames:") fail(frames_kw, "'Frames:' after MOTION");
    auto frames_tok = lex_.next();
    auto frames = to_double(frames_tok.text);
    if (!frames || *frames < 0 || std::floor(*frames) != *frames || *frames > 1e9) {
      fail(frames_tok, "the number of frames (a whole number >= 0) after 'Frames:'");
    }
    auto frame_kw = lex_.next();
    auto time_kw = lex_.next();
    if (frame_kw.text != "Frame" || time_kw.text != "Time:") fail(frame_kw, "'Frame Time:' after the frame count");
    auto time_tok = lex_.next();
    auto frame_time = to_double(time_tok.text);
    if (!frame_time || !(*frame_time >= 1.0 / kMaxRateHz && *frame_time <= 1.0 / kMinRateHz)) {
      fail(time_tok, fmt::format("the frame time in seconds after 'Frame Time:', from {:g} to {:g} s ({:g} Hz to "
                                 "{:g} kHz)", 1.0 / kMaxRateHz, 1.0 / kMinRateHz, kMinRateHz, kMaxRateHz / 1000.0));
    }
    clip.frame_time_s = *frame_time;

    const auto n_frames = static_cast<std::size_t>(*frames);
    const std::size_t n = clip.channel_count;
    // Every value takes at least two characters ("0 "), every frame a line: a count the rest of the file cannot
    // hold is refused before anything is reserved for it.
    const std::size_t rest = lex_.remaining_bytes();
    if (n_frames > rest / (2 * std::max<std::size_t>(n, 1)) + 1) {
      fail(frames_tok, fmt::format("a frame count that the file can hold ({} bytes remain, {} values a frame)", rest,
                                   n));
    }
    clip.values.reserve(n_frames * n);
    for (std::size_t f = 0; f < n_frames; ++f) {
      auto line = lex_.next_line();
      if (line.text.empty()) {
        fail_input(source_, line.line,
                   "the file ends after " + std::to_string(f) + " of the " + std::to_string(n_frames) +
                       " frames that 'Frames:' announces (truncated?)");
      }
      std::size_t count = 0;
      std::size_t i = 0;
      const std::string_view s = line.text;
      while (i < s.size()) {
        while (i < s.size() && is_space(s[i])) ++i;
        if (i >= s.size()) break;
        std::size_t j = i;
        while (j < s.size() && !is_space(s[j])) ++j;
        const std::string_view tok = s.substr(i, j - i);
        ++count;
        if (count > n) {
          fail_input(source_, line.line,
                     "frame " + std::to_string(f + 1) + " has more than the " + std::to_string(n) +
                         " values that the hierarchy's CHANNELS add up to");
        }
        auto v = to_double(tok);
        if (!v) {
          fail_input(source_, line.line,
                     "expected a finite number for value " + std::to_string(count) + " of frame " +
                         std::to_string(f + 1) + ", found '" + std::string(tok) + "'");
        }
        clip.values.push_back(*v);
        i = j;
      }
      if (count != n) {
        fail_input(source_, line.line,
                   "frame " + std::to_string(f + 1) + " has " + std::to_string(count) + " values, expected " +
                       std::to_string(n) + " (the hierarchy's CHANNELS add up to that)");
      }
    }
    auto extra = lex_.next_line();
    if (!extra.text.empty()) {
      fail_input(source_, extra.line,
                 "more frames than the " + std::to_string(n_frames) + " that 'Frames:' announces");
    }
  }

  Lexer lex_;
  const std::string& source_;
};

Eigen::Vector3d axis(BvhChannel c) {
  switch (c) {
    case BvhChannel::x_position:
    case BvhChannel::x_rotation: return Eigen::Vector3d::UnitX();
    case BvhChannel::y_position:
    case BvhChannel::y_rotation: return Eigen::Vector3d::UnitY();
    default: return Eigen::Vector3d::UnitZ();
  }
}

bool is_rotation(BvhChannel c) { return static_cast<int>(c) >= static_cast<int>(BvhChannel::x_rotation); }

Eigen::Vector3d local_translation(const BvhJoint& joint, std::span<const double> row) {
  Eigen::Vector3d t = joint.offset_F;
  for (std::size_t k = 0; k < joint.channels.size(); ++k) {
    const BvhChannel c = joint.channels[k];
    if (!is_rotation(c)) t[static_cast<int>(c)] = row[joint.first_channel + k];
  }
  return t;
}

Eigen::Quaterniond local_rotation(const BvhJoint& joint, std::span<const double> row) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (std::size_t k = 0; k < joint.channels.size(); ++k) {
    const BvhChannel c = joint.channels[k];
    if (!is_rotation(c)) continue;
    const double rad = row[joint.first_channel + k] * std::numbers::pi / 180.0;
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(rad, axis(c)));
  }
  return q.normalized();
}

}  // namespace

std::string_view name(BvhChannel c) { return kChannelNames[static_cast<std::size_t>(c)]; }

std::span<const double> BvhClip::frame(std::size_t i) const {
  return std::span<const double>(values).subspan(i * channel_count, channel_count);
}

std::optional<std::size_t> BvhClip::find_joint(std::string_view joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint_name) return i;
  }
  return std::nullopt;
}

std::size_t BvhClip::require_joint(std::string_view joint_name) const {
  auto j = find_joint(joint_name);
  if (!j) {
    std::string have;
    for (const auto& joint : joints) {
      if (!joint.end_site) have += (have.empty() ? "" : ", ") + joint.name;
    }
    fail_input(source, 0, "no joint named '" + std::string(joint_name) + "' (the file has: " + have + ")");
  }
  return *j;
}

BvhClip parse_bvh(std::string_view text, const std::string& source) { return Parser(text, source).parse(); }

BvhClip read_bvh(const std::string& path) {
  return parse_bvh(read_text_file(path, kMaxTextFileBytes), path);
}

Eigen::Quaterniond calc_local_rotation(const BvhClip& clip, std::size_t joint, std::size_t frame) {
  return local_rotation(clip.joints.at(joint), clip.frame(frame));
}

std::vector<BvhPose> calc_global_poses(const BvhClip& clip, std::size_t frame) {
  const auto row = clip.frame(frame);
  std::vector<BvhPose> poses(clip.joints.size());
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    const auto& joint = clip.joints[j];
    const Eigen::Vector3d t = local_translation(joint, row);
    const Eigen::Quaterniond q = local_rotation(joint, row);
    if (joint.parent) {
      const auto& p = poses[*joint.parent];
      poses[j].p_F = p.p_F + p.q_FJ * t;
      poses[j].q_FJ = (p.q_FJ * q).normalized();
    } else {
      poses[j].p_F = t;
      poses[j].q_FJ = q;
    }
  }
  return poses;
}

std::vector<std::vector<BvhPose>> calc_all_global_poses(const BvhClip& clip) {
  std::vector<std::vector<BvhPose>> out;
  out.reserve(clip.frame_count());
  for (std::size_t f = 0; f < clip.frame_count(); ++f) out.push_back(calc_global_poses(clip, f));
  return out;
}

std::vector<Eigen::Vector3d> calc_rest_positions(const BvhClip& clip) {
  std::vector<Eigen::Vector3d> p(clip.joints.size());
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    const auto& joint = clip.joints[j];
    p[j] = joint.parent ? Eigen::Vector3d(p[*joint.parent] + joint.offset_F) : joint.offset_F;
  }
  return p;
}

double metres_per_unit(BvhLengthUnit unit) {
  switch (unit) {
    case BvhLengthUnit::metre: return 1.0;
    case BvhLengthUnit::centimetre: return 0.01;
    case BvhLengthUnit::millimetre: return 0.001;
    case BvhLengthUnit::inch: return 0.0254;
  }
  return 1.0;
}

std::optional<BvhLengthUnit> guess_length_unit(const BvhClip& clip, int up_axis) {
  if (clip.joints.empty() || up_axis < 0 || up_axis > 2) return std::nullopt;
  const auto rest = calc_rest_positions(clip);
  double lo = rest[0][up_axis], hi = lo;
  for (const auto& p : rest) {
    lo = std::min(lo, p[up_axis]);
    hi = std::max(hi, p[up_axis]);
  }
  const double extent = hi - lo;
  for (auto unit : {BvhLengthUnit::metre, BvhLengthUnit::centimetre, BvhLengthUnit::millimetre}) {
    const double m = extent * metres_per_unit(unit);
    if (m >= 0.4 && m <= 2.5) return unit;
  }
  return std::nullopt;
}

Eigen::Quaterniond q_zup_from_yup() {
  Eigen::Matrix3d R_WF;
  R_WF << 0, 0, 1,  //
      1, 0, 0,      //
      0, 1, 0;
  return Eigen::Quaterniond(R_WF);
}

BvhAxes yup_axes(BvhLengthUnit unit) { return {q_zup_from_yup(), metres_per_unit(unit)}; }

WorldPose to_world(const BvhPose& pose, const BvhAxes& axes) {
  return {axes.metres_per_unit * (axes.q_WF * pose.p_F), (axes.q_WF * pose.q_FJ).normalized()};
}

std::vector<WorldPose> to_world(const std::vector<BvhPose>& poses, const BvhAxes& axes) {
  std::vector<WorldPose> out;
  out.reserve(poses.size());
  for (const auto& p : poses) out.push_back(to_world(p, axes));
  return out;
}

}  // namespace mmocap
