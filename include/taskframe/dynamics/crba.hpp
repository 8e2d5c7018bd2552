#pragma once
/// @file The joint-space inertia matrix by the composite-rigid-body algorithm (Walker & Orin 1982;
/// Featherstone, Rigid Body Dynamics Algorithms, §6.2), O(n²).

#include <Eigen/Core>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"

namespace taskframe::dynamics {

/// M(q) in the robot's generalized coordinates (kg, kg·m, kg·m²). Result in ws.M.
const Eigen::MatrixXd& crba(const model::RobotModel& model, model::Workspace& ws,
                            const Eigen::VectorXd& q);

/// crba at the joint poses that ws holds from the last kinematics::forwardKinematics(model, ws, q),
/// running none of its own (for a caller that needs several terms at one q). Result in ws.M.
const Eigen::MatrixXd& crbaAtPose(const model::RobotModel& model, model::Workspace& ws);

}  // namespace taskframe::dynamics
