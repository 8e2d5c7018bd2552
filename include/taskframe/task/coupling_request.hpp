#pragma once
/// @file `coupling:` of a hybrid task — the coupling-matrix measurement of decoupling test 4
/// (issue 4; docs/hybrid-control.md, "The coupling matrix"). A small step on each artificial
/// reference of one phase in turn; the response of every other controlled quantity, normalized
/// by its own axis's response to its own step, must stay below `max`.

#include <array>
#include <optional>
#include <string>

#include "taskframe/task/axes.hpp"

namespace taskframe::task {

struct CouplingRequest {
  std::string phase;     ///< a phase in contact (default: the first one)
  double after = 0.6;    ///< s into the phase when each step is made
  double observe = 0.4;  ///< s observed after the step
  /// The step on the reference of each artificial axis of the phase (its unit: m/s, rad/s, N,
  /// N·m); nullopt on the phase's natural axes.
  std::array<std::optional<double>, kAxisCount> step{};
  double max = 0.05;  ///< bound on every off-diagonal entry of the normalized matrix
};

}  // namespace taskframe::task
