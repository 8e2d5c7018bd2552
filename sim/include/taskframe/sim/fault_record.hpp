#pragma once
/// @file One entry of a hybrid run's fault list (summary.json `faults`; issue 16).

#include <string>

namespace taskframe::sim {

/// An injected fault (or a detection without one, such as a watchdog trip), when it was
/// detected and the response.
struct FaultRecord {
  std::string type;         ///< the task file's type, or the detection's name
  double at = -1;           ///< s, when injected (for a detection alone: when detected)
  double detected_at = -1;  ///< s; < 0: not detected
  /// `ride-through`, `hold-estimate`, `safe-hold`, `stop-path` or `none` (not detected).
  std::string response;
};

}  // namespace taskframe::sim
