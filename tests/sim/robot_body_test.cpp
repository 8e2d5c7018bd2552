// The robot file → Bullet conversion that every simulation relies on (issue 2): the Bullet
// multibody must have the same dynamics and kinematics as the library's model. Expected values
// come from the library's own RNEA and forward kinematics (themselves checked against KDL and the
// exam's closed forms in tests/dynamics); Bullet computes its side with its own
// articulated-body algorithm, an independent algorithm.
#include "taskframe/sim/robot_body.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <btBulletDynamicsCommon.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <random>

#include "taskframe/dynamics/rnea.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/model/robot_reader.hpp"
#include "taskframe/sim/precision.hpp"

namespace {

using taskframe::model::RobotModel;
using taskframe::model::Workspace;

std::vector<std::filesystem::path> robotFiles() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Eigen::VectorXd uniform(std::mt19937& rng, int n, double half_range) {
  std::uniform_real_distribution<double> u(-half_range, half_range);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

constexpr int kStates = 50;

}  // namespace

TEST_CASE("the linked Bullet library is double precision", "[sim]") {
  // Header side: the define reached us. Library side: an out-of-line virtual computes an exact
  // double result (precision.cpp explains why a header check alone proves nothing).
  STATIC_REQUIRE(sizeof(btScalar) == sizeof(double));
  CHECK(taskframe::sim::bulletLibraryIsDoublePrecision());
  CHECK_NOTHROW(taskframe::sim::requireDoublePrecisionBullet());
  // A value that float cannot hold survives a round trip through the library's code.
  btSphereShape sphere(0.1 + 1e-12);
  CHECK(sphere.getRadius() == 0.1 + 1e-12);
}

TEST_CASE("Bullet's forward dynamics reproduces RNEA's acceleration for every robot", "[sim]") {
  for (const auto& file : robotFiles()) {
    const RobotModel robot = taskframe::model::readRobot(file);
    INFO(file.filename().string());
    taskframe::sim::World world(robot);
    taskframe::sim::RobotBody body(world, robot);
    Workspace ws(robot);
    std::mt19937 rng(2024);
    double worst = 0;
    for (int k = 0; k < kStates; ++k) {
      const Eigen::VectorXd q = uniform(rng, robot.dof(), 3.0);
      const Eigen::VectorXd qd = uniform(rng, robot.dof(), 2.0);
      const Eigen::VectorXd qdd = uniform(rng, robot.dof(), 5.0);
      const Eigen::VectorXd tau = taskframe::dynamics::rnea(robot, ws, q, qd, qdd);
      body.setState(q, qd);
      const Eigen::VectorXd qdd_bullet = body.forwardDynamics(tau);
      worst = std::max(worst, (qdd_bullet - qdd).cwiseAbs().maxCoeff());
    }
    CHECK(worst <= 1e-9);
  }
}

TEST_CASE("one World step integrates RNEA's acceleration by semi-implicit Euler", "[sim]") {
  // btMultiBodyDynamicsWorld: q̇⁺ = q̇ + dt q̈ (forward dynamics), then q⁺ = q + dt q̇⁺.
  for (const auto& file : robotFiles()) {
    const RobotModel robot = taskframe::model::readRobot(file);
    INFO(file.filename().string());
    taskframe::sim::World world(robot, {.dt = 0.001, .solver_iterations = 10});
    taskframe::sim::RobotBody body(world, robot);
    Workspace ws(robot);
    std::mt19937 rng(7);
    double worst_qdd = 0, worst_q = 0;
    for (int k = 0; k < kStates; ++k) {
      const Eigen::VectorXd q = uniform(rng, robot.dof(), 3.0);
      const Eigen::VectorXd qd = uniform(rng, robot.dof(), 2.0);
      const Eigen::VectorXd qdd = uniform(rng, robot.dof(), 5.0);
      const Eigen::VectorXd tau = taskframe::dynamics::rnea(robot, ws, q, qd, qdd);
      body.setState(q, qd);
      body.applyTorques(tau);
      world.step();
      const Eigen::VectorXd qd_next = body.jointVelocities();
      const Eigen::VectorXd q_next = body.jointPositions();
      worst_qdd = std::max(worst_qdd, ((qd_next - qd) / world.dt() - qdd).cwiseAbs().maxCoeff());
      worst_q = std::max(worst_q, (q_next - (q + world.dt() * qd_next)).cwiseAbs().maxCoeff());
    }
    // Rounding of q̇ (|q̇| ≲ 3, ulp ≈ 4e-16) divided by dt = 1e-3 is ≈ 1e-12.
    CHECK(worst_qdd <= 1e-9);
    CHECK(worst_q <= 1e-12);
    CHECK(world.steps() == kStates);
  }
}

TEST_CASE("Bullet link and tool poses equal the library's forward kinematics", "[sim]") {
  for (const auto& file : robotFiles()) {
    const RobotModel robot = taskframe::model::readRobot(file);
    INFO(file.filename().string());
    taskframe::sim::World world(robot);
    taskframe::sim::RobotBody body(world, robot);
    Workspace ws(robot);
    std::mt19937 rng(11);
    double worst = 0;
    auto distance = [](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
      return std::max((a.translation() - b.translation()).norm(),
                      (a.linear() - b.linear()).cwiseAbs().maxCoeff());
    };
    for (int k = 0; k < kStates; ++k) {
      const Eigen::VectorXd q = uniform(rng, robot.dof(), 3.0);
      body.setState(q, Eigen::VectorXd::Zero(robot.dof()));
      taskframe::kinematics::forwardKinematics(robot, ws, q);
      for (int i = 0; i < robot.dof(); ++i) {
        worst = std::max(worst,
                         distance(body.linkPose(i), taskframe::kinematics::linkPose(robot, ws, i)));
        worst = std::max(worst, distance(body.jointFramePose(i), ws.T_world_body[i]));
      }
      worst =
          std::max(worst, distance(body.toolPose(), taskframe::kinematics::toolPose(robot, ws)));
      worst =
          std::max(worst, distance(body.comFramePose(body.lastLinkIndex()) * body.T_lastcom_tool(),
                                   taskframe::kinematics::toolPose(robot, ws)));
      // Round trip of the generalized coordinates (θ = A q for absolute-angle robots).
      worst = std::max(worst, (body.jointPositions() - q).cwiseAbs().maxCoeff());
    }
    CHECK(worst <= 1e-12);
  }
}

TEST_CASE("the Bullet robot has no damping and the configured velocity clamp", "[sim]") {
  const RobotModel robot = taskframe::model::readRobot(std::string(TASKFRAME_SOURCE_DIR) +
                                                       "/tasks/robots/planar-2r.yaml");
  taskframe::sim::World world(Eigen::Vector3d::Zero());
  taskframe::sim::RobotBody body(world, robot, {.max_coordinate_velocity = 100});
  CHECK(body.multiBody()->getLinearDamping() == 0);
  CHECK(body.multiBody()->getAngularDamping() == 0);
  // Without gravity and torque the second joint alone (first joint held at zero speed is not
  // possible, so both spin): kinetic energy is conserved to rounding over 1000 steps only if no
  // damping acts. E from the library's inertia matrix is the independent side.
  Eigen::VectorXd qd(2);
  qd << 1.0, -0.5;
  body.setState(Eigen::VectorXd::Zero(2), qd);
  Workspace ws(robot);
  const double energy0 =
      0.5 * qd.dot(taskframe::dynamics::rnea(robot, ws, Eigen::VectorXd::Zero(2),
                                             Eigen::VectorXd::Zero(2), qd, false));
  for (int k = 0; k < 1000; ++k) world.step();
  const Eigen::VectorXd q1 = body.jointPositions(), qd1 = body.jointVelocities();
  const double energy1 =
      0.5 * qd1.dot(taskframe::dynamics::rnea(robot, ws, q1, Eigen::VectorXd::Zero(2), qd1, false));
  // Semi-implicit Euler keeps the energy error O(dt) without drift; damping 0.04 would remove
  // ≈ 4 % per second.
  CHECK(std::abs(energy1 - energy0) / energy0 < 2e-3);

  // The clamp: a requested 150 rad/s comes back as 100 rad/s after one step.
  qd << 150.0, 0.0;
  body.setState(Eigen::VectorXd::Zero(2), qd);
  world.step();
  CHECK(std::abs(body.jointVelocities()[0]) <= 100.0 + 1e-9);
}
