#pragma once
/// @file Reads a `kind: regulation` task file (keys in docs/regulation.md) into a
/// control::RegulationTask. Every mistake throws yaml::SpecError at its line and column.

#include <filesystem>

#include "taskframe/control/regulation_task.hpp"
#include "taskframe/yaml/reader_fwd.hpp"

namespace taskframe::control {

/// Reads and validates the task whose map is `reader.root()`.
RegulationTask readRegulationTask(const yaml::Reader& reader);
/// The same for the task file `file`.
RegulationTask readRegulationTask(const std::filesystem::path& file);

}  // namespace taskframe::control
