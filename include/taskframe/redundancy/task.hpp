#pragma once
/// @file One task of a kinematic stack: its kinematics r = f(q), Jacobian J = ∂f/∂q (in the
/// robot's generalized coordinates) and error e = r_d − f(q) (Siciliano et al., Robotics, §3.5).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"
#include "taskframe/redundancy/reference.hpp"

namespace taskframe::redundancy {

struct Task {
  enum class Type {
    kPosition,     ///< tool position, selected rows of [x, y, z] (base frame, m)
    kPoint,        ///< position of a point fixed on a link, selected rows (base frame, m)
    kJoint,        ///< one generalized coordinate q_j (rad or m)
    kLinkAngle,    ///< absolute angle of a link's x axis about the base z axis (planar), rad
    kOrientation,  ///< tool orientation; error = axis·angle of R_d Rᵀ (base frame), rad
  };
  std::string name;
  Type type = Type::kPosition;
  std::vector<int> components;  ///< kPosition/kPoint: rows of [x, y, z] (0, 1, 2)
  int joint = 0;                ///< kJoint: 0-based coordinate index
  int body = 0;                 ///< kPoint/kLinkAngle: 0-based body index
  Eigen::Vector3d point_link = Eigen::Vector3d::Zero();  ///< kPoint: in the link's file frame
  Reference reference;
};

/// Task dimension m_i.
int dimension(const Task& task);

/// Names of the task's rows for logs ("x", "y", "q2", "angle", "wx", …).
std::vector<std::string> componentNames(const model::RobotModel& model, const Task& task);

/// r = f(q) for every task but kOrientation, whose value is its rotation's roll-pitch-yaw.
Eigen::VectorXd taskValue(const model::RobotModel& model, model::Workspace& ws, const Task& task,
                          const Eigen::VectorXd& q);

/// e = r_d − f(q); angles (kJoint on a revolute joint, kLinkAngle) are wrapped to (−π, π];
/// kOrientation: e = θ k with R_d Rᵀ = Rot(k, θ) (Siciliano et al., eq. 3.87).
Eigen::VectorXd taskError(const model::RobotModel& model, model::Workspace& ws, const Task& task,
                          const Eigen::VectorXd& q, const Eigen::VectorXd& r_d);

/// m_i × n Jacobian ∂f/∂q in the robot's generalized coordinates (kOrientation: the angular rows
/// of the geometric Jacobian).
Eigen::MatrixXd taskJacobian(const model::RobotModel& model, model::Workspace& ws, const Task& task,
                             const Eigen::VectorXd& q);

/// Wraps an angle to (−π, π].
double wrapAngle(double angle);

}  // namespace taskframe::redundancy
