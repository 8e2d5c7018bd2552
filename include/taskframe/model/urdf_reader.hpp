#pragma once
/// @file Reads a URDF robot description (urdfdom) into a RobotModel: the serial chain from a
/// base link to a tool link, fixed joints merged into their parent bodies (docs/dynamics.md,
/// "URDF robots").

#include <filesystem>
#include <string>

#include "taskframe/model/robot_model.hpp"

namespace taskframe::model {

/// Which chain of a URDF tree becomes the robot.
struct UrdfChain {
  std::string base;  ///< the link fixed in the world; empty: the tree's root link
  std::string tool;  ///< the end-effector link; empty: the single leaf below the base
};

/// Reads and validates a URDF file; throws yaml::SpecError (`FILE:LINE: error: …`, the line of
/// the offending element when known) at the first mistake: broken XML, a link or joint urdfdom
/// rejects, a negative mass, an inertia that is not positive definite, no such base or tool
/// link, no path from the base down to the tool, a moving joint branching off the chain, a
/// floating or planar joint on the chain.
RobotModel readUrdf(const std::filesystem::path& file, const UrdfChain& chain = {});
/// The same for URDF text, reported as if it were the contents of `file_name`.
RobotModel readUrdfString(const std::string& xml, const std::string& file_name,
                          const UrdfChain& chain = {});

/// True when `file` ends in `.urdf` (any case): readRobot then reads it as a URDF.
bool isUrdfFile(const std::filesystem::path& file);

}  // namespace taskframe::model
