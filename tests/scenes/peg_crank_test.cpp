// The peg-in-hole and crank scenes (issue 14): the shipped examples and variants of them, with
// their expected values from closed forms (the commanded profiles' integrals, Coulomb's axle
// friction) and from the geometry (the clearance).
#include <catch2/catch.hpp>
#include <cmath>

#include "scenes/scene_fixture.hpp"

using namespace taskframe;

using scene_test::editedTask;
using scene_test::last;
using scene_test::mean;

namespace {

/// ∫ column dt over the whole log (rectangle rule at the log's dt).
double integral(const sim::HybridLog& log, const std::string& column, double dt) {
  const int c = log.find(column);
  double sum = 0;
  for (std::size_t r = 0; r < log.rows(); ++r) sum += log.at(r, c) * dt;
  return sum;
}

/// The peg goes in: the depth the commanded speed profile gives, centred within the clearance,
/// without jamming (the insertion keeps its speed) and with bounded contact forces and moments.
sim::HybridRunResult checkInsertion(const task::HybridTask& task) {
  const sim::HybridRunResult run = sim::runHybrid(task);
  REQUIRE(run.completed);
  REQUIRE_FALSE(run.diverged);
  const task::SceneSettings::Hole& hole = *task.settings.scene.hole;
  // Closed form: a trapezoid to 0.01 m/s at 0.02 m/s² over 5.5 s travels 0.01 (5.5 − 0.5) m;
  // the tip started 1 cm above the mouth.
  const double travel = 0.01 * (5.5 - 0.01 / 0.02);
  CHECK(last(run.log, "depth") == Approx(travel - 0.01).margin(0.001));
  // Inside the hole the peg's axis is within the radial clearance of the hole's.
  CHECK(last(run.log, "axis_offset") <= hole.radius - task.settings.scene.payload.radius + 1e-4);
  const double t1 = run.sim_time;
  CHECK(hybrid_test::maxAbs(run.log, "v_z", 0.3, t1, "v_z_ref") <= 0.005);
  for (const char* f : {"f_x", "f_y", "f_z"}) CHECK(hybrid_test::maxAbs(run.log, f, 0, t1) <= 3.0);
  for (const char* m : {"m_x", "m_y"}) CHECK(hybrid_test::maxAbs(run.log, m, 0, t1) <= 0.4);
  return run;
}

}  // namespace

TEST_CASE("peg-in-hole: the chamfer catches a misaligned peg and it goes 4 cm deep") {
  const task::HybridTask task = editedTask("peg_in_hole.yaml");
  CHECK(sim::evaluateHybrid(task, checkInsertion(task)).expectations_ok);
}

// A third of the clearance: the peg, tilted 0.8° by the chamfer (nothing restores the tilt when
// m_x = m_y = 0 about the tip), rubs the walls in short 1–2.5 N contacts, but goes in.
TEST_CASE("peg-in-hole: a tighter hole (0.1 mm clearance), the peg off on the other side") {
  checkInsertion(editedTask(
      "peg_in_hole.yaml", {{"radius: 0.0103", "radius: 0.0101"},
                           {"misalignment: [0.002, -0.0015]", "misalignment: [-0.0015, 0.002]"}}));
}

TEST_CASE("peg-in-hole: a peg that would land beside the chamfer is refused before it runs") {
  try {
    editedTask("peg_in_hole.yaml",
               {{"misalignment: [0.002, -0.0015]", "misalignment: [0.012, 0.003]"}});
    FAIL("accepted");
  } catch (const yaml::SpecError& e) {
    CHECK_THAT(e.what(), Catch::Contains("misses the mouth"));
  }
}

TEST_CASE("peg in a fitted hole: the pair takes a lateral push and a moment, the peg on the axis") {
  // The scene's cylindrical joint is the fitted pair: the natural constraints v_x = v_y = w_x =
  // w_y = 0 hold, and on a rigid pair the decoupled law's wrench is what the walls take
  // (docs/control-reference.md 4: F_env = −F*), so the ground truth meets the references.
  scene_test::Edits edits = scene_test::kFittedPeg;
  edits.push_back({"artificial: {f_x: 0, f_y: 0, m_x: 0, m_y: 0,",
                   "artificial: {f_x: 0.5, f_y: 0, m_x: 0, m_y: 0.01,"});
  const task::HybridTask task = editedTask("peg_in_hole.yaml", edits);
  const sim::HybridRunResult run = checkInsertion(task);
  const double t1 = run.sim_time;
  for (const char* v : {"v_x", "v_y"}) CHECK(hybrid_test::maxAbs(run.log, v, 0.5, t1) <= 1e-5);
  for (const char* w : {"w_x", "w_y"}) CHECK(hybrid_test::maxAbs(run.log, w, 0.5, t1) <= 2e-4);
  CHECK(hybrid_test::maxAbs(run.log, "f_x", 0.5, t1, "f_x_ref") <= 0.01);
  CHECK(hybrid_test::maxAbs(run.log, "m_y", 0.5, t1, "m_y_ref") <= 0.002);
  // Two independent measurements of the walls' load agree: the joint's reaction (Bullet's
  // feedback, the ground truth) and the controller's estimate from the wrist sensor.
  for (const char* w : {"f_x", "f_y", "m_x", "m_y"}) {
    const std::string est = std::string("est_") + w;
    CHECK(hybrid_test::maxAbs(run.log, est, 0.5, t1, w) <= 1e-3);
  }
  CHECK(sim::evaluateHybrid(task, run).expectations_ok);
}

