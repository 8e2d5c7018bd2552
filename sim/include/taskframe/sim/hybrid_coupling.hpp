#pragma once
/// @file The coupling matrix of a hybrid task (decoupling test 4 of issue 4;
/// docs/hybrid-control.md, "The coupling matrix"): one extra run per artificial axis with a small
/// step on that axis's reference, compared with the unstepped run.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "taskframe/sim/hybrid_run.hpp"
#include "taskframe/task/hybrid_task.hpp"

namespace taskframe::sim {

struct CouplingMatrix {
  std::vector<std::string> quantities;  ///< the phase's artificial quantities, axis order
  std::vector<double> steps;            ///< the step on each (its quantity's unit)
  double step_time = 0;                 ///< s, when every step was made
  /// response(i, j): max |Δ| of quantity i after the step on j, Δ = stepped − unstepped run,
  /// through a 10 ms moving average (the measure for the normal force, applied to every
  /// quantity alike: it removes the contact solver's per-step noise, not the response). Unit of
  /// quantity i; ground truth from the physics.
  Eigen::MatrixXd response;
  /// normalized(i, j) = response(i, j) / response(i, i): 1 on the diagonal.
  Eigen::MatrixXd normalized;
  double max_off_diagonal = 0;
  int worst_row = -1, worst_column = -1;  ///< where max_off_diagonal is
  bool contact_lost = false;              ///< in any stepped run
  bool met = false;                       ///< max_off_diagonal ≤ the request's max, no loss
};

/// Measures the matrix. `unstepped` is the task run with `options` (its log must reach the last
/// observed instant); each stepped run uses the same options, so both are identical up to the
/// step. Throws std::runtime_error when the unstepped run ends before the step or the phase never
/// starts.
CouplingMatrix measureCoupling(const task::HybridTask& task, const task::CouplingRequest& request,
                               const HybridRunOptions& options, const HybridRunResult& unstepped);

}  // namespace taskframe::sim
