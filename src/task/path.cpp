#include "taskframe/task/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace taskframe::task {
namespace {

constexpr double kPi = std::numbers::pi;

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}
Eigen::Vector2d leftNormal(const Eigen::Vector2d& t) { return {-t.y(), t.x()}; }

// --- cubic pieces -------------------------------------------------------------------------------
Eigen::Vector2d cubicPos(const PathSegment& g, double u) {
  return g.c0 + u * (g.c1 + u * (g.c2 + u * g.c3));
}
Eigen::Vector2d cubicD1(const PathSegment& g, double u) {
  return g.c1 + u * (2 * g.c2 + 3 * u * g.c3);
}
Eigen::Vector2d cubicD2(const PathSegment& g, double u) { return 2 * g.c2 + 6 * u * g.c3; }

/// ∫_a^b |p'(u)| du by 5-point Gauss–Legendre (Abramowitz–Stegun 25.4.29).
double cubicArc(const PathSegment& g, double a, double b) {
  static constexpr double x[] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                 0.9061798459386640};
  static constexpr double w[] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                 0.2369268850561891, 0.2369268850561891};
  const double h = 0.5 * (b - a), m = 0.5 * (a + b);
  double sum = 0;
  for (int i = 0; i < 5; ++i) sum += w[i] * cubicD1(g, m + h * x[i]).norm();
  return h * sum;
}

/// The parameter u at arc length σ (relative to the piece's start), by table lookup and Newton.
double cubicU(const PathSegment& g, double sigma) {
  constexpr int n = PathSegment::kCubicSamples;
  sigma = std::clamp(sigma, 0.0, g.length);
  const auto it = std::upper_bound(g.s_of_u.begin(), g.s_of_u.end(), sigma);
  const int k = std::clamp(static_cast<int>(it - g.s_of_u.begin()) - 1, 0, n - 1);
  const double s_k = g.s_of_u[k], s_k1 = g.s_of_u[k + 1];
  const double u_k = static_cast<double>(k) / n, du = 1.0 / n;
  double u = u_k + du * (s_k1 > s_k ? (sigma - s_k) / (s_k1 - s_k) : 0.0);
  for (int it_n = 0; it_n < 4; ++it_n) {
    const double f = s_k + cubicArc(g, u_k, u) - sigma;
    const double d = cubicD1(g, u).norm();
    if (d <= 0) break;
    u = std::clamp(u - f / d, u_k, u_k + du);
  }
  return u;
}

PathPoint cubicAtU(const PathSegment& g, double u, double s) {
  PathPoint p;
  p.s = s;
  p.position = cubicPos(g, u);
  const Eigen::Vector2d d1 = cubicD1(g, u), d2 = cubicD2(g, u);
  const double speed = d1.norm();
  p.tangent = d1 / speed;
  // κ = (x'y'' − y'x'') / |p'|³ (do Carmo, Differential Geometry of Curves and Surfaces, §1-5).
  p.curvature = cross2(d1, d2) / (speed * speed * speed);
  return p;
}

/// s along the piece for parameter u.
double cubicS(const PathSegment& g, double u) {
  constexpr int n = PathSegment::kCubicSamples;
  const int k = std::clamp(static_cast<int>(u * n), 0, n - 1);
  return g.s_of_u[k] + cubicArc(g, static_cast<double>(k) / n, u);
}

void tabulate(PathSegment& g) {
  constexpr int n = PathSegment::kCubicSamples;
  g.s_of_u.assign(n + 1, 0.0);
  for (int k = 0; k < n; ++k) {
    g.s_of_u[k + 1] =
        g.s_of_u[k] + cubicArc(g, static_cast<double>(k) / n, static_cast<double>(k + 1) / n);
  }
  g.length = g.s_of_u[n];
}

