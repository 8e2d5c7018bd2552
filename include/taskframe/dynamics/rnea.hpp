#pragma once
/// @file Recursive Newton–Euler inverse dynamics (Luh, Walker, Paul 1980; Siciliano et al.,
/// Robotics, §7.5), in joint frames, O(n).

#include <Eigen/Core>

#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"

namespace taskframe::dynamics {

/// τ = M(q) q̈ + c(q, q̇) + g(q), in the robot's generalized coordinates (N, N·m). Result in
/// ws.tau. With `with_gravity` false the g term is left out.
const Eigen::VectorXd& rnea(const model::RobotModel& model, model::Workspace& ws,
                            const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& qdd, bool with_gravity = true);

/// rnea at the joint poses that ws holds from the last kinematics::forwardKinematics(model, ws, q),
/// running none of its own (for a caller that needs several terms at one q). Result in ws.tau.
const Eigen::VectorXd& rneaAtPose(const model::RobotModel& model, model::Workspace& ws,
                                  const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                  bool with_gravity = true);

/// The backward (force) pass of RNEA, after a forward pass on ws at the poses of the last
/// kinematics::forwardKinematics: from ws.omega, ws.omega_dot, ws.acceleration (each link's
/// joint frame; rad/s, rad/s², m/s², gravity included as the base's −g where wanted) the force
/// and moment (N, N·m, about the joint frame's origin) the parent applies to each body (ws.force,
/// ws.moment, in that body's joint frame) and the joint torques (Siciliano et al., Robotics, 2009,
/// eqs. 7.110–7.112, then τ_q = Aᵀ τ_θ). Result in ws.tau (N, N·m). O(n), allocation-free.
const Eigen::VectorXd& backwardPass(const model::RobotModel& model, model::Workspace& ws);

/// The forward (velocity and acceleration) pass of RNEA: kinematics::linkVelocitiesAndAccelerations
/// under its former name, kept so that existing callers compile.
inline void forwardPass(const model::RobotModel& model, model::Workspace& ws, bool with_gravity) {
  kinematics::linkVelocitiesAndAccelerations(model, ws, with_gravity);
}

}  // namespace taskframe::dynamics
