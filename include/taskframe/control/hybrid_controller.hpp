#pragma once
/// @file The hybrid force/motion controller in the task frame (docs/hybrid-control.md;
/// docs/control-reference.md; Khatib 1987; Raibert–Craig 1981; De Luca, Robotics 2, "Hybrid
/// force/velocity control").
///
/// Frames: W world (the model is placed so its base frame is W), T task frame with origin o_T at
/// a point fixed on the payload (GrippedPayload::p_payload_origin; by default the base centre).
/// Twists [v; ω] are the payload's absolute twist at o_T, wrenches [f; m] what the payload applies
/// to the environment at o_T; both in T's coordinates.
///
/// The controller sees only q, q̇ and the wrist sensor (the wrench the payload applies to the
/// flange, tool axes, about the tool origin). Its step allocates nothing and throws nothing; all
/// scratch is preallocated at construction (joint-space types of at most kMaxJoints entries).
/// Six joints (J_o square) or seven (one redundant degree of freedom: the task acceleration is
/// resolved with the dynamically consistent generalized inverse, a posture task in its null space;
/// docs/hybrid-control.md, "Redundant arms (7 dof)"); near singularities the joint acceleration is
/// found by damped least squares.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>

#include "taskframe/control/gripped_payload.hpp"
#include "taskframe/control/hybrid_laws.hpp"
#include "taskframe/control/jacobian_solve.hpp"
#include "taskframe/control/joint_disturbance_observer.hpp"
#include "taskframe/control/payload_mass_fit.hpp"
#include "taskframe/control/wrench_estimator.hpp"
#include "taskframe/model/payload.hpp"
#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"
#include "taskframe/spatial/types.hpp"
#include "taskframe/task/hybrid_settings.hpp"
#include "taskframe/task/hybrid_task.hpp"
#include "taskframe/task/path.hpp"

namespace taskframe::control {

using spatial::Matrix6d;
using spatial::Vector6d;
using Vector6i = Eigen::Matrix<int, 6, 1>;

/// What the controller measured and computed in its last step (for phases, faults and logs).
struct ControllerState {
  Eigen::Isometry3d T_world_task = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_payload = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_tool = Eigen::Isometry3d::Identity();
  Vector6d twist_task = Vector6d::Zero();       ///< V_T from q, q̇
  Vector6d wrench_task = Vector6d::Zero();      ///< F̂_T: tared, compensated, filtered
  Vector6d wrench_task_raw = Vector6d::Zero();  ///< the same before the filter
  Vector6d error_task = Vector6d::Zero();       ///< e_T on the motion axes (m, rad)
  Vector6d wrench_command = Vector6d::Zero();   ///< F* on the force axes
  task::PathPoint path_point;  ///< closest path point to o_T (s, lateral, tangent, κ)
  double path_error = 0;       ///< m, |lateral offset|
  double sigma_min = 0;        ///< smallest singular value of J_o (power-iteration estimate)
  bool dls_active = false;
  /// rad: ‖(I − J̄ J_o)(q_rest − q)‖, the part of the posture error that the null-space posture
  /// task can remove (7 joints; 0 for 6).
  double posture_error = 0;
  /// kg, the payload's mass the controller uses: its model's, plus what it has identified in
  /// contact (PayloadMassFit; the decoupled law on a frictionless plane).
  double payload_mass = 0;
  /// An impact on a plane: the payload's acceleration along the normal far beyond the command
  /// (decoupled law). The force loop holds (no proportional term, the integral frozen) until the
  /// payload follows the command again and the wrench filter has forgotten it
  /// (docs/hybrid-control.md, "Through an impact").
  bool force_loop_held = false;
  bool saturated = false;  ///< τ exceeded a joint's tau_max (the integrators held this step)
  bool finite = true;      ///< false when a NaN or Inf appeared (the runner stops)
};

class HybridController {
 public:
  /// `robot` is the arm alone with its base at T_world_base; `path` (may be null for tasks without
  /// one) must outlive the controller. Throws std::invalid_argument unless the arm has 6 joints,
  /// or 7 with the decoupled law.
  HybridController(const model::RobotModel& robot, const Eigen::Isometry3d& T_world_base,
                   const GrippedPayload& payload, const task::ControllerSettings& gains,
                   const task::TaskFrameSpec& task_frame, const task::Path* path, double dt);

  /// The arm with the payload merged into its last link, placed in W.
  const model::RobotModel& model() const { return model_; }

