// The admittance loop's stability margin (issue 17; docs/hybrid-control.md, "Stability margin"):
// the critical loop gain g_c = K_f k T from the sampled loop's characteristic polynomial, checked
// against an independent computation, and on the Bullet plant: just inside the margin the force
// converges, just beyond it the force oscillates with a growing amplitude.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "taskframe/control/velocity_hybrid_controller.hpp"
#include "velocity_fixture.hpp"

using namespace taskframe;
using namespace velocity_test;

namespace {

/// The sampled loop itself, iterated: F_(k+1) = F_k + g (F_d − F̂_(k−d)),
/// F̂_k = F̂_(k−1) + α (F_k − F̂_(k−1)); returns |F_d − F| over the last 50 of `steps`.
double iterateLoop(double g, int d, double alpha, int steps) {
  std::vector<double> F(steps + 1, 0.0), Fh(steps + 1, 0.0);
  const double Fd = 1.0;
  double worst = 0;
  for (int k = 0; k < steps; ++k) {
    const double delayed = k - d >= 0 ? Fh[k - d] : 0.0;
    F[k + 1] = F[k] + g * (Fd - delayed);
    Fh[k + 1] = Fh[k] + alpha * (F[k + 1] - Fh[k]);
    if (!std::isfinite(F[k + 1])) return INFINITY;  // diverged
    if (k >= steps - 50) worst = std::max(worst, std::abs(Fd - F[k + 1]));
  }
  return worst;
}

}  // namespace

TEST_CASE("the critical loop gain: closed form, characteristic roots and the iterated loop") {
  // 2 sin(π / (2 (2d + 1))): d = 0 → 2 (the first-order loop 1 − g inside the unit circle),
  // d = 1 → 1, d = 2 → 2 sin 18° = (√5 − 1)/2.
  CHECK(control::criticalLoopGain(0) == Approx(2.0).epsilon(1e-12));
  CHECK(control::criticalLoopGain(1) == Approx(1.0).epsilon(1e-12));
  CHECK(control::criticalLoopGain(2) == Approx((std::sqrt(5.0) - 1) / 2).epsilon(1e-12));
  for (int d = 0; d <= 3; ++d) {
    // Without the filter the numeric search over the roots finds the closed form.
    CHECK(control::criticalLoopGain(d, 1.0) == Approx(control::criticalLoopGain(d)).epsilon(1e-6));
    for (double alpha : {1.0, 0.5, 0.2}) {
      const double gc = control::criticalLoopGain(d, alpha);
      INFO("d = " << d << ", alpha = " << alpha << ": g_c = " << gc);
      // With a delay the filter's lag takes margin away (d = 0: Jury's bound 2 (2 − α) / α).
      if (d > 0) CHECK(gc <= control::criticalLoopGain(d) + 1e-9);
      if (d == 0) CHECK(gc == Approx(2 * (2 - alpha) / alpha).epsilon(1e-6));
      // The loop iterated by hand: settles inside, grows outside.
      CHECK(iterateLoop(0.9 * gc, d, alpha, 3000) < 1e-3);
      CHECK(iterateLoop(1.1 * gc, d, alpha, 3000) > 1.0);
    }
  }
}

namespace {

/// The compliant-plane task with the loop gain `g` and everything that the derivation leaves
/// out taken away: no sensor noise or bias, the wrench filter far above the control rate
/// (α ≈ 1), a straight path (no corner disturbance).
task::HybridTask marginTask(const char* stiffness, double g) {
  return velocityTask([&](const std::string& s) {
    std::ostringstream plane, controller;
    plane << "plane: {height: 0.0, friction: 0.0, stiffness: " << stiffness << "}";
    controller << "controller: {interface: velocity, rate: 500, servo_delay: 1, "
               << "force_filter_hz: 1.0e7, admittance: {loop_gain: " << g << "}}";
    std::string t = replaced(s, "plane: {height: 0.0, friction: 0.0}", plane.str());
    t = replaced(t, "controller: {interface: velocity, rate: 500, servo_delay: 1}",
                 controller.str());
    t = replaced(t, "noise: {force_sd: 0.05, torque_sd: 0.002}",
                 "noise: {force_sd: 0, torque_sd: 0}");
    t = replaced(t, "bias: [0.3, -0.2, 0.5, 0.01, -0.01, 0.005]", "bias: [0, 0, 0, 0, 0, 0]");
    return replaced(t, kCornerPath, "[[0.45, 0.0], [0.45, 0.1]]");
  });
}

struct Response {
  double early = NAN, late = NAN;  ///< peak-to-peak of the raw ground-truth f_z (N) in two windows
  bool lost = false;
};

double peakToPeak(const sim::HybridLog& log, double t0, double t1) {
  const int c_t = log.find("t"), c = log.find("f_z");
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t r = 0; r < log.rows(); ++r) {
    const double t = log.at(r, c_t), v = log.at(r, c);
    if (t > t0 && t <= t1 && std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  return hi >= lo ? hi - lo : NAN;
}

Response respond(const char* stiffness, double g) {
  const task::HybridTask task = marginTask(stiffness, g);
  const sim::HybridRunResult probe = sim::runHybrid(task, shortOptions(1.0));
  const double t0 = slideStart(probe);
  REQUIRE(t0 > 0);
  const sim::HybridRunResult run = sim::runHybrid(task, shortOptions(t0 + 1.0));
  Response r;
  r.lost = run.contact_lost;
  r.early = peakToPeak(run.log, t0 + 0.2, t0 + 0.4);
  r.late = peakToPeak(run.log, t0 + 0.7, t0 + 0.9);
  return r;
}

}  // namespace

TEST_CASE("an admittance just inside the margin converges, beyond it oscillates") {
  // Servo delay 1 period, no filter: the derived margin is g_c = 1 (criticalLoopGain(1), checked
  // above in closed form). The plant is Bullet's (velocity motors, a soft contact, the
  // estimator); its servo does not make the whole velocity step within the period, so its own
  // onset lies a little higher (measured between 1.25 and 1.6, docs/hybrid-control.md): the
  // derived margin is the conservative one. Beyond 1.6 g_c the force oscillates or the contact
  // opens.
  const double gc = control::criticalLoopGain(1);
  for (const char* k : {"3.0e6", "1.0e7"}) {
    const Response inside = respond(k, 0.8 * gc);
    const Response beyond = respond(k, 1.6 * gc);
    INFO("k = " << k << " N/m: f_z peak-to-peak inside " << inside.early << " → " << inside.late
                << " N; beyond " << beyond.early << " → " << beyond.late << " N, lost "
                << beyond.lost);
    CHECK_FALSE(inside.lost);
    CHECK(inside.late < 0.1);
    CHECK((beyond.lost || beyond.late > 1.0));
  }
}