// --- one segment ---------------------------------------------------------------------------------
PathPoint segmentAt(const PathSegment& g, double sigma) {
  sigma = std::clamp(sigma, 0.0, g.length);
  PathPoint p;
  p.s = g.s0 + sigma;
  switch (g.type) {
    case PathSegment::Type::kLine:
      p.position = g.a + sigma * g.t;
      p.tangent = g.t;
      p.curvature = 0;
      break;
    case PathSegment::Type::kArc: {
      const double dir = g.sweep >= 0 ? 1.0 : -1.0;
      const double th = g.angle0 + dir * sigma / g.radius;
      p.position = g.center + g.radius * Eigen::Vector2d(std::cos(th), std::sin(th));
      p.tangent = dir * Eigen::Vector2d(-std::sin(th), std::cos(th));
      p.curvature = dir / g.radius;
      break;
    }
    case PathSegment::Type::kCubic:
      return cubicAtU(g, cubicU(g, sigma), p.s);
  }
  return p;
}

/// The point of segment g nearest to q, as a local arc length σ; also its squared distance.
double segmentClosest(const PathSegment& g, const Eigen::Vector2d& q, double& dist2) {
  switch (g.type) {
    case PathSegment::Type::kLine: {
      const double sigma = std::clamp((q - g.a).dot(g.t), 0.0, g.length);
      dist2 = (g.a + sigma * g.t - q).squaredNorm();
      return sigma;
    }
    case PathSegment::Type::kArc: {
      const Eigen::Vector2d r = q - g.center;
      const double dir = g.sweep >= 0 ? 1.0 : -1.0;
      const double sweep = std::abs(g.sweep);
      double delta = std::fmod(dir * (std::atan2(r.y(), r.x()) - g.angle0), 2 * kPi);
      if (delta < 0) delta += 2 * kPi;
      double sigma;
      if (delta <= sweep) {
        sigma = delta * g.radius;
      } else {  // outside the arc: the nearer end
        const Eigen::Vector2d p0 = segmentAt(g, 0).position, p1 = segmentAt(g, g.length).position;
        sigma = (q - p0).squaredNorm() <= (q - p1).squaredNorm() ? 0.0 : g.length;
      }
      dist2 = (segmentAt(g, sigma).position - q).squaredNorm();
      return sigma;
    }
    case PathSegment::Type::kCubic: {
      // Coarse search over the tabulated parameters, then Newton on g(u) = (p(u) − q)·p'(u).
      constexpr int n = PathSegment::kCubicSamples;
      int best = 0;
      double best_d = std::numeric_limits<double>::infinity();
      for (int k = 0; k <= n; ++k) {
        const double d = (cubicPos(g, static_cast<double>(k) / n) - q).squaredNorm();
        if (d < best_d) best_d = d, best = k;
      }
      double u = static_cast<double>(best) / n;
      const double lo = std::max(0.0, u - 1.0 / n), hi = std::min(1.0, u + 1.0 / n);
      for (int it = 0; it < 8; ++it) {
        const Eigen::Vector2d e = cubicPos(g, u) - q, d1 = cubicD1(g, u), d2 = cubicD2(g, u);
        const double f = e.dot(d1), df = d1.dot(d1) + e.dot(d2);
        if (df <= 0) break;
        const double next = std::clamp(u - f / df, lo, hi);
        if (std::abs(next - u) < 1e-14) break;
        u = next;
      }
      dist2 = (cubicPos(g, u) - q).squaredNorm();
      return cubicS(g, u);
    }
  }
  dist2 = 0;
  return 0;
}

PathSegment makeLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double s0) {
  PathSegment g;
  g.type = PathSegment::Type::kLine;
  g.s0 = s0;
  g.a = a;
  g.length = (b - a).norm();
  g.t = (b - a) / g.length;
  return g;
}

PathSegment makeArc(const Eigen::Vector2d& c, double radius, double angle0, double sweep,
                    double s0) {
  PathSegment g;
  g.type = PathSegment::Type::kArc;
  g.s0 = s0;
  g.center = c;
  g.radius = radius;
  g.angle0 = angle0;
  g.sweep = sweep;
  g.length = radius * std::abs(sweep);
  return g;
}

