#pragma once
/// @file The simulation of a `kind: hybrid` task with the cylinder scene (issue 4): builds the
/// UR5e-with-payload plant in Bullet, solves the start pose, checks that the path is reachable,
/// runs the phases under the hybrid controller at the task's dt, enforces the torque limits and
/// logs every controlled and constrained quantity in the task frame with the ground truth.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "taskframe/control/hybrid_phases.hpp"
#include "taskframe/sim/fault_record.hpp"
#include "taskframe/task/hybrid_task.hpp"
#include "taskframe/yaml/spec_error.hpp"

namespace taskframe::sim {

class ReplayRecorder;

/// Scripted disturbances for the decoupling and fault tests (times in s of simulated time).
struct HybridDisturbances {
  double plane_drop_time = -1;                                ///< < 0: none
  double plane_drop_depth = 0.01;                             ///< m
  double push_start = -1;                                     ///< < 0: none
  double push_duration = 0;                                   ///< s
  Eigen::Vector3d push_force_task = Eigen::Vector3d::Zero();  ///< N, task axes at push time
  /// A step of `step_delta` on the reference of axis `step_axis` (0..5; < 0: none) at step_time.
  int step_axis = -1;
  double step_time = 0;
  double step_delta = 0;
};

struct HybridRunOptions {
  HybridDisturbances disturbances;
  /// Pose of the robot's base in the world (the frame-invariance test rotates the scene).
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  /// Height (m) of the base face above the plane at the start (the approach closes it).
  double start_clearance = 0.01;
  /// Stop the run at this simulated time (s; < 0: the task's own end).
  double stop_time = -1;
  /// Joint seed for the start pose (empty: a tool-down seed for six-joint arms).
  Eigen::VectorXd q_seed;
  /// The watchdog's limits: s of thread CPU time per control step (< 0: none, a simulated plant
  /// has no deadline), and |q̇_j| in rad/s or m/s (< 0: control::WatchdogOptions' default).
  double watchdog_step_time = -1;
  double watchdog_joint_speed = -1;
};

/// A column-oriented table kept in memory during the run and written as CSV at the end.
class HybridLog {
 public:
  int add(const std::string& name);
  void reserve(std::size_t rows);
  void beginRow();
  void set(int column, double value) { data_[row_start_ + column] = value; }
  std::size_t rows() const { return rows_; }
  int columns() const { return static_cast<int>(names_.size()); }
  const std::vector<std::string>& names() const { return names_; }
  /// Column index by name; -1 when absent.
  int find(const std::string& name) const;
  double at(std::size_t row, int column) const { return data_[row * names_.size() + column]; }
  /// The text column `phase` comes from `phase_names[phase index column]`.
  void write(const std::string& file, int phase_column,
             const std::vector<std::string>& phase_names) const;

