#pragma once
/// @file Geometric Jacobians and the bias acceleration J̇ q̇ (Siciliano et al., Robotics, §3.1).
/// Twists are [v; ω] in base-frame axes, v the velocity of the chosen point.

#include <Eigen/Core>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"
#include "taskframe/spatial/types.hpp"

namespace taskframe::kinematics {

/// 6×n Jacobian of a point fixed on link `body` (0-based), given in that link's file frame, in
/// the robot's generalized coordinates: twist = J q̇. Result in ws.jacobian. O(n).
const Eigen::MatrixXd& pointJacobian(const model::RobotModel& model, model::Workspace& ws,
                                     const Eigen::VectorXd& q, int body,
                                     const Eigen::Vector3d& point_link);

/// pointJacobian at the joint poses that ws holds from the last
/// kinematics::forwardKinematics(model, ws, q), running none of its own: for a caller that needs
/// several terms at one q (the hybrid controller's step). Result in ws.jacobian.
const Eigen::MatrixXd& pointJacobianAtPose(const model::RobotModel& model, model::Workspace& ws,
                                           int body, const Eigen::Vector3d& point_link);

/// 6×n Jacobian of the tool frame's origin and orientation. Result in ws.jacobian.
const Eigen::MatrixXd& toolJacobian(const model::RobotModel& model, model::Workspace& ws,
                                    const Eigen::VectorXd& q);

/// J̇(q, q̇) q̇ for a point on link `body`: the point's acceleration [a; ω̇] in base axes when
/// q̈ = 0 (the velocity-product terms). O(n).
spatial::Vector6d pointJdotQdot(const model::RobotModel& model, model::Workspace& ws,
                                const Eigen::VectorXd& q, const Eigen::VectorXd& qd, int body,
                                const Eigen::Vector3d& point_link);

/// pointJdotQdot at the joint poses of the last kinematics::forwardKinematics on ws (sets
/// ws.theta_dot, ws.theta_ddot = 0 and the links' velocities and accelerations).
spatial::Vector6d pointJdotQdotAtPose(const model::RobotModel& model, model::Workspace& ws,
                                      const Eigen::VectorXd& qd, int body,
                                      const Eigen::Vector3d& point_link);

/// J̇(q, q̇) q̇ of the tool frame.
spatial::Vector6d toolJdotQdot(const model::RobotModel& model, model::Workspace& ws,
                               const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

}  // namespace taskframe::kinematics
