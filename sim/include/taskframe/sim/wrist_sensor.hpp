#pragma once
/// @file The wrist force/torque sensor model: the exact weld wrench plus a constant bias, white
/// Gaussian noise, an optional first-order low-pass and an optional delay of whole samples (the
/// task's `sensor:` section), sampled at each physics step or averaged over the controller's
/// period (`sampling`). Readings are the wrench the payload applies to the flange, tool axes,
/// about the tool origin.

#include <Eigen/Core>
#include <array>
#include <random>
#include <vector>

#include "taskframe/task/hybrid_settings.hpp"

namespace taskframe::sim {

class WristSensor {
 public:
  /// `dt`: the internal sampling period, one physics step (s). `steps_per_reading`: physics
  /// steps per controller period, the window of `sampling: period-mean`. `seed` makes the noise
  /// reproducible.
  WristSensor(const task::SensorSettings& settings, double dt, int steps_per_reading,
              unsigned seed = 1);

  /// One reading from the exact wrench. Allocation-free.
  const Eigen::Matrix<double, 6, 1>& read(const Eigen::Matrix<double, 6, 1>& exact_tool);

 private:
  task::SensorSettings settings_;
  double alpha_ = 1.0;
  bool primed_ = false;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Matrix<double, 6, 1> out_ = Eigen::Matrix<double, 6, 1>::Zero();
  std::array<Eigen::Matrix<double, 6, 1>, task::SensorSettings::kMaxDelaySteps + 1> delayed_{};
  std::vector<Eigen::Matrix<double, 6, 1>> window_;  // the last exact wrenches averaged
  long samples_ = 0;                                 // exact wrenches seen
  int head_ = 0;
};

}  // namespace taskframe::sim
