#include "mmocap/io/body_json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <nlohmann/json.hpp>

#include "mmocap/core/error.hpp"
#include "mmocap/io/input_limits.hpp"
#include "mmocap/io/output_file.hpp"

namespace mmocap {

namespace {

using nlohmann::json;

constexpr double kUnitTolerance = 1e-3;

// Lengths an adult's or a child's lower body can have, metres: generous (a 1.2 m child to a 2.2 m adult, anthropometric
// tables scaled), to catch wrong units (a length in cm) and typing errors, not to judge anyone.
struct HumanRange {
  double min_m, max_m;
};
constexpr HumanRange kHumanHipWidth{0.08, 0.50};
constexpr HumanRange kHumanThigh{0.20, 0.75};
constexpr HumanRange kHumanShank{0.20, 0.70};
constexpr HumanRange kHumanAnkleHeight{0.02, 0.20};
constexpr HumanRange kHumanFoot{0.01, 0.40};  // foot length and heel_to_ankle
constexpr double kHumanSensorReach_m = 1.0;   // a sensor's position from its segment's origin
constexpr double kFootSensorMaxHeight_m = 0.3; // a foot sensor above the sole (ankle height + its z)

class BodyParser {
 public:
  BodyParser(std::string source, const BodyReadOptions& options) : source_(std::move(source)), options_(options) {}

  Body parse(const json& root) {
    expect_object(root, "");
    only_keys(root, "", {"segments", "sensors", "description"});
    if (root.contains("description") && !root["description"].is_string()) fail("description", "expected a string");
    if (!root.contains("segments")) fail("segments", "missing: the body file must give the segment lengths");
    const json& segs = root["segments"];
    expect_object(segs, "segments");
    Body body;
    for (Segment seg : kSegments) {
      const std::string key = "segments." + std::string(name(seg));
      if (!segs.contains(name(seg))) fail(key, "missing");
      const json& s = segs[std::string(name(seg))];
      expect_object(s, key);
      switch (seg) {
        case Segment::pelvis:
          only_keys(s, key, {"hip_width"});
          body.hip_width_m = length(s, key, "hip_width", kHumanHipWidth);
          break;
        case Segment::thigh_l:
        case Segment::thigh_r:
          only_keys(s, key, {"length"});
          body.leg(seg == Segment::thigh_l ? Side::left : Side::right).thigh_length_m = length(s, key, "length", kHumanThigh);
          break;
        case Segment::shank_l:
        case Segment::shank_r:
          only_keys(s, key, {"length"});
          body.leg(seg == Segment::shank_l ? Side::left : Side::right).shank_length_m = length(s, key, "length", kHumanShank);
          break;
        case Segment::foot_l:
        case Segment::foot_r: {
          only_keys(s, key, {"ankle_height", "length", "heel_to_ankle", "toe_yaw_deg"});
          FootGeometry& f = body.leg(seg == Segment::foot_l ? Side::left : Side::right).foot;
          f.ankle_height_m = length(s, key, "ankle_height", kHumanAnkleHeight);
          f.length_m = length(s, key, "length", kHumanFoot);
          f.heel_to_ankle_m =
              s.contains("heel_to_ankle") ? length(s, key, "heel_to_ankle", kHumanFoot) : 0.25 * f.length_m;
          if (f.heel_to_ankle_m >= f.length_m) fail(key + ".heel_to_ankle", "must be shorter than the foot's length");
          if (s.contains("toe_yaw_deg")) {
            const json& v = s["toe_yaw_deg"];
            if (!v.is_number() || !(std::abs(v.get<double>()) < 90.0)) {
              fail(key + ".toe_yaw_deg", "expected a number of degrees between -90 and 90");
            }
            f.toe_yaw_rad = v.get<double>() * std::numbers::pi / 180.0;
          }
          break;
        }
      }
    }
    for (auto it = segs.begin(); it != segs.end(); ++it) {
      if (!find_segment(it.key())) fail("segments." + it.key(), "unknown segment (expected " + segment_list() + ")");
    }

    if (root.contains("sensors")) {
      const json& sensors = root["sensors"];
      expect_object(sensors, "sensors");
      for (auto it = sensors.begin(); it != sensors.end(); ++it) {
        const std::string key = "sensors." + it.key();
        const auto seg = find_segment(it.key());
        if (!seg) fail(key, "unknown segment (expected " + segment_list() + ")");
        expect_object(it.value(), key);
        only_keys(it.value(), key, {"q_segment_sensor", "position"});
        SensorMounting& m = body.sensor(*seg);
        if (it.value().contains("q_segment_sensor")) {
          const auto v = numbers(it.value()["q_segment_sensor"], key + ".q_segment_sensor", 4);
          Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
          const double norm = q.norm();
          if (std::abs(norm - 1.0) > kUnitTolerance) {
            fail(key + ".q_segment_sensor",
                 "expected a unit quaternion [w, x, y, z], found norm " + std::to_string(norm));
          }
          m.q_BS = q.normalized();
        }
        if (it.value().contains("position")) {
          const auto v = numbers(it.value()["position"], key + ".position", 3);
          m.p_B_sensor = Eigen::Vector3d(v[0], v[1], v[2]);
          if (!options_.allow_any_lengths && !(m.p_B_sensor->norm() <= kHumanSensorReach_m)) {
            fail(key + ".position",
                 fmt::format("{:.4g} m from the segment's origin, more than {:g} m: not on a human segment (metres "
                             "expected; --allow-any-body accepts it)",
                             m.p_B_sensor->norm(), kHumanSensorReach_m));
          }
        }
      }
    }
    // A foot sensor's height above the sole is the lever arm of a rolling foot's velocity (feet alone,
    // pipeline/feet_estimate.hpp): under the sole or far above the foot is a wrong position or unit.
    for (Side side : kSides) {
      const auto& p = body.sensor(foot(side)).p_B_sensor;
      const double h = p ? body.leg(side).foot.ankle_height_m + p->z() : 0.0;
      if (p && !options_.allow_any_lengths && !(h >= 0.0 && h <= kFootSensorMaxHeight_m)) {
        fail("sensors." + std::string(name(foot(side))) + ".position",
             fmt::format("{:.3g} m above the sole (the foot's ankle_height {:.3g} m + the sensor's z {:.3g} m): "
                         "expected 0 to {:g} m, a sensor on the foot (--allow-any-body accepts it)",
                         h, body.leg(side).foot.ankle_height_m, p->z(), kFootSensorMaxHeight_m));
      }
    }
    return body;
  }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source_ + ": " + (key.empty() ? std::string("top level") : "'" + key + "'") + ": " + what);
  }

