#include "taskframe/control/fault_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace taskframe::control {

const char* detectedFaultName(DetectedFault f) {
  switch (f) {
    case DetectedFault::kNonFiniteReading:
      return "non-finite-reading";
    case DetectedFault::kSaturatedReading:
      return "saturated-reading";
    case DetectedFault::kStaleReading:
      return "stale-reading";
    case DetectedFault::kPayloadSlip:
      return "payload-slip";
    case DetectedFault::kObstacle:
      return "obstacle";
    case DetectedFault::kStepTime:
      return "watchdog-step-time";
    case DetectedFault::kJointSpeed:
      return "watchdog-joint-speed";
    case DetectedFault::kJointPosition:
      return "watchdog-joint-position";
  }
  return "?";
}

// --- SensorMonitor --------------------------------------------------------------------------

const Vector6d& SensorMonitor::check(const Vector6d& reading, bool range) {
  non_finite_ = !reading.allFinite();
  saturated_ = false;
  for (int i = 0; range && i < 6; ++i) {
    const double limit = options_.limit[i];
    if (limit > 0 && !(std::abs(reading[i]) < limit)) saturated_ = true;
  }
  // Bit-identical packets: a real sensor's noise (and a simulated one's) never repeats exactly.
  const bool repeated = has_previous_ && !non_finite_ && reading == previous_;
  repeats_ = repeated ? repeats_ + 1 : 0;
  stale_ = options_.stale_cycles > 0 && repeats_ >= options_.stale_cycles;
  previous_ = reading;
  has_previous_ = true;
  bad_ = non_finite_ || saturated_ || stale_;
  bad_cycles_ = bad_ ? bad_cycles_ + 1 : 0;
  if (!bad_) {
    last_good_ = reading;
    has_good_ = true;
    return last_good_;
  }
  if (has_good_) return last_good_;
  // No good reading yet: the reading clipped to the range, or zero where it is not finite.
  for (int i = 0; i < 6; ++i) {
    const double limit = options_.limit[i];
    double v = std::isfinite(reading[i]) ? reading[i] : 0.0;
    if (limit > 0) v = std::clamp(v, -limit, limit);
    fallback_[i] = v;
  }
  return fallback_;
}

// --- ContactMonitor -------------------------------------------------------------------------

ContactMonitor::ContactMonitor(const ContactMonitorOptions& options, double dt)
    : options_(options),
      period_(std::max(1, options.period_steps) * dt),
      f_z_history_(static_cast<std::size_t>(std::max(1, options.period_steps)) + 1, 0.0) {}

double ContactMonitor::normalForceRate(double f_z) {
  const int n = static_cast<int>(f_z_history_.size());
  f_z_history_[checks_ % n] = f_z;
  ++checks_;
  if (checks_ < n) return 0;
  // The oldest kept estimate is one period old.
  return (f_z - f_z_history_[checks_ % n]) / period_;
}

void ContactMonitor::check(const AxisCommand& command, const ControllerState& state) {
  bool slip = false, obstacle = false;
  // The compliant contact's own motion along its normal, v_z = ḟ_z / k (Hooke: z = z_0 + f_z / k,
  // f_z the payload's force on the environment, < 0 pressing).
  const double v_contact_z = normalForceRate(state.wrench_task[2]) / options_.normal_stiffness;
  if (command.in_contact) {
    double normal = 0;  // N, the largest force on a force-controlled translational axis
    for (int i = 0; i < 3; ++i)
      if (command.force[i]) normal = std::max(normal, std::abs(state.wrench_task[i]));
    // Coulomb friction |f_t| ≤ μ |f_n| (the contact's own law) is not an obstacle.
    const double obstacle_limit = options_.obstacle_force + options_.friction * normal;
    for (int i = 0; i < 3; ++i) {
      const double f = std::abs(state.wrench_task[i]);
      if (command.force[i]) {
        // The contact holds v_i = 0 here (v_z = ḟ_z / k on a compliant one): other motion with the
        // force still present is the grip moving through the payload.
        const double f_min = options_.slip_force_fraction * std::abs(command.wrench_ref[i]);
        const double v_through = state.twist_task[i] - (i == 2 ? v_contact_z : 0.0);
        slip = slip || (std::abs(v_through) > options_.slip_speed && f >= f_min && f_min > 0);
      } else {
        // A motion axis: its natural constraint is f_i = 0, so a force is something in the way.
        obstacle = obstacle || f > obstacle_limit;
      }
    }
  }
  slip_steps_ = slip ? slip_steps_ + 1 : 0;
  obstacle_steps_ = obstacle ? obstacle_steps_ + 1 : 0;
}

