// No heap allocation in the hot calls once the Workspace exists (issue 2), counted by
// tests/support/allocation_counter (operator new and, outside ASan, Eigen's malloc).
#include <catch2/catch.hpp>

#include "dynamics/test_robots.hpp"
#include "support/allocation_counter.hpp"
#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/dynamics/rnea.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"

namespace {
using namespace taskframe;
using test::allocationsIn;
}  // namespace

TEST_CASE("the counter sees allocations (Eigen's malloc and operator new)", "[dynamics][alloc]") {
  // Without this the test below could pass because nothing is counted.
  // Explicit ::operator new calls (unlike new-expressions) may not be elided by the compiler.
  CHECK(allocationsIn([] { ::operator delete(::operator new(16)); }) == 1);
  if (test::countsMalloc()) {
    CHECK(allocationsIn([] {
            Eigen::VectorXd v(100);
            v.setZero();
            REQUIRE(v.sum() == 0);
          }) == 1);
  }
}

TEST_CASE("kinematics and dynamics allocate nothing once the workspace exists",
          "[dynamics][alloc]") {
  std::mt19937 rng(31);
  for (const auto& robot : testing::propertyRobots()) {
    INFO(robot.name);
    model::Workspace ws(robot);
    Eigen::VectorXd q, qd;
    testing::randomState(robot, rng, q, qd);
    const Eigen::VectorXd qdd = Eigen::VectorXd::Constant(robot.dof(), 0.3);
    const Eigen::VectorXd tau = Eigen::VectorXd::Constant(robot.dof(), 1.0);
    const Eigen::Vector3d point(0.1, 0.0, 0.05);
    const int last = robot.dof() - 1;
    double sink = 0;  // keeps the results alive
    CHECK(allocationsIn([&] { kinematics::forwardKinematics(robot, ws, q); }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::rnea(robot, ws, q, qd, qdd)[0]; }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::crba(robot, ws, q)(0, 0); }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::gravity(robot, ws, q)[0]; }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::coriolis(robot, ws, q, qd)[0]; }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::nonlinearEffects(robot, ws, q, qd)[0]; }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::forwardDynamics(robot, ws, q, qd, tau)[0]; }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::kineticEnergy(robot, ws, q, qd); }) == 0);
    CHECK(allocationsIn([&] { sink += dynamics::potentialEnergy(robot, ws, q); }) == 0);
    CHECK(allocationsIn([&] { sink += kinematics::toolJacobian(robot, ws, q)(0, 0); }) == 0);
    CHECK(allocationsIn(
              [&] { sink += kinematics::pointJacobian(robot, ws, q, last, point)(0, 0); }) == 0);
    CHECK(allocationsIn([&] { sink += kinematics::toolJdotQdot(robot, ws, q, qd)[0]; }) == 0);
    CHECK(allocationsIn(
              [&] { sink += kinematics::pointJdotQdot(robot, ws, q, qd, last, point)[0]; }) == 0);
    CHECK(allocationsIn([&] {
            sink += kinematics::pointJacobianAtPose(robot, ws, last, point)(0, 0);
            sink += kinematics::pointJdotQdotAtPose(robot, ws, qd, last, point)[0];
            sink += dynamics::crbaAtPose(robot, ws)(0, 0);
            sink += dynamics::rneaAtPose(robot, ws, qd, qdd)[0];
            sink += dynamics::gravityAtPose(robot, ws)[0];
            sink += dynamics::nonlinearEffectsAtPose(robot, ws, qd)[0];
            sink += dynamics::pointJdotQdotAndNonlinearEffectsAtPose(robot, ws, qd, last, point)[0];
          }) == 0);
    CHECK(std::isfinite(sink));
  }
}
