#pragma once
/// @file Human-readable descriptions of spec items, for `taskframe check` and run reports.

#include <string>

#include "taskframe/task/hybrid_task.hpp"

namespace taskframe::task {

/// "0", "-10", "path-speed", "ramp -10 → -20 over 0.5 s from 2 s", "piecewise: …".
std::string describe(const Reference& reference);
/// "time ≥ 0.5 s", "f_z < -8", "path end", "any(…, …)".
std::string describe(const Condition& condition);
/// "0.1", "2 % of |reference|, at least 0.05".
std::string describe(const ErrorBound& bound);
/// Shortest decimal form of a number (up to 12 significant digits).
std::string formatNumber(double value);

}  // namespace taskframe::task
