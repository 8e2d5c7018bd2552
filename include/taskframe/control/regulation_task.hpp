#pragma once
/// @file A `kind: regulation` task (issue 7; keys in docs/regulation.md) as plain validated
/// structs; control/regulation_task_reader.hpp reads one from a file.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "taskframe/control/regulation.hpp"
#include "taskframe/model/robot_model.hpp"

namespace taskframe::control {

struct RegulationExpectations {
  std::optional<double> max_deviation;         ///< relative, feedback-linearizing laws
  std::optional<double> final_error;           ///< rad / m, every law whose condition holds
  std::optional<double> decay_rate_tolerance;  ///< relative, Cartesian law
};

struct RegulationTask {
  std::string name;
  std::filesystem::path robot_file;
  model::RobotModel robot;
  Eigen::VectorXd q0, qd0;              ///< initial state
  std::vector<RegulationLawSpec> laws;  ///< in file order, each law at most once
  double dt = 0.001;                    ///< s, control period (torque held in between)
  double duration = 4.0;                ///< s
  int substeps = 10;                    ///< Bullet steps per control period
  HoldCompensation hold = HoldCompensation::kMidpoint;
  RegulationExpectations expect;
};

/// Inverse kinematics for a Cartesian goal (first m tool coordinates): damped Newton from `q0`
/// and from a grid of starts. Returns the solution with the smallest residual ‖p(q) − p_goal‖.
Eigen::VectorXd solveCartesianGoal(const model::RobotModel& robot, const Eigen::VectorXd& q0,
                                   const Eigen::VectorXd& p_goal, double& residual);

}  // namespace taskframe::control
