#include "taskframe/sim/wrist_sensor.hpp"

namespace taskframe::sim {

WristSensor::WristSensor(const task::SensorSettings& settings, double dt, unsigned seed)
    : settings_(settings), rng_(seed) {
  constexpr double kPi = 3.14159265358979323846;
  // First-order low-pass, backward Euler: α = dt / (dt + 1/(2π f_c)); f_c = 0 means no filter.
  if (settings.filter_hz > 0) alpha_ = dt / (dt + 1.0 / (2.0 * kPi * settings.filter_hz));
}

const Eigen::Matrix<double, 6, 1>& WristSensor::read(const Eigen::Matrix<double, 6, 1>& exact) {
  Eigen::Matrix<double, 6, 1> raw = exact + settings_.bias;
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
