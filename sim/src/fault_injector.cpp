#include "taskframe/sim/fault_injector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "taskframe/sim/cylinder_scene.hpp"

namespace taskframe::sim {
namespace {

using Type = task::FaultSpec::Type;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool isPlantFault(Type t) { return t == Type::kPayloadSlip || t == Type::kObstacle; }

/// The seed of the encoder noise: the first encoder-noise fault's (a documented default of 16).
unsigned long long noiseSeed(const std::vector<task::FaultSpec>& faults) {
  for (const task::FaultSpec& f : faults)
    if (f.type == Type::kEncoderNoise) return f.seed;
  return 16;
}

}  // namespace

// --- FaultInjector --------------------------------------------------------------------------

FaultInjector::FaultInjector(const std::vector<task::FaultSpec>& faults, int dof, double dt)
    : faults_(faults), dt_(dt), rng_(noiseSeed(faults)) {
  const int length = task::FaultSpec::kMaxDelayCycles + 1;
  q_line_ = Eigen::MatrixXd::Zero(dof, length);
  qd_line_ = Eigen::MatrixXd::Zero(dof, length);
  reading_line_ = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, length);
  seen_.q = Eigen::VectorXd::Zero(dof);
  seen_.qd = Eigen::VectorXd::Zero(dof);
  seen_.reading.setZero();
}

FaultInjector::Vector6d FaultInjector::sensorFaults(double t, const Vector6d& reading) {
  Vector6d out = reading;
  bool repeat = false;
  for (const task::FaultSpec& f : faults_) {
    if (!f.activeAt(t, dt_)) continue;
    switch (f.type) {
      case Type::kSensorDropout:
        repeat = has_packet_;
        break;
      case Type::kSensorNaN:
        out.setConstant(kNaN);
        break;
      case Type::kSensorSpike:
        // One cycle only: the cycle whose time is nearest to `at`.
        if (std::abs(t - f.at) < 0.5 * dt_) out += f.value;
        break;
      case Type::kSensorSaturation:
        for (int i = 0; i < 6; ++i) out[i] = std::clamp(out[i], -f.limit[i], f.limit[i]);
        break;
      default:
        break;
    }
  }
  if (repeat) out = last_packet_;
  last_packet_ = out;
  has_packet_ = true;
  return out;
}

int FaultInjector::delayAt(double t) const {
  int cycles = 0;
  for (const task::FaultSpec& f : faults_)
    if (f.type == Type::kDelay && f.activeAt(t, dt_)) cycles = std::max(cycles, f.cycles);
  return cycles;
}

const FaultInjector::Seen& FaultInjector::apply(double t, const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& qd,
                                                const Vector6d& reading) {
  const int length = static_cast<int>(q_line_.cols());
  head_ = (head_ + 1) % length;
  ++pushed_;
  q_line_.col(head_) = q;
  for (const task::FaultSpec& f : faults_) {
    if (f.type != Type::kEncoderNoise || !f.activeAt(t, dt_) || f.sd <= 0) continue;
    for (Eigen::Index j = 0; j < q.size(); ++j) q_line_(j, head_) += f.sd * normal_(rng_);
  }
  qd_line_.col(head_) = qd;
  reading_line_.col(head_) = sensorFaults(t, reading);
  // k cycles late: the sample pushed k cycles ago (the oldest one while fewer exist).
  const int k = static_cast<int>(std::min<long>(delayAt(t), pushed_ - 1));
  const int index = (head_ - k + length) % length;
  seen_.q = q_line_.col(index);
  seen_.qd = qd_line_.col(index);
  seen_.reading = reading_line_.col(index);
  return seen_;
}

// --- PlantFaults ----------------------------------------------------------------------------

PlantFaults::PlantFaults(const std::vector<task::FaultSpec>& faults, double dt) : dt_(dt) {
  for (const task::FaultSpec& f : faults)
    if (isPlantFault(f.type)) faults_.push_back(f);
  done_.assign(faults_.size(), false);
}

void PlantFaults::apply(double t, CylinderScene& scene) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const task::FaultSpec& f = faults_[i];
    if (done_[i] || t < f.at - 0.5 * dt_) continue;
    done_[i] = true;
    if (f.type == Type::kPayloadSlip) scene.releasePayload();
    if (f.type == Type::kObstacle) scene.addObstacle(f.position, f.size);
  }
}

