#pragma once
/// @file The faults of a task's `faults:` section in the simulated loop (issue 16;
/// docs/reliability.md, "Faults").
///
/// - FaultInjector sits between the plant and the controller: it takes what the plant measured
///   (t, q, q̇, the wrist sensor's reading) and returns what the controller sees, with the
///   sensor-side faults applied in the order of a real loop: the sensor's own faults (dropout,
///   NaN, spike, saturation), then the encoders' noise on q, then the transport delay of all three.
///   Fixed-size ring buffers, sized at construction: apply() allocates nothing.
/// - PlantFaults changes the scene at the faults' times (payload slip, obstacle); the plane drop
///   goes through HybridDisturbances (withTaskFaults), the mechanism the decoupling tests use.
/// - faultRecords matches the injected faults with what the controller's FaultMonitor detected.

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "taskframe/control/fault_monitor.hpp"
#include "taskframe/sim/fault_record.hpp"
#include "taskframe/sim/hybrid_run.hpp"
#include "taskframe/task/faults.hpp"

namespace taskframe::sim {

class CylinderScene;

class FaultInjector {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  /// What the controller sees in one cycle.
  struct Seen {
    Eigen::VectorXd q, qd;  ///< rad (m for prismatic joints), rad/s (m/s)
    Vector6d reading;       ///< N, N·m, tool axes
  };

  /// `faults`: the task's list (its sensor-side entries are used); `dof`: joints; `dt`: s.
  FaultInjector(const std::vector<task::FaultSpec>& faults, int dof, double dt);

  /// The cycle at time t (s): the plant's q, q̇ and reading in, what the controller sees out.
  const Seen& apply(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                    const Vector6d& reading);

 private:
  Vector6d sensorFaults(double t, const Vector6d& reading);
  int delayAt(double t) const;

  std::vector<task::FaultSpec> faults_;
  double dt_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Vector6d last_packet_ = Vector6d::Zero();  // the sensor's last output
  bool has_packet_ = false;
  // Delay line: column k of each buffer is one cycle; head_ the newest.
  Eigen::MatrixXd q_line_, qd_line_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> reading_line_;
  int head_ = -1;
  long pushed_ = 0;
  Seen seen_;
};

/// Applies the plant faults (payload-slip, obstacle) to the scene when their time comes.
class PlantFaults {
 public:
  PlantFaults(const std::vector<task::FaultSpec>& faults, double dt);
  /// Before the physics step at time t (s).
  void apply(double t, CylinderScene& scene);

 private:
  std::vector<task::FaultSpec> faults_;  // plant faults only
  std::vector<bool> done_;
  double dt_;
};

/// `base` with the task's first plane-drop fault as its plane drop (unless `base` has one).
HybridDisturbances withTaskFaults(const HybridDisturbances& base,
                                  const std::vector<task::FaultSpec>& faults);

/// The FaultMonitor's options for a run of a task whose faults are `faults`: the sensor's range
/// from a sensor-saturation fault, staleness checks only for a noisy sensor (a noise-free one
/// may repeat itself at rest), the contact's Coulomb coefficient `friction`.
control::FaultMonitorOptions faultMonitorOptions(const std::vector<task::FaultSpec>& faults,
                                                 bool sensor_has_noise, double friction);

/// The records of a finished run: each injected fault matched with the monitor's first detection
/// of its kind at or after its time (plane-drop with the contact loss at `contact_lost_at`, s,
/// < 0: none), then the monitor's hold cause when no injected fault accounts for it. `stopped`
/// receives the text naming the fault that stopped the task, or stays empty.
std::vector<FaultRecord> faultRecords(const std::vector<task::FaultSpec>& faults,
                                      const control::FaultMonitor& monitor, double contact_lost_at,
                                      std::string& stopped);

}  // namespace taskframe::sim
