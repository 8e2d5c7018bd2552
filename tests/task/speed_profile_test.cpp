// The progress profile s(t) along a path: the trapezoid on a line, the curves' speed limit
// ṡ² |κ| ≤ accel against closed forms, and s(t), ṡ(t), s̈(t) consistent with one another.
#include "taskframe/task/speed_profile.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "support/allocation_counter.hpp"

using Eigen::Vector2d;
using taskframe::task::Path;
using taskframe::task::SpeedProfile;

namespace {
constexpr double kPi = std::numbers::pi;

/// Over the whole profile, on a 0.1 ms grid: the largest normal acceleration ṡ² |κ(s)| and
/// tangential |s̈|, and the largest gaps between ṡ and the central difference of s and between s̈
/// and that of ṡ.
struct Sweep {
  double normal = 0, tangential = 0, speed_gap = 0, accel_gap = 0, top_speed = 0;
};
Sweep sweep(const SpeedProfile& p, const Path& path) {
  Sweep w;
  const double h = 1e-4;
  for (double t = h; t < p.duration() - h; t += h) {
    const double v = p.speedAt(t), k = path.at(p.progress(t)).curvature;
    w.normal = std::max(w.normal, v * v * std::abs(k));
    w.tangential = std::max(w.tangential, std::abs(p.accelAt(t)));
    w.top_speed = std::max(w.top_speed, v);
    // Central differences are exact on a quadratic: compare where s̈ is one constant.
    if (p.accelAt(t - h) != p.accelAt(t + h)) continue;
    const double ds = (p.progress(t + h) - p.progress(t - h)) / (2 * h);
    const double dv = (p.speedAt(t + h) - p.speedAt(t - h)) / (2 * h);
    w.speed_gap = std::max(w.speed_gap, std::abs(ds - v));
    w.accel_gap = std::max(w.accel_gap, std::abs(dv - p.accelAt(t)));
  }
  return w;
}
}  // namespace

TEST_CASE("Speed profile: trapezoid reaches the path end at its duration") {
  // Closed form: t_a = v/a, T = L/v + v/a; s(T) = L; ṡ integrates to s.
  const SpeedProfile p{0.05, 0.25, 0.4};
  CHECK(p.duration() == Approx(0.4 / 0.05 + 0.05 / 0.25).epsilon(1e-14));
  CHECK(p.progress(p.duration()) == Approx(0.4).epsilon(1e-14));
  double s = 0;
  const double dt = 1e-5;
  for (double t = 0; t < p.duration(); t += dt) s += dt * p.speedAt(t + dt / 2);
  CHECK(s == Approx(0.4).epsilon(1e-6));
  CHECK(p.speedAt(1.0) == 0.05);
  CHECK(p.accelAt(0.1) == 0.25);
  CHECK(p.accelAt(p.duration() - 0.1) == -0.25);
  CHECK(p.progress(0.1) == Approx(0.5 * 0.25 * 0.01).epsilon(1e-14));
  // Too short to reach the speed: triangular, peak √(aL).
  const SpeedProfile tri{1.0, 0.5, 0.02};
  CHECK(tri.duration() == Approx(2 * std::sqrt(0.02 / 0.5)).epsilon(1e-12));
  CHECK(tri.speedAt(0.5 * tri.duration()) == Approx(std::sqrt(0.5 * 0.02)).epsilon(1e-12));
  // A speed step (accel 0): T = L/v.
  CHECK(SpeedProfile{0.05, 0, 0.4}.duration() == Approx(8.0).epsilon(1e-14));
  // Outside the profile: at the start before it, at rest at the end after it.
  CHECK(p.progress(-1) == 0);
  CHECK(p.speedAt(-1) == 0);
  CHECK(p.progress(100) == 0.4);
  CHECK(p.speedAt(100) == 0);
  CHECK(p.accelAt(100) == 0);
}