HybridDisturbances withTaskFaults(const HybridDisturbances& base,
                                  const std::vector<task::FaultSpec>& faults) {
  HybridDisturbances d = base;
  if (d.plane_drop_time >= 0) return d;
  for (const task::FaultSpec& f : faults) {
    if (f.type != Type::kPlaneDrop) continue;
    d.plane_drop_time = f.at;
    d.plane_drop_depth = f.depth;
    break;
  }
  return d;
}

control::FaultMonitorOptions faultMonitorOptions(const std::vector<task::FaultSpec>& faults,
                                                 bool sensor_has_noise, double friction) {
  control::FaultMonitorOptions o;
  o.contact.friction = friction;
  for (const task::FaultSpec& f : faults) {
    if (f.type != Type::kSensorSaturation) continue;
    o.sensor.limit = f.limit;
    o.sensor_range_from = f.at;
  }
  if (!sensor_has_noise) o.sensor.stale_cycles = 0;
  return o;
}

// --- records --------------------------------------------------------------------------------

namespace {

using control::DetectedFault;

/// The detection that reveals an injected fault of type `t`; false when none can.
bool detectionOf(Type t, DetectedFault& d) {
  switch (t) {
    case Type::kSensorDropout:
      d = DetectedFault::kStaleReading;
      return true;
    case Type::kSensorNaN:
      d = DetectedFault::kNonFiniteReading;
      return true;
    case Type::kSensorSaturation:
      d = DetectedFault::kSaturatedReading;
      return true;
    case Type::kPayloadSlip:
      d = DetectedFault::kPayloadSlip;
      return true;
    case Type::kObstacle:
      d = DetectedFault::kObstacle;
      return true;
    default:
      return false;
  }
}

bool isSensorReadingFault(Type t) {
  return t == Type::kSensorDropout || t == Type::kSensorNaN || t == Type::kSensorSaturation;
}

std::string stopText(const FaultRecord& r) {
  std::ostringstream o;
  o << "fault " << r.type << " (at t = " << r.at << " s, detected at " << r.detected_at
    << " s): " << r.response;
  return o.str();
}

}  // namespace

std::vector<FaultRecord> faultRecords(const std::vector<task::FaultSpec>& faults,
                                      const control::FaultMonitor& monitor, double contact_lost_at,
                                      std::string& stopped) {
  std::vector<FaultRecord> out;
  const double hold_at = monitor.holdRequested() ? monitor.holdRequestedAt() : -1;
  bool hold_explained = hold_at < 0;
  for (const task::FaultSpec& f : faults) {
    FaultRecord r;
    r.type = std::string(task::faultTypeName(f.type));
    r.at = f.at;
    DetectedFault d{};
    if (f.type == Type::kPlaneDrop) {
      r.detected_at = contact_lost_at >= f.at - 1e-9 ? contact_lost_at : -1;
      r.response = r.detected_at >= 0 ? "safe-hold" : "none";
      if (r.detected_at >= 0 && stopped.empty()) stopped = stopText(r);
    } else if (detectionOf(f.type, d)) {
      r.detected_at = monitor.detectedAt(d, f.at);
      const bool held = hold_at >= 0 && monitor.holdCause() == d && hold_at >= f.at - 1e-9;
      if (r.detected_at < 0) {
        r.response = "none";
      } else if (held) {
        r.response = f.type == Type::kObstacle ? "stop-path" : "safe-hold";
      } else {
        r.response = isSensorReadingFault(f.type) ? "hold-estimate" : "none";
      }
      if (held && !hold_explained) {
        hold_explained = true;
        stopped = stopText(r);
      }
    } else {
      r.response = "ride-through";
    }
    out.push_back(r);
  }
  if (!hold_explained) {
    FaultRecord r;
    r.type = control::detectedFaultName(monitor.holdCause());
    r.at = hold_at;
    r.detected_at = hold_at;
    r.response = "safe-hold";
    out.push_back(r);
    stopped = stopText(r);
  }
  return out;
}

}  // namespace taskframe::sim
