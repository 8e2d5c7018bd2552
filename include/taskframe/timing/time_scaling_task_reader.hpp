#pragma once
/// @file Reads a `kind: time-scaling` task (issue 6): robot, duration, torque bounds, and either
/// the exam's `peaks` or a whole `trajectory` (quintic, waypoints or a CSV file).

#include <Eigen/Core>
#include <filesystem>
#include <istream>
#include <vector>

#include "taskframe/timing/time_scaling_task.hpp"
#include "taskframe/yaml/reader_fwd.hpp"

namespace taskframe::timing {

/// Validates the task; throws yaml::SpecError (FILE:LINE:COL) at the first mistake, including
/// mistakes inside the robot file and the CSV file.
TimeScalingTask readTimeScalingTask(const yaml::Reader& reader);
/// The same for the task file `file`.
TimeScalingTask readTimeScalingTask(const std::filesystem::path& file);

/// Reads `t, q1 … qn` rows (a header row first, then numbers; t strictly increasing).
void readTrajectoryCsv(const std::filesystem::path& file, int dof, std::vector<double>& times,
                       std::vector<Eigen::VectorXd>& samples);
/// The same from a stream; `file` names it in the errors.
void readTrajectoryCsv(std::istream& in, const std::filesystem::path& file, int dof,
                       std::vector<double>& times, std::vector<Eigen::VectorXd>& samples);

}  // namespace taskframe::timing
