// mmocap's Python module _mmocap (the package mmocap re-exports it: python/mmocap/__init__.py; docs/SDK.md):
// recordings, bodies and trajectories in and out as numpy arrays, the estimate as `mmocap estimate` runs it, the
// streaming estimator, evaluation, the simulator and the stride parameters. Units and frames as in the C++
// headers: SI, W = world (Z up, X forward at the start), quaternions (w, x, y, z). The library's InputError
// becomes mmocap.InputError (a ValueError) with the library's message.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "mmocap/core/error.hpp"
#include "mmocap/core/parameter_range.hpp"
#include "mmocap/core/trajectory.hpp"
#include "mmocap/evaluation/metrics.hpp"
#include "mmocap/gait/stride_summary.hpp"
#include "mmocap/gait/strides.hpp"
#include "mmocap/io/body_json.hpp"
#include "mmocap/io/output_file.hpp"
#include "mmocap/io/recording_input.hpp"
#include "mmocap/io/trajectory_input.hpp"
#include "mmocap/pipeline/estimate_recording.hpp"
#include "mmocap/pipeline/feet_estimate.hpp"
#include "mmocap/pipeline/parameters.hpp"
#include "mmocap/pipeline/streaming_estimator.hpp"
#include "mmocap/report/batch.hpp"
#include "mmocap/simulation/simulate.hpp"

namespace py = pybind11;
using namespace mmocap;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Params = std::map<std::string, double>;

