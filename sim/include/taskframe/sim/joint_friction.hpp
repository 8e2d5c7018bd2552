#pragma once
/// @file The plant's viscous joint friction τ_f = −B q̇ (`scene.joint_friction`), which the
/// controller's model does not have.
///
/// Applied as an explicit torque −B q̇ₖ, the friction of a joint with a small inertia I makes the
/// step itself unstable once b dt / I > 2 (the UR5e's last joint with a light payload:
/// I ≈ 1.3e-4 kg·m², so b = 0.3 N·m·s/rad at dt = 1 ms): the torque then reverses the velocity by
/// more than it had, and the joint diverges in a few milliseconds, which no real friction does.
/// The term is integrated backward (implicit Euler on the damping alone, as for stiff damping
/// forces in Baraff & Witkin 1998, "Large steps in cloth simulation", §4):
///   M (q̇⁺ − q̇)/dt = −B q̇⁺  ⇒  τ_f = −B q̇⁺ = −B (M + dt B)⁻¹ M q̇,
/// which is −B q̇ to first order in dt B M⁻¹ and never reverses a velocity. M is the plant's arm
/// from the robot file without the payload (a separate welded body, which may slip): the
/// friction is never overstated.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"

namespace taskframe::sim {

class JointFriction {
 public:
  /// `b`: N·m·s/rad (N·s/m on prismatic joints), one per joint (the task reader expands a single
  /// coefficient); empty: none.
  JointFriction(const model::RobotModel& arm, const Eigen::VectorXd& b);

  bool active() const { return active_; }
  /// τ_f (robot coordinates) for the next step of `dt` seconds from (q, q̇). Allocates nothing.
  const Eigen::VectorXd& torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double dt);

 private:
  const model::RobotModel& arm_;
  model::Workspace ws_;
  Eigen::VectorXd b_;
  bool active_ = false;
  Eigen::MatrixXd M_plus_dtB_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  Eigen::VectorXd Mqd_, tau_;
};

}  // namespace taskframe::sim
