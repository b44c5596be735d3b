#pragma once
// A scalar function of time that is twice continuously differentiable (C2): knots carry a value, a first and a
// second derivative, and each span between two knots is the unique quintic that matches all six. The simulator
// builds every smooth motion from these, so that the accelerations it differentiates out of positions are clean
// (no steps in acceleration, hence no spikes in the simulated accelerometer).
//
// Outside the knots the track continues as the Taylor polynomial of its end knot (value + v*dt + a*dt^2/2), so
// that a track whose end knot has v = a = 0 holds still and one that ends mid-motion stays C2.

#include <cstddef>
#include <vector>

namespace mmocap::sim {

struct Knot {
  double t_s = 0.0;  // time, seconds
  double x = 0.0;    // value (any unit u)
  double v = 0.0;    // first derivative, u/s
  double a = 0.0;    // second derivative, u/s^2
};

class Track {
 public:
  Track() = default;                       // zero everywhere
  explicit Track(double constant);         // that value everywhere
  // Appends a knot. Its time must be after the last knot's (std::invalid_argument otherwise).
  void add(double t_s, double x, double v = 0.0, double a = 0.0);
  void add(const Knot& k) { add(k.t_s, k.x, k.v, k.a); }

  double value(double t_s) const;
  bool empty() const { return knots_.empty(); }
  const std::vector<Knot>& knots() const { return knots_; }
  // The knot-defined state at the end (or a zero knot when empty).
  Knot back() const;
  // Value, derivative and second derivative at t (exact, from the polynomial).
  Knot state(double t_s) const;

 private:
  std::size_t span_index(double t_s) const;  // for t strictly inside the knots' range
  struct Span {
    double c[6];  // x(t) = sum c[i] (t - t0)^i
  };
  std::vector<Knot> knots_;
  std::vector<double> times_;  // knots_[i].t_s, contiguous for the search
  std::vector<Span> spans_;  // spans_[i] between knots_[i] and knots_[i + 1]
  double constant_ = 0.0;
};

// Derivatives for knots that are given values only: the parabola through each knot and its two neighbours gives
// v and a at that knot (end knots use the given end derivatives). Returns the knots with v and a filled in.
std::vector<Knot> fill_derivatives(const std::vector<Knot>& knots, double v_begin = 0.0, double a_begin = 0.0,
                                   double v_end = 0.0, double a_end = 0.0);

// 0 -> 1 on [0, 1] with zero first and second derivatives at both ends (6s^5 - 15s^4 + 10s^3); clamped outside.
double smoothstep5(double s);

}  // namespace mmocap::sim
