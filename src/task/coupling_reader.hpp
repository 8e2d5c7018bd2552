#pragma once
/// @file Reads `coupling:` of a hybrid task (task/coupling_request.hpp); used by readHybridTask.

#include "taskframe/task/coupling_request.hpp"
#include "taskframe/task/hybrid_task.hpp"
#include "taskframe/yaml/reader.hpp"

namespace taskframe::task {

/// Reads and checks `coupling:` against the task's phases and contact (every artificial axis of
/// the phase has a non-zero step, no step on a natural axis, no step that makes a plane contact's
/// normal force pull). Throws yaml::SpecError.
CouplingRequest readCouplingRequest(const yaml::Reader& reader, const YAML::Node& node,
                                    const HybridTask& task);

}  // namespace taskframe::task
