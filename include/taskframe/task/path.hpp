#pragma once
/// @file Planar paths on the contact plane, parameterized by arc length s (m): line, polyline with
/// blended corners, circle/arc, cubic spline through points. Queries are allocation-free and
/// never throw; paths are built (and validated) by the task reader.

#include <Eigen/Core>
#include <vector>

namespace taskframe::task {

/// A point of the path found by a query, in plane coordinates (world x, y at the plane height).
struct PathPoint {
  double s = 0;                                        ///< arc length from the start, m
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m
  Eigen::Vector2d tangent = Eigen::Vector2d::UnitX();  ///< unit, direction of increasing s
  /// Signed curvature, 1/m: > 0 when the path turns left (counter-clockwise seen from +z).
  double curvature = 0;
  /// For closestPoint: signed distance of the query point from the path along the left normal
  /// n = ẑ × t (= +y of a path-tangent task frame), m.
  double lateral = 0;
};

/// One primitive of a path: a straight segment, a circular arc, or one cubic spline piece.
struct PathSegment {
  enum class Type { kLine, kArc, kCubic };
  Type type = Type::kLine;
  double s0 = 0;      ///< arc length at the segment's start, m
  double length = 0;  ///< m, > 0
  // kLine: p(σ) = a + σ t, σ ∈ [0, length].
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d t = Eigen::Vector2d::UnitX();
  // kArc: centre, radius, start angle, signed sweep (rad, > 0 counter-clockwise).
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0;
  double angle0 = 0;
  double sweep = 0;
  // kCubic: p(u) = c0 + c1 u + c2 u² + c3 u³, u ∈ [0, 1]; arc length s(u) tabulated at
  // kCubicSamples + 1 equally spaced u (Gauss–Legendre per interval) and inverted by Newton.
  static constexpr int kCubicSamples = 32;
  Eigen::Vector2d c0, c1, c2, c3;
  std::vector<double> s_of_u;  ///< size kCubicSamples + 1, relative to s0
};

class Path {
 public:
  enum class Type { kLine, kPolyline, kCircle, kArc, kSpline };

  Path() = default;
  /// Straight line from a to b (|b − a| > 0).
  static Path line(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  /// Polyline through `points` (≥ 2, consecutive points distinct); every interior corner is
  /// replaced by a tangent circular arc of `blend_radius` (0: sharp corners). Throws
  /// std::invalid_argument when a blend does not fit on its two segments (the reader reports it).
  static Path polyline(const std::vector<Eigen::Vector2d>& points, double blend_radius);
  /// Arc of `radius` about `center` from `angle0` sweeping `sweep` rad (> 0 counter-clockwise);
  /// a full circle is |sweep| = 2π.
  static Path arc(const Eigen::Vector2d& center, double radius, double angle0, double sweep);
  /// Natural cubic spline through `points` (≥ 2, consecutive points distinct), parameterized by
  /// chord length and re-parameterized by arc length (Burden–Faires, Numerical Analysis, §3.5).
  static Path spline(const std::vector<Eigen::Vector2d>& points);

  Type type() const { return type_; }
  double length() const { return length_; }
  bool closed() const { return closed_; }
  const std::vector<PathSegment>& segments() const { return segments_; }

  /// Position, tangent and curvature at arc length s (clamped to [0, length]).
  PathPoint at(double s) const;
  /// The path point nearest to `p` (plane coordinates), with its lateral offset. O(number of
  /// segments) plus a few Newton steps on spline pieces. Allocation-free.
  PathPoint closestPoint(const Eigen::Vector2d& p) const;
  /// The same, searching only segments overlapping [s_hint − window, s_hint + window]; the
  /// controller passes the previous step's s so that a self-approaching path is not confused.
  PathPoint closestPoint(const Eigen::Vector2d& p, double s_hint, double window) const;

 private:
  Type type_ = Type::kLine;
  double length_ = 0;
  bool closed_ = false;
  std::vector<PathSegment> segments_;
};

}  // namespace taskframe::task
