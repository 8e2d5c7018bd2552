#include "taskframe/dynamics/rnea.hpp"

#include "taskframe/kinematics/forward_kinematics.hpp"

namespace taskframe::dynamics {

const Eigen::VectorXd& rnea(const model::RobotModel& model, model::Workspace& ws,
                            const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& qdd, bool with_gravity) {
  kinematics::forwardKinematics(model, ws, q);
  return rneaAtPose(model, ws, qd, qdd, with_gravity);
}

const Eigen::VectorXd& rneaAtPose(const model::RobotModel& model, model::Workspace& ws,
                                  const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                  bool with_gravity) {
  if (model.usesJointCoordinates()) {
    ws.theta_dot = qd;
    ws.theta_ddot = qdd;
  } else {
    ws.theta_dot.noalias() = model.theta_from_q * qd;
    ws.theta_ddot.noalias() = model.theta_from_q * qdd;
  }
  kinematics::linkVelocitiesAndAccelerations(model, ws, with_gravity);
  return backwardPass(model, ws);
}

const Eigen::VectorXd& backwardPass(const model::RobotModel& model, model::Workspace& ws) {
  // Siciliano et al., Robotics, eqs. 7.110–7.112: force and moment (about the body origin) that
  // the parent applies to body i, in body i's frame.
  const int n = model.dof();
  for (int i = n - 1; i >= 0; --i) {
    const model::Inertial& in = model.bodies[i].inertial;
    const Eigen::Vector3d& w = ws.omega[i];
    const Eigen::Vector3d a_com =
        ws.acceleration[i] + ws.omega_dot[i].cross(in.com) + w.cross(w.cross(in.com));
    ws.force[i] = in.mass * a_com;
    ws.moment[i] =
        in.inertia * ws.omega_dot[i] + w.cross(in.inertia * w) + in.com.cross(ws.force[i]);
    if (i + 1 < n) {
      const Eigen::Matrix3d& R = ws.T_parent_body[i + 1].linear();
      const Eigen::Vector3d f_child = R * ws.force[i + 1];
      ws.force[i] += f_child;
      ws.moment[i] += R * ws.moment[i + 1] + ws.T_parent_body[i + 1].translation().cross(f_child);
    }
    const Eigen::Vector3d& z = model.bodies[i].axis;
    ws.tau_theta[i] = model.bodies[i].type == model::JointType::kRevolute ? z.dot(ws.moment[i])
                                                                          : z.dot(ws.force[i]);
  }
  if (model.usesJointCoordinates()) {
    ws.tau = ws.tau_theta;
  } else {
    ws.tau.noalias() = model.theta_from_q.transpose() * ws.tau_theta;  // τ_q = Aᵀ τ_θ
  }
  return ws.tau;
}

}  // namespace taskframe::dynamics
