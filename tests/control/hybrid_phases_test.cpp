// control::HybridPhases at a touch: an axis that becomes force-controlled ramps its reference up
// from the measured wrench, never from beyond the reference (docs/hybrid-control.md, "Phases").
// The oracle is the controller's own estimate at the switch, the value the blend starts from.
#include "taskframe/control/hybrid_phases.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <numbers>

#include "taskframe/task/hybrid_task_reader.hpp"

using namespace taskframe;

namespace {

/// The estimate the phases read when they enter the slide, and the slide's first command, for
/// a sensor that adds `contact` to its reading after the tare (at rest, tool down).
struct Touch {
  control::Vector6d measured;
  control::AxisCommand command;
};

Touch touchWith(const control::Vector6d& contact) {
  const task::HybridTask task = task::readHybridTask(std::filesystem::path(TASKFRAME_SOURCE_DIR) /
                                                     "tasks/cylinder_slide.yaml");
  const double dt = task.settings.sim.dt;
  control::HybridController controller(task.robot, Eigen::Isometry3d::Identity(),
                                       control::grippedPayload(task.settings.scene.payload),
                                       task.settings.controller, task.task_frame, &*task.path, dt);
  control::HybridPhases phases(task, dt);
  Eigen::VectorXd q(6);
  q << 0, -std::numbers::pi / 2, std::numbers::pi / 2, -std::numbers::pi / 2, -std::numbers::pi / 2,
      0;
  const Eigen::VectorXd qd = Eigen::VectorXd::Zero(6);
  const control::Vector6d at_rest =
      (control::Vector6d() << 0.3, -0.2, -4.0, 0.01, -0.01, 0.005).finished();
  controller.reset(q, qd, at_rest);
  for (long k = 0; k < 5000; ++k) {
    const bool approaching = phases.phaseName() == "approach";
    const control::Vector6d measured = controller.state().wrench_task;
    const control::AxisCommand& command = phases.update(k * dt, controller);
    if (approaching && phases.phaseName() == "slide") return {measured, command};
    controller.step(q, qd, approaching ? at_rest + contact : at_rest, command);
  }
  FAIL("the approach never ended");
  return {};
}

/// The sensor's reading (payload on flange, tool axes) of a contact force `f_z` on the plane and
/// moments about the tool's x and y.
control::Vector6d contact(double f_z, double m_x, double m_y) {
  return (control::Vector6d() << 0, 0, f_z, m_x, m_y, 0).finished();
}

}  // namespace

TEST_CASE("at a touch the force reference ramps from the measured wrench below the reference") {
  const Touch touch = touchWith(contact(-3, 0, 0));
  const double f_ref = -10;            // tasks/cylinder_slide.yaml
  REQUIRE(touch.measured[2] < -1);     // the approach's condition held
  REQUIRE(touch.measured[2] > f_ref);  // between 0 and the reference
  CHECK(touch.command.wrench_ref[2] == Approx(touch.measured[2]).epsilon(1e-12));
}

TEST_CASE("at a touch a measured wrench beyond the reference is not where the ramp starts") {
  // An impact: −100 N and 0.5 N·m in the reading. The normal force starts at its reference, the
  // moments (reference 0) at 0; from the measurement they would start at its values.
  const Touch touch = touchWith(contact(-100, 0.5, -0.5));
  REQUIRE(touch.measured[2] < -10);
  REQUIRE(std::abs(touch.measured[3]) > 0.05);
  REQUIRE(std::abs(touch.measured[4]) > 0.05);
  CHECK(touch.command.wrench_ref[2] == -10);
  CHECK(touch.command.wrench_ref[3] == 0);
  CHECK(touch.command.wrench_ref[4] == 0);
}