  /// Starts from the measured state: desired pose = measured pose, integrators and filters
  /// cleared, s hint from the closest path point. Call once before the first step.
  /// The posture q_rest of the null-space task (7 joints) is set here: each joint's mid-range
  /// where the robot file limits it on both sides, else its position at reset.
  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Vector6d& sensor);
  /// Jump-free phase switch: desired pose = measured pose; force integrators cleared (the phase
  /// sequencer blends the force reference from the measured wrench).
  void restartTargets();

  /// The contact wrench estimator (tare, payload compensation, filters) the step feeds.
  WrenchEstimator& estimator() { return estimator_; }
  const WrenchEstimator& estimator() const { return estimator_; }
  /// τ̂_d (N·m): the joint disturbance observer's estimate of what the arm's model misses, zero
  /// while it is off or taring (decoupled law; docs/hybrid-control.md).
  const JointVector& jointDisturbance() const { return observer_.estimate(); }
  /// The payload's mass identified in contact (decoupled law).
  const PayloadMassFit& massFit() const { return mass_fit_; }

  /// One control step at the sampled state. Returns τ (N·m), always finite: a non-finite
  /// reading is replaced by the last finite one, a non-finite τ (from a non-finite q or q̇) by
  /// the last finite τ, with state().finite false. Allocation-free, never throws.
  const JointVector& step(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Vector6d& sensor, const AxisCommand& command);

  const ControllerState& state() const { return state_; }
  /// J_o of the last step: the 6×n point Jacobian of o_T on the payload, [v; ω] in W.
  const TaskJacobian& jacobian() const { return J_; }
  /// M of the last step (n×n, the arm with the payload, W).
  const JointMatrix& massMatrix() const { return M_; }
  /// The dynamically consistent generalized inverse of the last step's J_o, J̄ = M⁻¹ J_oᵀ Λ
  /// (n×6; 7 joints only, zero for 6).
  const TaskJacobianTransposed& dynamicallyConsistentInverse() const {
    return redundant_solver_.inverse();
  }
  /// The posture q_rest of the null-space task (rad), set by reset().
  const JointVector& posture() const { return q_rest_; }
  /// q̈₀ of the last step (rad/s²): the posture task's joint acceleration before the null-space
  /// projection (7 joints).
  const JointVector& postureAcceleration() const { return qdd_posture_; }
  /// Steps in which damped least squares was active since reset.
  long dlsSteps() const { return dls_steps_; }
  /// Steps in which the force loop held through an impact since reset.
  long impactHoldSteps() const { return impact_hold_total_; }
  /// The payload's pose and motion at the last step (its acceleration from the q̇ difference).
  const PayloadMotion& payloadMotion() const { return motion_; }

