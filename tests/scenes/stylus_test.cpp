// The point contact (issue 14): a sphere-tipped stylus on the plane, tasks/stylus_contour.yaml
// and a variant; a point contact needs a sphere payload.
#include <catch2/catch.hpp>

#include "scenes/scene_fixture.hpp"

using namespace taskframe;

namespace {

task::HybridTask stylusTask(const scene_test::Edits& edits = {}) {
  return scene_test::editedTask("stylus_contour.yaml", edits);
}

/// The trace phase's window after its settling time.
void traceWindow(const sim::HybridRunResult& run, double& t0, double& t1) {
  for (const auto& p : run.phases)
    if (p.name == "trace") t0 = p.start + 0.3, t1 = p.end;
}

void checkTrace(const task::HybridTask& task) {
  const sim::HybridRunResult run = sim::runHybrid(task);
  REQUIRE(run.completed);
  double t0 = -1, t1 = -1;
  traceWindow(run, t0, t1);
  REQUIRE(t1 - t0 > 1.0);
  // The whole contour was traced: the ground-truth progress reached the path's length.
  CHECK(run.log.at(run.log.rows() - 1, run.log.find("s")) >= task.path->length() - 1e-3);
  // A frictionless point contact transmits only the normal force (the natural constraints): no
  // tangential force and, while the stylus stays upright, no moment about the tip.
  CHECK(hybrid_test::maxAbs(run.log, "f_x", t0, t1) <= 1e-6);
  CHECK(hybrid_test::maxAbs(run.log, "f_y", t0, t1) <= 1e-6);
  CHECK(hybrid_test::maxAbs(run.log, "m_z", t0, t1) <= 1e-9);
  CHECK(sim::evaluateHybrid(task, run).expectations_ok);
}

}  // namespace

TEST_CASE("stylus: a sphere tip traces the contour with a constant normal force") {
  checkTrace(stylusTask());
}

TEST_CASE("stylus: a smaller tip pressed more lightly traces it too") {
  checkTrace(stylusTask({{"radius: 0.01, mass: 0.05", "radius: 0.005, mass: 0.02"},
                         {"f_z: -5, w_x", "f_z: -2, w_x"},
                         {"f_z: {rms: 0.25", "f_z: {rms: 0.1"}}));
}

TEST_CASE("a point contact needs a sphere payload, and a sphere makes only point contacts") {
  const auto refused = [](const scene_test::Edits& edits, const char* message) {
    try {
      stylusTask(edits);
      FAIL("accepted");
    } catch (const yaml::SpecError& e) {
      CHECK_THAT(e.what(), Catch::Contains(message));
    }
  };
  refused(
      {{"shape: sphere, radius: 0.01, mass: 0.05", "shape: cylinder, radius: 0.01, mass: 0.05"}},
      "needs a sphere payload");
  refused({{"contact: {type: point-on-plane}", "contact: {type: face-on-plane}"}},
          "a sphere payload makes a point contact");
  refused({{"mass: 0.05,", "mass: 0.05, height: 0.02,"}}, "a sphere payload has no height");
}
