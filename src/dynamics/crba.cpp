#include "taskframe/dynamics/crba.hpp"

#include "taskframe/kinematics/forward_kinematics.hpp"

namespace taskframe::dynamics {

const Eigen::MatrixXd& crba(const model::RobotModel& model, model::Workspace& ws,
                            const Eigen::VectorXd& q) {
  kinematics::forwardKinematics(model, ws, q);
  return crbaAtPose(model, ws);
}

const Eigen::MatrixXd& crbaAtPose(const model::RobotModel& model, model::Workspace& ws) {
  const int n = model.dof();
  // In joint coordinates M_θ is the result: written in place, no copy.
  const bool joint_coordinates = model.usesJointCoordinates();
  Eigen::MatrixXd& H = joint_coordinates ? ws.M : ws.M_theta;

  // The motion subspace of each joint in world coordinates, once per call: the twist [v_O; ω] of
  // unit joint rate, v_O the velocity of the point at the world origin (Featherstone, RBDA, ch. 2,
  // Plücker coordinates in the world frame). Revolute about the unit axis z_j through o_j (the
  // joint frame's origin, m): S_j = [o_j × z_j; z_j] (m/rad, 1). Prismatic along z_j:
  // S_j = [z_j; 0] (1).
  for (int j = 0; j < n; ++j) {
    const Eigen::Isometry3d& T = ws.T_world_body[j];
    const Eigen::Vector3d z = T.linear() * model.bodies[j].axis;
    Eigen::Matrix<double, 6, 1>& S = ws.subspace_world[j];
    if (model.bodies[j].type == model::JointType::kRevolute) {
      S.head<3>() = T.translation().cross(z);
      S.tail<3>() = z;
    } else {
      S.head<3>() = z;
      S.tail<3>().setZero();
    }
  }

  // Composite-rigid-body algorithm (Walker & Orin 1982; Featherstone, RBDA, §6.2) in world
  // coordinates: the composite of bodies i..n−1, written as mass m (kg), first moment h = Σ m c
  // (kg·m) and inertia J about the world origin (kg·m²), is a plain running sum, so no frame
  // changes are needed.
  double m = 0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 6, 1> momentum;  // [f; L] of the composite under unit joint rate
  for (int i = n - 1; i >= 0; --i) {
    const model::Inertial& in = model.bodies[i].inertial;
    const Eigen::Matrix3d& R = ws.T_world_body[i].linear();
    const Eigen::Vector3d c = ws.T_world_body[i] * in.com;
    m += in.mass;
    h += in.mass * c;
    J.noalias() += R * in.inertia * R.transpose();
    J += in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());

    // Momentum of the composite under the twist S_i = [v_O; ω]: linear f = m v_O + ω × h (kg·m/s
    // per unit joint rate) and angular L = J ω + h × v_O about the world origin.
    const Eigen::Matrix<double, 6, 1>& S_i = ws.subspace_world[i];
    const Eigen::Vector3d v_origin = S_i.head<3>();
    const Eigen::Vector3d omega = S_i.tail<3>();
    momentum.head<3>() = m * v_origin + omega.cross(h);
    momentum.tail<3>() = J * omega + h.cross(v_origin);
    // M_ji = S_jᵀ I^c_i S_i (Featherstone, RBDA, §6.2) for j ≤ i: the power of the momentum
    // under S_j, f·v_O,j + L·ω_j — the moment about o_j along z_j (revolute; L − o_j × f is the
    // moment about o_j) or the force along z_j (prismatic).
    for (int j = i; j >= 0; --j) {
      H(j, i) = ws.subspace_world[j].dot(momentum);
      H(i, j) = H(j, i);
    }
  }
  if (!joint_coordinates) {
    // M_q = Aᵀ M_θ A: the kinetic energy ½ θ̇ᵀ M_θ θ̇ with θ̇ = A q̇.
    // Two products into preallocated matrices: a triple product would allocate a temporary.
    ws.M_scratch.noalias() = H * model.theta_from_q;
    ws.M.noalias() = model.theta_from_q.transpose() * ws.M_scratch;
  }
  return ws.M;
}

}  // namespace taskframe::dynamics
