#include "taskframe/dynamics/rnea.hpp"

#include "taskframe/kinematics/forward_kinematics.hpp"

namespace taskframe::dynamics {

void forwardPass(const model::RobotModel& model, model::Workspace& ws, bool with_gravity) {
  // Siciliano et al., Robotics, eqs. 7.107–7.109, with every vector in the body's own joint
  // frame. The base accelerating by −g puts gravity into every link at once.
  Eigen::Vector3d omega_parent = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_dot_parent = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_parent = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_parent =
      with_gravity ? Eigen::Vector3d(-model.gravity) : Eigen::Vector3d::Zero();
  for (int i = 0; i < model.dof(); ++i) {
    const model::Body& body = model.bodies[i];
    const Eigen::Matrix3d R_body_parent = ws.T_parent_body[i].linear().transpose();
    const Eigen::Vector3d& r = ws.T_parent_body[i].translation();  // parent origin → body origin
    const Eigen::Vector3d& z = body.axis;
    const double rate = ws.theta_dot[i];
    const double accel = ws.theta_ddot[i];

    const Eigen::Vector3d omega_in_body = R_body_parent * omega_parent;
    ws.velocity[i] = R_body_parent * (velocity_parent + omega_parent.cross(r));
    ws.acceleration[i] = R_body_parent * (acceleration_parent + omega_dot_parent.cross(r) +
                                          omega_parent.cross(omega_parent.cross(r)));
    if (body.type == model::JointType::kRevolute) {
      ws.omega[i] = omega_in_body + rate * z;
      ws.omega_dot[i] = R_body_parent * omega_dot_parent + accel * z + omega_in_body.cross(rate * z);
    } else {
      ws.omega[i] = omega_in_body;
      ws.omega_dot[i] = R_body_parent * omega_dot_parent;
      ws.velocity[i] += rate * z;
      ws.acceleration[i] += accel * z + 2.0 * ws.omega[i].cross(rate * z);
    }
    omega_parent = ws.omega[i];
    omega_dot_parent = ws.omega_dot[i];
    velocity_parent = ws.velocity[i];
    acceleration_parent = ws.acceleration[i];
  }
}

const Eigen::VectorXd& rnea(const model::RobotModel& model, model::Workspace& ws,
                            const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& qdd, bool with_gravity) {
  kinematics::forwardKinematics(model, ws, q);
  if (model.usesJointCoordinates()) {
    ws.theta_dot = qd;
    ws.theta_ddot = qdd;
  } else {
    ws.theta_dot.noalias() = model.theta_from_q * qd;
    ws.theta_ddot.noalias() = model.theta_from_q * qdd;
  }
  forwardPass(model, ws, with_gravity);

  // Backward pass, eqs. 7.110–7.112: force and moment (about the body origin) that the parent
  // applies to body i, in body i's frame.
  const int n = model.dof();
  for (int i = n - 1; i >= 0; --i) {
    const model::Inertial& in = model.bodies[i].inertial;
    const Eigen::Vector3d& w = ws.omega[i];
    const Eigen::Vector3d a_com =
        ws.acceleration[i] + ws.omega_dot[i].cross(in.com) + w.cross(w.cross(in.com));
    ws.force[i] = in.mass * a_com;
    ws.moment[i] = in.inertia * ws.omega_dot[i] + w.cross(in.inertia * w) + in.com.cross(ws.force[i]);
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
