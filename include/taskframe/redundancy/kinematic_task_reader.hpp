#pragma once
/// @file Reads a `kind: kinematic` task file (issue 5) with yaml::Reader; every mistake is a
/// yaml::SpecError at its line and column.

#include "taskframe/redundancy/kinematic_task.hpp"
#include "taskframe/yaml/reader.hpp"

namespace taskframe::redundancy {

/// Reads and validates the task whose map is `reader.root()`.
KinematicTask readKinematicTask(const yaml::Reader& reader);

}  // namespace taskframe::redundancy
