#pragma once
/// @file The wrist force/torque sensor model: the exact weld wrench plus a constant bias, white
/// Gaussian noise, an optional first-order low-pass and an optional delay of whole samples (the
/// task's `sensor:` section). Readings are the wrench the payload applies to the flange, tool axes,
/// about the tool origin.

#include <Eigen/Core>
#include <array>
#include <random>

#include "taskframe/task/hybrid_settings.hpp"

namespace taskframe::sim {

class WristSensor {
 public:
  /// `seed` makes the noise reproducible. `dt` is the sampling period (s).
  WristSensor(const task::SensorSettings& settings, double dt, unsigned seed = 1);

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
  int head_ = 0;
};

}  // namespace taskframe::sim