Array to_numpy(const std::vector<double>& v) {
  Array a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

Array to_numpy(const Eigen::Vector3d& v) {
  Array a(3);
  for (py::ssize_t k = 0; k < 3; ++k) a.mutable_at(k) = v(k);
  return a;
}

Array to_numpy(const std::vector<Eigen::Vector3d>& v) {  // N x 3
  Array a({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (py::ssize_t k = 0; k < 3; ++k) m(static_cast<py::ssize_t>(i), k) = v[i](k);
  }
  return a;
}

Array to_numpy(const std::vector<Eigen::Quaterniond>& v) {  // N x 4, (w, x, y, z)
  Array a({static_cast<py::ssize_t>(v.size()), py::ssize_t{4}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto r = static_cast<py::ssize_t>(i);
    m(r, 0) = v[i].w();
    m(r, 1) = v[i].x();
    m(r, 2) = v[i].y();
    m(r, 3) = v[i].z();
  }
  return a;
}

py::object value_or_none(const std::optional<double>& v) { return v ? py::cast(*v) : py::none(); }

template <class F>
Array channel(const SensorSeries& s, F get) {
  Array a({static_cast<py::ssize_t>(s.samples.size()), py::ssize_t{3}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < s.samples.size(); ++i) {
    const Eigen::Vector3d& v = get(s.samples[i]);
    for (py::ssize_t k = 0; k < 3; ++k) m(static_cast<py::ssize_t>(i), k) = v(k);
  }
  return a;
}

const SensorSeries& sensor_of(const Recording& rec, const std::string& sensor) {
  const SensorSeries* s = rec.find(sensor);
  if (!s) throw InputError(rec.source + ": no sensor '" + sensor + "'");
  return *s;
}

template <class E>
std::vector<std::string> names_of(const std::vector<E>& v) {
  std::vector<std::string> out;
  out.reserve(v.size());
  for (E e : v) out.emplace_back(name(e));
  return out;
}

std::vector<std::string> segment_names() {
  std::vector<std::string> out;
  for (Segment s : kSegments) out.emplace_back(name(s));
  return out;
}

Recording py_read_recording(const std::string& path, const std::string& format, const std::string& sensors) {
  RecordingInput in;
  in.paths = {path};
  if (format == "auto") {
    in.format = guess_recording_format(in.paths, sensors);
  } else {
    const auto f = find_recording_format(format);
    if (!f) throw InputError("format: expected auto, csv, xsens-mt, csv-map, xio, gaitmap or hdf5, got '" + format + "'");
    in.format = *f;
  }
  in.sensors_json = sensors;
  return read_recording_input(in);
}

Trajectory py_read_trajectory(const std::string& path, const std::string& format) {
  TrajectoryInput in;
  in.path = path;
  const auto f = find_trajectory_format(format);
  if (!f) throw InputError("format: expected csv, vicon-csv or bvh, got '" + format + "'");
  in.format = *f;
  return read_trajectory_input(in);
}

// The options as `mmocap estimate --method M --param K=V [--no-mag] [--smooth-orientation] [--heading H]` makes
// them.
pipeline::EstimateOptions options_of(const std::string& method, const Params& params, bool use_mag,
                                     bool smooth_orientation, const std::string& heading) {
  pipeline::EstimateOptions o;
  const auto m = pipeline::find_method(method);
  if (!m) throw InputError("method: expected zupt, paper or int, got '" + method + "'");
  o.method = *m;
  o.orientation.use_mag = use_mag;
  o.smooth_orientation = smooth_orientation;
  if (heading == "per-sensor") {
    o.params.heading = kinematics::HeadingReference::per_sensor;
  } else if (heading == "pelvis") {
    o.params.heading = kinematics::HeadingReference::pelvis;
  } else {
    throw InputError("heading: expected per-sensor or pelvis, got '" + heading + "'");
  }
  for (const auto& [k, v] : params) pipeline::set_parameter(o, k, v, "params");
  return o;
}

// A trajectory with what the estimate of it said: the Python face of pipeline::RecordingEstimate.
struct Estimate : Trajectory {
  std::vector<std::string> warnings;
  bool feet_only = false;
  bool feet_apart_known = false;
  bool mountings_calibrated = false;
};

Estimate py_estimate(const Recording& rec, const std::optional<Body>& body, const std::string& method,
                     const Params& params, bool use_mag, bool smooth_orientation, const std::string& heading,
                     bool orientations) {
  pipeline::EstimateOptions o = options_of(method, params, use_mag, smooth_orientation, heading);
  o.write_orientations = orientations;
  pipeline::RecordingEstimate r = [&] {
    py::gil_scoped_release release;
    return pipeline::estimate_recording(rec, body ? &*body : nullptr, o);
  }();
  Estimate e;
  static_cast<Trajectory&>(e) = std::move(r.trajectory);
  e.warnings = rec.warnings;
  e.warnings.insert(e.warnings.end(), r.warnings.begin(), r.warnings.end());
  e.feet_only = r.feet_only;
  e.feet_apart_known = r.feet_apart_known;
  e.mountings_calibrated = r.mountings_calibrated;
  return e;
}

py::dict frame_dict(const pipeline::FrameOutput& f) {
  py::dict d;
  d["position_paper"] = to_numpy(f.p_W_root);
  d["position_int"] = to_numpy(f.p_W_root_int);
  d["position_zupt"] = to_numpy(f.p_W_root_zupt);
  d["phase"] = std::string(name(f.phase));
  d["support"] = std::string(name(f.support));
  return d;
}

// The Python face of StreamingEstimator: one frame as 7 x 3 arrays (mmocap.SEGMENTS order); a row with a NaN in
// acc or gyr is a sensor without a sample in this frame (a dropped sample, as the C++ contract says).
class PyStreaming {
 public:
  PyStreaming(const Body& body, const std::string& method, const Params& params, bool use_mag,
              const std::string& heading)
      : est_(make(body, method, params, use_mag, heading)), method_(*pipeline::find_method(method)) {}

  py::object update(double time_s, const Array& acc, const Array& gyr, const std::optional<Array>& mag) {
    const auto check = [](const Array& a, const char* what) {
      if (a.ndim() != 2 || a.shape(0) != static_cast<py::ssize_t>(kSegmentCount) || a.shape(1) != 3) {
        throw InputError(std::string(what) + ": expected a 7 x 3 array (rows pelvis, thigh_l, shank_l, foot_l, "
                                             "thigh_r, shank_r, foot_r; columns x y z)");
      }
    };
    check(acc, "acc");
    check(gyr, "gyr");
    if (mag) check(*mag, "mag");
    std::array<const ImuSample*, kSegmentCount> imu{};
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
      const auto r = static_cast<py::ssize_t>(s);
      for (py::ssize_t k = 0; k < 3; ++k) {
        frame_[s].acc_S(k) = acc.at(r, k);
        frame_[s].gyr_S(k) = gyr.at(r, k);
        frame_[s].mag_S(k) = mag ? mag->at(r, k) : kNaN;
      }
      imu[s] = frame_[s].has_inertial() ? &frame_[s] : nullptr;
    }
    const pipeline::FrameOutput* f = est_.update(time_s, imu);
    if (!f) return py::none();
    py::dict d = frame_dict(*f);
    d["position"] = method_ == pipeline::Method::zupt           ? d["position_zupt"]
                    : method_ == pipeline::Method::int_baseline ? d["position_int"]
                                                                : d["position_paper"];
    return d;
  }

  void reset() { est_.reset(); }
  std::size_t frames() const { return est_.frames(); }

  py::list diagnostics() const {
    py::list out;
    const auto d = est_.diagnostics();
    for (Segment seg : kSegments) {
      const auto& x = d[index(seg)];
      py::dict e;
      e["sensor"] = std::string(name(seg));
      e["initialised"] = x.initialised;
      e["gyro_bias"] = to_numpy(x.gyro_bias_S);
      e["rest"] = x.rest;
      e["mag_disturbed"] = x.mag_disturbed;
      e["mag_reference"] = x.mag_reference;
      e["dropped"] = x.dropped;
      out.append(e);
    }
    return out;
  }

 private:
  static pipeline::StreamingEstimator make(const Body& body, const std::string& method, const Params& params,
                                           bool use_mag, const std::string& heading) {
    const pipeline::EstimateOptions o = options_of(method, params, use_mag, false, heading);
    return {body, pipeline::require_mountings(body, "body"), o.params, o.orientation.ckf, use_mag};
  }

  pipeline::StreamingEstimator est_;
  pipeline::Method method_;
  std::array<ImuSample, kSegmentCount> frame_;
};

py::dict metrics_dict(const evaluation::Metrics& m) {
  py::dict d;
  d["samples"] = m.samples;
  d["rmse_x_m"] = m.rmse_m.x();
  d["rmse_y_m"] = m.rmse_m.y();
  d["rmse_z_m"] = m.rmse_m.z();
  d["rmse_horizontal_m"] = m.rmse_horizontal_m;
  d["rmse_3d_m"] = m.rmse_3d_m;
  d["end_error_m"] = m.end_error_m;
  d["end_error_horizontal_m"] = m.end_error_horizontal_m;
  d["distance_m"] = m.distance_m;
  d["end_error_percent"] = m.end_error_percent;
  d["phase_agreement"] = value_or_none(m.phase_agreement);
  d["support_agreement"] = value_or_none(m.support_agreement);
  d["alignment"] = std::string(name(m.alignment.kind));
  d["alignment_yaw_rad"] = m.alignment.yaw_rad;  // the estimate on the truth's axes: R_z(yaw) p + offset
  d["alignment_offset_m"] = to_numpy(m.alignment.offset_m);
  return d;
}

py::dict stride_dict(const gait::Stride& s) {
  py::dict d;
  d["foot"] = std::string(name(s.foot));
  d["start_s"] = s.start_s;
  d["end_s"] = s.end_s;
  d["ic_s"] = s.ic_s;
  d["tc_s"] = s.tc_s;
  d["length_m"] = s.length_m;
  d["width_m"] = s.width_m;
  d["time_s"] = s.time_s;
  d["stance_s"] = s.stance_s;
  d["swing_s"] = s.swing_s;
  d["cadence_spm"] = s.cadence_spm;
  d["speed_mps"] = s.speed_mps;
  d["clearance_m"] = s.clearance_m;
  d["turning_rad"] = s.turning_rad;
  return d;
}

// `mmocap gait`: the feet's strapdowns, then the strides.
py::dict py_strides(const Recording& rec, const std::optional<Body>& body, const Params& params) {
  const pipeline::EstimateOptions o = options_of("zupt", params, true, false, "per-sensor");
  std::vector<gait::Stride> strides;
  {
    py::gil_scoped_release release;
    const pipeline::FeetEstimate feet = pipeline::estimate_feet(rec, body ? &*body : nullptr, pipeline::feet_options(o));
    strides = gait::find_strides(feet.trajectory, rec, feet.feet_apart_known);
  }
  py::list rows;
  for (const auto& s : strides) rows.append(stride_dict(s));
  py::dict summary;
  for (const auto& p : gait::summarize_strides(strides)) {
    py::dict e;
    e["count"] = p.count;
    e["mean"] = p.mean;
    e["sd"] = p.sd;
    e["cv"] = p.cv;
    e["mean_left"] = p.mean_left;
    e["mean_right"] = p.mean_right;
    e["asymmetry"] = p.asymmetry;
    summary[py::str(std::string(p.name))] = e;
  }
  py::dict out;
  out["strides"] = rows;
  out["summary"] = summary;
  return out;
}

py::tuple py_simulate(const std::string& scenario, std::uint64_t seed, const std::string& noise, double duration_s,
                      double rate_hz, const std::string& sampling) {
  sim::SimulationConfig cfg;
  const auto s = sim::find_scenario(scenario);
  if (!s) throw InputError("scenario: unknown '" + scenario + "' (mmocap simulate --list names them)");
  cfg.scenario = *s;
  const auto n = sim::find_noise_preset(noise);
  if (!n) throw InputError("noise: expected ideal, mems or consumer, got '" + noise + "'");
  cfg.noise = *n;
  const auto sm = sim::find_sampling(sampling);
  if (!sm) throw InputError("sampling: expected mean or point, got '" + sampling + "'");
  cfg.sampling = *sm;
  cfg.seed = seed;
  check_parameter("simulate", "rate", rate_hz, ParameterRange{0.0, 10000.0, false, true});
  cfg.rate_hz = rate_hz;
  if (duration_s != 0.0) {
    check_parameter("simulate", "duration", duration_s, kPositive);
    cfg.options.duration_s = duration_s;
  }
  sim::Simulation out = [&] {
    py::gil_scoped_release release;
    return sim::simulate(cfg);
  }();
  return py::make_tuple(std::move(out.recording), std::move(out.truth), std::move(out.measured_body));
}

py::dict row_dict(const report::BatchRow& r) {
  py::dict d;
  d["name"] = r.name;
  d["ok"] = r.ok;
  d["error"] = r.error;
  d["samples"] = r.samples;
  d["duration_s"] = r.duration_s;
  d["distance_m"] = r.distance_m;
  d["rmse_horizontal_m"] = value_or_none(r.rmse_horizontal_m);
  d["rmse_3d_m"] = value_or_none(r.rmse_3d_m);
  d["end_error_m"] = value_or_none(r.end_error_m);
  d["warnings"] = r.warnings;
  return d;
}

// The inverse of row_dict (the rows may come back from dask workers as plain dicts).
report::BatchRow row_of(const py::dict& d) {
  report::BatchRow r;
  r.name = d["name"].cast<std::string>();
  r.ok = d["ok"].cast<bool>();
  r.error = d["error"].cast<std::string>();
  r.samples = d["samples"].cast<std::size_t>();
  r.duration_s = d["duration_s"].cast<double>();
  r.distance_m = d["distance_m"].cast<double>();
  r.rmse_horizontal_m = d["rmse_horizontal_m"].cast<std::optional<double>>();
  r.rmse_3d_m = d["rmse_3d_m"].cast<std::optional<double>>();
  r.end_error_m = d["end_error_m"].cast<std::optional<double>>();
  r.warnings = d["warnings"].cast<std::vector<std::string>>();
  return r;
}

void py_write_summary(const py::list& rows, const std::string& path, bool force) {
  std::vector<report::BatchRow> out;
  for (const auto& r : rows) out.push_back(row_of(r.cast<py::dict>()));
  report::write_batch_summary_csv(out, path, force);
}

// `mmocap batch`'s jobs for these recordings, here on `threads` threads (0: one per core), rows in their order.
py::list py_run_batch(const std::vector<std::string>& recordings, const std::string& body,
                      const std::string& out_dir, const std::string& method, const Params& params, bool force,
                      unsigned threads) {
  const pipeline::EstimateOptions o = options_of(method, params, true, false, "per-sensor");
  std::vector<report::BatchJob> jobs;
  for (const auto& r : recordings) jobs.push_back(report::make_batch_job(r, body, out_dir));
  std::vector<report::BatchRow> rows;
  {
    py::gil_scoped_release release;
    Progress silent;
    rows = report::run_batch(jobs, o, force, threads, silent);
  }
  py::list out;
  for (const auto& r : rows) out.append(row_dict(r));
  return out;
}

py::dict orientations_of(const Trajectory& t) {
  py::dict d;
  for (Segment seg : kSegments) {
    if (!t.q_WB[index(seg)].empty()) d[py::str(std::string(name(seg)))] = to_numpy(t.q_WB[index(seg)]);
  }
  return d;
}

py::dict feet_of(const Trajectory& t) {
  py::dict d;
  for (Side side : kSides) {
    if (t.has_foot(side)) d[py::str(std::string(name(foot(side))))] = to_numpy(t.p_W_foot[index(side)]);
  }
  return d;
}

// What `repr` shows: the source, the sensors or what was estimated, the samples and their span (a user's first
// look at an object in the interpreter; the arrays are the properties).
std::string span_of(const std::vector<double>& time_s) {
  if (time_s.empty()) return "0 samples";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%zu samples, %.2f s", time_s.size(), time_s.back() - time_s.front());
  return buf;
}

std::string repr_of(const Recording& r) {
  std::string sensors;
  for (const auto& s : r.sensors) sensors += (sensors.empty() ? "" : ", ") + s.name;
  return "<mmocap.Recording '" + r.source + "': " + span_of(r.time_s) + "; " + std::to_string(r.sensors.size()) +
         " sensors (" + sensors + ")" +
         (r.warnings.empty() ? "" : "; " + std::to_string(r.warnings.size()) + " warnings") + ">";
}

std::string contents_of(const Trajectory& t) {
  std::string what;
  if (!t.p_W_root.empty()) what = "root";
  for (Side side : kSides) {
    if (t.has_foot(side)) what += (what.empty() ? "" : ", ") + std::string(name(foot(side)));
  }
  if (t.has_orientations()) what += (what.empty() ? "" : ", ") + std::string("orientations");
  return span_of(t.time_s) + (what.empty() ? "" : "; " + what);
}

}  // namespace

PYBIND11_MODULE(_mmocap, m) {
  m.doc() = "mmocap: displacement of the lower body from seven IMUs (pelvis, thighs, shanks, feet).";
  m.attr("__version__") = MMOCAP_VERSION;
  m.attr("SEGMENTS") = segment_names();
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  py::class_<Recording>(m, "Recording", "IMU samples on one time axis (SI units; each sensor in its frame S).")
      .def_readonly("source", &Recording::source, "Where it was read from.")
      .def_readonly("metadata", &Recording::metadata,
                    "The file's comment lines without '#' (the simulator's: rate_hz, device, scenario, seed, sampling).")
      .def_readonly("warnings", &Recording::warnings, "Degraded data found on reading, one sentence each.")
      .def_property_readonly("time", [](const Recording& r) { return to_numpy(r.time_s); }, "Sample times, s (N).")
      .def_property_readonly(
          "sensors",
          [](const Recording& r) {
            std::vector<std::string> n;
            for (const auto& s : r.sensors) n.push_back(s.name);
            return n;
          },
          "Sensor names, in file order.")
      .def(
          "acc",
          [](const Recording& r, const std::string& s) {
            return channel(sensor_of(r, s), [](const ImuSample& x) -> const Eigen::Vector3d& { return x.acc_S; });
          },
          py::arg("sensor"), "Specific force f_S of a sensor, m/s^2 (N x 3; NaN rows where dropped).")
      .def(
          "gyr",
          [](const Recording& r, const std::string& s) {
            return channel(sensor_of(r, s), [](const ImuSample& x) -> const Eigen::Vector3d& { return x.gyr_S; });
          },
          py::arg("sensor"), "Angular rate in S, rad/s (N x 3; NaN rows where dropped).")
      .def(
          "mag",
          [](const Recording& r, const std::string& s) {
            return channel(sensor_of(r, s), [](const ImuSample& x) -> const Eigen::Vector3d& { return x.mag_S; });
          },
          py::arg("sensor"), "Magnetic field in S, any unit (N x 3; NaN where there is none).")
      .def("__len__", &Recording::size)
      .def("__repr__", &repr_of);

  py::class_<Body>(m, "Body", "The body model: segment lengths (m) and each sensor's mounting q_BS where known.")
      .def_readwrite("hip_width_m", &Body::hip_width_m, "Distance between the hip joint centres, m.")
      .def("has_all_mountings", &Body::has_all_mountings, "Every sensor's q_BS is known (no calibration needed).")
      .def("__repr__", [](const Body& b) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "<mmocap.Body: hip width %.3f m, %s>", b.hip_width_m,
                      b.has_all_mountings() ? "every mounting known" : "mountings to calibrate");
        return std::string(buf);
      });

  py::class_<Trajectory>(m, "Trajectory",
                         "A trajectory in W: an estimate (estimate()) or a truth (read_trajectory(), simulate()).")
      .def_property_readonly("time", [](const Trajectory& t) { return to_numpy(t.time_s); }, "Times, s (N).")
      .def_property_readonly("position", [](const Trajectory& t) { return to_numpy(t.p_W_root); },
                             "Root (the midpoint of the hips) p_W_root in W, m (N x 3; 0 x 3 for the feet alone).")
      .def_property_readonly("phases", [](const Trajectory& t) { return names_of(t.phase); },
                             "Phase per sample: stand, walk, squat, jump, flight, landing, run (empty if none).")
      .def_property_readonly("support", [](const Trajectory& t) { return names_of(t.support); },
                             "Support leg per sample: none, left, right, double (empty if none).")
      .def_property_readonly("orientations", &orientations_of,
                             "Segment orientations q_WB by segment name, (w, x, y, z) (N x 4 each; {} if none).")
      .def_property_readonly("feet", &feet_of,
                             "Each estimated foot sensor's position p_W_foot by segment name (foot_l, foot_r), m "
                             "(N x 3 each; the feet alone, or a truth with feet; {} if none).")
      .def("__len__", &Trajectory::size)
      .def("__repr__", [](const Trajectory& t) { return "<mmocap.Trajectory: " + contents_of(t) + ">"; });

  py::class_<Estimate, Trajectory>(m, "Estimate", "A trajectory estimate() made, with what it says about itself.")
      .def_readonly("warnings", &Estimate::warnings,
                    "The recording's degraded data and what the estimate changed (the heading fallback).")
      .def_readonly("feet_only", &Estimate::feet_only, "The feet's paths (feet), no root (the feet alone).")
      .def_readonly("feet_apart_known", &Estimate::feet_apart_known,
                    "Feet alone: both feet placed hip width apart by the body (stride width known).")
      .def_readonly("mountings_calibrated", &Estimate::mountings_calibrated,
                    "The body lacked sensor mountings and they were calibrated from the recording.")
      .def("__repr__", [](const Estimate& e) {
        return "<mmocap.Estimate: " + contents_of(e) +
               (e.warnings.empty() ? "" : "; " + std::to_string(e.warnings.size()) + " warnings") + ">";
      });

  m.def("read_recording", &py_read_recording, py::arg("path"), py::arg("format") = "auto",
        py::arg("sensors") = "",
        "Reads a recording in any supported format (docs/FORMATS.md, docs/FORMATS-REAL.md): the project's CSV, a "
        "folder of Xsens MT exports (sensors= its SENSORS.json), any CSV with a column map (sensors= MAP.json), "
        "x-io or gaitmap foot CSVs; format 'auto' guesses as the command line does. Raises mmocap.InputError "
        "naming the file, the line and what was expected.");
  m.def(
      "read_body",
      [](const std::string& path, bool allow_any_lengths) {
        return read_body_json(path, {.allow_any_lengths = allow_any_lengths});
      },
      py::arg("path"), py::arg("allow_any_lengths") = false,
      "Reads a body file (*.body.json, docs/FORMATS.md); allow_any_lengths is --allow-any-body (lengths outside "
      "a human's range).");
  m.def("read_trajectory", &py_read_trajectory, py::arg("path"), py::arg("format") = "csv",
        "Reads a truth or trajectory: csv (*.truth.csv, *.traj.csv), vicon-csv or bvh.");
  m.def("estimate", &py_estimate, py::arg("recording"), py::arg("body") = py::none(), py::arg("method") = "zupt",
        py::arg("params") = Params{}, py::arg("use_mag") = true, py::arg("smooth_orientation") = false,
        py::arg("heading") = "per-sensor", py::arg("orientations") = true,
        "The estimate `mmocap estimate` writes, as an Estimate (a Trajectory): with the full suit the root's "
        "displacement (method 'zupt', the default: the paper's re-anchored on the feet; 'paper'; 'int', the "
        "baseline), the mountings the body lacks calibrated from the recording; with the feet alone each foot's "
        "path (body optional). params as --param NAME=VALUE ({'ckf.acc_noise': 0.03}); use_mag False is "
        "--no-mag; heading 'pelvis' is --heading pelvis; orientations adds q_WB per segment.");
  m.def(
      "parameters",
      [] {
        std::vector<std::tuple<std::string, double, std::string, std::string>> out;
        for (const auto& p : pipeline::parameters(pipeline::PipelineParams{})) {
          out.emplace_back(p.name, p.value, p.note, p.range.text());
        }
        return out;
      },
      "The pipeline's named parameters: (name, default, meaning and unit, allowed range).");
  m.def(
      "evaluate",
      [](const Trajectory& est, const Trajectory& truth, const std::string& align) {
        const auto a = evaluation::find_alignment(align);
        if (!a) throw InputError("align: expected none, start or start+yaw, got '" + align + "'");
        pipeline::require_finite_positions(est, "the estimate");
        return metrics_dict(evaluation::evaluate(est, truth, *a));
      },
      py::arg("estimate"), py::arg("truth"), py::arg("align") = "start",
      "Errors of an estimate against a truth, as `mmocap evaluate` prints them: a dict (metres; agreements as "
      "fractions, None without labels).");
  m.def("simulate", &py_simulate, py::arg("scenario") = "walk-line", py::arg("seed") = 1,
        py::arg("noise") = "ideal", py::arg("duration") = 0.0, py::arg("rate") = 100.0, py::arg("sampling") = "mean",
        "Seven IMUs on a moving body with exact truth, as `mmocap simulate SCENARIO --seed --noise --duration "
        "--rate --sampling` makes them: returns (recording, truth, body). duration 0: the scenario's own length; "
        "sampling 'mean' (each reading its sample interval's mean) or 'point' (point samples).");
  m.def("strides", &py_strides, py::arg("recording"), py::arg("body") = py::none(), py::arg("params") = Params{},
        "Stride parameters as `mmocap gait` computes them (docs/GAIT.md), from the foot sensors alone: a dict "
        "with 'strides' (one dict per stride and foot: foot, start_s, end_s, ic_s, tc_s, length_m, width_m, "
        "time_s, stance_s, swing_s, cadence_spm, speed_mps, clearance_m, turning_rad) and 'summary' (per column "
        "of the stride table: count, mean, sd, cv, mean_left, mean_right, asymmetry).");

  m.def("_run_batch", &py_run_batch, py::arg("recordings"), py::arg("body"), py::arg("out_dir"),
        py::arg("method"), py::arg("params"), py::arg("force"), py::arg("threads"),
        "`mmocap batch`'s jobs (report/batch.hpp) on threads here; mmocap.batch() calls it.");

  m.def("_write_summary", &py_write_summary, py::arg("rows"), py::arg("path"), py::arg("force"),
        "OUT_DIR/summary.csv from batch rows, the file `mmocap batch` writes (report::write_batch_summary_csv).");
  m.def("_check_can_write", &check_can_write, py::arg("path"), py::arg("force"),
        "Raises InputError where path exists and force is false (io/output_file.hpp).");

  py::class_<PyStreaming>(m, "StreamingEstimator",
                          "The estimate frame by frame, as a live capture feeds it "
                          "(pipeline/streaming_estimator.hpp states the contract).")
      .def(py::init<const Body&, const std::string&, const Params&, bool, const std::string&>(), py::arg("body"),
           py::arg("method") = "zupt", py::arg("params") = Params{}, py::arg("use_mag") = true,
           py::arg("heading") = "per-sensor",
           "body must have every sensor's mounting (a calibrated body file); method picks 'position'.")
      .def("update", &PyStreaming::update, py::arg("time"), py::arg("acc"), py::arg("gyr"),
           py::arg("mag") = py::none(),
           "One frame: time (s, increasing), acc/gyr/mag as 7 x 3 arrays in mmocap.SEGMENTS order (a NaN row: "
           "that sensor has no sample). Returns None until every filter has an orientation, then a dict: "
           "position (the method's), position_paper, position_int, position_zupt (3-vectors in W, m), phase "
           "(before the offline relabelling of estimate()), support.")
      .def("reset", &PyStreaming::reset, "Back to the state just after construction.")
      .def_property_readonly("frames", &PyStreaming::frames, "Frames accepted since construction or reset().")
      .def("diagnostics", &PyStreaming::diagnostics,
           "Per sensor: initialised, gyro_bias (rad/s, in S), rest, mag_disturbed, mag_reference, dropped.");
}
