#include "mmocap/report/playback.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "mmocap/core/error.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/io/bvh_export.hpp"
#include "mmocap/kinematics/body_kinematics.hpp"

namespace mmocap::report {

namespace {

// The sample at or before time t (the last one before a later frame), by bisection on increasing stamps.
std::size_t sample_at(const std::vector<double>& time_s, double t) {
  const auto it = std::upper_bound(time_s.begin(), time_s.end(), t + 1e-9);
  return it == time_s.begin() ? 0 : static_cast<std::size_t>(std::distance(time_s.begin(), it) - 1);
}

// A point on the sole of a foot in its frame B: `along` metres from the ankle along the foot's long axis.
Eigen::Vector3d sole_point_B(const FootGeometry& f, double along_m) {
  return Eigen::AngleAxisd(f.toe_yaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(along_m, 0, 0) +
         Eigen::Vector3d(0, 0, -f.ankle_height_m);
}

// The eleven points of a body (see kPlaybackPoints) at one sample, in W, metres.
std::array<Eigen::Vector3d, kPlaybackPoints> body_points(const kinematics::KinematicModel& model, const Body& body,
                                                         const kinematics::Orientations& q_WB,
                                                         const Eigen::Vector3d& p_W_root) {
  const kinematics::BodyPose pose = kinematics::calc_body_pose(model, q_WB);
  std::array<Eigen::Vector3d, kPlaybackPoints> p;
  p[0] = p_W_root;
  std::size_t k = 1;
  for (Side s : kSides) {
    const kinematics::LegPose& leg = pose.leg(s);
    const FootGeometry& f = body.leg(s).foot;
    p[k++] = p_W_root + leg.hip;
    p[k++] = p_W_root + leg.knee;
    p[k++] = p_W_root + leg.ankle;
    p[k++] = p_W_root + kinematics::calc_segment_point(pose, q_WB, foot(s), sole_point_B(f, -f.heel_to_ankle_m));
    p[k++] = p_W_root + kinematics::calc_segment_point(pose, q_WB, foot(s),
                                                       sole_point_B(f, f.length_m - f.heel_to_ankle_m));
  }
  return p;
}

bool finite(const kinematics::Orientations& q) {
  return std::all_of(q.begin(), q.end(), [](const Eigen::Quaterniond& v) { return v.coeffs().allFinite(); });
}

kinematics::Orientations orientations_at(const Trajectory& t, std::size_t i) {
  kinematics::Orientations q;
  for (Segment s : kSegments) q[index(s)] = t.q_WB[index(s)][i];
  return q;
}

// Millimetres as integers: the animation needs no finer step, and the page stays small.
void put_mm(fmt::memory_buffer& out, double v_m) {
  fmt::format_to(std::back_inserter(out), "{}", static_cast<long>(std::lround(v_m * 1000.0)));
}

// Per frame, the body's points: a frame whose sample has no finite pose or position holds the last good one
// (the standing start before any).
void put_bodies(fmt::memory_buffer& out, const Trajectory& t, const Body& body, const std::vector<double>& frames) {
  const kinematics::KinematicModel model = kinematics::make_kinematic_model(body);
  kinematics::Orientations last_q;
  last_q.fill(Eigen::Quaterniond::Identity());
  Eigen::Vector3d last_p = Eigen::Vector3d::Zero();
  bool first = true;
  out.push_back('[');
  for (double tf : frames) {
    const std::size_t i = sample_at(t.time_s, tf);
    const kinematics::Orientations q = orientations_at(t, i);
    if (finite(q)) last_q = q;
    if (t.p_W_root[i].allFinite()) last_p = t.p_W_root[i];
    for (const Eigen::Vector3d& p : body_points(model, body, last_q, last_p)) {
      for (int a = 0; a < 3; ++a) {
        if (!first) out.push_back(',');
        first = false;
        put_mm(out, p[a]);
      }
    }
  }
  out.push_back(']');
}

template <class Label>
void put_labels(fmt::memory_buffer& out, const std::vector<Label>& labels, const Trajectory& t,
                const std::vector<double>& frames) {
  out.push_back('[');
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (k > 0) out.push_back(',');
    fmt::format_to(std::back_inserter(out), "{}",
                   labels.size() == t.size() ? static_cast<int>(labels[sample_at(t.time_s, frames[k])]) : -1);
  }
  out.push_back(']');
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string make_playback_data(const PlaybackInput& in, const PlaybackOptions& options) {
  if (in.estimate == nullptr || in.body == nullptr) throw std::invalid_argument("playback: no estimate or body");
  const Trajectory& est = *in.estimate;
  if (!est.has_orientations() || est.size() < 2) {
    throw InputError("playback: the estimate needs the orientations of all seven segments and two samples or more");
  }
  if (!(options.frame_rate_hz > 0)) throw std::invalid_argument("playback: frame_rate_hz must be positive");
  const double t0 = est.time_s.front(), t1 = est.time_s.back(), dt = 1.0 / options.frame_rate_hz;
  std::vector<double> frames;
  for (std::size_t k = 0; t0 + static_cast<double>(k) * dt <= t1 + 1e-9; ++k) frames.push_back(t0 + static_cast<double>(k) * dt);

  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  fmt::format_to(it, R"({{"t0":{:.6f},"dt":{:.6f},"n":{},"points":{},"floor":)", t0, dt, frames.size(), kPlaybackPoints);
  put_mm(out, -standing_height(*in.body));
  fmt::format_to(it, R"(,"phases":[)");
  for (std::size_t p = 0; p < kPhaseCount; ++p) fmt::format_to(it, "{}\"{}\"", p > 0 ? "," : "", name(static_cast<Phase>(p)));
  fmt::format_to(it, R"(],"supports":["none","left","right","double"],"est":)");
  put_bodies(out, est, *in.body, frames);
  fmt::format_to(it, R"(,"phase":)");
  put_labels(out, est.phase, est, frames);
  fmt::format_to(it, R"(,"support":)");
  put_labels(out, est.support, est, frames);
  if (in.truth != nullptr && in.truth->size() > 0) {
    const Trajectory& tr = *in.truth;
    // The truth's root per frame, null outside its time span or where it has no position.
    fmt::format_to(it, R"(,"truth":[)");
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const bool inside = frames[k] >= tr.time_s.front() - 1e-9 && frames[k] <= tr.time_s.back() + 1e-9;
      const Eigen::Vector3d p = inside ? tr.p_W_root[sample_at(tr.time_s, frames[k])] : Eigen::Vector3d::Constant(kNaN);
      for (int a = 0; a < 3; ++a) {
        if (k > 0 || a > 0) out.push_back(',');
        if (std::isfinite(p[a])) {
          put_mm(out, p[a]);
        } else {
          fmt::format_to(it, "null");
        }
      }
    }
    out.push_back(']');
    if (tr.has_orientations()) {
      fmt::format_to(it, R"(,"truth_body":)");
      put_bodies(out, tr, *in.body, frames);
    }
  }
  out.push_back('}');
  return fmt::to_string(out);
}

std::string make_playback_html(const std::string& data_json) {
  return fmt::format(R"html(<div id="mmocap-playback" class="playback">
<div class="playback-view" role="img" aria-label="3D playback of the estimated lower body"></div>
<div class="playback-bar">
<button type="button" class="playback-play" aria-label="play or pause">pause</button>
<label>speed <select class="playback-speed"><option value="0.25">0.25&#215;</option><option value="0.5">0.5&#215;</option><option value="1" selected>1&#215;</option><option value="2">2&#215;</option><option value="4">4&#215;</option></select></label>
<input type="range" class="playback-time" min="0" max="0" step="1" value="0" aria-label="time"/>
<span class="playback-clock"></span>
</div>
<p class="playback-legend">estimate: pelvis and root path <span class="swatch" style="background:#D55E00"></span>, left leg <span class="swatch" style="background:#0072B2"></span>, right leg <span class="swatch" style="background:#E69F00"></span>, a disc under the foot that carries the body; truth: root and path <span class="swatch" style="background:#000000"></span>, body in greys</p>
<p class="playback-none" hidden>The 3D playback needs WebGL, which this browser does not offer.</p>
<script type="application/json" class="playback-data">{}</script>
</div>
)html",
                     data_json);
}

const char* playback_script() {
  return R"js(
(function () {
  'use strict';
  var root = document.getElementById('mmocap-playback');
  if (!root) return;
  var view = root.querySelector('.playback-view');
  var data = JSON.parse(root.querySelector('.playback-data').textContent);
  var P = data.points;
  var renderer;
  try {
    var probe = document.createElement('canvas');
    if (!(probe.getContext('webgl') || probe.getContext('experimental-webgl'))) throw new Error('no WebGL');
    renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  } catch (e) {
    view.hidden = true;
    root.querySelector('.playback-none').hidden = false;
    return;
  }
  var width = view.clientWidth || 640, height = view.clientHeight || 360;
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(width, height);
  renderer.setClearColor(0xffffff, 1);
  view.appendChild(renderer.domElement);

  // W is Z up, X forward at the start, Y left: three.js is told that up is +Z, and millimetres become metres.
  var scene = new THREE.Scene();
  var camera = new THREE.PerspectiveCamera(40, width / height, 0.05, 500);
  camera.up.set(0, 0, 1);
  var floorZ = data.floor / 1000;
  // The floor: 0.5 m squares over the walk's extent and 2 m around it.
  (function () {
    var lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
    for (var f = 0; f < data.n; ++f) {
      for (var a = 0; a < 2; ++a) {
        var v = data.est[f * P * 3 + a] / 1000;
        lo[a] = Math.min(lo[a], v);
        hi[a] = Math.max(hi[a], v);
      }
    }
    var x0 = Math.floor(lo[0] / 0.5) * 0.5 - 2, x1 = Math.ceil(hi[0] / 0.5) * 0.5 + 2;
    var y0 = Math.floor(lo[1] / 0.5) * 0.5 - 2, y1 = Math.ceil(hi[1] / 0.5) * 0.5 + 2;
    var pts = [];
    for (var x = x0; x <= x1 + 1e-9; x += 0.5) pts.push(new THREE.Vector3(x, y0, floorZ), new THREE.Vector3(x, y1, floorZ));
    for (var y = y0; y <= y1 + 1e-9; y += 0.5) pts.push(new THREE.Vector3(x0, y, floorZ), new THREE.Vector3(x1, y, floorZ));
    scene.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(pts),
                                     new THREE.LineBasicMaterial({color: 0xc8c8c8})));
  })();

  function point(arr, frame, k) {
    var i = (frame * P + k) * 3;
    return new THREE.Vector3(arr[i] / 1000, arr[i + 1] / 1000, arr[i + 2] / 1000);
  }
  function pathLine(arr, stride, colour, dashed) {
    var pts = [];
    for (var f = 0; f < data.n; ++f) {
      var i = f * stride * 3;
      if (arr[i] === null) continue;
      pts.push(new THREE.Vector3(arr[i] / 1000, arr[i + 1] / 1000, floorZ + 0.002));
    }
    var g = new THREE.BufferGeometry().setFromPoints(pts);
    var m = dashed ? new THREE.LineDashedMaterial({color: colour, dashSize: 0.08, gapSize: 0.05})
                   : new THREE.LineBasicMaterial({color: colour});
    var line = new THREE.Line(g, m);
    if (dashed) line.computeLineDistances();
    scene.add(line);
  }
  // The root's paths on the floor: the estimate's dashed vermillion, the truth's solid black.
  pathLine(data.est, P, 0xD55E00, true);
  if (data.truth) pathLine(data.truth, 1, 0x000000, false);

  // A body: bones as lines (pelvis, then each leg hip-knee-ankle and the foot's sole triangle), joints as dots.
  var LEG = [[1, 2], [2, 3], [3, 4], [3, 5], [4, 5]];
  function makeBody(colours) {
    var segs = [[1, 6]];
    LEG.forEach(function (b) { segs.push(b); segs.push([b[0] + 5, b[1] + 5]); });
    var pos = new Float32Array(segs.length * 6), col = new Float32Array(segs.length * 6);
    segs.forEach(function (s, j) {
      var c = new THREE.Color(s[0] === 1 && s[1] === 6 ? colours.pelvis : (s[0] <= 5 ? colours.left : colours.right));
      for (var e = 0; e < 2; ++e) { col[j * 6 + e * 3] = c.r; col[j * 6 + e * 3 + 1] = c.g; col[j * 6 + e * 3 + 2] = c.b; }
    });
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    g.setAttribute('color', new THREE.BufferAttribute(col, 3));
    var lines = new THREE.LineSegments(g, new THREE.LineBasicMaterial({vertexColors: THREE.VertexColors}));
    scene.add(lines);
    var dots = [];
    var dotGeo = new THREE.SphereBufferGeometry(colours.dot, 12, 8);
    for (var k = 0; k < P; ++k) {
      var d = new THREE.Mesh(dotGeo, new THREE.MeshBasicMaterial({color: k === 0 ? colours.pelvis : (k <= 5 ? colours.left : colours.right)}));
      scene.add(d);
      dots.push(d);
    }
    return {segs: segs, lines: lines, dots: dots};
  }
  function poseBody(body, arr, frame) {
    var pos = body.lines.geometry.attributes.position;
    body.segs.forEach(function (s, j) {
      var a = point(arr, frame, s[0]), b = point(arr, frame, s[1]);
      pos.setXYZ(2 * j, a.x, a.y, a.z);
      pos.setXYZ(2 * j + 1, b.x, b.y, b.z);
    });
    pos.needsUpdate = true;
    body.lines.geometry.computeBoundingSphere();
    for (var k = 0; k < P; ++k) body.dots[k].position.copy(point(arr, frame, k));
  }
  var est = makeBody({pelvis: 0xD55E00, left: 0x0072B2, right: 0xE69F00, dot: 0.025});
  var truthBody = data.truth_body ? makeBody({pelvis: 0x000000, left: 0x555555, right: 0x999999, dot: 0.018}) : null;
  var truthRoot = null;
  if (data.truth) {
    truthRoot = new THREE.Mesh(new THREE.SphereBufferGeometry(0.035, 16, 10), new THREE.MeshBasicMaterial({color: 0x000000}));
    scene.add(truthRoot);
  }
  // Support: a disc on the floor under each foot that carries the body (left blue, right orange).
  function disc(colour) {
    var m = new THREE.Mesh(new THREE.CircleBufferGeometry(0.09, 24),
                           new THREE.MeshBasicMaterial({color: colour, transparent: true, opacity: 0.55}));
    scene.add(m);
    return m;
  }
  var discs = [disc(0x0072B2), disc(0xE69F00)];

  // The time plots' cursors (svg.cpp draws them hidden, with the data-to-page mapping as attributes).
  var cursors = Array.prototype.slice.call(document.querySelectorAll('line.mmocap-cursor'));

  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  var start = point(data.est, 0, 0);
  camera.position.set(start.x - 1.9, start.y - 1.7, start.z + 0.5);
  controls.target.copy(start);
  controls.update();

  var playBtn = root.querySelector('.playback-play');
  var speedSel = root.querySelector('.playback-speed');
  var slider = root.querySelector('.playback-time');
  var clock = root.querySelector('.playback-clock');
  slider.max = String(data.n - 1);

  // #t=SECONDS, #speed=FACTOR and #paused in the page's address start the playback there (also for tests).
  var params = {};
  location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
    var p = kv.split('='); if (p[0]) params[p[0]] = p.length > 1 ? p[1] : '';
  });
  var speed = parseFloat(params.speed) || 1;
  var playing = !('paused' in params);
  var t = Math.min(Math.max(parseFloat(params.t) || 0, 0), (data.n - 1) * data.dt);
  var last = null, frameShown = -1;
  if ([0.25, 0.5, 1, 2, 4].indexOf(speed) >= 0) speedSel.value = String(speed);

  function show(frame) {
    if (frame === frameShown) return;
    frameShown = frame;
    poseBody(est, data.est, frame);
    if (truthBody) poseBody(truthBody, data.truth_body, frame);
    if (truthRoot) {
      var i = frame * 3;
      truthRoot.visible = data.truth[i] !== null;
      if (truthRoot.visible) truthRoot.position.set(data.truth[i] / 1000, data.truth[i + 1] / 1000, data.truth[i + 2] / 1000);
    }
    var sup = data.support[frame];
    [4, 9].forEach(function (heel, side) {
      var on = sup === 3 || sup === side + 1;
      discs[side].visible = on;
      if (on) {
        var h = point(data.est, frame, heel), toe = point(data.est, frame, heel + 1);
        discs[side].position.set((h.x + toe.x) / 2, (h.y + toe.y) / 2, floorZ + 0.004);
      }
    });
    // The camera follows the body: the orbit's centre moves with the root.
    var now = point(data.est, frame, 0);
    var shift = now.clone().sub(controls.target);
    camera.position.add(shift);
    controls.target.copy(now);
    controls.update();
    slider.value = String(frame);
    var tt = data.t0 + frame * data.dt;
    var phase = data.phase[frame] >= 0 ? data.phases[data.phase[frame]] : '';
    var support = sup >= 0 ? data.supports[sup] : '';
    clock.textContent = 't = ' + tt.toFixed(2) + ' s' + (phase ? ', ' + phase : '') + (support ? ', support ' + support : '');
    cursors.forEach(function (c) {
      var t0 = parseFloat(c.getAttribute('data-t0')), t1 = parseFloat(c.getAttribute('data-t1'));
      var x0 = parseFloat(c.getAttribute('data-x0')), x1 = parseFloat(c.getAttribute('data-x1'));
      var x = x0 + (tt - t0) / (t1 - t0) * (x1 - x0);
      c.setAttribute('x1', x.toFixed(2));
      c.setAttribute('x2', x.toFixed(2));
      c.setAttribute('visibility', tt >= t0 && tt <= t1 ? 'visible' : 'hidden');
    });
  }

  function tick(now) {
    if (last !== null && playing) {
      t += (now - last) / 1000 * speed;
      if (t > (data.n - 1) * data.dt) t = 0;  // loop
    }
    last = now;
    show(Math.min(data.n - 1, Math.round(t / data.dt)));
    renderer.render(scene, camera);
    requestAnimationFrame(tick);
  }
  function setPlaying(p) { playing = p; playBtn.textContent = p ? 'pause' : 'play'; }
  playBtn.addEventListener('click', function () { setPlaying(!playing); });
  speedSel.addEventListener('change', function () { speed = parseFloat(speedSel.value) || 1; });
  slider.addEventListener('input', function () { t = parseInt(slider.value, 10) * data.dt; setPlaying(false); });
  window.addEventListener('resize', function () {
    var w = view.clientWidth || width, h = view.clientHeight || height;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  });
  setPlaying(playing);
  requestAnimationFrame(tick);
})();
)js";
}

std::optional<ThreeJs> find_three_js() {
  std::vector<std::filesystem::path> folders;
  if (const char* env = std::getenv("MMOCAP_THREE_JS"); env != nullptr && *env != '\0') folders.emplace_back(env);
  folders.emplace_back("/usr/share/javascript/three");
  folders.emplace_back("node_modules/three");
  for (const auto& f : folders) {
    std::filesystem::path three = f / "three.min.js";
    if (!std::filesystem::exists(three)) three = f / "build" / "three.min.js";
    const std::filesystem::path controls = f / "examples" / "js" / "controls" / "OrbitControls.js";
    std::error_code ec;
    if (std::filesystem::is_regular_file(three, ec) && std::filesystem::is_regular_file(controls, ec)) {
      ThreeJs t{slurp(three), slurp(controls), f.string()};
      if (!t.three.empty() && !t.controls.empty()) return t;
    }
  }
  return std::nullopt;
}

}  // namespace mmocap::report
