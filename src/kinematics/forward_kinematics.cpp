#include "taskframe/kinematics/forward_kinematics.hpp"

namespace taskframe::kinematics {

Eigen::Isometry3d jointMotion(const model::Body& body, double theta) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (body.type == model::JointType::kRevolute) {
    motion.linear() = Eigen::AngleAxisd(theta, body.axis).toRotationMatrix();
  } else {
    motion.translation() = body.axis * theta;
  }
  return motion;
}

void forwardKinematics(const model::RobotModel& model, model::Workspace& ws,
                       const Eigen::VectorXd& q) {
  if (model.usesJointCoordinates()) {
    ws.theta = q;
  } else {
    ws.theta.noalias() = model.theta_from_q * q;
  }
  for (int i = 0; i < model.dof(); ++i) {
    const model::Body& body = model.bodies[i];
    ws.T_parent_body[i] = body.T_parent_joint * jointMotion(body, ws.theta[i]);
    ws.T_world_body[i] = i == 0 ? ws.T_parent_body[i] : ws.T_world_body[i - 1] * ws.T_parent_body[i];
  }
}

Eigen::Isometry3d linkPose(const model::RobotModel& model, const model::Workspace& ws, int body) {
  return ws.T_world_body[body] * model.bodies[body].T_joint_link;
}

Eigen::Isometry3d toolPose(const model::RobotModel& model, const model::Workspace& ws) {
  return ws.T_world_body.back() * model.T_last_tool;
}

}  // namespace taskframe::kinematics
