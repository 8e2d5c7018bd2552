#include "taskframe/sim/hybrid_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "taskframe/sim/moving_average.hpp"

namespace taskframe::sim {
namespace {

/// max |10 ms moving average of (stepped − unstepped)| over (t_from, t_to]; the average starts a
/// window before t_from, where both runs are still identical.
double maxAveragedDifference(const HybridRunResult& stepped, const HybridRunResult& unstepped,
                             const std::string& quantity, double t_from, double t_to, double dt) {
  const int c = stepped.columns.of(quantity), cu = unstepped.columns.of(quantity);
  const int window = MovingAverage::samplesIn(kContactAverageWindow, dt);
  MovingAverage average(window);
  double largest = 0;
  const std::size_t rows = std::min(stepped.log.rows(), unstepped.log.rows());
  for (std::size_t r = 0; r < rows; ++r) {
    const double t = stepped.log.at(r, stepped.columns.t);
    if (t <= t_from - (window + 0.5) * dt || t > t_to + 0.5 * dt) continue;
    const double mean = average.push(stepped.log.at(r, c) - unstepped.log.at(r, cu));
    if (average.full()) largest = std::max(largest, std::abs(mean));
  }
  return largest;
}

}  // namespace

CouplingMatrix measureCoupling(const task::HybridTask& task, const task::CouplingRequest& request,
                               const HybridRunOptions& options, const HybridRunResult& unstepped) {
  double phase_start = -1;
  for (const auto& p : unstepped.phases) {
    if (p.name == request.phase) {
      phase_start = p.start;
      break;
    }
  }
  if (phase_start < 0) {
    throw std::runtime_error("coupling: phase '" + request.phase + "' never started");
  }
  CouplingMatrix m;
  m.step_time = phase_start + request.after;
  const double t_end = m.step_time + request.observe;
  const double dt = task.settings.sim.dt;
  if (unstepped.sim_time < t_end - 0.5 * dt) {
    throw std::runtime_error("coupling: the run ended before the last observed instant");
  }
  const auto phase = std::find_if(task.phases.begin(), task.phases.end(),
                                  [&](const task::Phase& p) { return p.name == request.phase; });
  if (phase == task.phases.end()) {
    throw std::runtime_error("coupling: the task has no phase '" + request.phase + "'");
  }
  std::vector<int> axes;
  for (int i = 0; i < task::kAxisCount; ++i) {
    if (!request.step[i]) continue;
    axes.push_back(i);
    m.quantities.emplace_back(task::quantityName(phase->artificial[i].quantity, task::axisAt(i)));
    m.steps.push_back(*request.step[i]);
  }
  const int n = static_cast<int>(axes.size());
  m.response.setZero(n, n);
  for (int j = 0; j < n; ++j) {
    HybridRunOptions o = options;
    o.stop_time = t_end;
    o.disturbances.step_axis = axes[j];
    o.disturbances.step_time = m.step_time;
    o.disturbances.step_delta = m.steps[j];
    const HybridRunResult stepped = runHybrid(task, o);
    m.contact_lost = m.contact_lost || stepped.contact_lost;
    for (int i = 0; i < n; ++i) {
      m.response(i, j) =
          maxAveragedDifference(stepped, unstepped, m.quantities[i], m.step_time, t_end, dt);
    }
  }
  m.normalized.setZero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      m.normalized(i, j) = m.response(i, i) > 0 ? m.response(i, j) / m.response(i, i) : INFINITY;
      if (i != j && m.normalized(i, j) > m.max_off_diagonal) {
        m.max_off_diagonal = m.normalized(i, j);
        m.worst_row = i;
        m.worst_column = j;
      }
    }
  }
  m.met = !m.contact_lost && m.max_off_diagonal <= request.max;
  return m;
}

}  // namespace taskframe::sim
