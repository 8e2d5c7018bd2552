// Coulomb friction on the plane (issue 14): the wipe circle (tasks/wipe_circle.yaml, mu = 0.3)
// slides once around its closed circle, the plant's friction force is Coulomb's law for a sliding
// contact, and the controller rejects it on the motion axes.
#include <catch2/catch.hpp>
#include <cmath>

#include "scenes/scene_fixture.hpp"

using namespace taskframe;

using scene_test::mean;
using scene_test::phaseNamed;

TEST_CASE("the wipe runs once around its closed circle: the start is s = 0, not s = L") {
  const task::HybridTask task = scene_test::editedTask("wipe_circle.yaml");
  REQUIRE(task.path);
  REQUIRE(task.path->closed());
  const sim::HybridRunResult run = sim::runHybrid(task, hybrid_test::shortOptions(-1));
  const control::PhaseRecord* wipe = phaseNamed(run, "wipe");
  REQUIRE(wipe);
  // Closed form: the trapezoid over L = 2 pi r at speed v and acceleration a lasts L/v + v/a.
  const double L = 2 * M_PI * 0.08, v = 0.04, a = 0.2;
  CHECK(wipe->end - wipe->start >= 0.99 * (L / v + v / a));
  // The ground-truth progress reached the end of the loop.
  const int c_s = run.log.find("s");
  CHECK(run.log.at(run.log.rows() - 1, c_s) >= 0.99 * L);
}

TEST_CASE("a sliding pad meets Coulomb friction: mu |f_z| against the slip, none across it") {
  const task::HybridTask task = scene_test::editedTask("wipe_circle.yaml");
  const double mu = task.settings.scene.plane.friction;
  REQUIRE(mu == 0.3);
  const sim::HybridRunResult run = sim::runHybrid(task, hybrid_test::shortOptions(4.0));
  const control::PhaseRecord* wipe = phaseNamed(run, "wipe");
  REQUIRE(wipe);
  // After the acceleration (v / a = 0.2 s) the pad slides at constant speed along x of T.
  const double t0 = wipe->start + 0.5, t1 = run.sim_time;
  REQUIRE(t1 - t0 > 1.0);
  const double f_z = mean(run.log, "f_z", t0, t1);
  REQUIRE(f_z == Approx(-15).margin(0.1));
  // What the pad applies to the table: +x (along its slip), mu |f_z| (Coulomb's law).
  CHECK(mean(run.log, "f_x", t0, t1) == Approx(mu * std::abs(f_z)).epsilon(0.01));
  // Coulomb's cone has no force across the slip (a second, orthogonal friction row would stick
  // and read up to mu |f_z| here).
  CHECK(hybrid_test::maxAbs(run.log, "f_y", t0, t1) <= 0.02 * mu * std::abs(f_z));
  // The controller's estimate sees the friction force too, and the motion loop rejects it.
  CHECK(mean(run.log, "est_f_x", t0, t1) == Approx(mu * std::abs(f_z)).epsilon(0.02));
  CHECK(hybrid_test::maxAbs(run.log, "v_x", t0, t1, "v_x_ref") <= 1e-3);
  CHECK(hybrid_test::maxAbs(run.log, "w_z", t0, t1, "w_z_ref") <= 0.05);
}
