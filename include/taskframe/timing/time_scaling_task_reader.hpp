#pragma once
/// @file Reads a `kind: time-scaling` task (issue 6): robot, duration, torque bounds, and either
/// the exam's `peaks` or a whole `trajectory` (quintic, waypoints or a CSV file).

#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/timing/time_scaling.hpp"
#include "taskframe/timing/trajectory.hpp"
#include "taskframe/timing/uniform_scaling.hpp"
#include "taskframe/yaml/reader.hpp"

namespace taskframe::timing {

struct TimeScalingTask {
  std::string name;
  model::RobotModel robot;
  double duration = 0;      ///< s, of the motion as given
  TorqueBounds bounds;      ///< τ_min defaults to −τ_max; τ_max to the robot's limits
  std::vector<Peak> peaks;  ///< when the task gives peaks
  std::optional<Trajectory> trajectory;  ///< when it gives a trajectory
  std::string trajectory_type;           ///< quintic, waypoints or csv
  int grid = 1000;                       ///< samples for uniform scaling and TOPP grid points
  bool time_optimal = true;              ///< also run the time-optimal retiming (trajectories only)
};

/// Validates the task; throws yaml::SpecError (FILE:LINE:COL) at the first mistake, including
/// mistakes inside the robot file and the CSV file.
TimeScalingTask readTimeScalingTask(const yaml::Reader& reader);

/// Reads `t, q1 … qn` rows (a header row first, then numbers; t strictly increasing).
void readTrajectoryCsv(const std::filesystem::path& file, int dof, std::vector<double>& times,
                       std::vector<Eigen::VectorXd>& samples);
/// The same from a stream; `file` names it in the errors.
void readTrajectoryCsv(std::istream& in, const std::filesystem::path& file, int dof,
                       std::vector<double>& times, std::vector<Eigen::VectorXd>& samples);

}  // namespace taskframe::timing