// --- Watchdog -------------------------------------------------------------------------------

void Watchdog::check(double step_time, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  overruns_ = step_time > options_.step_time ? overruns_ + 1 : 0;
  for (Eigen::Index j = 0; j < qd.size(); ++j) {
    const bool own = j < options_.qd_max.size() && options_.qd_max[j] > 0;
    // A non-finite q̇ or q is beyond any limit too.
    if (!(std::abs(qd[j]) <= (own ? options_.qd_max[j] : options_.joint_speed)))
      joint_speed_ = true;
    if (j < options_.q_min.size() && j < options_.q_max.size() && j < q.size() &&
        !(q[j] >= options_.q_min[j] && q[j] <= options_.q_max[j]))
      joint_position_ = true;
  }
}

// --- FaultMonitor ---------------------------------------------------------------------------

FaultMonitor::FaultMonitor(const FaultMonitorOptions& options, double dt)
    : options_(options),
      dt_(dt),
      sensor_(options.sensor),
      contact_(options.contact, dt),
      watchdog_(options.watchdog) {}

void FaultMonitor::note(DetectedFault f, bool now, double t) {
  Episodes& e = episodes_[static_cast<int>(f)];
  if (now && !e.active && e.count < kEpisodes) {
    e.start[e.count] = t;
    e.end[e.count] = t;
    ++e.count;
  }
  if (now && e.count > 0) e.end[e.count - 1] = t;
  e.active = now;
}

void FaultMonitor::requestHold(DetectedFault f, double t) {
  if (hold_ >= 0) return;
  hold_ = t;
  hold_cause_ = f;
}

const Vector6d& FaultMonitor::sensor(double t, const Vector6d& reading) {
  const Vector6d& used = sensor_.check(reading, t >= options_.sensor_range_from - 0.5 * dt_);
  note(DetectedFault::kNonFiniteReading, sensor_.nonFinite(), t);
  note(DetectedFault::kSaturatedReading, sensor_.saturated(), t);
  note(DetectedFault::kStaleReading, sensor_.stale(), t);
  if (sensor_.bad() && sensor_.badCycles() * dt_ > options_.sensor_persist + 0.5 * dt_) {
    const DetectedFault cause = sensor_.nonFinite()   ? DetectedFault::kNonFiniteReading
                                : sensor_.saturated() ? DetectedFault::kSaturatedReading
                                                      : DetectedFault::kStaleReading;
    requestHold(cause, t);
  }
  return used;
}

void FaultMonitor::afterStep(double t, const AxisCommand& command, const ControllerState& state,
                             const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             double step_time) {
  contact_.check(command, state);
  watchdog_.check(step_time, q, qd);
  note(DetectedFault::kPayloadSlip, contact_.slip(), t);
  note(DetectedFault::kObstacle, contact_.obstacle(), t);
  note(DetectedFault::kStepTime, watchdog_.stepTimeTripped(), t);
  note(DetectedFault::kJointSpeed, watchdog_.jointSpeedTripped(), t);
  note(DetectedFault::kJointPosition, watchdog_.jointPositionTripped(), t);
  if (contact_.slip()) requestHold(DetectedFault::kPayloadSlip, t);
  if (contact_.obstacle()) requestHold(DetectedFault::kObstacle, t);
  if (watchdog_.stepTimeTripped()) requestHold(DetectedFault::kStepTime, t);
  if (watchdog_.jointSpeedTripped()) requestHold(DetectedFault::kJointSpeed, t);
  if (watchdog_.jointPositionTripped()) requestHold(DetectedFault::kJointPosition, t);
}

double FaultMonitor::detectedAt(DetectedFault f, double since) const {
  const Episodes& e = episodes_[static_cast<int>(f)];
  for (int k = 0; k < e.count; ++k)
    if (e.start[k] >= since - 0.5 * dt_) return e.start[k];
  return -1;
}

double FaultMonitor::episodeEnd(DetectedFault f, double start) const {
  const Episodes& e = episodes_[static_cast<int>(f)];
  for (int k = 0; k < e.count; ++k)
    if (e.start[k] >= start - 0.5 * dt_) return e.end[k];
  return -1;
}

}  // namespace taskframe::control
