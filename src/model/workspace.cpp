#include "taskframe/model/workspace.hpp"

namespace taskframe::model {

Workspace::Workspace(const RobotModel& model)
    : theta(Eigen::VectorXd::Zero(model.dof())),
      theta_dot(Eigen::VectorXd::Zero(model.dof())),
      theta_ddot(Eigen::VectorXd::Zero(model.dof())),
      tau_theta(Eigen::VectorXd::Zero(model.dof())),
      T_parent_body(model.dof(), Eigen::Isometry3d::Identity()),
      T_world_body(model.dof(), Eigen::Isometry3d::Identity()),
      omega(model.dof(), Eigen::Vector3d::Zero()),
      omega_dot(model.dof(), Eigen::Vector3d::Zero()),
      velocity(model.dof(), Eigen::Vector3d::Zero()),
      acceleration(model.dof(), Eigen::Vector3d::Zero()),
      force(model.dof(), Eigen::Vector3d::Zero()),
      moment(model.dof(), Eigen::Vector3d::Zero()),
      subspace_world(model.dof(), Eigen::Matrix<double, 6, 1>::Zero()),
      tau(Eigen::VectorXd::Zero(model.dof())),
      qdd(Eigen::VectorXd::Zero(model.dof())),
      M(Eigen::MatrixXd::Zero(model.dof(), model.dof())),
      M_theta(Eigen::MatrixXd::Zero(model.dof(), model.dof())),
      M_scratch(Eigen::MatrixXd::Zero(model.dof(), model.dof())),
      jacobian(Eigen::MatrixXd::Zero(6, model.dof())),
      llt(model.dof()) {}

}  // namespace taskframe::model
