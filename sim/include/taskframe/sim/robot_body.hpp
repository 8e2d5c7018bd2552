#pragma once
/// @file A robot file's serial chain as a fixed-base btMultiBody: the plant of every simulation.
///
/// Conversion (Featherstone's articulated bodies as Bullet stores them): each link's Bullet
/// frame sits at the link's centre of mass with its principal axes (btMultiBody takes a diagonal
/// inertia), so the model's inertia I_c (joint-frame axes) is rotated, I_c = R diag(d) Rᵀ, and the
/// joint axis, the pivot offsets and the parent-to-child rotation are expressed in those frames.
/// The base frame is the world frame. Linear and angular damping are zero (Bullet's default is
/// 0.04), there is no joint friction, and colliders are off unless added with attachCollider().
///
/// Coordinates: Bullet integrates the joint variables θ; for `coordinates: absolute` robots
/// every accessor maps to the robot's q through θ = A q (q = A⁻¹ θ, τ_θ = A⁻ᵀ τ_q).
///
/// Bullet clamps every joint velocity to ±maxCoordinateVelocity (100 rad/s or m/s by default,
/// btMultiBody.cpp); RobotBodyOptions::max_coordinate_velocity changes that limit.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/sim/world.hpp"

class btMultiBody;
class btCollisionShape;
class btMultiBodyLinkCollider;

namespace taskframe::sim {

struct RobotBodyOptions {
  double max_coordinate_velocity = 100;  ///< rad/s or m/s, Bullet's clamp per joint
};

class RobotBody {
 public:
  /// Builds the multibody from `robot` and adds it to `world` (which must outlive this object).
  /// The robot starts at q = 0, q̇ = 0.
  RobotBody(World& world, const model::RobotModel& robot, const RobotBodyOptions& options = {});
  ~RobotBody();
  RobotBody(const RobotBody&) = delete;
  RobotBody& operator=(const RobotBody&) = delete;

  int dof() const { return dof_; }
  const model::RobotModel& model() const { return robot_; }

  /// Sets positions and velocities (robot coordinates q, q̇) and updates the link poses and any
  /// collider transforms (docs/bullet-notes.md: forwardKinematics +
  /// updateCollisionObjectWorldTransforms).
  void setState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

  /// Joint torques/forces τ (robot coordinates, N·m or N) for the next World::step() only; Bullet
  /// clears them after the step. Call before every step. Allocates nothing.
  void applyTorques(const Eigen::VectorXd& tau);

  /// q and q̇ in the robot's coordinates. The out-parameter forms allocate nothing.
  Eigen::VectorXd jointPositions() const;
  Eigen::VectorXd jointVelocities() const;
  void jointPositions(Eigen::VectorXd& q) const;
  void jointVelocities(Eigen::VectorXd& qd) const;

  /// Bullet's own forward dynamics at the current state (articulated-body algorithm,
  /// btMultiBody::computeAccelerationsArticulatedBodyAlgorithmMultiDof with dt = 0, so nothing is
  /// integrated): q̈ for torques τ under the world's gravity, robot coordinates. Clears any
  /// torques or forces already applied for the next step.
  Eigen::VectorXd forwardDynamics(const Eigen::VectorXd& tau);

  /// World pose of body i's Bullet link frame (COM, principal axes).
  Eigen::Isometry3d comFramePose(int body) const;
  /// World pose of body i's joint frame (the model's internal frame,
  /// kinematics::forwardKinematics).
  Eigen::Isometry3d jointFramePose(int body) const;
  /// World pose of body i's file link frame (the DH frame for `dh:` robots), as
  /// kinematics::linkPose.
  Eigen::Isometry3d linkPose(int body) const;
  /// World pose of the tool frame (the flange), as kinematics::toolPose.
  Eigen::Isometry3d toolPose() const;
  /// Constant pose of body i's joint frame in its Bullet link (COM) frame: to attach things to a
  /// link given in the model's frames (e.g. T_com_tool = T_com_joint(last) * T_last_tool).
  const Eigen::Isometry3d& T_com_joint(int body) const { return T_com_joint_[body]; }
  /// The tool frame in the last link's Bullet (COM) frame.
  Eigen::Isometry3d T_lastcom_tool() const;

  /// The multibody and the Bullet link index of the last link (the flange's link).
  btMultiBody* multiBody() { return multibody_; }
  const btMultiBody* multiBody() const { return multibody_; }
  int lastLinkIndex() const { return dof_ - 1; }

  /// Gives link `body` a collider `shape` placed at T_joint_shape in the body's joint frame, in
  /// broadphase `group` with `mask`. The World keeps the shape alive. Returns the collider.
  btMultiBodyLinkCollider* attachCollider(int body, std::unique_ptr<btCollisionShape> shape,
                                          const Eigen::Isometry3d& T_joint_shape,
                                          int group = kGroupRobot,
                                          int mask = collideWithAllBut(kGroupRobot));

 private:
  void refreshPoses();

  World& world_;
  model::RobotModel robot_;
  int dof_ = 0;
  btMultiBody* multibody_ = nullptr;
  std::vector<Eigen::Isometry3d> T_com_joint_;  // body's joint frame in its COM frame
  Eigen::MatrixXd q_from_theta_;                // A⁻¹
  Eigen::MatrixXd tau_theta_from_tau_q_;        // A⁻ᵀ
  mutable Eigen::VectorXd theta_scratch_, tau_theta_scratch_;
  std::vector<btMultiBodyLinkCollider*> colliders_;
};

}  // namespace taskframe::sim
