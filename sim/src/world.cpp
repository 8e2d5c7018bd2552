#include "taskframe/sim/world.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <stdexcept>

#include "taskframe/sim/precision.hpp"

namespace taskframe::sim {

World::World(const Eigen::Vector3d& gravity_world, const WorldOptions& options)
    : gravity_world_(gravity_world), options_(options) {
  build();
}

World::World(const model::RobotModel& robot, const WorldOptions& options)
    : gravity_world_(robot.gravity), options_(options) {
  build();
}

void World::build() {
  requireDoublePrecisionBullet();
  if (!(options_.dt > 0)) throw std::invalid_argument("World: dt must be positive");
  if (options_.solver_iterations < 1) {
    throw std::invalid_argument("World: solver_iterations must be at least 1");
  }
  if (!(options_.contact_erp > 0 && options_.contact_erp <= 1))
    throw std::invalid_argument("World: contact_erp must be in (0, 1]");
  configuration_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(configuration_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btMultiBodyConstraintSolver>();
  world_ = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                      solver_.get(), configuration_.get());
  world_->setGravity(btVector3(gravity_world_.x(), gravity_world_.y(), gravity_world_.z()));
  world_->getSolverInfo().m_numIterations = options_.solver_iterations;
  world_->getSolverInfo().m_erp2 = options_.contact_erp;
  // Coulomb friction along the slip direction: btMultiBodyDynamicsWorld turns on a second
  // friction row per contact point, orthogonal to the slip and clamped on its own to μ f_n, so a
  // sliding contact also sticks sideways and the friction force reaches √2 μ f_n (a box, not
  // Coulomb's cone). One row along the pre-step slip velocity is Coulomb's law for a sliding
  // contact (docs/bullet-notes.md, "Friction").
  world_->getSolverInfo().m_solverMode &= ~SOLVER_USE_2_FRICTION_DIRECTIONS;
}

World::~World() {
  // The Bullet world first (it unregisters its objects' broadphase proxies), then its parts.
  world_.reset();
  solver_.reset();
  broadphase_.reset();
  dispatcher_.reset();
  configuration_.reset();
}

void World::step() {
  // maxSubSteps = 0: one internal step of exactly dt, no interpolation (docs/bullet-notes.md).
  world_->stepSimulation(options_.dt, 0, options_.dt);
  ++steps_;
}

void World::setSolverIterations(int iterations) {
  if (iterations < 1) throw std::invalid_argument("World: solver_iterations must be at least 1");
  options_.solver_iterations = iterations;
  world_->getSolverInfo().m_numIterations = iterations;
}

void World::addCollisionObject(btCollisionObject* object, int group, int mask) {
  world_->addCollisionObject(object, group, mask);
}

void World::addRigidBody(btRigidBody* body, int group, int mask) {
  world_->addRigidBody(body, group, mask);
}

}  // namespace taskframe::sim
