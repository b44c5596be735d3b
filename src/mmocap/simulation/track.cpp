#include "mmocap/simulation/track.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mmocap::sim {

Track::Track(double constant) : constant_(constant) {}

void Track::add(double t_s, double x, double v, double a) {
  if (!knots_.empty()) {
    const Knot& k0 = knots_.back();
    if (!(t_s > k0.t_s)) {
      throw std::invalid_argument("Track::add: knot time " + std::to_string(t_s) + " s is not after " +
                                  std::to_string(k0.t_s) + " s");
    }
    const double T = t_s - k0.t_s;
    // Residuals of the end conditions after the quadratic Taylor part of the start knot.
    const double dx = x - k0.x - k0.v * T - 0.5 * k0.a * T * T;
    const double dv = v - k0.v - k0.a * T;
    const double da = a - k0.a;
    Span s{};
    s.c[0] = k0.x;
    s.c[1] = k0.v;
    s.c[2] = 0.5 * k0.a;
    s.c[3] = (10.0 * dx - 4.0 * dv * T + 0.5 * da * T * T) / (T * T * T);
    s.c[4] = (-15.0 * dx + 7.0 * dv * T - da * T * T) / (T * T * T * T);
    s.c[5] = (6.0 * dx - 3.0 * dv * T + 0.5 * da * T * T) / (T * T * T * T * T);
    spans_.push_back(s);
  }
  knots_.push_back({t_s, x, v, a});
  times_.push_back(t_s);
}

Knot Track::back() const { return knots_.empty() ? Knot{0.0, constant_, 0.0, 0.0} : knots_.back(); }

Knot Track::state(double t) const {
  if (knots_.empty()) return {t, constant_, 0.0, 0.0};
  if (t <= knots_.front().t_s || knots_.size() == 1) {
    const Knot& k = t <= knots_.front().t_s ? knots_.front() : knots_.back();
    const double dt = t - k.t_s;
    return {t, k.x + k.v * dt + 0.5 * k.a * dt * dt, k.v + k.a * dt, k.a};
  }
  if (t >= knots_.back().t_s) {
    const Knot& k = knots_.back();
    const double dt = t - k.t_s;
    return {t, k.x + k.v * dt + 0.5 * k.a * dt * dt, k.v + k.a * dt, k.a};
  }
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), t,
                                   [](double tv, const Knot& k) { return tv < k.t_s; });
  const auto i = static_cast<std::size_t>(it - knots_.begin()) - 1;
  const double* c = spans_[i].c;
  const double d = t - knots_[i].t_s;
  const double x = c[0] + d * (c[1] + d * (c[2] + d * (c[3] + d * (c[4] + d * c[5]))));
  const double v = c[1] + d * (2.0 * c[2] + d * (3.0 * c[3] + d * (4.0 * c[4] + d * 5.0 * c[5])));
  const double a = 2.0 * c[2] + d * (6.0 * c[3] + d * (12.0 * c[4] + d * 20.0 * c[5]));
  return {t, x, v, a};
}

std::size_t Track::span_index(double t) const {
  // The span i with times_[i] <= t < times_[i + 1], for times_.front() < t < times_.back(). The long tracks
  // (root and pelvis: a knot every 50 ms, an hour is 72 000 of them) have nearly even knots, so the span is
  // first guessed from t and looked for a few knots either side; a binary search over the rest otherwise.
  const std::size_t last = times_.size() - 1;
  const double front = times_.front(), back = times_.back();
  const double g = (t - front) / (back - front) * static_cast<double>(last);
  std::size_t guess = g > 0.0 ? std::min(static_cast<std::size_t>(g), last - 1) : 0;  // (a NaN t: span 0)
  constexpr std::size_t kReach = 4;
  for (std::size_t k = 0; k < kReach; ++k) {
    if (times_[guess] > t) {
      --guess;  // times_[0] <= t, so guess stays >= 0
    } else if (times_[guess + 1] <= t) {
      ++guess;  // times_[last] > t, so guess stays < last
    } else {
      return guess;
    }
  }
  return static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1;
}

double Track::value(double t) const {
  // The hot path of every pose evaluation: the value alone, searched on the separate time array.
  if (knots_.empty()) return constant_;
  if (t <= times_.front() || t >= times_.back()) return state(t).x;
  const std::size_t i = span_index(t);
  const double* c = spans_[i].c;
  const double d = t - times_[i];
  return c[0] + d * (c[1] + d * (c[2] + d * (c[3] + d * (c[4] + d * c[5]))));
}

std::vector<Knot> fill_derivatives(const std::vector<Knot>& in, double v_begin, double a_begin, double v_end,
                                   double a_end) {
  std::vector<Knot> out = in;
  const std::size_t n = out.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0) {
      out[i].v = v_begin;
      out[i].a = a_begin;
      continue;
    }
    if (i + 1 == n) {
      out[i].v = v_end;
      out[i].a = a_end;
      continue;
    }
    // Parabola through (t0,x0), (t1,x1), (t2,x2), evaluated at t1.
    const double t0 = in[i - 1].t_s, t1 = in[i].t_s, t2 = in[i + 1].t_s;
    const double x0 = in[i - 1].x, x1 = in[i].x, x2 = in[i + 1].x;
    const double d01 = (x1 - x0) / (t1 - t0);
    const double d12 = (x2 - x1) / (t2 - t1);
    const double a = 2.0 * (d12 - d01) / (t2 - t0);
    out[i].a = a;
    out[i].v = d01 + 0.5 * a * (t1 - t0);
  }
  return out;
}

double smoothstep5(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

}  // namespace mmocap::sim
