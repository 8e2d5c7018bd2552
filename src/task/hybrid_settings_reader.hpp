#pragma once
/// @file Reads the `scene:`, `controller:`, `sensor:` and `sim:` sections of a hybrid task
/// (task/hybrid_settings.hpp); used by readHybridTask.

#include "taskframe/task/hybrid_settings.hpp"
#include "taskframe/yaml/reader.hpp"

namespace taskframe::task {

/// Reads the optional sections `scene`, `controller`, `sensor`, `sim` of `root` (a task map);
/// absent sections and keys keep the defaults of HybridSettings. Throws yaml::SpecError.
HybridSettings readHybridSettings(const yaml::Reader& reader, const YAML::Node& root);

}  // namespace taskframe::task
