// A tilted plane (issue 14): scene.plane.normal and .point; the task frame's z follows the normal
// and the path lies in the plane (tasks/tilted_slide.yaml and a variant tilted about another
// axis).
#include <catch2/catch.hpp>
#include <cmath>

#include "scenes/scene_fixture.hpp"

using namespace taskframe;

namespace {

task::HybridTask tiltedTask(const scene_test::Edits& edits = {}) {
  task::HybridTask task = scene_test::editedTask("tilted_slide.yaml", edits);
  task.phases[0].until.threshold = 0.2;  // a short tare
  return task;
}

void checkSlide(const task::HybridTask& task, const Eigen::Vector3d& normal) {
  // The reader put the task frame's z on the written normal.
  CHECK((task.task_frame.R_world_task.col(2) - normal).norm() <= 1e-12);
  const sim::HybridRunResult run = sim::runHybrid(task, hybrid_test::shortOptions(-1));
  REQUIRE(run.completed);
  double t0 = -1, t1 = -1;
  for (const auto& p : run.phases)
    if (p.name == "slide") t0 = p.start + 0.3, t1 = p.end;
  REQUIRE(t1 - t0 > 1.0);
  // A frictionless plane pushes along its normal only: in a frame whose z is the written normal
  // the contact force has no x or y component (on a horizontal plane it would: |f| sin(tilt)).
  CHECK(hybrid_test::maxAbs(run.log, "f_x", t0, t1) <= 1e-6);
  CHECK(hybrid_test::maxAbs(run.log, "f_y", t0, t1) <= 1e-6);
  // The base stays flat on the plane: the payload's axis along the normal.
  CHECK(hybrid_test::maxAbs(run.log, "tilt", t0, t1) <= 0.05 * M_PI / 180);
  CHECK(run.log.at(run.log.rows() - 1, run.log.find("s")) >= task.path->length() - 1e-3);
  CHECK(sim::evaluateHybrid(task, run).expectations_ok);
}

}  // namespace

TEST_CASE("tilted plane: the slide of the exam on a 15 degree slope") {
  const double a = 15 * M_PI / 180;
  checkSlide(tiltedTask(), Eigen::Vector3d(0, -std::sin(a), std::cos(a)));
}

TEST_CASE("tilted plane: 20 degrees about the world's y axis") {
  const double a = 20 * M_PI / 180;
  std::ostringstream normal;
  normal.precision(17);
  normal << "normal: [" << std::sin(a) << ", 0, " << std::cos(a) << "]";
  checkSlide(tiltedTask({{"normal: [0, -0.25881904510252074, 0.9659258262890683]", normal.str()}}),
             Eigen::Vector3d(std::sin(a), 0, std::cos(a)));
}

TEST_CASE("a plane is given by a height or by a point, not both") {
  try {
    tiltedTask({{"plane: {point:", "plane: {height: 0.1, point:"}});
    FAIL("accepted");
  } catch (const yaml::SpecError& e) {
    CHECK_THAT(e.what(), Catch::Contains("both height and point"));
  }
}
