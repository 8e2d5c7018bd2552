#include "taskframe/sim/joint_friction.hpp"

#include "taskframe/dynamics/crba.hpp"

namespace taskframe::sim {

JointFriction::JointFriction(const model::RobotModel& arm, const Eigen::VectorXd& b)
    : arm_(arm),
      ws_(arm),
      b_(b),
      active_(b_.size() == arm.dof() && (b_.array() > 0).any()),
      M_plus_dtB_(arm.dof(), arm.dof()),
      ldlt_(arm.dof()),
      Mqd_(arm.dof()),
      tau_(Eigen::VectorXd::Zero(arm.dof())) {}

const Eigen::VectorXd& JointFriction::torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                             double dt) {
  if (!active_) return tau_;
  const Eigen::MatrixXd& M = dynamics::crba(arm_, ws_, q);
  M_plus_dtB_ = M;
  M_plus_dtB_.diagonal() += dt * b_;
  Mqd_.noalias() = M * qd;
  ldlt_.compute(M_plus_dtB_);
  tau_ = ldlt_.solve(Mqd_);     // q̇⁺ = (M + dt B)⁻¹ M q̇
  tau_.array() *= -b_.array();  // τ_f = −B q̇⁺
  return tau_;
}

}  // namespace taskframe::sim
