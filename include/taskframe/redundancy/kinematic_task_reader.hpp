#pragma once
/// @file Reads a `kind: kinematic` task file (issue 5) with yaml::Reader; every mistake is a
/// yaml::SpecError at its line and column.

#include <filesystem>

#include "taskframe/redundancy/kinematic_task.hpp"
#include "taskframe/yaml/reader_fwd.hpp"

namespace taskframe::redundancy {

/// Reads and validates the task whose map is `reader.root()`.
KinematicTask readKinematicTask(const yaml::Reader& reader);
/// The same for the task file `file`.
KinematicTask readKinematicTask(const std::filesystem::path& file);

}  // namespace taskframe::redundancy
