// The environments of the contact models (issue 14, sim/environment.hpp): the scene's options
// pick one class per model, and each answers for its own model only (a plane moves, a crank holds
// the payload, a hole touches the peg's side); a plane's ground truth is the manifolds' impulses.
#include "taskframe/sim/environment.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <catch2/catch.hpp>

#include "taskframe/sim/cylinder_scene.hpp"

using namespace taskframe;

TEST_CASE("each contact model's options make its own environment") {
  sim::World world(Eigen::Vector3d(0, 0, -9.81));
  sim::CylinderSceneOptions plane;
  const auto on_plane = sim::makeEnvironment(world, plane);
  CHECK(on_plane->setPlaneHeight(0.01));
  CHECK_FALSE(on_plane->holdsPayload());
  CHECK_FALSE(on_plane->touchesPayloadSide());

  sim::CylinderSceneOptions hole = plane;
  hole.hole = sim::CylinderSceneOptions::Hole{};
  hole.hole->radius = 0.01;
  hole.hole->depth = 0.05;
  const auto in_hole = sim::makeEnvironment(world, hole);
  CHECK_FALSE(in_hole->setPlaneHeight(0.01));  // no plane to move
  CHECK(in_hole->touchesPayloadSide());
  CHECK_FALSE(in_hole->holdsPayload());

  sim::CylinderSceneOptions crank = plane;
  crank.crank = sim::CylinderSceneOptions::Crank{};
  const auto on_crank = sim::makeEnvironment(world, crank);
  CHECK(on_crank->holdsPayload());
  CHECK_FALSE(on_crank->setPlaneHeight(0.01));
}

TEST_CASE("a box resting on the plane: the ground truth is its weight, at its centre") {
  // A 2 kg box on the horizontal plane, at rest after a few hundred steps: the plane carries its
  // weight, f_z = −m g (the box's force on the plane), and no moment about the box's centre line.
  sim::World world(Eigen::Vector3d(0, 0, -9.81), {.dt = 0.001, .solver_iterations = 50});
  sim::CylinderSceneOptions options;
  const auto plane = sim::makeEnvironment(world, options);
  auto* shape = world.keep(std::make_unique<btBoxShape>(btVector3(0.05, 0.05, 0.02)));
  const double m = 2.0;
  btVector3 inertia;
  shape->calculateLocalInertia(m, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(m, nullptr, shape, inertia);
  info.m_startWorldTransform.setIdentity();
  info.m_startWorldTransform.setOrigin(btVector3(0.3, 0.1, 0.02));
  btRigidBody* box = world.keep(std::make_unique<btRigidBody>(info));
  world.addRigidBody(box, sim::kGroupPayload, sim::kGroupEnvironment);
  for (int k = 0; k < 500; ++k) world.step();
  sim::PayloadState payload;
  payload.body = box;
  const Eigen::Vector3d centre(0.3, 0.1, 0.0);
  const sim::ContactWrench c = plane->contact(payload, centre);
  INFO("f = " << c.force_world.transpose() << ", m = " << c.moment_world.transpose());
  CHECK(c.points >= 3);
  CHECK(c.force_world.z() == Approx(-m * 9.81).epsilon(1e-3));
  CHECK(c.force_world.head<2>().norm() <= 1e-6);
  CHECK(c.moment_world.norm() <= 1e-3 * m * 9.81 * 0.05);
  CHECK((c.cop_world - centre).head<2>().norm() <= 1e-3);
  world.dynamicsWorld().removeRigidBody(box);
}
