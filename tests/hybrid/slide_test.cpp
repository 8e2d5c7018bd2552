// The issue-4 targets in the slide phase, checked on the ground truth of Bullet (contact
// manifolds and the payload body's own velocity), never on what the controller estimates.
#include <catch2/catch.hpp>

#include "hybrid_fixture.hpp"

using namespace taskframe;
using namespace hybrid_test;

TEST_CASE("slide through a corner meets the issue's targets on the physics ground truth") {
  const task::HybridTask task = taskWithPath(kCornerPath);
  // 0.2 s tare + ~0.25 s approach, then the whole 8.7 cm path (about 2 s) and the lift-off.
  sim::HybridRunResult run = sim::runHybrid(task, shortOptions(-1));
  REQUIRE_FALSE(run.refusal);
  REQUIRE(run.completed);
  REQUIRE_FALSE(run.diverged);
  REQUIRE_FALSE(run.contact_lost);
  REQUIRE(run.phases.size() == 4);
  CHECK(run.phases[2].name == "slide");
  CHECK(run.saturated_steps == 0);
  const sim::HybridEvaluation ev = sim::evaluateHybrid(task, run, 0.3);
  REQUIRE(ev.samples > 1000);

  auto art = [&](const std::string& q) {
    for (const auto& a : ev.artificial)
      if (a.quantity == q) return a;
    FAIL("no artificial " << q);
    return sim::AxisStat{};
  };
  auto nat = [&](const std::string& q) {
    for (const auto& a : ev.natural)
      if (a.quantity == q) return a;
    FAIL("no natural " << q);
    return sim::AxisStat{};
  };
  // Normal force (10 ms moving average): rms ≤ 1 %, max ≤ 5 % of |f_z,d| = 10 N (issue 4).
  CHECK(art("f_z").reference == Approx(-10.0).margin(1e-9));
  CHECK(art("f_z").rms_error <= 0.1);
  CHECK(art("f_z").max_error <= 0.5);
  // Lateral path error ≤ 0.5 mm, v_y rms ≤ 1 mm/s, ω_z rms ≤ 0.01 rad/s, v_x within 1 % rms on
  // the straight parts.
  CHECK(ev.path_error_max <= 0.5e-3);
  // The moving frame's term Ȧ V_T feeds the centripetal acceleration v² κ forward. Without it the
  // PD alone would hold the corner with a lateral error of v² κ / k_p (the steady state of
  // ë + k_d ė + k_p e = v² κ): 0.05² · (1/0.03) / 400 = 0.21 mm; with it the error must be far
  // below that.
  // Measured on the law alone, the joint disturbance observer off: on this plant, which has the
  // model's own parameters, what the observer reads is the plant's numerical difference from the
  // model, and cancelling it a filter's lag late adds about 0.01 mm in the corner (0.021 mm
  // against 0.011 mm; docs/hybrid-control.md, "The joint disturbance observer").
  const double v = task.path_speed.speed(), kappa = 1.0 / 0.03;
  const double kp = task.settings.controller.motion_kp[1];
  task::HybridTask law_only = task;
  law_only.settings.controller.joint_observer_hz = 0;
  const sim::HybridRunResult law_run = sim::runHybrid(law_only, shortOptions(-1));
  REQUIRE(law_run.completed);
  CHECK(sim::evaluateHybrid(law_only, law_run, 0.3).path_error_max <= 0.25 * v * v * kappa / kp);
  CHECK(art("v_y").rms_error <= 1e-3);
  CHECK(art("w_z").rms_error <= 0.01);
  CHECK(ev.v_x_relative_rms_straight <= 0.01);
  // Full-face contact: CoP inside the support polygon, moments rms ≤ 0.005 N·m, tilt ≤ 0.05°,
  // never lost, every ring point carrying load.
  CHECK(ev.cop_margin_min > 0);
  CHECK(ev.contact_moment_rms <= 0.005);
  CHECK(ev.tilt_max <= 0.05 * M_PI / 180);
  CHECK(ev.contact_lost_time == 0);
  CHECK(ev.points_min >= 3);
  // Natural constraints hold in the physics: a frictionless plane transmits no tangential force
  // (Bullet: ≈ 1e-9 N, docs/bullet-notes.md); the face cannot move along or turn about the normal's
  // perpendiculars beyond solver compliance.
  CHECK(nat("f_x").max_error <= 1e-6);
  CHECK(nat("f_y").max_error <= 1e-6);
  CHECK(nat("v_z").max_error <= 1e-4);
  CHECK(nat("w_x").max_error <= 1e-3);
  CHECK(nat("w_y").max_error <= 1e-3);
  // The controller's tared, compensated estimate agrees with the manifold's normal force.
  const double t0 = ev.window_start, t1 = ev.window_end;
  CHECK(maxAbs(run.log, "est_f_z", t0, t1, "f_z_avg10ms") <= 0.5);
  // The curved part was really driven: the frame turned by the corner's 90°.
  const int c_kappa = run.log.find("curvature");
  double kappa_max = 0;
  for (std::size_t r = 0; r < run.log.rows(); ++r)
    kappa_max = std::max(kappa_max, std::abs(run.log.at(r, c_kappa)));
  CHECK(kappa_max == Approx(1.0 / 0.03).epsilon(1e-6));
}
