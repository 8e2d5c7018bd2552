#pragma once
/// @file What each contact model puts around the gripped payload (issue 14), one class per
/// model: the plane (face-on-plane, point-on-plane; tilted, with friction, compliant), the block
/// with a hole (peg-in-hole) and the crank (revolute-crank). Each adds its bodies to the world,
/// puts its constraint on the payload, measures the ground truth of what the payload applies to
/// it, draws itself in the replay, and says where the payload starts. CylinderScene owns one
/// (makeEnvironment).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "taskframe/sim/contact_wrench.hpp"
#include "taskframe/sim/world.hpp"
#include "taskframe/task/hybrid_task.hpp"

class btCollisionShape;
class btRigidBody;

namespace taskframe::sim {

struct CylinderSceneOptions;
class ReplayRecorder;

/// The payload as the environment's ground truth needs it, after a step.
struct PayloadState {
  const btRigidBody* body = nullptr;
  Eigen::Isometry3d T_world_payload = Eigen::Isometry3d::Identity();  ///< centre, payload axes
  Eigen::Vector3d p_world_base = Eigen::Vector3d::Zero();  ///< base centre (a sphere's pole)
};

class Environment {
 public:
  virtual ~Environment() = default;
  /// After the payload is welded to the flange: the environment's constraint on it (a hinge).
  virtual void attach(btRigidBody& /*payload*/) {}
  /// What the payload applied to the environment in the last step (world axes), moments about
  /// `p_world_o` (the task origin at the pre-step pose).
  virtual ContactWrench contact(const PayloadState& payload,
                                const Eigen::Vector3d& p_world_o) const = 0;
  /// The environment carries the payload at rest, not the flange alone (a crank).
  virtual bool holdsPayload() const { return false; }
  /// The payload collides through rings of spheres up its side too, not its base alone.
  virtual bool touchesPayloadSide() const { return false; }
  /// Moves a plane along its normal to world height `height` (m; the plane-drop fault). False:
  /// the environment has no plane.
  virtual bool setPlaneHeight(double /*height*/) { return false; }
  /// Draws itself in the replay, given the payload's start pose and its base point (payload
  /// frame). Returns the replay body that follows the payload (−1: none).
  virtual int draw(ReplayRecorder& replay, const Eigen::Isometry3d& T_world_payload_start,
                   const Eigen::Vector3d& p_payload_base) const = 0;
};

/// Where the payload's base frame (base centre, payload axes) starts, world. Plane: `clearance`
/// above the path start (or the origin), x along the path's initial tangent. Hole: `clearance`
/// above the mouth, `misalignment` off the axis along the task's x and y. Crank: the handle's
/// base on the crank arm, `radius` from the axle along the task's x.
Eigen::Isometry3d startPose(const task::HybridTask& task, double clearance);

/// The scene's environment from the task: a hole, a crank, or (neither) the plane.
void addEnvironment(const task::HybridTask& task, CylinderSceneOptions& options);

/// The environment `options` describe: a hole, a crank, or (neither) the plane. Adds its bodies
/// to `world` (which must outlive it).
std::unique_ptr<Environment> makeEnvironment(World& world, const CylinderSceneOptions& options);

/// A static environment body of `shape` at `T_world` (world), Coulomb coefficient `friction`, in
/// the world: it collides with the groups `collides_with` (by default the payload and the arm).
btRigidBody* addStaticBody(World& world, btCollisionShape* shape, const Eigen::Isometry3d& T_world,
                           double friction,
                           int collides_with = kGroupPayload | kGroupRobot | kGroupTool);

/// What the payload applied through its contact points in the last step (the manifolds' normal
/// and friction impulses over dt), moments about `p_world_o`, and the centre of pressure.
ContactWrench manifoldWrench(const World& world, const btRigidBody& payload,
                             const Eigen::Vector3d& p_world_o);

}  // namespace taskframe::sim
