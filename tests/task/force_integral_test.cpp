// The force gains derived from the loop (docs/hybrid-control.md, "Default gains"): the normal
// force's K_I on a rigid plane (task::rigidContactForceIntegral), checked against the loop's
// frequency response computed here on its own; the rotations' damping
// (task::forceRotationDamping), checked against the discrete loop run here step by step; and
// where readHybridTask applies them.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <fstream>
#include <iterator>
#include <numbers>
#include <vector>

#include "taskframe/task/hybrid_task_reader.hpp"
#include "taskframe/yaml/reader.hpp"

using namespace taskframe;

namespace {

constexpr double kPi = std::numbers::pi;

/// The open loop of the force axis, L(jω) = (K_P + K_I / jω) e^{−2jω dt} / (1 + jω τ).
std::complex<double> openLoop(double w, double kp, double ki, double filter_hz, double dt) {
  const std::complex<double> jw(0, w);
  const double tau = 1 / (2 * kPi * filter_hz);
  return (kp + ki / jw) * std::exp(-2.0 * dt * jw) / (1.0 + tau * jw);
}

/// Degrees: 180° + arg L at the crossover |L| = 1 (|L| falls monotonically here: bisection).
double phaseMargin(double kp, double ki, double filter_hz, double dt) {
  double lo = 1e-3, hi = 1e5;
  for (int k = 0; k < 200; ++k) {
    const double mid = std::sqrt(lo * hi);
    (std::abs(openLoop(mid, kp, ki, filter_hz, dt)) > 1 ? lo : hi) = mid;
  }
  const std::complex<double> L = openLoop(lo, kp, ki, filter_hz, dt);
  // arg L unwrapped: the PI's phase, the filter's and the delay's, each continuous in ω.
  const double tau = 1 / (2 * kPi * filter_hz);
  const double arg = std::atan2(-ki / lo, kp) - std::atan(lo * tau) - 2 * dt * lo;
  REQUIRE(std::abs(std::remainder(arg - std::arg(L), 2 * kPi)) < 1e-9);
  return 180 + arg * 180 / kPi;
}

/// The rotation rate of a free rotation damped by a_T = −K_vf ω through one period of delay,
/// ω(k+1) = ω(k) − g K_vf dt ω(k−1), from ω = 1 at rest before: g the model's inertia over the
/// plant's (the law's torque is the model's inertia times the commanded acceleration). Returns the
/// rates of `steps` steps.
std::vector<double> dampedRotation(double kvf, double dt, double g, int steps) {
  std::vector<double> w = {1.0, 1.0};
  for (int k = 1; k < steps; ++k) w.push_back(w[k] - g * kvf * dt * w[k - 1]);
  return w;
}

bool changesSign(const std::vector<double>& w) {
  for (double v : w)
    if (v < 0) return true;
  return false;
}

/// The shipped task `name` (tasks/) with `from` replaced by `to`.
/// `controller:` sections (before the main task's `sim:`) whose law or interface derives no
/// force gain: the defaults stay there.
constexpr const char* kOtherLawOrInterface[] = {"controller: {law: impedance}\nsim: {",
                                                "controller: {interface: velocity}\nsim: {"};

task::HybridTask shippedWith(const std::string& name, const std::string& from,
                             const std::string& to) {
  const std::string file = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/" + name;
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!from.empty()) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  }
  return task::readHybridTask(yaml::Reader::fromString(text, file));
}

task::HybridTask slideWith(const std::string& from, const std::string& to) {
  return shippedWith("cylinder_slide.yaml", from, to);
}

}  // namespace

TEST_CASE("the rigid normal's K_I puts the filter and the delay's lag at 30° at its crossover") {
  for (const double kp : {0.0, 0.5, 0.8}) {
    for (const double filter_hz : {20.0, 50.0, 200.0}) {
      const double dt = 1e-3;
      const double ki = task::rigidContactForceIntegral(kp, filter_hz, dt);
      const double w_c = ki / std::sqrt(1 - kp * kp);
      INFO("K_P " << kp << ", " << filter_hz << " Hz: K_I " << ki << " 1/s");
      CHECK(std::atan(w_c / (2 * kPi * filter_hz)) + 2 * dt * w_c == Approx(kPi / 6));
      // The loop's own phase margin: 60° + asin(K_P) if |H| were 1 at ω_c; the filter's gain
      // below 1 there moves the crossover down, by a few degrees either way.
      const double margin = phaseMargin(kp, ki, filter_hz, dt);
      CHECK(margin == Approx(60 + std::asin(kp) * 180 / kPi).margin(6));
    }
  }
  // The shipped default: 50 Hz at 1 kHz with K_P = 0.5.
  CHECK(task::rigidContactForceIntegral(0.5, 50, 1e-3) == Approx(89.5).margin(0.5));
}

