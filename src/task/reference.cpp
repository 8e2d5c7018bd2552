#include "taskframe/task/reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace taskframe::task {
namespace {

/// Trapezoidal profile 0 → v with |acceleration| ≤ a, back to 0 at total time T (T = 0: never);
/// returns value (which = 0) or rate (which = 1) at time τ from its start. Assumes T ≥ 2|v|/a
/// (checked by the reader). Standard trapezoidal velocity profile (Biagiotti–Melchiorri,
/// Trajectory Planning for Automatic Machines and Robots, §3.2).
double trapezoid(double v, double a, double T, double tau, int which) {
  if (tau <= 0) return 0;
  const double ta = std::abs(v) / a;
  const double sign = v >= 0 ? 1.0 : -1.0;
  if (T > 0 && tau >= T) return 0;
  if (T > 0 && tau > T - ta) {  // decelerating
    const double rem = T - tau;
    return which == 0 ? sign * a * rem : -sign * a;
  }
  if (tau < ta) return which == 0 ? sign * a * tau : sign * a;
  return which == 0 ? v : 0;
}

}  // namespace

double TimeFunction::valueAt(double t, double path_speed) const {
  switch (type) {
    case Type::kConstant:
      return value;
    case Type::kPathSpeed:
      return path_speed;
    case Type::kRamp:
      if (t <= start) return from;
      if (t >= start + duration) return to;
      return from + (to - from) * (t - start) / duration;
    case Type::kTrapezoid:
      return trapezoid(to, accel, duration, t - start, 0);
    case Type::kSinusoid:
      if (t < start) return offset + amplitude * std::sin(phase);
      return offset + amplitude * std::sin(2 * std::numbers::pi * frequency * (t - start) + phase);
  }
  return 0;
}

double TimeFunction::rateAt(double t, double path_accel) const {
  switch (type) {
    case Type::kConstant:
      return 0;
    case Type::kPathSpeed:
      return path_accel;
    case Type::kRamp:
      return (t > start && t < start + duration) ? (to - from) / duration : 0;
    case Type::kTrapezoid:
      return trapezoid(to, accel, duration, t - start, 1);
    case Type::kSinusoid: {
      if (t < start) return 0;
      const double w = 2 * std::numbers::pi * frequency;
      return amplitude * w * std::cos(w * (t - start) + phase);
    }
  }
  return 0;
}

namespace {
int pieceAt(const Reference& r, double t) {
  int k = 0;
  const int n = static_cast<int>(r.piece_start.size());
  while (k + 1 < n && t >= r.piece_start[k + 1]) ++k;
  return k;
}
}  // namespace

bool Reference::isPathSpeed() const {
  return std::any_of(pieces.begin(), pieces.end(), [](const TimeFunction& f) {
    return f.type == TimeFunction::Type::kPathSpeed;
  });
}

double Reference::value(double t, double path_speed) const {
  return pieces[pieceAt(*this, t)].valueAt(t, path_speed);
}

double Reference::rate(double t, double path_accel) const {
  return pieces[pieceAt(*this, t)].rateAt(t, path_accel);
}

void Reference::range(double horizon, double path_speed_min, double path_speed_max, double& lo,
                      double& hi) const {
  lo = hi = value(0, path_speed_min);
  auto take = [&](double t) {
    for (double ps : {path_speed_min, path_speed_max}) {
      const double v = value(t, ps);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  const int steps = static_cast<int>(std::min(1e6, std::ceil(horizon / 1e-3)));
  for (int i = 0; i <= steps; ++i) take(horizon * i / std::max(steps, 1));
  for (double s : piece_start) {
    if (s <= horizon) take(s);
  }
}

Reference Reference::constant(double v) {
  Reference r;
  TimeFunction f;
  f.value = v;
  r.pieces.push_back(f);
  r.piece_start.push_back(0);
  return r;
}

}  // namespace taskframe::task
