#pragma once
/// @file A `kind: kinematic` task (issue 5): a robot, a stack of tasks in priority order, a
/// redundancy resolution and the settings of the run and of the singularity analysis.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/redundancy/stack.hpp"
#include "taskframe/redundancy/task.hpp"

namespace taskframe::redundancy {

/// Settings of the search for unavoidable singularities and of the workspace exit.
struct AnalysisSettings {
  double duration = 0;  ///< s; path horizon searched (default: the run, or one full period)
  int samples = 240;    ///< path points on [0, duration]
  int seeds = 12;       ///< random configurations tried at the first point (and 2 at each next)
  unsigned seed = 1;    ///< random generator seed (runs are reproducible)
};

struct KinematicTask {
  std::string name;
  model::RobotModel robot;
  Eigen::VectorXd initial_q;
  std::vector<Task> tasks;  ///< priority order
  ResolutionSettings resolution;
  double dt = 0.001;    ///< s
  double duration = 1;  ///< s
  AnalysisSettings analysis;
};

}  // namespace taskframe::redundancy
