#pragma once
/// @file The Bullet scene every simulation runs in: a btMultiBodyDynamicsWorld (double precision,
/// checked at construction) stepped with a fixed step of exactly dt (docs/bullet-notes.md: one
/// internal substep per `stepSimulation(dt, 0)` call; torques and external forces are applied
/// during that substep and cleared after it).
///
/// Ownership: the World owns Bullet's broadphase, dispatcher, solver and the world itself. Bodies,
/// shapes and constraints that other code adds stay owned by that code and must be removed from
/// the world (or outlive it) before the World is destroyed; RobotBody does so in its destructor.
/// `keep()` hands simple objects (shapes, rigid bodies) to the World for the scene's lifetime.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "taskframe/model/robot_model.hpp"

class btMultiBodyDynamicsWorld;
class btCollisionObject;
class btRigidBody;
class btBroadphaseInterface;
class btCollisionDispatcher;
class btDefaultCollisionConfiguration;
class btMultiBodyConstraintSolver;

namespace taskframe::sim {

/// Broadphase collision groups (bit flags) for the scene parts of taskframe tasks. A pair
/// (a, b) is tested only if (a.group & b.mask) && (b.group & a.mask) (Bullet's
/// btOverlapFilterCallback default). docs/bullet-notes.md: setIgnoreCollisionCheck does not stop a
/// multibody link from colliding, these bits do.
enum CollisionGroup : int {
  kGroupRobot = 1 << 0,        ///< robot link colliders
  kGroupEnvironment = 1 << 1,  ///< static planes, tables, walls
  kGroupPayload = 1 << 2,      ///< objects carried or pushed by the robot
  kGroupTool = 1 << 3,         ///< a tool or sensor body rigidly attached to the flange
  kGroupAll = -1,
};

/// The mask that collides with everything except the given groups.
constexpr int collideWithAllBut(int groups) { return ~groups; }

struct WorldOptions {
  double dt = 0.001;           ///< s, the fixed step
  int solver_iterations = 10;  ///< multibody constraint solver (PGS) iterations per step
  /// Contact error reduction (Bullet's m_erp2, Baumgarte): the fraction of a contact's
  /// penetration corrected per step, in (0, 1]; Bullet's default.
  double contact_erp = 0.2;
};

class World {
 public:
  /// A world with the given gravity (m/s², world axes).
  World(const Eigen::Vector3d& gravity_world, const WorldOptions& options = {});
  /// A world with the robot model's gravity; the robot's base frame is the world frame.
  explicit World(const model::RobotModel& robot, const WorldOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Advances the scene by exactly dt (one internal substep). Apply torques before each call.
  void step();

  double dt() const { return options_.dt; }
  /// s, simulated time since construction (steps × dt).
  double time() const { return static_cast<double>(steps_) * options_.dt; }
  long steps() const { return steps_; }

  int solverIterations() const { return options_.solver_iterations; }
  void setSolverIterations(int iterations);

  Eigen::Vector3d gravity() const { return gravity_world_; }

  /// The underlying Bullet world, for the scene's other parts (planes, payloads, constraints).
  btMultiBodyDynamicsWorld& dynamicsWorld() { return *world_; }
  const btMultiBodyDynamicsWorld& dynamicsWorld() const { return *world_; }

  /// Adds a collision object / rigid body with explicit group and mask bits.
  void addCollisionObject(btCollisionObject* object, int group, int mask);
  void addRigidBody(btRigidBody* body, int group, int mask);

  /// Keeps `object` alive as long as the World (shapes, motion states, bodies created for the
  /// scene). Objects kept are destroyed after the Bullet world, so anything added to the world
  /// may be kept here. Returns the raw pointer.
  template <class T>
  T* keep(std::unique_ptr<T> object) {
    T* raw = object.get();
    kept_.push_back(std::shared_ptr<void>(std::move(object)));
    return raw;
  }

 private:
  void build();

  Eigen::Vector3d gravity_world_;
  WorldOptions options_;
  long steps_ = 0;
  // Declared first so it is destroyed last, after the world that may point into it.
  std::vector<std::shared_ptr<void>> kept_;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
};

}  // namespace taskframe::sim
