#pragma once
// The robots the symbolic tests run on: every file in tasks/robots/ and a small random chain.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "dynamics/test_robots.hpp"

namespace taskframe::testing {

/// Every robot file shipped in tasks/robots/, sorted.
inline std::vector<std::filesystem::path> robotFiles() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// The robot files, and a random 3-dof chain (skewed axes, a prismatic joint, full inertia
/// tensors: no special geometry to hide behind).
inline std::vector<model::RobotModel> symbolicTestRobots() {
  std::vector<model::RobotModel> robots;
  for (const auto& file : robotFiles()) robots.push_back(model::readRobot(file));
  robots.push_back(randomRobot(11, 3));
  return robots;
}

}  // namespace taskframe::testing
