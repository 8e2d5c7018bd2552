// The controller's payload model (control/gripped_payload.hpp, `controller.model.payload`): each
// field given as a value or relative to the plant's. Expected values: the solid cylinder's
// moments of inertia in closed form (I_xx = m (3 r² + h²)/12, I_zz = m r²/2).
#include "taskframe/control/gripped_payload.hpp"

#include <catch2/catch.hpp>

using namespace taskframe;

namespace {

task::SceneSettings::Payload plantPayload() {
  task::SceneSettings::Payload p;
  p.radius = 0.04;
  p.height = 0.12;
  p.mass = 0.8;
  return p;
}

Eigen::Matrix3d cylinderInertia(double m, double r, double h) {
  return Eigen::Vector3d(m * (3 * r * r + h * h) / 12, m * (3 * r * r + h * h) / 12, m * r * r / 2)
      .asDiagonal();
}

}  // namespace

TEST_CASE("the controller's payload relative to the plant's: mass, inertia and COM error") {
  const task::SceneSettings::Payload plant = plantPayload();
  task::ControllerSettings::ModelPayload model;
  SECTION("nothing set: the plant's solid cylinder") {
    const control::GrippedPayload p = control::modelPayload(plant, model);
    CHECK(p.inertial.mass == 0.8);
    CHECK(p.inertial.inertia.isApprox(cylinderInertia(0.8, 0.04, 0.12), 1e-15));
    CHECK(p.inertial.com.isZero());
  }
  SECTION("mass_scale alone: the solid of the scaled mass") {
    model.mass_scale = 1.5;
    const control::GrippedPayload p = control::modelPayload(plant, model);
    CHECK(p.inertial.mass == Approx(1.2).epsilon(1e-15));
    CHECK(p.inertial.inertia.isApprox(cylinderInertia(1.2, 0.04, 0.12), 1e-14));
  }
  SECTION("inertia_scale scales the plant's moments, whatever the model's mass") {
    model.mass_scale = 1.5;
    model.inertia_scale = 0.7;
    const control::GrippedPayload p = control::modelPayload(plant, model);
    CHECK(p.inertial.mass == Approx(1.2).epsilon(1e-15));
    CHECK(p.inertial.inertia.isApprox(0.7 * cylinderInertia(0.8, 0.04, 0.12), 1e-14));
  }
  SECTION("com_offset moves the plant's centre of mass") {
    model.com_offset = Eigen::Vector3d(0.01, -0.002, 0.003);
    const control::GrippedPayload p = control::modelPayload(plant, model);
    CHECK(p.inertial.com == Eigen::Vector3d(0.01, -0.002, 0.003));
    CHECK(p.inertial.mass == 0.8);
  }
  SECTION("absolute values still work") {
    model.mass = 0.4;
    model.com = Eigen::Vector3d(0, 0, 0.01);
    model.inertia = Eigen::Vector3d(1e-3, 2e-3, 5e-4);
    const control::GrippedPayload p = control::modelPayload(plant, model);
    CHECK(p.inertial.mass == 0.4);
    CHECK(p.inertial.com == Eigen::Vector3d(0, 0, 0.01));
    CHECK(p.inertial.inertia == Eigen::Matrix3d(Eigen::Vector3d(1e-3, 2e-3, 5e-4).asDiagonal()));
  }
}
