// The control loop allocates nothing (docs/style.md, issue 7): RegulationController::torque for
// every law and hold mode, and the RobotBody calls the loop makes, counted by
// tests/support/allocation_counter (operator new and, outside ASan, Eigen's malloc).
#include <catch2/catch.hpp>

#include "support/allocation_counter.hpp"
#include "taskframe/control/regulation_task.hpp"
#include "taskframe/control/regulation_task_reader.hpp"
#include "taskframe/sim/robot_body.hpp"
#include "taskframe/yaml/reader.hpp"

using taskframe::test::allocationsIn;

TEST_CASE("the allocation counter counts", "[regulation][alloc]") {
  CHECK(allocationsIn([] { ::operator delete(::operator new(16)); }) == 1);
}

TEST_CASE("the regulation control loop allocates nothing", "[regulation][alloc]") {
  using namespace taskframe;
  const control::RegulationTask task = control::readRegulationTask(
      yaml::Reader::load(std::string(TASKFRAME_SOURCE_DIR) + "/tasks/exam_regulation.yaml"));
  sim::World world(task.robot);
  sim::RobotBody body(world, task.robot);
  body.setState(task.q0, task.qd0);
  Eigen::VectorXd q(2), qd(2), tau(2);
  for (const auto hold : {control::HoldCompensation::kNone, control::HoldCompensation::kMidpoint}) {
    for (const auto& spec : task.laws) {
      INFO(control::lawName(spec.law));
      control::RegulationController controller(task.robot, spec, task.dt, hold);
      body.jointPositions(q);
      body.jointVelocities(qd);
      controller.torque(q, qd, tau);  // the first call primes the hold prediction
      CHECK(allocationsIn([&] {
              body.jointPositions(q);
              body.jointVelocities(qd);
              controller.torque(q, qd, tau);
              body.applyTorques(tau);
            }) == 0);
      CHECK(tau.allFinite());
    }
  }
}
