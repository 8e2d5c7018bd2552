#pragma once
/// @file Reads a robot file (docs/design.md, "Robot files"): `links:` or `dh:` form, or a URDF
/// (model/urdf_reader.hpp).

#include <filesystem>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/yaml/reader_fwd.hpp"

namespace taskframe::model {

/// Reads and validates a robot file; throws yaml::SpecError pointing at the first mistake. A
/// `.urdf` file is read with readUrdf (root link to its single leaf).
RobotModel readRobot(const std::filesystem::path& file);
/// The same for a robot map inside an already-open file (`node` is the robot's map).
RobotModel readRobot(const yaml::Reader& reader, const YAML::Node& node);

/// A task file's `robot:` entry, read.
struct RobotEntry {
  RobotModel model;
  std::filesystem::path file;  ///< the robot file, resolved against the task file's folder
};
/// The one reader of every task kind's `robot:` node: a robot file (`robots/arm.yaml` or
/// `robots/arm.urdf`) or a URDF chain `{urdf: FILE, base: LINK, tool: LINK}` (base and tool
/// optional), with paths relative to the task file's folder (`reader`'s). A bad node throws
/// yaml::SpecError at its FILE:LINE:COL; a bad robot file, the robot file's own error.
RobotEntry readRobotEntry(const yaml::Reader& reader, const YAML::Node& node);

}  // namespace taskframe::model
