#pragma once
/// @file Reads a robot file (docs/design.md, "Robot files"): `links:` or `dh:` form.

#include <filesystem>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/yaml/reader_fwd.hpp"

namespace taskframe::model {

/// Reads and validates a robot file; throws yaml::SpecError pointing at the first mistake.
RobotModel readRobot(const std::filesystem::path& file);
/// The same for a robot map inside an already-open file (`node` is the robot's map).
RobotModel readRobot(const yaml::Reader& reader, const YAML::Node& node);

}  // namespace taskframe::model