void checkDistinct(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 2) throw std::invalid_argument("a path needs at least 2 points");
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    if ((points[i + 1] - points[i]).norm() < 1e-9) {
      throw std::invalid_argument("points " + std::to_string(i) + " and " + std::to_string(i + 1) +
                                  " coincide (zero-length segment)");
    }
  }
}

}  // namespace

Path Path::line(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  checkDistinct({a, b});
  Path p;
  p.type_ = Type::kLine;
  p.segments_.push_back(makeLine(a, b, 0));
  p.length_ = p.segments_.back().length;
  return p;
}

Path Path::polyline(const std::vector<Eigen::Vector2d>& points, double blend_radius) {
  checkDistinct(points);
  const size_t n = points.size();
  // Tangent length of each interior corner's blend: d = r tan(|φ|/2), φ the turning angle.
  std::vector<double> d(n, 0.0), phi(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d t1 = (points[i] - points[i - 1]).normalized();
    const Eigen::Vector2d t2 = (points[i + 1] - points[i]).normalized();
    phi[i] = std::atan2(cross2(t1, t2), t1.dot(t2));
    if (std::abs(std::abs(phi[i]) - kPi) < 1e-9) {
      throw std::invalid_argument("the path reverses at point " + std::to_string(i));
    }
    d[i] = blend_radius * std::tan(std::abs(phi[i]) / 2);
  }
  for (size_t i = 0; i + 1 < n; ++i) {
    const double len = (points[i + 1] - points[i]).norm();
    if (d[i] + d[i + 1] > len * (1 + 1e-12)) {
      throw std::invalid_argument("blend radius " + std::to_string(blend_radius) +
                                  " does not fit between points " + std::to_string(i) + " and " +
                                  std::to_string(i + 1));
    }
  }
  Path p;
  p.type_ = Type::kPolyline;
  double s = 0;
  Eigen::Vector2d start = points[0];
  for (size_t i = 1; i < n; ++i) {
    const Eigen::Vector2d t1 = (points[i] - points[i - 1]).normalized();
    const Eigen::Vector2d end = points[i] - d[i] * t1;
    if ((end - start).norm() > 1e-12) {
      p.segments_.push_back(makeLine(start, end, s));
      s += p.segments_.back().length;
    }
    if (i + 1 < n && d[i] > 0) {
      // Arc tangent to both segments (centre on the inner side, at r from each).
      const double dir = phi[i] > 0 ? 1.0 : -1.0;
      const Eigen::Vector2d c = end + dir * blend_radius * leftNormal(t1);
      const Eigen::Vector2d r0 = end - c;
      p.segments_.push_back(makeArc(c, blend_radius, std::atan2(r0.y(), r0.x()), phi[i], s));
      s += p.segments_.back().length;
      const Eigen::Vector2d t2 = (points[i + 1] - points[i]).normalized();
      start = points[i] + d[i] * t2;
    } else {
      start = end;
    }
  }
  p.length_ = s;
  return p;
}

Path Path::arc(const Eigen::Vector2d& center, double radius, double angle0, double sweep) {
  if (!(radius > 0)) throw std::invalid_argument("the radius must be positive");
  if (!(std::abs(sweep) > 0)) throw std::invalid_argument("the sweep must not be zero");
  Path p;
  p.type_ = std::abs(std::abs(sweep) - 2 * kPi) < 1e-12 ? Type::kCircle : Type::kArc;
  p.closed_ = p.type_ == Type::kCircle;
  p.segments_.push_back(makeArc(center, radius, angle0, sweep, 0));
  p.length_ = p.segments_.back().length;
  return p;
}