TEST_CASE("peg in a fitted hole: an offset or a chamfer, or a hole below the peg, is refused") {
  const auto refused = [](scene_test::Edits edits, const std::string& what) {
    try {
      editedTask("peg_in_hole.yaml", edits);
      FAIL("accepted");
    } catch (const yaml::SpecError& e) {
      CHECK_THAT(e.what(), Catch::Contains(what));
    }
  };
  refused({scene_test::kFittedPeg[0]}, "its misalignment must be [0, 0]");
  refused(
      {{"radius: 0.0103, depth: 0.06,", "radius: 0.01, depth: 0.06,"}, scene_test::kFittedPeg[1]},
      "chamfer must be 0");
  refused({{"radius: 0.0103,", "radius: 0.0099,"}}, "is below the peg's");
}

TEST_CASE("crank: the handle turns about the axle, the bearing carries no load but friction") {
  const task::HybridTask task = editedTask("turn_crank.yaml");
  const sim::HybridRunResult run = sim::runHybrid(task);
  REQUIRE(run.completed);
  const double dt = task.settings.sim.dt;
  // Closed form: the ramp to 0.5 rad/s in 0.5 s, then 3 s at 0.5 rad/s, turns 0.125 + 1.5 rad.
  CHECK(integral(run.log, "w_z", dt) == Approx(1.625).epsilon(0.01));
  // The frame's origin stays on the axle: no velocity there (the revolute pair's natural
  // constraints), within the solver's compliance.
  const double t1 = run.sim_time;
  for (const char* v : {"v_x", "v_y", "v_z", "w_x", "w_y"})
    CHECK(hybrid_test::maxAbs(run.log, v, 0.3, t1) <= 2e-3);
  // Two independent measurements of the bearing's load agree: the hinge's reaction (Bullet's
  // joint feedback, the ground truth) and the controller's estimate from the weld's impulses
  // (the wrist sensor) by Newton–Euler on the handle.
  for (const char* w : {"f_x", "f_y", "f_z", "m_x", "m_y", "m_z"}) {
    const std::string est = std::string("est_") + w;
    CHECK(hybrid_test::maxAbs(run.log, est, 0.5, t1, w) <= 0.01);
  }
  // Coulomb friction in the axle: turning forward, the handle applies +friction_torque to it.
  CHECK(mean(run.log, "m_z", 1.0, t1) ==
        Approx(task.settings.scene.crank->friction_torque).epsilon(0.01));
  CHECK(sim::evaluateHybrid(task, run).expectations_ok);
}

TEST_CASE("crank: a longer arm and a stiffer bearing meet the same expectations") {
  // Three times the friction: Bullet's projected Gauss–Seidel needs more iterations to bring the
  // axle's friction row to its bound in the closed chain (10 reach 0.33 of 0.6 N·m).
  const task::HybridTask task =
      editedTask("turn_crank.yaml",
                 {{"radius: 0.1, friction_torque: 0.2", "radius: 0.14, friction_torque: 0.6"},
                  {"  crank:", "  solver_iterations: 50\n  crank:"}});
  const sim::HybridRunResult run = sim::runHybrid(task);
  REQUIRE(run.completed);
  CHECK(mean(run.log, "m_z", 1.0, run.sim_time) == Approx(0.6).epsilon(0.01));
  CHECK(sim::evaluateHybrid(task, run).expectations_ok);
}

TEST_CASE(
    "crank: a task frame off the axle is refused (the revolute pair's constraints hold there)") {
  try {
    editedTask("turn_crank.yaml", {{"origin: [0.45, 0.0, 0.05]", "origin: [0.55, 0.0, 0.05]"}});
    FAIL("accepted");
  } catch (const yaml::SpecError& e) {
    CHECK_THAT(e.what(), Catch::Contains("a point of the axle"));
  }
}
