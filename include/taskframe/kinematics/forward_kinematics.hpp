#pragma once
/// @file Forward kinematics of a serial chain (Siciliano et al., Robotics, §2.9).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"

namespace taskframe::kinematics {

/// Sets ws.theta = A q and every joint frame's pose (ws.T_parent_body, ws.T_world_body). O(n).
void forwardKinematics(const model::RobotModel& model, model::Workspace& ws,
                       const Eigen::VectorXd& q);

/// After forwardKinematics: the pose of link `body` (0-based) in its file's link frame (the DH
/// frame for `dh:` robots), in the base frame.
Eigen::Isometry3d linkPose(const model::RobotModel& model, const model::Workspace& ws, int body);

/// After forwardKinematics: the tool frame in the base frame.
Eigen::Isometry3d toolPose(const model::RobotModel& model, const model::Workspace& ws);

/// After forwardKinematics, with ws.theta_dot and ws.theta_ddot set: every joint frame's angular
/// velocity and acceleration and its origin's velocity and acceleration, in that joint frame
/// (ws.omega, ws.omega_dot, ws.velocity, ws.acceleration; rad/s, rad/s², m/s, m/s²). With
/// `with_gravity` the base accelerates by −g, which puts gravity into every link at once (the
/// forward pass of RNEA). O(n), allocation-free.
void linkVelocitiesAndAccelerations(const model::RobotModel& model, model::Workspace& ws,
                                    bool with_gravity);

/// The joint variables' own transform: a rotation about or a translation along `axis`.
Eigen::Isometry3d jointMotion(const model::Body& body, double theta);

}  // namespace taskframe::kinematics
