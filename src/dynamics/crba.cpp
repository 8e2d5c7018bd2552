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
  Eigen::MatrixXd& H = ws.M_theta;
  for (int i = 0; i < n; ++i) ws.axis_world[i] = ws.T_world_body[i].linear() * model.bodies[i].axis;

  // Composite-rigid-body algorithm (Walker & Orin 1982; Featherstone, RBDA, §6.2) in world
  // coordinates: the composite of bodies i..n−1, written as mass m, first moment h = Σ m c and
  // inertia J about the world origin, is a plain running sum, so no frame changes are needed.
  double m = 0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const model::Inertial& in = model.bodies[i].inertial;
    const Eigen::Matrix3d& R = ws.T_world_body[i].linear();
    const Eigen::Vector3d c = ws.T_world_body[i] * in.com;
    m += in.mass;
    h += in.mass * c;
    J.noalias() += R * in.inertia * R.transpose();
    J += in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());

    // Momentum of the composite under unit motion of joint i: linear f and angular L about the
    // world origin (for a twist with origin velocity v_O and ω: f = m v_O + ω × h, L = J ω + h ×
    // v_O).
    const Eigen::Vector3d& z = ws.axis_world[i];
    const Eigen::Vector3d& o = ws.T_world_body[i].translation();
    Eigen::Vector3d f, L;
    if (model.bodies[i].type == model::JointType::kRevolute) {
      const Eigen::Vector3d v_origin = o.cross(z);  // velocity of the point at the world origin
      f = m * v_origin + z.cross(h);
      L = J * z + h.cross(v_origin);
    } else {
      f = m * z;
      L = h.cross(z);
    }
    // M_ji: the generalized force on joint j ≤ i, the moment about o_j (revolute) or the force
    // (prismatic) along z_j.
    for (int j = i; j >= 0; --j) {
      const Eigen::Vector3d& zj = ws.axis_world[j];
      H(j, i) = model.bodies[j].type == model::JointType::kRevolute
                    ? zj.dot(L - ws.T_world_body[j].translation().cross(f))
                    : zj.dot(f);
      H(i, j) = H(j, i);
    }
  }
  if (model.usesJointCoordinates()) {
    ws.M = H;
  } else {
    // M_q = Aᵀ M_θ A: the kinetic energy ½ θ̇ᵀ M_θ θ̇ with θ̇ = A q̇.
    // Two products into preallocated matrices: a triple product would allocate a temporary.
    ws.M_scratch.noalias() = H * model.theta_from_q;
    ws.M.noalias() = model.theta_from_q.transpose() * ws.M_scratch;
  }
  return ws.M;
}

}  // namespace taskframe::dynamics
