#pragma once
/// @file Fault detection on the controller's side (issue 16; docs/reliability.md, "Faults"):
/// what a controller can tell from its own inputs — the wrist sensor's reading, q̇, the task-frame
/// twist and wrench estimates of HybridController, and its own step time — with no knowledge of
/// the plant. Three small monitors and one owner that records the first detection of each kind:
///
/// - SensorMonitor: non-finite and out-of-range (saturated) readings at once, a stale sensor
///   (identical packets) after `stale_cycles`; hands the controller the last good reading.
/// - ContactMonitor: a payload slip (motion on a force-controlled translational axis while the
///   estimated force there has not vanished) and an obstacle (a force beyond the contact's
///   friction and a threshold on a motion axis whose natural constraint is a zero force), each
///   for `steps` cycles.
/// - Watchdog: the controller's step time (thread CPU time) over a budget for `overruns`
///   consecutive steps, and any |q̇_j| beyond a joint-speed limit.
///
/// Everything is fixed-size: check calls allocate nothing and never throw.

#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

#include "taskframe/control/hybrid_controller.hpp"

namespace taskframe::control {

/// The kinds of fault a monitor can detect.
enum class DetectedFault {
  kNonFiniteReading,  ///< a NaN or Inf in the sensor reading
  kSaturatedReading,  ///< a component at or beyond the sensor's range
  kStaleReading,      ///< the same packet `stale_cycles` times in a row
  kPayloadSlip,       ///< motion where the contact holds a force (the grip let go)
  kObstacle,          ///< a force where the contact model says there is none
  kStepTime,          ///< the controller's step took longer than its budget
  kJointSpeed,        ///< a joint faster than the limit
  kJointPosition,     ///< a joint beyond its position limits
};
constexpr int kDetectedFaultCount = 8;

/// Name used in summaries and messages (`non-finite-reading`, …).
const char* detectedFaultName(DetectedFault f);

struct SensorMonitorOptions {
  /// Range of each reading component (N, N·m, tool axes); a reading with |r_i| ≥ limit_i is
  /// saturated. 0: no range check on that component.
  Vector6d limit = Vector6d::Zero();
  /// A reading bit-identical to the previous one this many times in a row is stale; 0: off (a
  /// noise-free simulated sensor may legitimately repeat itself).
  int stale_cycles = 3;
};

/// Checks each reading before the controller sees it.
class SensorMonitor {
 public:
  explicit SensorMonitor(const SensorMonitorOptions& options = {}) : options_(options) {}
  /// Checks `reading` (tool axes, N and N·m) and returns what the controller should use: the
  /// reading itself when good, else the last good one (the clipped reading while none exists;
  /// zero if that is not finite either). `range`: whether the range check applies this cycle.
  const Vector6d& check(const Vector6d& reading, bool range = true);
  /// This cycle's verdict.
  bool bad() const { return bad_; }
  bool nonFinite() const { return non_finite_; }
  bool saturated() const { return saturated_; }
  bool stale() const { return stale_; }
  /// Consecutive bad cycles up to this one.
  int badCycles() const { return bad_cycles_; }

 private:
  SensorMonitorOptions options_;
  Vector6d previous_ = Vector6d::Zero();
  Vector6d last_good_ = Vector6d::Zero();
  Vector6d fallback_ = Vector6d::Zero();
  bool has_previous_ = false, has_good_ = false;
  int repeats_ = 0, bad_cycles_ = 0;
  bool bad_ = false, non_finite_ = false, saturated_ = false, stale_ = false;
};

struct ContactMonitorOptions {
  /// m/s: |v_i| on a force-controlled translational axis in contact beyond which the payload is
  /// taken to move through its constraint (2× the cylinder task's approach speed).
  double slip_speed = 0.02;
  /// Fraction of |F_d,i| the estimated force must keep for a motion to count as a slip (below
  /// it, the contact itself is lost: HybridPhases' ContactLossRule).
  double slip_force_fraction = 0.3;
  /// N: |f̂_i| on a motion-controlled translational axis whose natural constraint is f_i = 0,
  /// beyond the contact's friction.
  double obstacle_force = 3.0;
  /// Coulomb coefficient of the contact: up to μ |f̂_n| on a motion axis is friction, where f̂_n
  /// is the largest force on a force-controlled translational axis (the normal force).
  double friction = 0;
  /// N/m: the contact's stiffness along the task frame's z (a compliant plane's normal);
  /// infinity: rigid. A compliant contact moves with its force, v_z = ḟ_z / k (the payload sinks
  /// as it presses harder), which is not a slip.
  double normal_stiffness = std::numeric_limits<double>::infinity();
  /// Checks per controller period (the monitor checks every physics step; the estimate changes
  /// once a period): ḟ is differenced over one period.
  int period_steps = 1;
  int steps = 5;  ///< consecutive control steps
};

/// Slip and obstacle detection from the controller's own estimates (task frame T).
class ContactMonitor {
 public:
  /// `dt`: the time between two checks (s).
  ContactMonitor(const ContactMonitorOptions& options, double dt);
  /// After a controller step: `command` as given to it, `state` as it left it.
  void check(const AxisCommand& command, const ControllerState& state);
  bool slip() const { return slip_steps_ >= options_.steps; }
  bool obstacle() const { return obstacle_steps_ >= options_.steps; }