Path Path::spline(const std::vector<Eigen::Vector2d>& points) {
  checkDistinct(points);
  const int n = static_cast<int>(points.size());
  // Natural cubic spline in the chord-length parameter t: second derivatives M from the
  // tridiagonal system h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (Δ_i − Δ_{i−1}),
  // M_0 = M_{n−1} = 0 (Burden–Faires §3.5, Thomas algorithm).
  std::vector<double> h(n - 1);
  for (int i = 0; i + 1 < n; ++i) h[i] = (points[i + 1] - points[i]).norm();
  std::vector<Eigen::Vector2d> M(n, Eigen::Vector2d::Zero());
  if (n > 2) {
    const int m = n - 2;
    std::vector<double> diag(m), upper(m), lower(m);
    std::vector<Eigen::Vector2d> rhs(m);
    for (int k = 0; k < m; ++k) {
      const int i = k + 1;
      lower[k] = h[i - 1];
      diag[k] = 2 * (h[i - 1] + h[i]);
      upper[k] = h[i];
      rhs[k] = 6 * ((points[i + 1] - points[i]) / h[i] - (points[i] - points[i - 1]) / h[i - 1]);
    }
    for (int k = 1; k < m; ++k) {
      const double w = lower[k] / diag[k - 1];
      diag[k] -= w * upper[k - 1];
      rhs[k] -= w * rhs[k - 1];
    }
    M[m] = rhs[m - 1] / diag[m - 1];
    for (int k = m - 2; k >= 0; --k) M[k + 1] = (rhs[k] - upper[k] * M[k + 2]) / diag[k];
  }
  Path p;
  p.type_ = Type::kSpline;
  double s = 0;
  for (int i = 0; i + 1 < n; ++i) {
    PathSegment g;
    g.type = PathSegment::Type::kCubic;
    g.s0 = s;
    const double hi = h[i];
    const Eigen::Vector2d b = (points[i + 1] - points[i]) / hi - hi * (2 * M[i] + M[i + 1]) / 6;
    g.c0 = points[i];
    g.c1 = b * hi;
    g.c2 = M[i] / 2 * hi * hi;
    g.c3 = (M[i + 1] - M[i]) / (6 * hi) * hi * hi * hi;
    tabulate(g);
    s += g.length;
    p.segments_.push_back(std::move(g));
  }
  p.length_ = s;
  return p;
}

PathPoint Path::at(double s) const {
  s = std::clamp(s, 0.0, length_);
  // Binary search over the segments' start lengths.
  auto it = std::upper_bound(segments_.begin(), segments_.end(), s,
                             [](double v, const PathSegment& g) { return v < g.s0; });
  const PathSegment& g = it == segments_.begin() ? segments_.front() : *(it - 1);
  return segmentAt(g, s - g.s0);
}

namespace {
PathPoint closestIn(const std::vector<PathSegment>& segments, const Eigen::Vector2d& q, double s_lo,
                    double s_hi) {
  const PathSegment* best = nullptr;
  double best_sigma = 0, best_d = std::numeric_limits<double>::infinity();
  for (const PathSegment& g : segments) {
    if (g.s0 + g.length < s_lo || g.s0 > s_hi) continue;
    double d2 = 0;
    const double sigma = segmentClosest(g, q, d2);
    if (d2 < best_d) best_d = d2, best_sigma = sigma, best = &g;
  }
  if (!best) best = &segments.front();
  PathPoint p = segmentAt(*best, best_sigma);
  p.lateral = (q - p.position).dot(leftNormal(p.tangent));
  return p;
}
}  // namespace

PathPoint Path::closestPoint(const Eigen::Vector2d& p) const {
  PathPoint point = closestIn(segments_, p, -std::numeric_limits<double>::infinity(),
                              std::numeric_limits<double>::infinity());
  // On a closed path s = L is the point s = 0: a global query answers in [0, L), so a run that
  // starts at the path's start has the whole loop ahead of it, not behind.
  if (closed_ && point.s >= length_ - 1e-9 * std::max(1.0, length_)) point.s = 0;
  return point;
}

PathPoint Path::closestPoint(const Eigen::Vector2d& p, double s_hint, double window) const {
  PathPoint point = closestIn(segments_, p, s_hint - window, s_hint + window);
  // On a closed path s and s ± L are one point: keep the one nearest the hint (a point just
  // behind the start is at s = 0, not at s = L), within [0, L].
  if (closed_) {
    if (point.s - s_hint > 0.5 * length_) point.s -= length_;
    if (s_hint - point.s > 0.5 * length_) point.s += length_;
    point.s = std::clamp(point.s, 0.0, length_);
  }
  return point;
}

}  // namespace taskframe::task
