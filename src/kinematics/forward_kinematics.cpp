#include "taskframe/kinematics/forward_kinematics.hpp"

#include <cmath>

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
    Eigen::Isometry3d& T = ws.T_parent_body[i];
    const Eigen::Matrix3d& R0 = body.T_parent_joint.linear();
    const double theta = ws.theta[i];
    if (body.type == model::JointType::kRevolute) {
      // T_parent_joint · Rot(axis, θ) with one sin/cos. About z (every DH joint) the product
      // only mixes two columns: R0 Rz(θ) = [c r0 + s r1, −s r0 + c r1, r2].
      const double s = std::sin(theta), c = std::cos(theta);
      const Eigen::Vector3d& a = body.axis;
      if (a.x() == 0 && a.y() == 0 && a.z() == 1) {
        T.linear().col(0) = c * R0.col(0) + s * R0.col(1);
        T.linear().col(1) = c * R0.col(1) - s * R0.col(0);
        T.linear().col(2) = R0.col(2);
      } else {
        // Rodrigues: R = c I + s [a]× + (1 − c) a aᵀ (Murray–Li–Sastry, eq. 2.14).
        Eigen::Matrix3d R = (1 - c) * a * a.transpose();
        R.diagonal().array() += c;
        R(0, 1) -= s * a.z();
        R(1, 0) += s * a.z();
        R(0, 2) += s * a.y();
        R(2, 0) -= s * a.y();
        R(1, 2) -= s * a.x();
        R(2, 1) += s * a.x();
        T.linear().noalias() = R0 * R;
      }
      T.translation() = body.T_parent_joint.translation();
    } else {
      T.linear() = R0;
      T.translation() = body.T_parent_joint.translation() + R0 * (theta * body.axis);
    }
    if (i == 0) {
      ws.T_world_body[i] = T;
    } else {
      const Eigen::Isometry3d& W = ws.T_world_body[i - 1];
      ws.T_world_body[i].linear().noalias() = W.linear() * T.linear();
      ws.T_world_body[i].translation() = W.linear() * T.translation() + W.translation();
    }
  }
}

Eigen::Isometry3d linkPose(const model::RobotModel& model, const model::Workspace& ws, int body) {
  return ws.T_world_body[body] * model.bodies[body].T_joint_link;
}

Eigen::Isometry3d toolPose(const model::RobotModel& model, const model::Workspace& ws) {
  return ws.T_world_body.back() * model.T_last_tool;
}

void linkVelocitiesAndAccelerations(const model::RobotModel& model, model::Workspace& ws,
                                    bool with_gravity) {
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
      ws.omega_dot[i] =
          R_body_parent * omega_dot_parent + accel * z + omega_in_body.cross(rate * z);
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

}  // namespace taskframe::kinematics
