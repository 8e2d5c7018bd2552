#pragma once
/// @file The velocity interface of a position/velocity-controlled arm (issue 17): Bullet's joint
/// velocity motors (one btMultiBodyJointMotor per joint, max impulse τ_max·dt), the controller
/// run every m-th physics step (controller.rate) and a servo delay of whole control periods
/// between a command and the motors acting on it (controller.servo_delay).

#include <Eigen/Core>
#include <array>
#include <vector>

#include "taskframe/control/velocity_hybrid_controller.hpp"
#include "taskframe/sim/hybrid_run.hpp"
#include "taskframe/sim/robot_body.hpp"
#include "taskframe/task/hybrid_task.hpp"

class btMultiBodyJointMotor;

namespace taskframe::sim {

/// One velocity motor per joint: the motor's constraint row drives the joint's velocity to the
/// target within the step, bounded by τ_max·dt (unbounded joints: 1e6 N·m·dt).
class JointVelocityServo {
 public:
  JointVelocityServo(World& world, RobotBody& robot);
  ~JointVelocityServo();
  JointVelocityServo(const JointVelocityServo&) = delete;
  JointVelocityServo& operator=(const JointVelocityServo&) = delete;
  /// Targets q̇ (robot coordinates) from the next step on. Allocates nothing.
  void setTargets(const Eigen::VectorXd& qd);
  /// After a physics step: counts the joints whose motor impulse reached its bound τ_max·dt in
  /// it (the servo saturated: the joint did not reach its target). Returns how many.
  int countBoundImpulses();
  long boundSteps() const { return bound_steps_; }
  const std::vector<long>& boundPerJoint() const { return bound_per_joint_; }

 private:
  World& world_;
  RobotBody& robot_;
  std::vector<btMultiBodyJointMotor*> motors_;
  Eigen::VectorXd theta_dot_;
  std::vector<double> max_impulse_;  // N·m·s per joint
  long bound_steps_ = 0;
  std::vector<long> bound_per_joint_;
};

/// The contact stiffness per axis of T the admittance gains are derived from (N/m; N·m/rad):
/// the plane's `stiffness` k (or `rigid_stiffness` for a rigid plane) on translations, and on
/// rotations about an in-plane axis the base ring's k r²/2 (N equal springs k/N on a ring of
/// radius r: Σ (k/N) (r sin φ_i)² = k r²/2); none about the normal (normal springs do not
/// resist torsion) nor along the plane, so K_f = 0 there.
control::Vector6d contactStiffness(const task::HybridTask& task);

/// The payload's mass (translations, kg) and its moments of inertia about o_T (rotations,
/// kg·m², about the task axes at the start: a solid cylinder, Steiner from its centre).
control::Vector6d payloadInertia(const task::HybridTask& task);

/// Physics steps per control period m: 1 / (rate·dt) for the velocity interface with a rate,
/// else 1 (the controller runs every physics step).
int controlSteps(const task::HybridTask& task);
/// The controller's period T = m dt (s).
double controlPeriod(const task::HybridTask& task);

/// The velocity-controlled plant and its controller, stepped from the runner's loop.
class VelocityInterface {
 public:
  VelocityInterface(World& world, RobotBody& robot, control::HybridController& estimator,
                    const task::HybridTask& task);
  /// Steps per control period m = 1 / (rate·dt).
  int stepsPerPeriod() const { return steps_per_period_; }
  double period() const { return period_; }
  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const control::Vector6d& sensor);
  /// Physics step `step`: on a control tick runs the controller and queues its q̇*; sets the
  /// motors to the command due now (servo_delay periods old). Allocates nothing.
  void step(long step, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
            const control::Vector6d& sensor, const control::AxisCommand& command);
  /// The joint velocities the motors are driving to in this step (rad/s).
  const Eigen::VectorXd& applied() const { return applied_; }
  const control::VelocityHybridController& controller() const { return controller_; }
  const JointVelocityServo& servo() const { return servo_; }
  /// The parameters used and the limits' counts so far.
  VelocityInterfaceReport report() const;

 private:
  JointVelocityServo servo_;
  control::AdmittanceDesign design_;
  control::Vector6d stiffness_;
  control::VelocityHybridController controller_;
  int steps_per_period_ = 1;
  double period_ = 0;
  int delay_ = 0;
  /// Ring buffer of the last delay + 1 commands.
  std::array<control::Vector6d, task::ControllerSettings::kMaxServoDelay + 1> queue_{};
  long ticks_ = 0;
  Eigen::VectorXd applied_;
  control::Vector6d gains_kp_, accel_max_;
  Eigen::VectorXd qd_max_;  // rad/s, the robot file's (0: none)
  double measured_speed_ratio_ = 0;
};

}  // namespace taskframe::sim
