#include "taskframe/dynamics/crba.hpp"

#include "taskframe/kinematics/forward_kinematics.hpp"

namespace taskframe::dynamics {
namespace {

/// Inertia about the origin of a point-like mass distribution: m (|c|² I − c cᵀ).
Eigen::Matrix3d parallelAxis(double mass, const Eigen::Vector3d& c) {
  return mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

}  // namespace

const Eigen::MatrixXd& crba(const model::RobotModel& model, model::Workspace& ws,
                            const Eigen::VectorXd& q) {
  kinematics::forwardKinematics(model, ws, q);
  const int n = model.dof();
  Eigen::MatrixXd& H = ws.M_theta;

  for (int i = n - 1; i >= 0; --i) {
    // Composite body i: link i plus the composite of i + 1 moved into frame i.
    const model::Inertial& in = model.bodies[i].inertial;
    double m = in.mass;
    Eigen::Vector3d c = in.com;
    Eigen::Matrix3d I = in.inertia;
    if (i + 1 < n) {
      const Eigen::Isometry3d& T = ws.T_parent_body[i + 1];
      const double m_child = ws.composite_mass[i + 1];
      const Eigen::Vector3d c_child = T * ws.composite_com[i + 1];
      const double m_total = m + m_child;
      const Eigen::Vector3d c_total =
          m_total > 0 ? Eigen::Vector3d((m * c + m_child * c_child) / m_total) : c;
      I = I + parallelAxis(m, c - c_total) +
          T.linear() * ws.composite_inertia[i + 1] * T.linear().transpose() +
          parallelAxis(m_child, c_child - c_total);
      m = m_total;
      c = c_total;
    }
    ws.composite_mass[i] = m;
    ws.composite_com[i] = c;
    ws.composite_inertia[i] = I;

    // Momentum of the composite under unit motion of joint i, at the origin of frame i
    // (Featherstone, RBDA, alg. 6.2: F = I_c S), then carried to the ancestors' frames.
    const Eigen::Vector3d& z = model.bodies[i].axis;
    Eigen::Vector3d f, mu;
    if (model.bodies[i].type == model::JointType::kRevolute) {
      f = m * z.cross(c);
      mu = I * z + c.cross(f);
    } else {
      f = m * z;
      mu = c.cross(f);
    }
    for (int j = i; j >= 0; --j) {
      if (j < i) {
        const Eigen::Isometry3d& T = ws.T_parent_body[j + 1];
        f = T.linear() * f;
        mu = T.linear() * mu + T.translation().cross(f);
      }
      const Eigen::Vector3d& zj = model.bodies[j].axis;
      H(j, i) = model.bodies[j].type == model::JointType::kRevolute ? zj.dot(mu) : zj.dot(f);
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
