#include "taskframe/dynamics/dynamics.hpp"

#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/rnea.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"

namespace taskframe::dynamics {

const Eigen::VectorXd& gravity(const model::RobotModel& model, model::Workspace& ws,
                               const Eigen::VectorXd& q) {
  ws.qdd.setZero();  // used as the zero vector for q̇ and q̈
  return rnea(model, ws, q, ws.qdd, ws.qdd, true);
}

const Eigen::VectorXd& coriolis(const model::RobotModel& model, model::Workspace& ws,
                                const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  ws.qdd.setZero();
  return rnea(model, ws, q, qd, ws.qdd, false);
}

const Eigen::VectorXd& nonlinearEffects(const model::RobotModel& model, model::Workspace& ws,
                                        const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  ws.qdd.setZero();
  return rnea(model, ws, q, qd, ws.qdd, true);
}

const Eigen::VectorXd& gravityAtPose(const model::RobotModel& model, model::Workspace& ws) {
  ws.qdd.setZero();
  return rneaAtPose(model, ws, ws.qdd, ws.qdd, true);
}

const Eigen::VectorXd& nonlinearEffectsAtPose(const model::RobotModel& model, model::Workspace& ws,
                                              const Eigen::VectorXd& qd) {
  ws.qdd.setZero();
  return rneaAtPose(model, ws, qd, ws.qdd, true);
}

spatial::Vector6d pointJdotQdotAndNonlinearEffectsAtPose(const model::RobotModel& model,
                                                         model::Workspace& ws,
                                                         const Eigen::VectorXd& qd, int body,
                                                         const Eigen::Vector3d& point_link) {
  // J̇ q̇ from the pass with q̈ = 0 and no gravity (as kinematics::pointJdotQdotAtPose).
  const spatial::Vector6d jdot_qdot =
      kinematics::pointJdotQdotAtPose(model, ws, qd, body, point_link);
  // The same pass with gravity: a_i += R_0iᵀ (−g), the base's −g carried into frame i (see the
  // header); ω_i, ω̇_i and v_i are unchanged.
  for (int i = 0; i < model.dof(); ++i) {
    ws.acceleration[i].noalias() -= ws.T_world_body[i].linear().transpose() * model.gravity;
  }
  backwardPass(model, ws);
  return jdot_qdot;
}

const Eigen::VectorXd& forwardDynamics(const model::RobotModel& model, model::Workspace& ws,
                                       const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       const Eigen::VectorXd& tau) {
  nonlinearEffects(model, ws, q, qd);
  crba(model, ws, q);
  ws.llt.compute(ws.M);
  ws.qdd = tau - ws.tau;
  ws.llt.solveInPlace(ws.qdd);
  return ws.qdd;
}

double kineticEnergy(const model::RobotModel& model, model::Workspace& ws, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd) {
  kinematics::forwardKinematics(model, ws, q);
  if (model.usesJointCoordinates()) {
    ws.theta_dot = qd;
  } else {
    ws.theta_dot.noalias() = model.theta_from_q * qd;
  }
  ws.theta_ddot.setZero();
  kinematics::linkVelocitiesAndAccelerations(model, ws, false);
  double energy = 0;
  for (int i = 0; i < model.dof(); ++i) {
    const model::Inertial& in = model.bodies[i].inertial;
    const Eigen::Vector3d v_com = ws.velocity[i] + ws.omega[i].cross(in.com);
    energy += 0.5 * (in.mass * v_com.squaredNorm() + ws.omega[i].dot(in.inertia * ws.omega[i]));
  }
  return energy;
}

double potentialEnergy(const model::RobotModel& model, model::Workspace& ws,
                       const Eigen::VectorXd& q) {
  kinematics::forwardKinematics(model, ws, q);
  double energy = 0;
  for (int i = 0; i < model.dof(); ++i) {
    const model::Inertial& in = model.bodies[i].inertial;
    energy -= in.mass * model.gravity.dot(ws.T_world_body[i] * in.com);
  }
  return energy;
}

}  // namespace taskframe::dynamics