 private:
  // The step's parts, in the order it calls them (docs/control-reference.md steps 0–4).
  /// J_o, J̇_o q̇, M, n, the task frame and the closest path point at (q, q̇).
  void kinematics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  /// The payload's acceleration at o_T over the last step, J_o q̈ + J̇_o q̇ with q̈ = Δq̇ / dt.
  void estimateAcceleration(const Eigen::VectorXd& qd);
  /// e_T on the motion axes (zero on the force axes) and the next step's desired pose.
  void updateMotionErrors(const AxisCommand& command);
  /// The contact's Coulomb friction on the motion axes (T, the payload's wrench on the plane; zero
  /// on the force axes and without friction or friction_feedforward).
  Vector6d frictionFeedForward(const AxisCommand& command) const;
  /// τ of the decoupled law: q̈* from b = A a_T + Ȧ V_T − J̇_o q̇ (square or redundant solve),
  /// τ = M q̈* + n + J_oᵀ A F.
  void decoupledTorque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Matrix6d& A,
                       const Vector6d& a_task, const AxisCommand& command);
  /// The decoupled law's bumpless transfer: when an axis becomes force-controlled, what the
  /// motion integral held on every axis (an acceleration, K_i ∫ e) becomes the wrench it
  /// produced, Λ A K_i ∫ e, held constant in W from then on, and the integral restarts
  /// (docs/hybrid-control.md, "Integral action on the motion axes").
  void transferMotionIntegral(const Matrix6d& A, const AxisCommand& command);
  /// Λ at the last kinematics() pose, W (kg, kg·m²): the task inertia of the arm with its payload.
  Matrix6d taskInertiaWorld() const;
  /// The wrench estimate of this step, and with it the fit of the payload's mass: the force
  /// directions the contact cannot transmit (AxisCommand::untransmitted_force) in W.
  void estimateWrench(const Vector6d& sensor, const AxisCommand& command);
  /// The joint disturbance observer's sample (decoupled law, joint_observer_hz > 0): reset while
  /// taring.
  void observeJointDisturbance(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               const Vector6d& sensor);
  /// At the observer's first sample: the motion integral gives up what the observer now cancels.
  void handOverToObserver();
  /// −S_c τ̂_d (N·m): the observer's estimate on the joints it is cancelled on, zero elsewhere.
  JointVector cancelledDisturbance() const;
  /// Sets state().force_loop_held: through an impact along a plane's normal, its aftermath and
  /// the wrench filter's memory of it.
  void holdThroughImpact(const AxisCommand& command);
  /// q̈* = J_o⁻¹ b (DLS near singularities), or for 7 joints J̄ b + (I − J̄ J_o) q̈₀.
  void resolveAcceleration(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Vector6d& b);

  model::RobotModel model_;
  model::Workspace ws_;
  task::ControllerSettings gains_;
  task::TaskFrameSpec task_frame_;
  Eigen::Isometry3d T_plane_world_;  // the path's plane frame P, inverted
  const task::Path* path_;
  double dt_;
  int last_;
  int dof_;
  Eigen::Vector3d p_link_o_;           // o_T in the last body's file link frame
  Eigen::Vector3d p_joint_o_;          // o_T in the last joint frame
  Eigen::Isometry3d T_joint_payload_;  // payload frame in the last joint frame
  Eigen::Isometry3d T_joint_tool_;
  Vector6d lambda0_;  // diagonal task inertia at reset (kg, kg·m²): Jacobian transpose, impedance

  // Per-step scratch and state (fixed size: no allocation).
  TaskJacobian J_;
  JointMatrix M_;
  Matrix6d J_square_;  // J_o for 6 joints, fixed size for the square solve
  Vector6d qdd_square_;
  Vector6d jdot_qdot_;
  PayloadMotion motion_;
  WrenchEstimator estimator_;
  JointDisturbanceObserver observer_;  // τ̂_d of the arm (decoupled law)
  JointVector tau_applied_;            // the last command as the motors apply it (clamped), N·m
  std::array<bool, kMaxJoints> observer_cancels_{};  // the joints whose τ̂_d is cancelled
  JointVector n_, qdd_, qdd_prev_, qd_prev_, tau_;
  JacobianSolver solver_;  // J_o⁻¹ with damped least squares near singularities (6 joints)
  RedundantJacobianSolver redundant_solver_;  // J̄ and the null-space solve (7 joints)
  JointVector q_rest_, qdd_posture_;          // posture q_rest (rad), q̈₀ (rad/s²)
  JointVector posture_delta_;                 // scratch: (I − J̄ J_o)(q_rest − q), rad
  Eigen::Vector3d p_desired_;
  Eigen::Matrix3d R_desired_;
  Vector6d integral_force_world_ = Vector6d::Zero();   // ∫ A S_f (F_d − F̂) dt, W axes
  Vector6d integral_motion_world_ = Vector6d::Zero();  // ∫ A S_v e_T dt, W axes (m·s, rad·s)
  Vector6d wrench_held_world_ = Vector6d::Zero();      // the transferred integral, [N; N·m] in W
  PayloadMassFit mass_fit_;                            // δm from the untransmitted residual
  Eigen::Matrix3d P_untransmitted_world_ = Eigen::Matrix3d::Zero();  // this step's, W
  Eigen::Vector3d accel_command_world_ = Eigen::Vector3d::Zero();    // o_T's, last step, m/s²
  Eigen::Vector3d accel_com_untransmitted_world_ = Eigen::Vector3d::Zero();  // P a_c, m/s²
  std::array<bool, 6> force_axes_prev_{};                                    // S_f of the last step
  JointVector tau_max_;                                                      // N·m, 0 = unlimited
  JointVector tau_last_finite_;  // the last finite command (N·m)
  double s_hint_ = 0;
  long dls_steps_ = 0;
  long impact_memory_steps_;   // the hold after an impact: kImpactMemory filter time constants
  long impact_hold_left_ = 0;  // steps of it still to go
  long impact_hold_total_ = 0;
  ControllerState state_;
};

}  // namespace taskframe::control