  void expect_object(const json& j, const std::string& key) const {
    if (!j.is_object()) fail(key, std::string("expected an object, found ") + j.type_name());
  }

  void only_keys(const json& j, const std::string& key, std::initializer_list<std::string_view> allowed) const {
    for (auto it = j.begin(); it != j.end(); ++it) {
      bool known = false;
      for (auto a : allowed) known = known || a == it.key();
      if (!known) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(key.empty() ? it.key() : key + "." + it.key(), "unknown key (expected one of: " + list + ")");
      }
    }
  }

  double length(const json& j, const std::string& key, const char* field, const HumanRange& human) const {
    const std::string full = key + "." + field;
    if (!j.contains(field)) fail(full, "missing (a length in metres)");
    const json& v = j[field];
    if (!v.is_number()) fail(full, std::string("expected a length in metres, found ") + v.type_name());
    const double x = v.get<double>();
    if (!(x > 0.0) || !std::isfinite(x)) fail(full, "expected a positive length in metres, found " + brief_json(v));
    if (!options_.allow_any_lengths && !(x >= human.min_m && x <= human.max_m)) {
      fail(full, fmt::format("{:g} m is outside a human's {:g} to {:g} m (metres expected; --allow-any-body "
                             "accepts it)", x, human.min_m, human.max_m));
    }
    return x;
  }

  std::vector<double> numbers(const json& j, const std::string& key, std::size_t count) const {
    if (!j.is_array() || j.size() != count) fail(key, "expected an array of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (const json& v : j) {
      if (!v.is_number()) fail(key, "expected an array of " + std::to_string(count) + " numbers");
      out.push_back(v.get<double>());
    }
    return out;
  }

  static std::string segment_list() {
    std::string s;
    for (Segment seg : kSegments) s += (s.empty() ? "" : ", ") + std::string(name(seg));
    return s;
  }

  std::string source_;
  BodyReadOptions options_;
};

json vector_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

}  // namespace

Body parse_body_json(const std::string& text, const std::string& source, const BodyReadOptions& options) {
  return BodyParser(source, options).parse(parse_json_limited(text, source));
}

Body read_body_json(const std::string& path, const BodyReadOptions& options) {
  const std::string text = read_text_file(path, kMaxJsonBytes);
  if (text.empty()) fail_input(path, 0, "empty file: expected a JSON body description");
  return parse_body_json(text, path, options);
}

void write_body_json(const Body& body, const std::string& path, const WriteOptions& options) {
  json segs = json::object();
  segs["pelvis"] = {{"hip_width", body.hip_width_m}};
  for (Side side : kSides) {
    const Leg& leg = body.leg(side);
    segs[std::string(name(thigh(side)))] = {{"length", leg.thigh_length_m}};
    segs[std::string(name(shank(side)))] = {{"length", leg.shank_length_m}};
    segs[std::string(name(foot(side)))] = {{"ankle_height", leg.foot.ankle_height_m},
                                          {"length", leg.foot.length_m},
                                          {"heel_to_ankle", leg.foot.heel_to_ankle_m}};
    if (leg.foot.toe_yaw_rad != 0.0) {
      segs[std::string(name(foot(side)))]["toe_yaw_deg"] = leg.foot.toe_yaw_rad * 180.0 / std::numbers::pi;
    }
  }
  json root = {{"segments", segs}};
  json sensors = json::object();
  for (Segment seg : kSegments) {
    const SensorMounting& m = body.sensor(seg);
    json s = json::object();
    if (m.q_BS) s["q_segment_sensor"] = json::array({m.q_BS->w(), m.q_BS->x(), m.q_BS->y(), m.q_BS->z()});
    if (m.p_B_sensor) s["position"] = vector_json(*m.p_B_sensor);
    if (!s.empty()) sensors[std::string(name(seg))] = s;
  }
  if (!sensors.empty()) root["sensors"] = sensors;
  OutputFile out(path, options.overwrite);
  out.write(root.dump(2));
  out.write("\n");
  out.commit();
}

}  // namespace mmocap
