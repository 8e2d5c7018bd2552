#include "taskframe/sim/wrist_sensor.hpp"

#include <algorithm>

namespace taskframe::sim {

namespace {

/// Physics steps per reading that `sampling` averages: the period's, or one.
std::size_t windowSize(const task::SensorSettings& settings, int steps_per_reading) {
  if (settings.sampling != task::SensorSettings::Sampling::kPeriodMean) return 1;
  return static_cast<std::size_t>(std::max(1, steps_per_reading));
}

}  // namespace

WristSensor::WristSensor(const task::SensorSettings& settings, double dt, int steps_per_reading,
                         unsigned seed)
    : settings_(settings),
      rng_(seed),
      window_(windowSize(settings, steps_per_reading), Eigen::Matrix<double, 6, 1>::Zero()) {
  constexpr double kPi = 3.14159265358979323846;
  // First-order low-pass, backward Euler: α = dt / (dt + 1/(2π f_c)); f_c = 0 means no filter.
  if (settings.filter_hz > 0) alpha_ = dt / (dt + 1.0 / (2.0 * kPi * settings.filter_hz));
}

const Eigen::Matrix<double, 6, 1>& WristSensor::read(const Eigen::Matrix<double, 6, 1>& exact) {
  // `period-mean`: the mean of the last m exact wrenches, m physics steps per control period (a
  // boxcar anti-aliasing filter: its zeros lie at the multiples of the reading rate; at a tick
  // it is the mean over the period just ended). Noise is added to the reading, not the samples.
  const int n = static_cast<int>(window_.size());
  window_[samples_ % n] = exact;
  ++samples_;
  const int count = static_cast<int>(std::min<long>(samples_, n));
  Eigen::Matrix<double, 6, 1> mean = Eigen::Matrix<double, 6, 1>::Zero();
  for (int k = 0; k < count; ++k) mean += window_[k];
  mean /= count;
  Eigen::Matrix<double, 6, 1> raw = mean + settings_.bias;
  for (int i = 0; i < 6; ++i) {
    const double sd = i < 3 ? settings_.noise_force_sd : settings_.noise_torque_sd;
    if (sd > 0) raw[i] += sd * normal_(rng_);
  }
  if (!primed_) {
    out_ = raw;
    for (auto& d : delayed_) d = raw;
    primed_ = true;
  } else {
    out_ += alpha_ * (raw - out_);
  }
  if (settings_.delay_steps == 0) return out_;
  // A transport delay of delay_steps samples: a ring of the last readings.
  delayed_[head_] = out_;
  head_ = (head_ + 1) % (settings_.delay_steps + 1);
  return delayed_[head_];
}

}  // namespace taskframe::sim
