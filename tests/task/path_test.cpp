// Paths: arc length, tangent and curvature against closed forms and finite differences, and the
// closest-point query against brute force.
#include "taskframe/task/path.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "support/allocation_counter.hpp"

using Eigen::Vector2d;
using taskframe::task::Path;
using taskframe::task::PathPoint;

namespace {
constexpr double kPi = std::numbers::pi;

double cross2(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Checks the arc-length parameterization by central differences: |dp/ds| = 1, dp/ds = tangent,
/// dt/ds = κ n (Frenet–Serret in the plane, n the left normal).
void checkFiniteDifferences(const Path& path, double h, double tol_t, double tol_k) {
  for (int k = 1; k < 200; ++k) {
    const double s = path.length() * k / 200.0;
    if (s < 2 * h || s > path.length() - 2 * h) continue;
    const PathPoint p = path.at(s), a = path.at(s - h), b = path.at(s + h);
    const Vector2d dp = (b.position - a.position) / (2 * h);
    INFO("s = " << s);
    CHECK(dp.norm() == Approx(1.0).margin(tol_t));
    CHECK((dp - p.tangent).norm() < tol_t);
    const Vector2d dt = (b.tangent - a.tangent) / (2 * h);
    const Vector2d n(-p.tangent.y(), p.tangent.x());
    // Skip the points where curvature jumps (segment joints), where the difference straddles.
    if (std::abs(a.curvature - b.curvature) < 1e-9) {
      CHECK((dt - p.curvature * n).norm() < tol_k);
    }
  }
}

/// Brute-force nearest point by dense sampling (an independent algorithm).
PathPoint bruteClosest(const Path& path, const Vector2d& q) {
  PathPoint best = path.at(0);
  double best_d = 1e300;
  const int n = 200000;
  for (int i = 0; i <= n; ++i) {
    const PathPoint p = path.at(path.length() * i / n);
    const double d = (p.position - q).squaredNorm();
    if (d < best_d) best_d = d, best = p;
  }
  return best;
}
}  // namespace

TEST_CASE("Circle: length 2πR, curvature 1/R, positions and tangents in closed form") {
  // Expected: p(s) = c + R (cos(θ0 + s/R), sin(θ0 + s/R)), t = (−sin, cos), κ = 1/R (ccw).
  const Vector2d c(0.5, -0.1);
  const double R = 0.12, th0 = 0.3;
  const Path path = Path::arc(c, R, th0, 2 * kPi);
  CHECK(path.type() == Path::Type::kCircle);
  CHECK(path.closed());
  CHECK(path.length() == Approx(2 * kPi * R).epsilon(1e-14));
  for (double s : {0.0, 0.1, 0.3, 0.7}) {
    const PathPoint p = path.at(s);
    const double th = th0 + s / R;
    CHECK((p.position - (c + R * Vector2d(std::cos(th), std::sin(th)))).norm() < 1e-14);
    CHECK((p.tangent - Vector2d(-std::sin(th), std::cos(th))).norm() < 1e-14);
    CHECK(p.curvature == Approx(1 / R).epsilon(1e-14));
  }
  // Clockwise: κ = −1/R.
  const Path cw = Path::arc(c, R, th0, -2 * kPi);
  CHECK(cw.at(0.2).curvature == Approx(-1 / R).epsilon(1e-14));
  checkFiniteDifferences(path, 1e-5, 1e-8, 1e-4);
  checkFiniteDifferences(cw, 1e-5, 1e-8, 1e-4);
}

TEST_CASE("Circle: closest point and lateral offset in closed form") {
  // Expected: s = R·(angle of q − c from θ0), lateral = R − |q − c| (left normal points inward
  // on a counter-clockwise circle).
  const Vector2d c(0.4, 0.0);
  const double R = 0.1;
  const Path path = Path::arc(c, R, 0.0, 2 * kPi);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ang(0.01, 2 * kPi - 0.01), rad(0.05, 0.15);
  for (int i = 0; i < 50; ++i) {
    const double a = ang(rng), r = rad(rng);
    const Vector2d q = c + r * Vector2d(std::cos(a), std::sin(a));
    const PathPoint p = path.closestPoint(q);
    CHECK(p.s == Approx(a * R).margin(1e-12));
    CHECK(p.lateral == Approx(R - r).margin(1e-12));
  }
}

TEST_CASE("Polyline with blended corners: length and curvature in closed form") {
  // An L with legs 0.3 and 0.15 and a 90° corner blended by r = 0.03: the corner replaces
  // 2r of straight line by a quarter circle, L = 0.3 + 0.15 − 2r + πr/2; κ = ±1/r on the arc.
  const double r = 0.03;
  const Path path = Path::polyline({{0.45, -0.15}, {0.45, 0.15}, {0.30, 0.15}}, r);
  CHECK(path.segments().size() == 3);
  CHECK(path.length() == Approx(0.3 + 0.15 - 2 * r + kPi * r / 2).epsilon(1e-13));
  // The corner turns left (from +y to −x): κ = +1/r in the middle of the arc.
  const double s_mid = 0.3 - r + kPi * r / 4;
  CHECK(path.at(s_mid).curvature == Approx(1 / r).epsilon(1e-12));
  CHECK(path.at(0.1).curvature == 0);
  // Tangent continuity at the joints (G1): the blend is tangent to both legs.
  const double s1 = 0.3 - r, s2 = s1 + kPi * r / 2;
  CHECK((path.at(s1 - 1e-12).tangent - path.at(s1 + 1e-12).tangent).norm() < 1e-9);
  CHECK((path.at(s2 - 1e-12).tangent - path.at(s2 + 1e-12).tangent).norm() < 1e-9);
  // The end point is the polyline's last point.
  CHECK((path.at(path.length()).position - Vector2d(0.30, 0.15)).norm() < 1e-14);
  checkFiniteDifferences(path, 1e-6, 1e-7, 1e-3);
  // A sharp corner (r = 0) keeps the polyline's length.
  CHECK(Path::polyline({{0, 0}, {1, 0}, {1, 1}}, 0).length() == Approx(2.0).epsilon(1e-15));
  // A blend that does not fit is refused.
  CHECK_THROWS_AS(Path::polyline({{0, 0}, {0.05, 0}, {0.05, 1}}, 0.1), std::invalid_argument);
}

TEST_CASE("Cubic spline: interpolates its points, arc-length parameterized, κ by differences") {
  const std::vector<Vector2d> pts = {{0.3, -0.1}, {0.4, 0.0}, {0.45, 0.1}, {0.4, 0.2}, {0.3, 0.25}};
  const Path path = Path::spline(pts);
  // Passes through every point: the knots are at the pieces' start lengths.
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    CHECK((path.at(path.segments()[i].s0).position - pts[i]).norm() < 1e-12);
  }
  CHECK((path.at(path.length()).position - pts.back()).norm() < 1e-12);
  // Arc length against an independent integration: a 20000-chord polygon of the same curve
  // sampled by the spline's own parameter (chord sum converges to the length as O(h²)).
  double chords = 0;
  for (const auto& g : path.segments()) {
    Vector2d prev = g.c0;
    for (int k = 1; k <= 20000; ++k) {
      const double u = k / 20000.0;
      const Vector2d p = g.c0 + u * (g.c1 + u * (g.c2 + u * g.c3));
      chords += (p - prev).norm();
      prev = p;
    }
  }
  CHECK(path.length() == Approx(chords).epsilon(1e-8));
  // Natural end conditions: zero curvature at both ends.
  CHECK(std::abs(path.at(0).curvature) < 1e-9);
  CHECK(std::abs(path.at(path.length()).curvature) < 1e-9);
  checkFiniteDifferences(path, 1e-5, 1e-7, 1e-4);
  // Collinear points give a straight line: length = distance, κ = 0.
  const Path straight = Path::spline({{0, 0}, {0.1, 0.1}, {0.3, 0.3}});
  CHECK(straight.length() == Approx(0.3 * std::sqrt(2.0)).epsilon(1e-12));
  CHECK(std::abs(straight.at(0.2).curvature) < 1e-9);
}

