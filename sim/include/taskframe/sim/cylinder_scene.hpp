#pragma once
/// @file The scenes of a gripped cylinder in Bullet (issues 4 and 14). The payload cylinder is a
/// separate rigid body welded to the robot's flange with a btMultiBodyFixedConstraint, whose
/// impulses are an exact wrist force/torque sensor (docs/bullet-notes.md, "Force/torque
/// sensing"); the flange–payload pair is filtered out of the collision pipeline with group/mask
/// bits. The environment, one class per contact model (sim/environment.hpp), is one of:
/// - a plane (the exam's Exercise 3; friction from the task): the payload collides through a ring
///   of small spheres at its base rim (the notes' measured quiet option: persistent points), so the
///   base touches the plane on a regular polygon whose centre of pressure is meaningful;
/// - a block with a round hole (peg-in-hole): walls, a 45° chamfer, a top plate and a floor made of
///   boxes; the peg collides through rings of spheres on its side and base;
/// - a crank (revolute-crank): the payload is the handle, hinged to the world about the crank's
///   axle (a btHingeConstraint whose motor models the axle's Coulomb friction); the hinge's
///   reaction is the ground truth.
/// The payload's inertia is always the solid cylinder's.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

#include "taskframe/sim/contact_wrench.hpp"
#include "taskframe/sim/environment.hpp"
#include "taskframe/sim/robot_body.hpp"
#include "taskframe/sim/world.hpp"

class btRigidBody;
class btMultiBodyFixedConstraint;
class btCompoundShape;

namespace taskframe::sim {

struct CylinderSceneOptions {
  double plane_height = 0;  ///< m, world z of the plane's point
  /// The plane's pose: its top face is the x–y plane, its normal z (identity at plane_height: a
  /// horizontal plane).
  Eigen::Isometry3d T_world_plane = Eigen::Isometry3d::Identity();
  double plane_friction = 0;  ///< Coulomb coefficient of the plane (Bullet multiplies both)
  double radius = 0.04;       ///< m
  double height = 0.12;       ///< m
  double mass = 0.8;          ///< kg
  bool sphere =
      false;  ///< a solid sphere of `radius` (collision: the sphere itself), not a cylinder
  /// Payload frame (centre, z = cylinder axis) in the tool frame; the base in contact is the
  /// face at z = −height/2.
  Eigen::Isometry3d T_tool_payload = Eigen::Isometry3d::Identity();
  int ring_spheres = 8;          ///< spheres on the base rim (≥ 3)
  double sphere_radius = 0.002;  ///< m
  bool plane = true;             ///< the plane is there (no hole, no crank)
  struct Hole {
    Eigen::Isometry3d T_world_hole = Eigen::Isometry3d::Identity();  ///< mouth centre, z out
    double radius = 0, depth = 0, chamfer = 0;                       ///< m
    int segments = 48;  ///< boxes around the wall (the hole's section is a regular polygon)
    /// A fitted pair (radius = the peg's): a cylindrical joint holds the peg on the axis, the
    /// walls let it through (sim/environment.hpp, the hole's environment).
    bool fitted = false;
  };
  struct Crank {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< m, world: a point of the axle
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< unit, world
    double friction_torque = 0;                        ///< N·m
  };
  std::optional<Hole> hole;
  std::optional<Crank> crank;
  /// N/m and N·s/m of the whole base on the plane (0: rigid); Bullet's contact stiffness and
  /// damping, shared equally by the ring's points.
  double plane_stiffness = 0, plane_damping = 0;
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
  /// the tool origin (N, N·m). Exact up to the solver's convergence. Before the first step: the
  /// static load of the payload hanging at rest (its weight at its centre of mass), unless a crank
  /// shares its support.
  Eigen::Matrix<double, 6, 1> weldWrenchTool() const;

  /// After a step: what the payload applied to the environment, with moments about `p_world_o`
  /// (the task origin at the pre-step pose; the manifold points are from the collision pass
  /// before the solve): the contact points' normal and friction impulses, or the crank hinge's
  /// reaction. The centre-of-pressure margin is the base ring's, on the plane only.
  ContactWrench contact(const Eigen::Vector3d& p_world_o) const;

  /// The payload's pose (centre, payload axes) and its twist [v; ω] at `p_world` (world axes).
  Eigen::Isometry3d payloadPose() const;
  Eigen::Matrix<double, 6, 1> payloadTwistAt(const Eigen::Vector3d& p_world) const;
  /// The base centre (world) at the payload's current pose (a sphere's lowest pole).
  Eigen::Vector3d baseCenter() const;
  /// The base centre (or pole) in the payload frame, m.
  Eigen::Vector3d basePoint() const;

  /// Moves the plane to world height `height` (m), e.g. for the plane-drop fault.
  /// (Moves it along its normal by height − planeHeight(); for a horizontal plane, to that z.)
  void setPlaneHeight(double height);
  double planeHeight() const { return plane_height_; }
  /// A force (N, world) on the payload's centre during the next step only.
  void pushPayload(const Eigen::Vector3d& f_world);

  /// The grasp lets go (the payload-slip fault): the weld leaves the world and the wrist
  /// sensor reads zero from then on; the payload is a free body on the plane.
  void releasePayload();
  bool payloadReleased() const { return released_; }
  /// A static box appears (the obstacle fault): centre `center` (world, m), edge lengths
  /// `size` (m), world axes. It collides with the payload and the arm.
  void addObstacle(const Eigen::Vector3d& center, const Eigen::Vector3d& size);

  const CylinderSceneOptions& options() const { return options_; }
  /// The contact model's environment (its ground truth, its drawing in the replay).
  const Environment& environment() const { return *environment_; }
  btRigidBody* payloadBody() { return payload_; }

 private:
  World& world_;
  RobotBody& robot_;
  CylinderSceneOptions options_;
  double plane_height_;
  std::unique_ptr<Environment> environment_;  // the contact model's bodies and ground truth
  btRigidBody* payload_ = nullptr;
  std::unique_ptr<btMultiBodyFixedConstraint> weld_;
  bool released_ = false;
  std::vector<btRigidBody*> obstacles_;
  Eigen::Isometry3d T_lastcom_tool_;
};

}  // namespace taskframe::sim