 private:
  /// The rate of the estimated normal force over the last period (N/s); 0 until one has passed.
  double normalForceRate(double f_z);

  ContactMonitorOptions options_;
  double period_;  // s, over which ḟ is differenced
  int slip_steps_ = 0, obstacle_steps_ = 0;
  std::vector<double> f_z_history_;  // the last period_steps + 1 estimates of f_z (N)
  long checks_ = 0;
};

struct WatchdogOptions {
  /// s of thread CPU time a control step may take (half the 1 ms control period of the tasks).
  double step_time = 0.5e-3;
  int overruns = 3;  ///< consecutive steps over the budget
  /// |q̇_j| limit, rad/s (m/s for prismatic joints), for a joint whose robot file gives none:
  /// the UR5e's joint speed limit (180°/s, UR5e technical specifications).
  double joint_speed = 3.14159265358979323846;
  /// Per joint, from the robot file (URDF limits, YAML q_min/q_max/qd_max; empty: none): the
  /// position range (rad or m) and the speed limit (0: joint_speed).
  Eigen::VectorXd q_min, q_max, qd_max;
};

class Watchdog {
 public:
  explicit Watchdog(const WatchdogOptions& options = {}) : options_(options) {}
  /// `step_time`: s of CPU time of the last control step; `q`, `qd`: the joint positions and
  /// velocities it saw.
  void check(double step_time, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  bool stepTimeTripped() const { return overruns_ >= options_.overruns; }
  bool jointSpeedTripped() const { return joint_speed_; }
  bool jointPositionTripped() const { return joint_position_; }
  const WatchdogOptions& options() const { return options_; }

 private:
  WatchdogOptions options_;
  int overruns_ = 0;
  bool joint_speed_ = false;
  bool joint_position_ = false;
};

struct FaultMonitorOptions {
  SensorMonitorOptions sensor;
  ContactMonitorOptions contact;
  WatchdogOptions watchdog;
  /// s: a bad reading for longer than this asks for the safe hold (before it, the controller
  /// holds the last good estimate).
  double sensor_persist = 0.05;
  /// s: the range check applies from this time on (when the sensor is given its range).
  double sensor_range_from = 0;
};

/// The three monitors, the first detection time of each kind, and whether to hold.
class FaultMonitor {
 public:
  FaultMonitor(const FaultMonitorOptions& options, double dt);
  /// Before the controller step at time t (s): the reading the controller should use.
  const Vector6d& sensor(double t, const Vector6d& reading);
  /// After it: its command and state, the q̇ it saw, its CPU time (s).
  void afterStep(double t, const AxisCommand& command, const ControllerState& state,
                 const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double step_time);
  /// True once a detected fault calls for the safe hold (persistent bad reading, slip, obstacle,
  /// watchdog).
  bool holdRequested() const { return hold_ >= 0; }
  /// The fault that asked for the hold (valid when holdRequested()).
  DetectedFault holdCause() const { return hold_cause_; }
  double holdRequestedAt() const { return hold_; }
  /// s of the first detection of `f` at or after `since` (s); < 0: never. Every detection is
  /// kept as the first time of each of its episodes (up to kEpisodes per kind).
  double detectedAt(DetectedFault f, double since) const;
  /// s of the last cycle of the episode of `f` that started at `start` (s).
  double episodeEnd(DetectedFault f, double start) const;
  const FaultMonitorOptions& options() const { return options_; }

  static constexpr int kEpisodes = 16;

 private:
  void note(DetectedFault f, bool now, double t);
  void requestHold(DetectedFault f, double t);

  FaultMonitorOptions options_;
  double dt_;
  SensorMonitor sensor_;
  ContactMonitor contact_;
  Watchdog watchdog_;
  struct Episodes {
    std::array<double, kEpisodes> start{}, end{};
    int count = 0;
    bool active = false;
  };
  std::array<Episodes, kDetectedFaultCount> episodes_{};
  double hold_ = -1;
  DetectedFault hold_cause_ = DetectedFault::kNonFiniteReading;
};

}  // namespace taskframe::control