TEST_CASE("Closest point agrees with brute force on polyline and spline paths") {
  const Path poly = Path::polyline({{0.45, -0.15}, {0.45, 0.15}, {0.30, 0.15}}, 0.03);
  const Path spl = Path::spline({{0.3, -0.1}, {0.4, 0.0}, {0.45, 0.1}, {0.4, 0.2}, {0.3, 0.25}});
  std::mt19937 rng(7);
  for (const Path* path : {&poly, &spl}) {
    for (int i = 0; i < 20; ++i) {
      std::uniform_real_distribution<double> sd(0.02, path->length() - 0.02), off(-0.01, 0.01);
      const PathPoint on = path->at(sd(rng));
      const Vector2d n(-on.tangent.y(), on.tangent.x());
      const Vector2d q = on.position + off(rng) * n;
      const PathPoint fast = path->closestPoint(q);
      const PathPoint brute = bruteClosest(*path, q);
      CHECK(fast.s == Approx(brute.s).margin(2e-5));
      CHECK((fast.position - q).norm() <= (brute.position - q).norm() + 1e-12);
      // lateral is the signed distance along the left normal
      CHECK(std::abs(fast.lateral) == Approx((fast.position - q).norm()).margin(1e-12));
      CHECK(cross2(fast.tangent, q - fast.position) * fast.lateral >= 0);
    }
  }
}

TEST_CASE("Closest-point and evaluation queries do not allocate") {
  const Path spl = Path::spline({{0.3, -0.1}, {0.4, 0.0}, {0.45, 0.1}, {0.4, 0.2}});
  const Path poly = Path::polyline({{0.45, -0.15}, {0.45, 0.15}, {0.30, 0.15}}, 0.03);
  double sum = 0;
  const long before = taskframe::test::allocationCount();
  for (int i = 0; i < 100; ++i) {
    const Vector2d q(0.4 + 1e-3 * i, 0.05);
    sum += spl.closestPoint(q).s + poly.closestPoint(q).lateral + spl.at(0.01 * i).curvature;
    sum += poly.closestPoint(q, 0.2, 0.05).s;
  }
  CHECK(taskframe::test::allocationCount() == before);
  CHECK(std::isfinite(sum));
}
