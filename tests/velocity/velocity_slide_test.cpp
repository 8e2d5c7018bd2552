// The velocity interface (issue 17) on the cylinder task: the targets of
// tasks/cylinder_slide_velocity.yaml (f_z rms ≤ 5 % of 10 N, path error ≤ 1 mm) on a rigid plane
// and on compliant planes, judged on Bullet's ground truth (contact manifolds, the payload
// body's pose), never on the controller's estimate; the torque interface's decoupled law on the
// compliant planes' range too; and the impedance law on the torque interface for comparison.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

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
  const task::HybridTask task = velocityTask(
      [&](const std::string& s) { return stiffness ? withStiffness(s, stiffness) : s; });
  REQUIRE(task.settings.controller.interface == task::ControllerSettings::Interface::kVelocity);
  const sim::HybridRunResult run = sim::runHybrid(task, shortOptions(-1));
  REQUIRE_FALSE(run.refusal);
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
  const double k = stiffness ? std::stod(stiffness) : 0.0;
  if (k > 0 && k <= 1e5) {
    // The plane is compliant as written (Hooke): while the force blends from its value at contact
    // to −10 N the payload sinks by Δz = ΔF / k (F_z = k (z − z₀)), integrated from the payload
    // body's own v_z (ground truth), against the manifolds' normal force. Measurable on soft
    // planes only (0.3 mm at 3e4 N/m; at 3e6 N/m the 3 µm drown in the solver's own error).
    const double t0 = slideStart(run), t1 = t0 + 0.3;
    const int c_t = run.log.find("t"), c_vz = run.log.find("v_z"),
              c_fz = run.log.find("f_z_avg10ms");
    double dz = 0, f0 = NAN, f1 = NAN;
    for (std::size_t r = 0; r < run.log.rows(); ++r) {
      const double t = run.log.at(r, c_t);
      if (t <= t0 || t > t1) continue;
      if (std::isnan(f0)) f0 = run.log.at(r, c_fz);
      f1 = run.log.at(r, c_fz);
      dz += run.log.at(r, c_vz) * task.settings.sim.dt;
    }
    INFO("sank " << dz * 1e3 << " mm while f_z went " << f0 << " → " << f1 << " N");
    CHECK(dz == Approx((f1 - f0) / k).epsilon(0.25));
  }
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

TEST_CASE(
    "the impedance law on the torque interface: same task, worse on the force axis than the "
    "decoupled law") {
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
    if (!controller.empty())
      text = replaced(text, "sensor: {bias:", controller + "\nsensor: {bias:");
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

TEST_CASE("the torque interface's slide meets its targets on compliant planes, 1e4 and 1e7 N/m") {
  // tasks/cylinder_slide.yaml (decoupled law, its default gains) on the corner path with the
  // plane's stiffness at the ends of issue 17's range. At 1e4 N/m the force loop presses the
  // payload 1 mm into the plane at up to 2 cm/s: the contact's own motion v_z = ḟ_z / k, which
  // the slip detector must not take for the grip letting go (before it knew the stiffness it
  // stopped the slide into the safe hold 75 ms in).
  const std::string file = sourceFile("tasks/cylinder_slide.yaml");
  for (const char* stiffness : {"1.0e4", "1.0e7"}) {
    std::string text = withStiffness(readText(file), stiffness);
    const std::size_t a = text.find("points: [[");
    const std::size_t b = text.find("]]", a);
    std::ostringstream edited;
    edited << text.substr(0, a) << "points: " << kCornerPath << text.substr(b + 2);
    const task::HybridTask task = parse(edited.str(), file);
    REQUIRE(task.settings.scene.plane.stiffness);
    const sim::HybridRunResult run = sim::runHybrid(task, shortOptions(-1));
    const Figures f = figures(task, run);
    INFO("plane stiffness " << stiffness << ": f_z rms " << f.fz_rms << " N, max " << f.fz_max
                            << " N, path " << f.path_max * 1e3 << " mm");
    REQUIRE(f.completed);
    CHECK_FALSE(f.lost);
    CHECK(f.fz_rms <= 0.05 * 10);
    CHECK(f.path_max <= 1e-3);
  }
}
