// The plant's viscous joint friction (scene.joint_friction, sim/joint_friction.hpp) on a rotor:
// one revolute joint about the vertical (no gravity torque) with a small inertia I, spinning
// down under τ_f = −b q̇. Expected values are closed forms: the exact decay q̇(t) = q̇₀ e^(−b t/I)
// and backward Euler's q̇ₖ = q̇₀ (1 + b dt/I)^(−k); Bullet integrates the motion.
#include "taskframe/sim/joint_friction.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "taskframe/model/robot_reader.hpp"
#include "taskframe/sim/robot_body.hpp"
#include "taskframe/sim/world.hpp"
#include "taskframe/yaml/reader.hpp"

namespace {

constexpr double kInertia = 1e-4;  // kg·m², about the joint axis (a UR5e wrist with a light load)
constexpr double kDt = 1e-3;

taskframe::model::RobotModel rotor() {
  const auto reader = taskframe::yaml::Reader::fromString(
      "name: rotor\ngravity: [0, 0, -9.81]\ndh:\n"
      "  - {name: disc, type: revolute, a: 0, alpha: 0, d: 0, theta: 0, mass: 1, com: [0, 0, 0],\n"
      "     inertia: {ixx: 1e-4, iyy: 1e-4, izz: 1e-4}}\n",
      "rotor.yaml");
  return taskframe::model::readRobot(reader, reader.root());
}

/// q̇ after `steps` World steps from q̇₀ = 1 rad/s, the friction applied by `friction` (true: the
/// plant's implicit JointFriction; false: the explicit torque −b q̇ₖ).
double spinDown(double b, int steps, bool implicit) {
  const taskframe::model::RobotModel robot = rotor();
  taskframe::sim::World world(robot.gravity, {.dt = kDt});
  taskframe::sim::RobotBody body(world, robot);
  body.setState(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1));
  taskframe::sim::JointFriction friction(robot, Eigen::VectorXd::Constant(1, b));
  Eigen::VectorXd q(1), qd(1);
  for (int k = 0; k < steps; ++k) {
    body.jointPositions(q);
    body.jointVelocities(qd);
    body.applyTorques(implicit ? friction.torque(q, qd, kDt) : Eigen::VectorXd(-b * qd));
    world.step();
  }
  body.jointVelocities(qd);
  return qd[0];
}

}  // namespace

TEST_CASE(
    "joint friction stiffer than the step (b dt / I = 3): backward Euler's decay, where the "
    "explicit torque diverges",
    "[sim]") {
  const double b = 3 * kInertia / kDt;  // 0.3 N·m·s/rad
  // Explicit: q̇ₖ₊₁ = (1 − b dt/I) q̇ₖ = −2 q̇ₖ, so |q̇| doubles every step (until Bullet's
  // 100 rad/s clamp).
  CHECK(spinDown(b, 5, false) == Approx(-32.0).epsilon(1e-9));
  // Implicit: q̇ₖ = (1 + b dt/I)^(−k) = 4^(−k), never reversed.
  for (int k = 1; k <= 5; ++k) {
    INFO("step " << k);
    CHECK(spinDown(b, k, true) == Approx(std::pow(4.0, -k)).epsilon(1e-9));
  }
}

TEST_CASE("joint friction well inside the step: the exact exponential decay", "[sim]") {
  const double b = 1e-3 * kInertia / kDt;  // b dt / I = 1e-3: a time constant of 1 s
  const double expected = std::exp(-b * 1.0 / kInertia);
  // Backward Euler's error over 1000 steps: (1 + 1e-3)^(−1000) / e^(−1) − 1 ≈ 5e-4.
  CHECK(spinDown(b, 1000, true) == Approx(expected).epsilon(1e-3));
  CHECK(spinDown(b, 1000, false) == Approx(expected).epsilon(1e-3));
}
