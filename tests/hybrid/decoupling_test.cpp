// The decoupling properties of issue 4 (tests 1–5): a reference step or a push on one axis must
// leave the other controlled quantities nearly untouched. Bounds are the issue's; every measured
// value is Bullet's ground truth.
#include <algorithm>
#include <catch2/catch.hpp>
#include <iomanip>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

#include "hybrid_fixture.hpp"
#include "taskframe/sim/hybrid_coupling.hpp"

using namespace taskframe;
using namespace hybrid_test;

namespace {

/// The first 25 cm of the first straight: the steps happen on a straight part.
const char* kStraight = "[[0.45, -0.15], [0.45, 0.10]]";
constexpr double kStepAfter = 0.6;  // s after the slide starts (past the 0.3 s settling)
constexpr double kObserve = 0.4;    // s observed after the step

struct Stepped {
  sim::HybridRunResult run;
  double t_step = 0;
};

/// Runs until the slide is `kStepAfter` s old, then applies the disturbance and observes.
Stepped runStepped(const task::HybridTask& task, sim::HybridDisturbances d,
                   const Eigen::Isometry3d& T_world_base = Eigen::Isometry3d::Identity(),
                   double observe = kObserve) {
  // Where the slide starts (the approach's end depends on the plant): a short probe run.
  const double slide_start = slideStart(sim::runHybrid(task, shortOptions(1.0)));
  Stepped s;
  s.t_step = slide_start + kStepAfter;
  if (d.step_axis >= 0) d.step_time = s.t_step;
  if (d.push_duration > 0) d.push_start = s.t_step;
  sim::HybridRunOptions o = shortOptions(s.t_step + observe);
  o.disturbances = d;
  o.T_world_base = T_world_base;
  s.run = sim::runHybrid(task, o);
  return s;
}

}  // namespace

TEST_CASE("a normal-force step leaves the motion axes alone (decoupling test 1)") {
  const task::HybridTask task = taskWithPath(kStraight);
  sim::HybridDisturbances d;
  d.step_axis = 2;  // f_z: −10 → −20 N
  d.step_delta = -10;
  const Stepped s = runStepped(task, d);
  REQUIRE_FALSE(s.run.contact_lost);
  const double t0 = s.t_step, t1 = s.t_step + kObserve;
  CHECK(maxAbs(s.run.log, "v_x", t0, t1, "v_x_ref") <= 2e-3);
  CHECK(maxAbs(s.run.log, "v_y", t0, t1) <= 2e-3);
  CHECK(maxAbs(s.run.log, "path_error", t0, t1) <= 1e-3);
  // The step itself was followed: −20 N within 5 % once the 10 ms average has caught up.
  CHECK(maxAbs(s.run.log, "f_z_avg10ms", t0 + 0.1, t1, "f_z_ref") <= 1.0);
}

TEST_CASE("a speed step leaves the normal force alone (decoupling test 2)") {
  const task::HybridTask task = taskWithPath(kStraight);
  sim::HybridDisturbances d;
  d.step_axis = 0;  // v_x: 5 → 10 cm/s
  d.step_delta = 0.05;
  const Stepped s = runStepped(task, d);
  REQUIRE_FALSE(s.run.contact_lost);
  const double t0 = s.t_step, t1 = s.t_step + kObserve;
  CHECK(maxAbs(s.run.log, "f_z_avg10ms", t0, t1, "f_z_ref") <= 0.05 * 10);
  // And the speed step was followed: the designed error dynamics ë + k_d ė + k_p e = 0
  // (k_p = 400, k_d = 40: a double pole at −20/s) leave (1 + 20 t) e^(−20 t) × 5 cm/s
  // = 0.87 mm/s of the velocity error after 0.3 s.
  CHECK(maxAbs(s.run.log, "v_x", t0 + 0.3, t1, "v_x_ref") <= 2e-3);
}

/// The 2 N lateral push of decoupling test 3, observed for the push and 0.4 s after it.
Stepped pushed(const task::HybridTask& task,
               const Eigen::Isometry3d& T_world_base = Eigen::Isometry3d::Identity()) {
  sim::HybridDisturbances d;
  d.push_duration = 0.2;
  d.push_force_task = Eigen::Vector3d(0, 2.0, 0);  // 2 N along y_T, at the payload's centre
  return runStepped(task, d, T_world_base, 0.6);
}