TEST_CASE("the rigid normal's K_I is the default where the file gives none") {
  const double derived = task::rigidContactForceIntegral(0.5, 50, 1e-3);
  const task::HybridTask slide = slideWith("", "");
  CHECK(slide.settings.controller.force_ki[2] == derived);
  CHECK(slide.settings.controller.force_ki[3] == 20);  // the moments keep theirs
  // Written, it wins; on a compliant plane, or on the velocity interface, the default stays.
  CHECK(slideWith("sim: {", "controller: {force: {ki: 30}}\nsim: {")
            .settings.controller.force_ki[2] == 30);
  CHECK(slideWith("plane: {height: 0.0, friction: 0.0}",
                  "plane: {height: 0.0, friction: 0.0, stiffness: 3.0e6}")
            .settings.controller.force_ki[2] == 20);
  CHECK(slideWith("sim: {", "controller: {interface: velocity}\nsim: {")
            .settings.controller.force_ki[2] == 20);
}

TEST_CASE("the rotations' damping is the fastest decay that does not oscillate") {
  for (const double dt : {1e-3, 2e-3, 4e-4}) {
    const double kvf = task::forceRotationDamping(dt);
    INFO("dt " << dt << " s: K_vf " << kvf << " 1/s");
    // At K_vf the rate decays without changing sign; 10 % more and it overshoots through zero.
    const std::vector<double> w = dampedRotation(kvf, dt, 1.0, 400);
    CHECK_FALSE(changesSign(w));
    CHECK(std::abs(w.back()) < 1e-6);
    CHECK(changesSign(dampedRotation(1.1 * kvf, dt, 1.0, 400)));
    // A model with twice the plant's inertia rings but still decays.
    const std::vector<double> heavy = dampedRotation(kvf, dt, 2.0, 400);
    CHECK(changesSign(heavy));
    CHECK(std::abs(heavy.back()) < 1e-6);
  }
  CHECK(task::forceRotationDamping(1e-3) == 250);
}

TEST_CASE("the rotations' damping is the default where the file gives none") {
  const task::HybridTask slide = slideWith("", "");
  const task::Vector6d& kd = slide.settings.controller.force_kd;
  CHECK(kd.tail<3>().isConstant(task::forceRotationDamping(1e-3)));
  CHECK(kd.head<3>().isConstant(40));  // the translations keep theirs
  // It follows the loop's period (the torque interface's: the physics step).
  CHECK(slideWith("sim: {dt: 0.001", "sim: {dt: 0.002").settings.controller.force_kd[3] ==
        task::forceRotationDamping(2e-3));
  // Written, it wins; with another law, or on the velocity interface, the default stays.
  CHECK(slideWith("sim: {", "controller: {force: {kd: 30}}\nsim: {")
            .settings.controller.force_kd[4] == 30);
  for (const char* other : kOtherLawOrInterface)
    CHECK(slideWith("sim: {", other).settings.controller.force_kd[3] == 75);
  // A contact that is not a plane keeps the motion axes' K_d: the peg's rotations comply.
  CHECK(shippedWith("peg_in_hole.yaml", "", "").settings.controller.force_kd[3] == 75);
}

TEST_CASE("a face's moments have no proportional term by default, as written otherwise") {
  // docs/hybrid-control.md, "Default gains": with the moment integrals held while the base turns
  // back from its rim, the term on the rim no longer pays on the campaigns.
  const task::Vector6d& kp = slideWith("", "").settings.controller.force_kp;
  CHECK(kp[3] == 0);
  CHECK(kp[4] == 0);
  CHECK(kp[2] == 0.5);  // the normal force and the motion axes keep theirs
  CHECK(kp[5] == 0.5);
  // Written, it wins (on the rim, ControllerSettings::rim_fraction); with another law, or on
  // the velocity interface, the default stays; the peg's and the crank's moments keep theirs.
  CHECK(slideWith("sim: {", "controller: {force: {kp: 0.4}}\nsim: {")
            .settings.controller.force_kp[3] == 0.4);
  for (const char* other : kOtherLawOrInterface)
    CHECK(slideWith("sim: {", other).settings.controller.force_kp[4] == 0.5);
  CHECK(shippedWith("peg_in_hole.yaml", "", "").settings.controller.force_kp[3] == 0.5);
  CHECK(shippedWith("turn_crank.yaml", "", "").settings.controller.force_kp[3] == 0.5);
}