 private:
  std::vector<std::string> names_;
  std::vector<double> data_;
  std::size_t rows_ = 0;
  std::size_t row_start_ = 0;
};

/// The columns of a hybrid run's log by name (log.csv, in this order; docs/report.md): indices
/// into the run's HybridLog, −1 for a column this run does not have. Ground truth is Bullet's,
/// in the task frame at the true base centre's nearest path point.
struct HybridLogColumns {
  int t = -1;           ///< s, at the end of the step
  int phase = -1;       ///< index into HybridRunResult::phase_names
  int s = -1;           ///< m, arc length of the nearest path point
  int s_ref = -1;       ///< m, the reference's (NaN while the path is not followed)
  int path_error = -1;  ///< m, signed lateral offset from the path
  int curvature = -1;   ///< 1/m, of the path at s
  /// Per task axis: the true twist (m/s, rad/s) and contact wrench (N, N·m) and their references
  /// (NaN on the other kind of axis), the controller's estimate of the contact wrench, and the
  /// wrist sensor's reading (tool frame).
  std::array<int, 6> twist{}, twist_ref{}, wrench{}, wrench_ref{}, wrench_estimate{}, sensor{};
  int f_z_avg10ms = -1;     ///< N, f_z's 10 ms moving average (what the f_z targets judge)
  int contact_points = -1;  ///< contact points with the environment
  int cop_margin = -1;      ///< m, the centre of pressure's distance inside the support
  int tilt = -1;            ///< rad, the payload's axis against its start
  int contact_moment = -1;  ///< N·m, |(m_x, m_y)| (NaN without contact)
  int path_error_est = -1;  ///< m, the controller's own path error
  /// kg, the payload's mass as the torque-law controller identifies it (its model's at first;
  /// not in velocity-interface runs)
  int payload_mass = -1;
  int depth = -1;           ///< m, the peg's base centre below the hole's mouth (hole only)
  int axis_offset = -1;     ///< m, the peg's axis from the hole's (hole only)
  std::vector<int> q, tau;  ///< per joint: rad or m, N·m or N (after saturation)
  /// Per joint, N·m: the joint disturbance observer's τ̂_d (decoupled torque law with
  /// joint_observer_hz > 0 only), cancelled on the joints its rule admits.
  std::vector<int> tau_d;
  /// Per joint, the velocity interface only: the applied q̇* and the robot file's speed limit as
  /// a band (−1 for a joint without one).
  std::vector<int> qd_cmd, qd_cmd_min, qd_cmd_max;
  int posture_error = -1;     ///< rad, the null-space posture error (redundant arms only)
  int dls_active = -1;        ///< 1 while damped least squares acts
  int saturated_joints = -1;  ///< joints at their torque limit
  /// The column of a quantity that `expect:` or a coupling matrix names (v_x … m_z, or one of
  /// task::kExpectableQuantities), −1 for any other name; `judged`: f_z's 10 ms average.
  int of(std::string_view quantity, bool judged = false) const;
  /// The reference column of an axis quantity (v_x … m_z), −1 for any other name.
  int referenceOf(std::string_view quantity) const;
};

/// What the velocity interface used and how often its limits acted (summary.json
/// `velocity_interface`; docs/hybrid-control.md, "Limits").
struct VelocityInterfaceReport {
  double period = 0;         ///< s, the control period T
  int servo_delay = 0;       ///< control periods
  double loop_gain = 0;      ///< g = K_f k T of the stiffness design (0: the file's K_f)
  double critical_gain = 0;  ///< g_c(servo delay)
  Eigen::VectorXd stiffness, kf, kfi, motion_kp;  ///< per T axis (N/m | N·m/rad; m/(N·s) …; 1/s)
  std::vector<std::string> bound;                 ///< per T axis: file, stiffness, inertial, none
  Eigen::VectorXd qd_max;                         ///< rad/s per joint (0: none), the robot file's
  Eigen::VectorXd max_acceleration;               ///< per T axis (0: none), m/s², rad/s²
  long periods = 0;                               ///< control periods run
  long speed_limited_periods = 0;                 ///< q̇* scaled down to the joint speed limits
  std::vector<long> speed_limited_per_joint;
  double peak_speed_ratio = 0;  ///< max_j |q̇*_j| / bound_j before the scaling
  /// max_j |q̇_j| / qd_max_j of the measured joint speeds over the physics steps (the file's
  /// qd_max: above 1 the watchdog holds)
  double measured_speed_ratio = 0;
  long acceleration_limited_periods = 0;
  long motor_bound_steps = 0;  ///< physics steps with a motor's impulse at its bound τ_max·dt
  std::vector<long> motor_bound_per_joint;
};

struct HybridRunResult {
  bool completed = false;  ///< the last phase ended (or the run reached sim.duration)
  bool diverged = false;   ///< NaN/Inf in the state or the torques
  std::string failure;     ///< why the run failed (diverged, refused)
  /// Why the task was refused before simulating (planHybridStart), at the place in its file.
  std::optional<yaml::SpecError> refusal;
  std::vector<control::PhaseRecord> phases;
  std::vector<std::string> phase_names;  ///< index → name, for the log's phase column
  bool contact_lost = false;
  double contact_lost_at = -1;   ///< s (detected by the controller's sensor estimate)
  double plane_dropped_at = -1;  ///< s
  int collision_link = -1;       ///< the arm's body that touched the environment (the run stopped)
  double collision_at = -1;      ///< s
  long dls_steps = 0;
  long impact_hold_steps = 0;  ///< steps the force loop held through an impact (torque law)
  /// kg, the payload's mass in the controller's model and as it identified it by the run's end
  /// (torque law; 0 in velocity-interface runs).
  double payload_mass_model = 0, payload_mass_identified = 0;
  /// m²/s⁴, the mass fit's Σ |a|² by the run's end (control::PayloadMassFit::weight).
  double payload_mass_weight = 0;
  long saturated_steps = 0;
  std::vector<long> saturated_per_joint;
  std::optional<VelocityInterfaceReport> velocity;  ///< interface velocity only
  long steps = 0;
  double sim_time = 0;
  double wall_time = 0;             ///< s of the stepping loop
  double real_time_factor = 0;      ///< sim_time / wall_time
  double cpu_time = 0;              ///< s of process CPU time in the loop (load-independent)
  double real_time_factor_cpu = 0;  ///< sim_time / cpu_time
  double controller_step_us = 0;    ///< mean
  double bullet_step_us = 0;        ///< mean World::step
  double sensing_us = 0;            ///< mean ground truth + sensor
  double logging_us = 0;            ///< mean
  Eigen::VectorXd q_start;
  HybridLog log;
  HybridLogColumns columns;
  /// The task's faults and what became of them, then detections no injected fault explains.
  std::vector<FaultRecord> faults;
  /// Names the fault that stopped the task (safe hold or stop of the path); empty: none did.
  std::string fault_stop;
};

/// Where a run of the task starts, or why it cannot: the checks made before any simulation.
struct HybridStart {
  /// The payload's base frame (base centre, payload axes) at the start, world.
  Eigen::Isometry3d T_world_base_face = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q;  ///< the start pose's joint positions
  /// o_T in the payload frame (control::taskOriginInPayload), m.
  Eigen::Vector3d p_payload_origin = Eigen::Vector3d::Zero();
  /// The first reason the task cannot be done, at its place in the file: the start pose out of
  /// reach or with a link in the environment, a path point out of reach (or at a singularity,
  /// or past a reconfiguration), or force references beyond a joint's torque limit at rest
  /// (control::staticTorqueExcess, at every path point).
  std::optional<yaml::SpecError> refusal;
};

/// The start pose and the checks before simulating. `taskframe check` and `run` both make them.
HybridStart planHybridStart(const task::HybridTask& task, const HybridRunOptions& options = {});

/// Runs the task. Never throws for a run that fails; bad tasks are rejected by the reader.
HybridRunResult runHybrid(const task::HybridTask& task, const HybridRunOptions& options = {},
                          ReplayRecorder* replay = nullptr);

}  // namespace taskframe::sim
