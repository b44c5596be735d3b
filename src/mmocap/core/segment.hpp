#pragma once
// The seven segments of the paper's lower-body model (Section II.A) and their names in files.
// Names follow docs/CONVENTIONS.md: pelvis, thigh_l, shank_l, foot_l, thigh_r, shank_r, foot_r.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace mmocap {

enum class Segment : std::uint8_t { pelvis, thigh_l, shank_l, foot_l, thigh_r, shank_r, foot_r };

inline constexpr std::size_t kSegmentCount = 7;

inline constexpr std::array<Segment, kSegmentCount> kSegments = {
    Segment::pelvis,  Segment::thigh_l, Segment::shank_l, Segment::foot_l,
    Segment::thigh_r, Segment::shank_r, Segment::foot_r};

// Which leg. The paper's Sup_b "equals 0 or 1 only, representing the left and right leg"; mmocap never
// stores a leg as a bare number: left and right are this enum everywhere (docs/METHOD.md, support leg).
enum class Side : std::uint8_t { left, right };

inline constexpr std::array<Side, 2> kSides = {Side::left, Side::right};

constexpr std::size_t index(Segment s) { return static_cast<std::size_t>(s); }
constexpr std::size_t index(Side s) { return static_cast<std::size_t>(s); }
constexpr Side other(Side s) { return s == Side::left ? Side::right : Side::left; }

constexpr Segment thigh(Side s) { return s == Side::left ? Segment::thigh_l : Segment::thigh_r; }
constexpr Segment shank(Side s) { return s == Side::left ? Segment::shank_l : Segment::shank_r; }
constexpr Segment foot(Side s) { return s == Side::left ? Segment::foot_l : Segment::foot_r; }
constexpr bool is_foot(Segment s) { return s == Segment::foot_l || s == Segment::foot_r; }

// The name used in file columns and JSON keys ("thigh_l").
std::string_view name(Segment s);
std::string_view name(Side s);  // "left" / "right"

// Parses a segment name as written in files; std::nullopt for anything else.
std::optional<Segment> find_segment(std::string_view name);

}  // namespace mmocap
