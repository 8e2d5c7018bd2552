#pragma once
/// @file Reads a `kind: hybrid` task file into a task::HybridTask (task/hybrid_task.hpp). Every
/// mistake throws yaml::SpecError at the offending node (FILE:LINE:COL).

#include <filesystem>

#include "taskframe/task/hybrid_task.hpp"
#include "taskframe/yaml/reader_fwd.hpp"

namespace taskframe::task {

/// Reads and validates a `kind: hybrid` task (the root of `reader`). The robot is read with
/// model::readRobot from the `robot:` path, relative to the task file.
HybridTask readHybridTask(const yaml::Reader& reader);
/// The same for the task file `file`.
HybridTask readHybridTask(const std::filesystem::path& file);

}  // namespace taskframe::task