TEST_CASE("Speed profile: a blended corner is taken at the speed its curvature allows") {
  // (0, 0) → (1, 0) → (1, 1), blend R = 2 cm, 0.2 m/s, 0.5 m/s²: the blend allows
  // v_c = √(a R) = 0.1 m/s. Closed form: each straight (1 − R) accelerates (or brakes) between
  // rest and v, and brakes (or accelerates) between v and v_c next to the blend; the quarter
  // circle is taken at v_c.
  const double R = 0.02, v = 0.2, a = 0.5, v_c = std::sqrt(a * R);
  const Path path = Path::polyline({{0, 0}, {1, 0}, {1, 1}}, R);
  const SpeedProfile p(v, a, path);
  const double straight = 1 - R;
  const double ramps = v / a + (v - v_c) / a;
  const double ramp_length = v * v / (2 * a) + (v * v - v_c * v_c) / (2 * a);
  const double blend_time = 0.5 * kPi * R / v_c;
  const double T = 2 * (ramps + (straight - ramp_length) / v) + blend_time;
  CHECK(p.curveSpeed() == Approx(v_c).epsilon(1e-14));
  CHECK(p.duration() == Approx(T).epsilon(1e-12));
  // In the blend: at v_c, no tangential acceleration; its normal acceleration is `accel`.
  const double t_mid = 0.5 * p.duration();
  CHECK(p.progress(t_mid) == Approx(straight + 0.25 * kPi * R).epsilon(1e-12));
  CHECK(p.speedAt(t_mid) == Approx(v_c).epsilon(1e-12));
  CHECK(p.accelAt(t_mid) == 0);
  // Braking ends where the blend starts: s(t) at the blend's entry time is the straight's end.
  const double t_entry = ramps + (straight - ramp_length) / v;
  CHECK(p.progress(t_entry) == Approx(straight).epsilon(1e-12));
  CHECK(p.progress(p.duration()) == path.length());
  const Sweep w = sweep(p, path);
  CHECK(w.normal <= a * (1 + 1e-9));
  CHECK(w.normal >= a * (1 - 1e-3));  // the limit is reached, not undershot
  CHECK(w.tangential == a);
  CHECK(w.top_speed == Approx(v).epsilon(1e-12));
  CHECK(w.speed_gap <= 1e-9);
  CHECK(w.accel_gap <= 1e-9);
  // A speed step (accel 0) is an infinite acceleration: no curve limit.
  const SpeedProfile step(v, 0, path);
  CHECK(step.curveSpeed() == v);
  CHECK(step.duration() == Approx(path.length() / v).epsilon(1e-14));
}

TEST_CASE("Speed profile: a whole circle cruises at √(a R) when that is below the speed") {
  // One arc of constant curvature: accelerate to v_c, cruise, brake; T = L/v_c + v_c/a.
  const double R = 0.05, a = 1.0, v_c = std::sqrt(a * R);
  const Path circle = Path::arc({0.4, 0.0}, R, 0.3, -2 * kPi);
  const SpeedProfile p(0.25, a, circle);
  CHECK(p.curveSpeed() == Approx(v_c).epsilon(1e-14));
  CHECK(p.duration() == Approx(circle.length() / v_c + v_c / a).epsilon(1e-12));
  // A circle the speed fits: the trapezoid of its length.
  const SpeedProfile slow(0.1, a, circle);
  CHECK(slow.curveSpeed() == 0.1);
  CHECK(slow.duration() == Approx(SpeedProfile(0.1, a, circle.length()).duration()).epsilon(1e-14));
}

TEST_CASE("Speed profile: on a spline the normal acceleration stays within accel") {
  // Curvature varies along each piece; each 1/64 of a piece is held to its largest |κ| over five
  // points. Checked on a 0.1 ms grid against the path's own curvature.
  const Path spl = Path::spline({{0.30, -0.10}, {0.40, 0.00}, {0.45, 0.10}, {0.40, 0.20}});
  const double a = 0.5;
  const SpeedProfile p(0.25, a, spl);
  REQUIRE(p.curveSpeed() < 0.25);
  const Sweep w = sweep(p, spl);
  CHECK(w.normal <= a * (1 + 1e-9));
  CHECK(w.tangential <= a);
  CHECK(w.speed_gap <= 1e-9);
  CHECK(w.accel_gap <= 1e-9);
  CHECK(p.progress(p.duration()) == Approx(spl.length()).epsilon(1e-14));
  // The queries allocate nothing (they run in the control loop).
  double sum = 0;
  const long before = taskframe::test::allocationCount();
  for (int i = 0; i < 1000; ++i) {
    const double t = p.duration() * i / 1000.0;
    sum += p.progress(t) + p.speedAt(t) + p.accelAt(t);
  }
  CHECK(taskframe::test::allocationCount() == before);
  CHECK(std::isfinite(sum));
}
