#pragma once
/// @file Reads the `faults:` section of a hybrid task (task/faults.hpp); used by readHybridTask.

#include <vector>

#include "taskframe/task/faults.hpp"
#include "taskframe/yaml/reader.hpp"

namespace taskframe::task {

/// The faults of `root` (a task map); none when the section is absent. Every entry is checked:
/// a known type, `at` ≥ 0, the keys of that type only, vectors of the right length, no negative
/// duration, sd or cycles. Throws yaml::SpecError at the offending node.
std::vector<FaultSpec> readFaults(const yaml::Reader& reader, const YAML::Node& root);

}  // namespace taskframe::task