TEST_CASE("a lateral push is rejected and the path recovers (decoupling test 3)") {
  const Stepped s = pushed(taskWithPath(kStraight));
  REQUIRE_FALSE(s.run.contact_lost);
  const double t0 = s.t_step, t1 = s.t_step + 0.6;
  const double peak = maxAbs(s.run.log, "path_error", t0, t1);
  CHECK(peak <= 2e-3);
  CHECK(peak > 1e-4);  // the push did move it
  // Recovers: 0.4 s after the push the designed double pole at −20/s leaves (1 + 8) e^(−8)
  // = 0.3 % of the offset; allow 10 %.
  CHECK(maxAbs(s.run.log, "path_error", t1 - 0.05, t1) <= 0.1 * peak);
  CHECK(maxAbs(s.run.log, "v_y", t1 - 0.05, t1) <= 1e-3);
}

/// The task on a plant whose contacts are solved with `iterations` Bullet iterations, with or
/// without the controller's disturbance compensation.
task::HybridTask onPlant(task::HybridTask task, int iterations, bool compensation) {
  task.settings.scene.solver_iterations = iterations;
  task.settings.controller.disturbance_compensation = compensation;
  return task;
}

// The push has a lateral part on a motion axis (2 N on y_T) and, applied 6 cm above the base, a
// moment on the force axis m_x. The lateral part reaches f_z through the off-diagonal terms of
// J_o M⁻¹ J_oᵀ unless the controller cancels the measured lateral force (disturbance
// compensation). On the main task's plant (10 iterations) the contact solve's own error then
// dominates (measured 0.65 N with compensation, 0.52 N without, against the unpushed run); on
// a converged plant (100 iterations) compensation takes the deviation from the reference from
// 0.59 N to 0.35 N (docs/hybrid-control.md).
TEST_CASE("a lateral push leaves the normal force within 5 % (decoupling test 3, force)") {
  const task::HybridTask task = taskWithPath(kStraight);
  const Stepped with = pushed(onPlant(task, 100, true));
  const Stepped without = pushed(onPlant(task, 100, false));
  REQUIRE_FALSE(with.run.contact_lost);
  const double t0 = with.t_step, t1 = with.t_step + 0.6;
  const double deviation = maxAbs(with.run.log, "f_z_avg10ms", t0, t1, "f_z_ref");
  const double uncompensated = maxAbs(without.run.log, "f_z_avg10ms", t0, t1, "f_z_ref");
  INFO("f_z deviation " << deviation << " N with compensation, " << uncompensated << " without");
  CHECK(deviation <= 0.05 * 10);
  CHECK(deviation <= 0.75 * uncompensated);  // the compensation is what brings it down
  // The path part holds on this plant too.
  CHECK(maxAbs(with.run.log, "path_error", t0, t1) <= 2e-3);
}

/// The coupling matrix of tasks/cylinder_coupling.yaml on a plant with `iterations`, with `law`.
sim::CouplingMatrix couplingOn(
    int iterations, task::ControllerSettings::Law law = task::ControllerSettings::Law::kDecoupled) {
  task::HybridTask task = onPlant(taskFromFile(couplingTaskFile()), iterations, true);
  task.settings.controller.law = law;
  REQUIRE(task.coupling);
  return couplingOf(task, *task.coupling, shortOptions(-1), 1.0);
}

TEST_CASE("the coupling matrix of the artificial axes is diagonal within 5 % (decoupling test 4)") {
  // tasks/cylinder_coupling.yaml as written: its plant solves the contacts with 100 iterations.
  const sim::CouplingMatrix m = couplingOn(100);
  REQUIRE(m.quantities == std::vector<std::string>{"v_x", "v_y", "f_z", "m_x", "m_y", "w_z"});
  CHECK_FALSE(m.contact_lost);
  for (int i = 0; i < 6; ++i) {
    // Each axis followed its own step: at least half of it (the 10 ms average of a step).
    CHECK(m.response(i, i) >= 0.5 * std::abs(m.steps[i]));
    for (int j = 0; j < 6; ++j) {
      if (i == j) continue;
      INFO(m.quantities[i] << " after the step on " << m.quantities[j] << ": "
                           << 100 * m.normalized(i, j) << " %");
      CHECK(m.normalized(i, j) <= 0.05);
    }
  }
  CHECK(m.met);
}

TEST_CASE("the remaining coupling on the main task's plant is the contact solve's, not the law's") {
  // The same matrix on the 10-iteration plant of tasks/cylinder_slide.yaml: the moment rows
  // couple far more (measured 32 % against 3 %), and only the plant changed.
  const sim::CouplingMatrix converged = couplingOn(100);
  const sim::CouplingMatrix coarse = couplingOn(10);
  INFO("max off-diagonal: " << coarse.max_off_diagonal << " at 10 iterations, "
                            << converged.max_off_diagonal << " at 100");
  CHECK(coarse.max_off_diagonal > 0.05);
  CHECK(coarse.max_off_diagonal > 3 * converged.max_off_diagonal);
  CHECK(coarse.quantities[coarse.worst_row][0] == 'm');  // a moment row
}

