#pragma once
/// @file The scene of the exam's Exercise 3 in Bullet: a plane (friction 0 by default) at the
/// task's height and the payload cylinder as a separate rigid body welded to the robot's flange
/// with a btMultiBodyFixedConstraint, whose impulses are an exact wrist force/torque sensor
/// (docs/bullet-notes.md, "Force/torque sensing"). The flange–payload pair is filtered out of the
/// collision pipeline with group/mask bits.
///
/// The base contact: a ring of small spheres at the base rim (the notes' measured quiet option:
/// persistent points, no expiring-point noise), so the base touches the plane on a regular
/// polygon — a real full-face contact whose centre of pressure and moments are meaningful. The
/// payload's collision shape is only that ring; its inertia is the solid cylinder's.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "taskframe/sim/contact_wrench.hpp"
#include "taskframe/sim/robot_body.hpp"
#include "taskframe/sim/world.hpp"

class btRigidBody;
class btMultiBodyFixedConstraint;
class btCompoundShape;

namespace taskframe::sim {

struct CylinderSceneOptions {
  double plane_height = 0;    ///< m, world z of the plane
  double plane_friction = 0;  ///< Coulomb coefficient of the plane (Bullet multiplies both)
  double radius = 0.04;       ///< m
  double height = 0.12;       ///< m
  double mass = 0.8;          ///< kg
  /// Payload frame (centre, z = cylinder axis) in the tool frame; the base in contact is the
  /// face at z = −height/2.
  Eigen::Isometry3d T_tool_payload = Eigen::Isometry3d::Identity();
  int ring_spheres = 8;          ///< spheres on the base rim (≥ 3)
  double sphere_radius = 0.002;  ///< m
};

class CylinderScene {
 public:
  /// Adds the plane and the payload to `world` and welds the payload to `robot`'s flange at the
  /// robot's current pose. Both must outlive the scene.
  CylinderScene(World& world, RobotBody& robot, const CylinderSceneOptions& options);
  ~CylinderScene();
  CylinderScene(const CylinderScene&) = delete;
  CylinderScene& operator=(const CylinderScene&) = delete;

  /// Puts the payload at its welded pose, at rest (after robot.setState with q̇ = 0).
  void placePayloadAtWeld();

  /// After a step: the wrench [f; m] the payload applied to the flange, tool axes, moment about
  /// the tool origin (N, N·m). Exact up to the solver's convergence.
  Eigen::Matrix<double, 6, 1> weldWrenchTool() const;

  /// After a step: the base contact, with moments about `p_world_base` (the base centre at the
  /// pre-step pose; the manifold points are from the collision pass before the solve).
  ContactWrench contact(const Eigen::Vector3d& p_world_base) const;

  /// The payload's pose (centre, payload axes) and its twist [v; ω] at `p_world` (world axes).
  Eigen::Isometry3d payloadPose() const;
  Eigen::Matrix<double, 6, 1> payloadTwistAt(const Eigen::Vector3d& p_world) const;
  /// The base centre (world) at the payload's current pose.
  Eigen::Vector3d baseCenter() const;

  /// Moves the plane to world height `height` (m), e.g. for the plane-drop fault.
  void setPlaneHeight(double height);
  double planeHeight() const { return plane_height_; }
  /// A force (N, world) on the payload's centre during the next step only.
  void pushPayload(const Eigen::Vector3d& f_world);

  const CylinderSceneOptions& options() const { return options_; }
  btRigidBody* payloadBody() { return payload_; }

 private:
  World& world_;
  RobotBody& robot_;
  CylinderSceneOptions options_;
  double plane_height_;
  btRigidBody* plane_ = nullptr;
  btRigidBody* payload_ = nullptr;
  std::unique_ptr<btMultiBodyFixedConstraint> weld_;
  Eigen::Isometry3d T_lastcom_tool_;
};

}  // namespace taskframe::sim
