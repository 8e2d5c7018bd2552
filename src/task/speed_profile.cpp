#include "taskframe/task/speed_profile.hpp"

#include <algorithm>
#include <cmath>

namespace taskframe::task {
namespace {

/// A spline piece is split into this many intervals of equal arc length, each limited by the
/// largest |κ| of kCurvatureSamples + 1 points spread over it.
constexpr int kSplineIntervals = 64;
constexpr int kCurvatureSamples = 4;

}  // namespace

SpeedProfile::SpeedProfile(double speed, double accel, double length)
    : speed_(speed), accel_(accel), length_(length) {
  plan({{length, speed}});
}

SpeedProfile::SpeedProfile(double speed, double accel, const Path& path)
    : speed_(speed), accel_(accel), length_(path.length()) {
  // Speed steps: no curve limits to find.
  if (accel <= 0) {
    plan({{length_, speed}});
    return;
  }
  // The speed a curvature κ allows: ṡ² |κ| ≤ accel.
  auto limit = [&](double kappa) {
    const double k = std::abs(kappa);
    return k > 0 ? std::min(speed, std::sqrt(accel / k)) : speed;
  };
  std::vector<Interval> intervals;
  auto add = [&](double length, double v_max) {
    if (!intervals.empty() && intervals.back().v_max == v_max) {
      intervals.back().length += length;
    } else {
      intervals.push_back({length, v_max});
    }
  };
  for (const PathSegment& g : path.segments()) {
    switch (g.type) {
      case PathSegment::Type::kLine:
        add(g.length, speed);
        break;
      case PathSegment::Type::kArc:
        add(g.length, limit(1.0 / g.radius));
        break;
      case PathSegment::Type::kCubic: {
        const double h = g.length / kSplineIntervals;
        for (int i = 0; i < kSplineIntervals; ++i) {
          double kappa = 0;
          for (int j = 0; j <= kCurvatureSamples; ++j) {
            const double s = g.s0 + h * (i + static_cast<double>(j) / kCurvatureSamples);
            kappa = std::max(kappa, std::abs(path.at(s).curvature));
          }
          add(h, limit(kappa));
        }
        break;
      }
    }
  }
  plan(intervals);
}

void SpeedProfile::plan(const std::vector<Interval>& intervals) {
  pieces_.clear();
  curve_speed_ = speed_;
  if (speed_ <= 0 || length_ <= 0 || intervals.empty()) return;
  if (accel_ <= 0) {
    pieces_.push_back({0, 0, speed_, 0});
    duration_ = length_ / speed_;
    return;
  }
  const std::size_t n = intervals.size();
  // Speeds at the intervals' boundaries: at rest at both ends, within both neighbours' limits
  // inside, then reachable braking (backward pass) and accelerating (forward pass) at `accel`.
  std::vector<double> u(n + 1, 0.0);
  for (std::size_t j = 1; j < n; ++j) u[j] = std::min(intervals[j - 1].v_max, intervals[j].v_max);
  for (std::size_t j = n; j-- > 0;) {
    u[j] = std::min(u[j], std::sqrt(u[j + 1] * u[j + 1] + 2 * accel_ * intervals[j].length));
  }
  for (std::size_t j = 0; j < n; ++j) {
    u[j + 1] = std::min(u[j + 1], std::sqrt(u[j] * u[j] + 2 * accel_ * intervals[j].length));
  }
  // Each interval: accelerate from u_j to the peak, cruise, brake to u_{j+1} (a trapezoid whose
  // peak is the interval's limit or, when it is too short to reach it, √(aL + (u_j² +
  // u_{j+1}²)/2)).
  const double a = accel_;
  double t = 0, s = 0, s_end = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const Interval& in = intervals[j];
    curve_speed_ = std::min(curve_speed_, in.v_max);
    const double u0 = u[j], u1 = u[j + 1];
    const double peak = std::min(in.v_max, std::sqrt(a * in.length + 0.5 * (u0 * u0 + u1 * u1)));
    const double d_up = (peak * peak - u0 * u0) / (2 * a);
    const double d_down = (peak * peak - u1 * u1) / (2 * a);
    const double d_cruise = std::max(0.0, in.length - d_up - d_down);
    if (peak > u0) {
      pieces_.push_back({t, s, u0, a});
      t += (peak - u0) / a;
      s += d_up;
    }
    if (d_cruise > 0) {
      pieces_.push_back({t, s, peak, 0});
      t += d_cruise / peak;
      s += d_cruise;
    }
    if (peak > u1) {
      pieces_.push_back({t, s, peak, -a});
      t += (peak - u1) / a;
    }
    s_end += in.length;
    s = s_end;  // exactly where the next interval starts (no rounding drift)
  }
  duration_ = t;
}

const SpeedProfile::Piece* SpeedProfile::pieceAt(double t) const {
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                                   [](double v, const Piece& p) { return v < p.t0; });
  return it == pieces_.begin() ? &pieces_.front() : &*(it - 1);
}

double SpeedProfile::duration() const { return pieces_.empty() ? 0.0 : duration_; }

double SpeedProfile::progress(double t) const {
  if (pieces_.empty() || t <= 0) return 0;
  if (t >= duration_) return length_;
  const Piece& p = *pieceAt(t);
  const double tau = t - p.t0;
  return std::clamp(p.s0 + tau * (p.v0 + 0.5 * p.a * tau), 0.0, length_);
}

double SpeedProfile::speedAt(double t) const {
  if (pieces_.empty() || t < 0 || t >= duration_) return 0;
  const Piece& p = *pieceAt(t);
  return std::max(0.0, p.v0 + p.a * (t - p.t0));
}

double SpeedProfile::accelAt(double t) const {
  if (pieces_.empty() || t < 0 || t >= duration_) return 0;
  return pieceAt(t)->a;
}

}  // namespace taskframe::task