TEST_CASE("without the decoupling (law jacobian-transpose) the motion steps reach the moments") {
  // The Jacobian-transpose PD acts through the diagonal of the task inertia at the start and
  // leaves out its off-diagonal terms and the Coriolis ones: a speed step on v_x makes a moment
  // about y that the decoupled law does not (measured: 1038 % against 0.26 % of the m_y step).
  const sim::CouplingMatrix decoupled = couplingOn(100);
  const sim::CouplingMatrix transpose =
      couplingOn(100, task::ControllerSettings::Law::kJacobianTranspose);
  const int m_y = 4, v_x = 0;
  INFO("m_y after the step on v_x: " << 100 * transpose.normalized(m_y, v_x) << " % against "
                                     << 100 * decoupled.normalized(m_y, v_x) << " %");
  CHECK(decoupled.normalized(m_y, v_x) <= 0.05);
  CHECK(transpose.normalized(m_y, v_x) > 1.0);
  CHECK(transpose.max_off_diagonal > 10 * decoupled.max_off_diagonal);
  CHECK_FALSE(transpose.met);
}

TEST_CASE("the impedance law's coupling matrix: worse than the decoupled law's on the force axes") {
  // Issue 17's comparison: the Cartesian impedance with the force fed forward has no force
  // feedback, so what a motion step does to the contact wrench stays there (measured: f_z 29 %
  // after the v_x step, the force rows' largest entry 1701 %, against 2.7 % for the decoupled law).
  const sim::CouplingMatrix decoupled = couplingOn(100);
  const sim::CouplingMatrix impedance = couplingOn(100, task::ControllerSettings::Law::kImpedance);
  const int v_x = 0, f_z = 2, m_x = 3, m_y = 4;
  double decoupled_force_rows = 0, impedance_force_rows = 0;  // largest entry of f_z, m_x, m_y
  for (int i : {f_z, m_x, m_y}) {
    for (int j = 0; j < 6; ++j) {
      if (i == j) continue;
      decoupled_force_rows = std::max(decoupled_force_rows, decoupled.normalized(i, j));
      impedance_force_rows = std::max(impedance_force_rows, impedance.normalized(i, j));
    }
  }
  INFO("force rows' largest entry: impedance " << 100 * impedance_force_rows << " %, decoupled "
                                               << 100 * decoupled_force_rows << " %; f_z after v_x "
                                               << 100 * impedance.normalized(f_z, v_x) << " %");
  CHECK_FALSE(impedance.contact_lost);
  CHECK(decoupled_force_rows <= 0.05);
  CHECK(impedance_force_rows > 10 * decoupled_force_rows);
  CHECK(impedance.normalized(f_z, v_x) > 0.2);
  CHECK(impedance.normalized(m_y, v_x) > 1.0);
  CHECK_FALSE(impedance.met);
}

TEST_CASE("task-frame errors do not depend on where the scene points (decoupling test 5)") {
  // The same task with the robot's base and the path rotated by 37° about the world z axis,
  // under the same lateral push: the task-frame responses agree within 5 %.
  const double a = 37.0 * M_PI / 180;
  auto rotated = [&](double x, double y) {
    std::ostringstream o;
    o << "[" << std::setprecision(17) << std::cos(a) * x - std::sin(a) * y << ", "
      << std::sin(a) * x + std::cos(a) * y << "]";
    return o.str();
  };
  const task::HybridTask plain = taskWithPath(kStraight);
  std::ostringstream turned_points;
  turned_points << "[" << rotated(0.45, -0.15) << ", " << rotated(0.45, 0.10) << "]";
  const task::HybridTask turned = taskWithPath(turned_points.str());
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  T_world_base.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Stepped s0 = pushed(plain);
  const Stepped s1 = pushed(turned, T_world_base);
  REQUIRE(s0.run.phases.size() == s1.run.phases.size());
  const double t0 = s0.t_step, t1 = s0.t_step + 0.6;
  for (const char* q : {"path_error", "v_y", "v_x"}) {
    const char* ref = std::string_view(q) == "v_x" ? "v_x_ref" : "";
    const double e0 = maxAbs(s0.run.log, q, t0, t1, ref);
    const double e1 = maxAbs(s1.run.log, q, t0, t1, ref);
    INFO(q << ": " << e0 << " vs " << e1);
    CHECK(e1 == Approx(e0).epsilon(0.05));
  }
  const double f0 = maxAbs(s0.run.log, "f_z_avg10ms", t0, t1, "f_z_ref");
  const double f1 = maxAbs(s1.run.log, "f_z_avg10ms", t0, t1, "f_z_ref");
  INFO("f_z: " << f0 << " vs " << f1);
  CHECK(f1 == Approx(f0).epsilon(0.05));
}
