// The velocity interface (issue 17) on the cylinder task: the targets of
// tasks/cylinder_slide_velocity.yaml (f_z rms ≤ 5 % of 10 N, path error ≤ 1 mm) on a rigid plane
// and on compliant planes, judged on Bullet's ground truth (contact manifolds, the payload
// body's pose), never on the controller's estimate; and the impedance law on the torque
// interface for comparison.
#include <catch2/catch.hpp>

#include "velocity_fixture.hpp"

using namespace taskframe;
using namespace velocity_test;

namespace {

/// The task with the plane's stiffness (N/m) set, the loop gain designed for it.
std::string withStiffness(const std::string& text, const char* stiffness) {
  std::ostringstream plane;
  plane << "plane: {height: 0.0, friction: 0.0, stiffness: " << stiffness << "}";
  return replaced(text, "plane: {height: 0.0, friction: 0.0}", plane.str());
}

Figures runVelocity(const char* stiffness) {
  const task::HybridTask task = velocityTask([&](const std::string& s) {
    return stiffness ? withStiffness(s, stiffness) : s;
  });
  REQUIRE(task.settings.controller.interface == task::ControllerSettings::Interface::kVelocity);
  const sim::HybridRunResult run = sim::runHybrid(task, shortOptions(-1));
  REQUIRE_FALSE(run.unreachable);
  REQUIRE(run.phases.size() == 4);
  // The report's commanded joint velocities are logged, and they moved the arm.
  REQUIRE(run.log.find("qd_cmd1") >= 0);
  REQUIRE(run.log.find("qd_cmd6") >= 0);
  REQUIRE(run.log.find("qd_cmd7") < 0);
  double qd_max = 0;
  const int c = run.log.find("qd_cmd2");
  for (std::size_t r = 0; r < run.log.rows(); ++r)
    qd_max = std::max(qd_max, std::abs(run.log.at(r, c)));
  CHECK(qd_max > 0.01);
  return figures(task, run);
}

}  // namespace

namespace {

/// The targets: f_z rms ≤ 5 % of |f_z| = 10 N, path error ≤ 1 mm, contact kept.
void checkTargets(const char* stiffness) {
  const Figures f = runVelocity(stiffness);
  INFO("plane stiffness " << (stiffness ? stiffness : "rigid") << ": f_z rms " << f.fz_rms
                          << " N, max " << f.fz_max << " N, path " << f.path_max * 1e3 << " mm");
  REQUIRE(f.completed);
  CHECK_FALSE(f.lost);
  CHECK(f.fz_rms <= 0.05 * 10);
  CHECK(f.path_max <= 1e-3);
}

}  // namespace

TEST_CASE("the velocity-resolved slide meets its targets on a rigid plane") {
  checkTargets(nullptr);
}

TEST_CASE("the velocity-resolved slide meets its targets on a compliant plane, 3e4 N/m") {
  checkTargets("3.0e4");
}

TEST_CASE("the velocity-resolved slide meets its targets on a compliant plane, 3e6 N/m") {
  checkTargets("3.0e6");
}

TEST_CASE("the impedance law on the torque interface: same task, worse on the force axis than the decoupled law") {
  // tasks/cylinder_slide.yaml (the torque interface) on the same corner path, once with its
  // decoupled hybrid law and once with the Cartesian impedance; the impedance has no force
  // feedback, so the force error is what the model gets wrong (the sensor's bias does not
  // matter to it, the payload's weight estimate does not enter either: it is fed forward).
  const std::string file = sourceFile("tasks/cylinder_slide.yaml");
  auto onCorner = [&](const std::string& controller) {
    std::string text = readText(file);
    const std::size_t a = text.find("points: [[");
    const std::size_t b = text.find("]]", a);
    std::ostringstream edited;
    edited << text.substr(0, a) << "points: " << kCornerPath << text.substr(b + 2);
    text = edited.str();
    if (!controller.empty()) text = replaced(text, "sensor: {bias:", controller + "\nsensor: {bias:");
    return parse(text, file);
  };
  const task::HybridTask hybrid = onCorner("");
  const task::HybridTask impedance = onCorner("controller: {law: impedance}");
  REQUIRE(impedance.settings.controller.law == task::ControllerSettings::Law::kImpedance);
  const Figures fh = figures(hybrid, sim::runHybrid(hybrid, shortOptions(-1)));
  const Figures fi = figures(impedance, sim::runHybrid(impedance, shortOptions(-1)));
  const Figures fv = runVelocity(nullptr);
  INFO("f_z rms: decoupled " << fh.fz_rms << " N, impedance " << fi.fz_rms << " N, velocity "
                             << fv.fz_rms << " N; path: " << fh.path_max * 1e3 << ", "
                             << fi.path_max * 1e3 << ", " << fv.path_max * 1e3 << " mm");
  REQUIRE(fi.completed);
  CHECK_FALSE(fi.lost);
  // It does press (within 20 % of the reference) and follows the path ...
  CHECK(fi.fz_rms <= 0.2 * 10);
  CHECK(fi.path_max <= 1e-3);
  // ... but with no force feedback its force error is larger than the decoupled hybrid law's,
  // on the same torque interface (the velocity interface's rigid-plane figure is reported for
  // comparison: docs/hybrid-control.md).
  CHECK(fi.fz_rms > 2 * fh.fz_rms);
}
