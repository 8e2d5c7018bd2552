#include "taskframe/kinematics/jacobian.hpp"

#include "taskframe/kinematics/forward_kinematics.hpp"

namespace taskframe::kinematics {
namespace {

/// Jacobian columns in θ for a point given in body `body`'s joint frame, then mapped to q, at the
/// poses in ws.
const Eigen::MatrixXd& jacobianAtJointFramePoint(const model::RobotModel& model,
                                                 model::Workspace& ws, int body,
                                                 const Eigen::Vector3d& point_joint) {
  const Eigen::Vector3d p_world = ws.T_world_body[body] * point_joint;
  ws.jacobian.setZero();
  // Column j: [z_j × (p − o_j); z_j] for revolute, [z_j; 0] for prismatic (Siciliano eq. 3.30).
  for (int j = 0; j <= body; ++j) {
    const Eigen::Vector3d z = ws.T_world_body[j].linear() * model.bodies[j].axis;
    if (model.bodies[j].type == model::JointType::kRevolute) {
      ws.jacobian.col(j).head<3>() = z.cross(p_world - ws.T_world_body[j].translation());
      ws.jacobian.col(j).tail<3>() = z;
    } else {
      ws.jacobian.col(j).head<3>() = z;
    }
  }
  if (!model.usesJointCoordinates()) {
    // J_q = J_θ A, done in place column by column (A is lower bidiagonal: no aliasing issue
    // when going left to right, since column j of J_q needs columns ≥ j of J_θ).
    const Eigen::MatrixXd& A = model.theta_from_q;
    for (int j = 0; j < model.dof(); ++j) {
      Eigen::Matrix<double, 6, 1> column = Eigen::Matrix<double, 6, 1>::Zero();
      for (int i = j; i < model.dof(); ++i) column += ws.jacobian.col(i) * A(i, j);
      ws.jacobian.col(j) = column;
    }
  }
  return ws.jacobian;
}

/// J̇ q̇ for a point given in body `body`'s joint frame, at the poses in ws.
spatial::Vector6d jdotQdotAtJointFramePoint(const model::RobotModel& model, model::Workspace& ws,
                                            const Eigen::VectorXd& qd, int body,
                                            const Eigen::Vector3d& point_joint) {
  if (model.usesJointCoordinates()) {
    ws.theta_dot = qd;
  } else {
    ws.theta_dot.noalias() = model.theta_from_q * qd;
  }
  ws.theta_ddot.setZero();
  linkVelocitiesAndAccelerations(model, ws, false);
  const Eigen::Vector3d& w = ws.omega[body];
  const Eigen::Vector3d a_point =
      ws.acceleration[body] + ws.omega_dot[body].cross(point_joint) + w.cross(w.cross(point_joint));
  const Eigen::Matrix3d& R = ws.T_world_body[body].linear();
  spatial::Vector6d out;
  out << R * a_point, R * ws.omega_dot[body];
  return out;
}

}  // namespace

const Eigen::MatrixXd& pointJacobian(const model::RobotModel& model, model::Workspace& ws,
                                     const Eigen::VectorXd& q, int body,
                                     const Eigen::Vector3d& point_link) {
  forwardKinematics(model, ws, q);
  return pointJacobianAtPose(model, ws, body, point_link);
}

const Eigen::MatrixXd& pointJacobianAtPose(const model::RobotModel& model, model::Workspace& ws,
                                           int body, const Eigen::Vector3d& point_link) {
  return jacobianAtJointFramePoint(model, ws, body, model.bodies[body].T_joint_link * point_link);
}

const Eigen::MatrixXd& toolJacobian(const model::RobotModel& model, model::Workspace& ws,
                                    const Eigen::VectorXd& q) {
  forwardKinematics(model, ws, q);
  return jacobianAtJointFramePoint(model, ws, model.dof() - 1, model.T_last_tool.translation());
}

spatial::Vector6d pointJdotQdot(const model::RobotModel& model, model::Workspace& ws,
                                const Eigen::VectorXd& q, const Eigen::VectorXd& qd, int body,
                                const Eigen::Vector3d& point_link) {
  forwardKinematics(model, ws, q);
  return pointJdotQdotAtPose(model, ws, qd, body, point_link);
}

spatial::Vector6d pointJdotQdotAtPose(const model::RobotModel& model, model::Workspace& ws,
                                      const Eigen::VectorXd& qd, int body,
                                      const Eigen::Vector3d& point_link) {
  return jdotQdotAtJointFramePoint(model, ws, qd, body,
                                   model.bodies[body].T_joint_link * point_link);
}

spatial::Vector6d toolJdotQdot(const model::RobotModel& model, model::Workspace& ws,
                               const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  forwardKinematics(model, ws, q);
  return jdotQdotAtJointFramePoint(model, ws, qd, model.dof() - 1, model.T_last_tool.translation());
}

}  // namespace taskframe::kinematics
