#include "taskframe/control/hybrid_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"

namespace taskframe::control {
static_assert(kMaxJoints == task::kMaxHybridJoints, "the reader refuses what the controller can't");
namespace {

/// Window (m) of arc length searched around the previous step's s for the closest path point.
constexpr double kPathWindow = 0.05;
/// m/s: the friction feed-forward's regularization of the sliding speed.
constexpr double kSlipSpeed = 1e-3;
/// The tracking gate of the mass fit and of the force loop: the payload's measured acceleration
/// follows the command when it is at most this multiple of the commanded one plus the floor
/// (m/s²); beyond, the payload is in an impact or rocking on its rim.
constexpr double kTracking = 2.0;
constexpr double kTrackingFloor = 0.1;
/// After an impact the force loop holds for this many time constants of the wrench filter: the
/// filter's memory of the impact decays as e^(−t/τ) (e^(−5) < 1 %).
constexpr double kImpactMemory = 5.0;

/// |a| ≤ kTracking |a_cmd| + kTrackingFloor, for a magnitude or a vector.
bool tracking(double accel, double accel_command) {
  return std::abs(accel) <= kTracking * std::abs(accel_command) + kTrackingFloor;
}
bool tracking(const Eigen::Vector3d& accel, const Eigen::Vector3d& accel_command) {
  return tracking(accel.norm(), accel_command.norm());
}

Eigen::Matrix3d expSo3(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

}  // namespace

HybridController::HybridController(const model::RobotModel& robot,
                                   const Eigen::Isometry3d& T_world_base,
                                   const GrippedPayload& payload,
                                   const task::ControllerSettings& gains,
                                   const task::TaskFrameSpec& task_frame, const task::Path* path,
                                   double dt)
    : model_(model::placedAt(model::withPayload(robot, payload.inertial, payload.T_tool_payload),
                             T_world_base)),
      ws_(model_),
      gains_(gains),
      task_frame_(task_frame),
      T_plane_world_(task_frame.T_world_plane.inverse()),
      path_(path),
      dt_(dt),
      last_(model_.dof() - 1),
      dof_(model_.dof()),
      estimator_(payload, model_.gravity, dt, gains.force_filter_hz, gains.disturbance_filter_hz),
      // The observer's cut-off must be > 0 even when it is off (joint_observer_hz = 0).
      observer_(robot, T_world_base, gains.joint_observer_hz > 0 ? gains.joint_observer_hz : 1.0,
                dt),
      redundant_solver_(std::clamp(model_.dof(), 1, kMaxJoints)),
      mass_fit_(payload.inertial.mass),
      impact_memory_steps_(static_cast<long>(
          std::ceil(kImpactMemory * lowPassTimeConstant(gains.force_filter_hz) / dt))) {
  if (dof_ < 6 || dof_ > kMaxJoints) {
    throw std::invalid_argument("the hybrid controller needs an arm of 6 or " +
                                std::to_string(kMaxJoints) + " joints (this one has " +
                                std::to_string(dof_) + ")");
  }
  if (dof_ > 6 && gains.law != task::ControllerSettings::Law::kDecoupled) {
    throw std::invalid_argument("a redundant arm (" + std::to_string(dof_) +
                                " joints) needs the decoupled law");
  }
  const Eigen::Vector3d p_tool_o = payload.T_tool_payload * payload.p_payload_origin;
  p_link_o_ = model::toolPointInLastLink(model_, p_tool_o);
  p_joint_o_ = model_.T_last_tool * p_tool_o;
  T_joint_tool_ = model_.T_last_tool;
  T_joint_payload_ = model_.T_last_tool * payload.T_tool_payload;
  J_.setZero(6, dof_);
  M_.setIdentity(dof_, dof_);
  J_square_.setZero();
  qdd_square_.setZero();
  n_.setZero(dof_);
  jdot_qdot_.setZero();
  qdd_.setZero(dof_);
  qdd_prev_.setZero(dof_);
  tau_.setZero(dof_);
  tau_last_finite_.setZero(dof_);
  tau_applied_.setZero(dof_);
  tau_max_.setZero(dof_);
  q_rest_.setZero(dof_);
  qdd_posture_.setZero(dof_);
  posture_delta_.setZero(dof_);
  lambda0_.setOnes();
  p_desired_.setZero();
  R_desired_.setIdentity();
  qd_prev_.setZero(dof_);
  for (int j = 0; j < dof_; ++j) tau_max_[j] = model_.bodies[j].tau_max;
}

void HybridController::kinematics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  // The joint poses once; J_o, J̇_o q̇, M and n all read them (the …AtPose functions).
  kinematics::forwardKinematics(model_, ws_, q);
  J_ = kinematics::pointJacobianAtPose(model_, ws_, last_, p_link_o_);
  const Eigen::Isometry3d& T_world_last = ws_.T_world_body[last_];
  state_.T_world_payload = motion_.T_world_payload = T_world_last * T_joint_payload_;
  state_.T_world_tool = motion_.T_world_tool = T_world_last * T_joint_tool_;
  const Eigen::Vector3d p_world_o = motion_.p_world_o = T_world_last * p_joint_o_;
  motion_.twist_world_o.noalias() = J_ * qd;
  if (gains_.law == task::ControllerSettings::Law::kDecoupled ||
      gains_.law == task::ControllerSettings::Law::kImpedance) {
    // J̇_o q̇ and n = c + g from one velocity pass.
    jdot_qdot_ =
        dynamics::pointJdotQdotAndNonlinearEffectsAtPose(model_, ws_, qd, last_, p_link_o_);
    n_ = ws_.tau;
  } else {
    jdot_qdot_ = kinematics::pointJdotQdotAtPose(model_, ws_, qd, last_, p_link_o_);
    n_ = dynamics::gravityAtPose(model_, ws_);
  }
  M_ = dynamics::crbaAtPose(model_, ws_);
  if (path_) {
    const Eigen::Vector2d p_plane = (T_plane_world_ * p_world_o).head<2>();
    state_.path_point = path_->closestPoint(p_plane, s_hint_, kPathWindow);
    s_hint_ = state_.path_point.s;
    state_.T_world_task.linear() = task_frame_.rotationAt(state_.path_point);
  } else {
    state_.T_world_task.linear() = task_frame_.R_world_task;
  }
  state_.T_world_task.translation() = p_world_o;
  state_.path_error = std::abs(state_.path_point.lateral);
}

void HybridController::reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Vector6d& sensor) {
  // A first pass, then the global closest point (no hint yet).
  kinematics(q, qd);
  if (path_) {
    state_.path_point =
        path_->closestPoint((T_plane_world_ * state_.T_world_task.translation()).head<2>());
    s_hint_ = state_.path_point.s;
    state_.T_world_task.linear() = task_frame_.rotationAt(state_.path_point);
  }
  qd_prev_ = qd;
  qdd_prev_.setZero();
  // The posture of the null-space task: mid-range where a joint is limited on both sides (as far
  // from both limits as it gets), else the start position.
  for (int j = 0; j < dof_; ++j) {
    const model::Body& body = model_.bodies[j];
    q_rest_[j] = std::isfinite(body.q_min) && std::isfinite(body.q_max)
                     ? 0.5 * (body.q_min + body.q_max)
                     : q[j];
  }
  qdd_posture_.setZero();
  state_.posture_error = 0;
  restartTargets();
  integral_motion_world_.setZero();
  wrench_held_world_.setZero();
  force_axes_prev_ = {};
  mass_fit_.reset();
  state_.payload_mass = mass_fit_.mass();
  estimator_.setMassCorrection(0);
  accel_command_world_.setZero();
  accel_com_untransmitted_world_.setZero();
  estimator_.reset(sensor);
  dls_steps_ = 0;
  impact_hold_left_ = 0;
  impact_hold_total_ = 0;
  state_.force_loop_held = false;
  // The Jacobian-transpose and impedance laws' Cartesian gains act through the task inertia at
  // the start, diagonal in T.
  const Matrix6d A = spatial::rotate6(state_.T_world_task.linear());
  lambda0_ = (A.transpose() * taskInertiaWorld() * A).diagonal();
  tau_last_finite_ = n_;  // gravity and bias: hold still
  if (!n_.allFinite()) tau_last_finite_.setZero();
  // The joints on which the observer's estimate is cancelled, fixed for the run at the start
  // pose's model inertia (observerCancelsJoint; docs/hybrid-control.md, "The joint disturbance
  // observer").
  for (int j = 0; j < dof_; ++j)
    observer_cancels_[j] =
        gains_.jointObserverOn() && observerCancelsJoint(M_(j, j), gains_.joint_observer_hz);
  observer_.reset(qd);
  tau_applied_ = tau_last_finite_;
}

void HybridController::restartTargets() {
  p_desired_ = state_.T_world_task.translation();
  R_desired_ = state_.T_world_payload.linear();
  integral_force_world_.setZero();  // the motion integral is kept: it must not drop at a switch
}

void HybridController::estimateAcceleration(const Eigen::VectorXd& qd) {
  for (int i = 0; i < dof_; ++i) qdd_prev_[i] = (qd[i] - qd_prev_[i]) / dt_;
  qd_prev_ = qd;
  motion_.accel_world_o.noalias() = J_ * qdd_prev_;
  motion_.accel_world_o += jdot_qdot_;
}

void HybridController::updateMotionErrors(const AxisCommand& command) {
  const Eigen::Matrix3d& R_wt = state_.T_world_task.linear();
  const Vector6d& V = state_.twist_task;
  const Eigen::Vector3d p_o = state_.T_world_task.translation();
  Eigen::Vector3d d_lin = R_wt.transpose() * (p_desired_ - p_o);
  const Eigen::Matrix3d& R = state_.T_world_payload.linear();
  Eigen::Vector3d e_rot_world = Eigen::Vector3d::Zero();
  // Orientation error ½ Σ r_i × r_d,i (Siciliano et al., Robotics, eq. 3.88; Luh et al. 1980).
  for (int i = 0; i < 3; ++i) e_rot_world += 0.5 * R.col(i).cross(R_desired_.col(i));
  Vector6d& e = state_.error_task;
  e.head<3>() = d_lin;
  e.tail<3>() = R_wt.transpose() * e_rot_world;
  if (command.follow_path && path_) {
    e[0] = command.s_ref - state_.path_point.s;
    e[1] = -state_.path_point.lateral;
    d_lin[0] = 0;
    d_lin[1] = 0;
  }
  for (int i = 0; i < 6; ++i) {
    if (command.force[i]) {
      e[i] = 0;
      if (i < 3) d_lin[i] = 0;
    }
  }
  // Next desired pose: motion axes integrate their reference, force axes follow the measurement.
  Eigen::Vector3d v_desired_task, w_desired_task;
  for (int i = 0; i < 3; ++i) {
    v_desired_task[i] = command.force[i] ? V[i] : command.twist_ref[i];
    w_desired_task[i] = command.force[3 + i] ? V[3 + i] : command.twist_ref[3 + i];
  }
  p_desired_ = p_o + R_wt * d_lin + R_wt * v_desired_task * dt_;
  R_desired_ = expSo3(R_wt * w_desired_task * dt_) * R_desired_;
}

void HybridController::resolveAcceleration(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                           const Vector6d& b) {
  if (dof_ == 6) {
    // Near singularities damped least squares (JacobianSolver; Chiaverini 1997).
    J_square_ = J_;
    solver_.solve(J_square_, b, gains_.dls_damping, qdd_square_);
    qdd_ = qdd_square_;
    state_.sigma_min = solver_.sigmaMin();
    state_.dls_active = solver_.dampedActive();
    return;
  }
  // Redundant arm: q̈* = J̄ b + (I − J̄ J_o) q̈₀ with J̄ = M⁻¹ J_oᵀ Λ (Khatib 1987, eqs. 51–52)
  // and the posture task q̈₀ = K_p (q_rest − q) − K_d q̇; its torque M (I − J̄ J_o) q̈₀
  // produces no task-frame force (eq. 55).
  redundant_solver_.compute(J_, M_, gains_.dls_damping);
  for (int j = 0; j < dof_; ++j)
    qdd_posture_[j] = gains_.posture.kp * (q_rest_[j] - q[j]) - gains_.posture.kd * qd[j];
  redundant_solver_.solve(b, qdd_posture_, qdd_);
  // Posture error in the null space: (I − J̄ J_o)(q_rest − q).
  for (int j = 0; j < dof_; ++j) posture_delta_[j] = q_rest_[j] - q[j];
  Vector6d J_delta;
  J_delta.noalias() = J_ * posture_delta_;
  posture_delta_.noalias() -= redundant_solver_.inverse() * J_delta;
  state_.posture_error = posture_delta_.norm();
  state_.sigma_min = redundant_solver_.sigmaMin();
  state_.dls_active = redundant_solver_.dampedActive();
}

void HybridController::decoupledTorque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       const Matrix6d& A, const Vector6d& a_task,
                                       const AxisCommand& command) {
  // q̈* = J_o⁻¹ (A a_T + Ȧ V_T − J̇_o q̇) (docs/control-reference.md 2).
  const Eigen::Matrix3d& R_wt = state_.T_world_task.linear();
  Vector6d b = A * a_task;
  if (task_frame_.moves_with_path && path_) {
    b += movingFrameTerm(R_wt, state_.twist_task, state_.path_point.curvature,
                         state_.path_point.lateral);
  }
  accel_command_world_ = b.head<3>();  // o_T's commanded acceleration, A a_T + Ȧ V_T
  b -= jdot_qdot_;
  resolveAcceleration(q, qd, b);
  if (state_.dls_active) ++dls_steps_;
  // τ = M q̈* + n + J_oᵀ A (F* + S_v F̂_f) (docs/control-reference.md 4). With
  // disturbance_compensation, on the translational motion axes of a contact, where the natural
  // constraints make the contact force zero, what F̂ measures is a disturbance (a push,
  // friction) that the plant adds as −J_oᵀ A F_T; cancelling it with the measurement keeps the
  // decoupling exact for it too (inverse dynamics with contact force measurement: Siciliano et
  // al., Robotics, 2009, §9.3). Without it a lateral push reaches the constrained rows through
  // the off-diagonal terms of J_o M⁻¹ J_oᵀ. Forces only: on the rotational axes the estimate's
  // noise would drive the wrist's small inertia. The estimate has its own low-pass
  // (disturbance_filter_hz), a trade of rejection speed against noise (docs/hybrid-control.md).
  // The friction model F_μ acts at once; the compensation's filter acts on what the model
  // misses, F_μ(k) + LPF(F̂(k) − F_μ(k − 1)): the reading at step k is the contact's response to
  // the command of step k − 1, so the estimator gets this step's model for its next sample.
  const Vector6d friction_task = frictionFeedForward(command);
  estimator_.setModelledForce(R_wt * friction_task.head<3>());
  Vector6d wrench_task = state_.wrench_command + friction_task;  // F* is 0 on the motion axes
  if (command.in_contact && gains_.disturbance_compensation) {
    const Eigen::Vector3d force_task = R_wt.transpose() * estimator_.disturbanceForceWorld();
    for (int i = 0; i < 3; ++i)
      if (!command.force[i]) wrench_task[i] += force_task[i];
  }
  tau_.noalias() = M_ * qdd_;
  tau_ += n_;
  // The observer's τ̂_d, what the model of the arm misses (its friction, its links' errors).
  tau_ += cancelledDisturbance();
  // The identified mass δm with the COM, along the contact: δm [P a; r_oc × P a] (W).
  Vector6d wrench_world = A * wrench_task + wrench_held_world_;
  const Eigen::Vector3d f_mass = mass_fit_.correction() * accel_com_untransmitted_world_;
  wrench_world.head<3>() += f_mass;
  wrench_world.tail<3>() += (estimator_.comWorld(motion_) - motion_.p_world_o).cross(f_mass);
  tau_.noalias() += J_.transpose() * wrench_world;
}

Vector6d HybridController::frictionFeedForward(const AxisCommand& command) const {
  // Coulomb sliding friction of a base translating on the plane, the payload's wrench on it in T
  // (z the normal): F_t = μ f_n v_t / |v_t|, f_n = −F*_z the commanded normal force, acting at
  // the centre of pressure of the commanded moments, r_c = (−m*_y, m*_x) / F*_z (a normal force
  // f_z at r has the moment r × f_z e_z), so m_z = x_c F_y − y_c F_x. |v_t| is regularized by
  // kSlipSpeed: at rest the friction has no direction (stiction is left to the motion loop).
  Vector6d friction = Vector6d::Zero();
  const Vector6d& F = state_.wrench_command;
  if (!gains_.friction_feedforward || !(command.friction > 0) || !command.force[2] || !(F[2] < 0))
    return friction;
  const Vector6d& V = state_.twist_task;
  const double scale = command.friction * -F[2] / std::hypot(V[0], V[1], kSlipSpeed);
  const double f_x = scale * V[0];
  const double f_y = scale * V[1];
  const double x_c = command.force[4] ? -F[4] / F[2] : 0.0;
  const double y_c = command.force[3] ? F[3] / F[2] : 0.0;
  if (!command.force[0]) friction[0] = f_x;
  if (!command.force[1]) friction[1] = f_y;
  if (!command.force[5]) friction[5] = x_c * f_y - y_c * f_x;
  return friction;
}

void HybridController::estimateWrench(const Vector6d& sensor, const AxisCommand& command) {
  // The decoupled torque law's estimate only: the envelope campaign measured it there
  // (docs/hybrid-control.md, "The natural constraints in the estimate").
  P_untransmitted_world_.setZero();
  accel_com_untransmitted_world_.setZero();
  if (gains_.law == task::ControllerSettings::Law::kDecoupled) {
    for (int i = 0; i < 3; ++i) {
      if (!command.untransmitted_force[i]) continue;
      const Eigen::Vector3d axis = state_.T_world_task.linear().col(i);
      P_untransmitted_world_.noalias() += axis * axis.transpose();
    }
  }
  estimator_.update(sensor, motion_, P_untransmitted_world_);
  if (P_untransmitted_world_.isZero(0)) return;
  // The residual there is (m̂ + δm − m) P a_c. A sample whose acceleration along the contact is
  // far beyond the commanded one (an impact, a base rocking on its rim) stays out of the fit:
  // the sensor, a sample late and filtered, does not see such steps in phase with a_c.
  accel_com_untransmitted_world_ = P_untransmitted_world_ * estimator_.comAcceleration(motion_);
  const Eigen::Vector3d& a_com = accel_com_untransmitted_world_;
  const Eigen::Vector3d a_command = P_untransmitted_world_ * accel_command_world_;
  if (!tracking(a_com, a_command)) return;
  const Eigen::Vector3d residual =
      -(P_untransmitted_world_ * estimator_.wrenchWorldRaw().head<3>());
  mass_fit_.add(residual, a_com);
  estimator_.setMassCorrection(mass_fit_.correction());
}

void HybridController::observeJointDisturbance(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                               const Vector6d& sensor) {
  // Not while taring: the sensor's bias is not known yet, and the observer would take it for a
  // wrench on the flange. A non-finite reading is skipped (the fault monitor reports it).
  if (!gains_.jointObserverOn()) return;
  if (estimator_.taring()) {
    observer_.reset(qd);
  } else if (!sensor.allFinite()) {
    observer_.hold(qd);
  } else {
    observer_.update(q, qd, sensor - estimator_.sensorBias(), tau_applied_);
    if (observer_.primedNow()) handOverToObserver();
  }
}

void HybridController::handOverToObserver() {
  // Until the observer's first sample the motion integral held what the model misses (at rest
  // after the tare: the links' gravity errors, the payload's weight error). The observer now
  // cancels its share on the joints it acts on, −S_c τ̂_d, whose task acceleration is
  // a = J_o M⁻¹ (−S_c τ̂_d) (W); the integral gives up the same acceleration, K_i ∫e −= Aᵀ a, so
  // the sum of the two stays what it was (a bumpless transfer, as at a phase switch).
  const Matrix6d A = spatial::rotate6(state_.T_world_task.linear());
  const Vector6d a_task = A.transpose() * (J_ * M_.llt().solve(cancelledDisturbance()));
  Vector6d integral_task = A.transpose() * integral_motion_world_;
  for (int i = 0; i < 6; ++i)
    if (gains_.motion_ki[i] > 0) integral_task[i] -= a_task[i] / gains_.motion_ki[i];
  integral_motion_world_ = A * integral_task;
}

JointVector HybridController::cancelledDisturbance() const {
  JointVector tau = JointVector::Zero(dof_);
  for (int j = 0; j < dof_; ++j)
    if (observer_cancels_[j]) tau[j] = -observer_.estimate()[j];
  return tau;
}

void HybridController::holdThroughImpact(const AxisCommand& command) {
  // In an impact on a plane (a touch, a landing from a bounce) the payload's acceleration along
  // the normal, which the plane blocks, is far beyond the command, and the estimate carries the
  // impact and the model's inertial error (m − m̂) a_c at a centre of mass that may be off:
  // the campaign's 1 cm offset times a touch's 70 N is 0.7 N·m, where the base holds a few
  // hundredths. Answered, the loop pulls the payload off the plane (the contact lost) or tips it
  // in the air and it lands on its rim. Along the normal a base rocking on its rim barely moves
  // (r θ̈), so the moment loop still answers the rim. The hold lasts while the payload's whole
  // acceleration is off the command (the bounce, the swing the impact started), then for the
  // wrench filter's memory of it (docs/hybrid-control.md, "Through an impact"). The decoupled
  // law's command is known here (A a_T + Ȧ V_T, last step); the others have none to compare
  // with.
  if (gains_.law != task::ControllerSettings::Law::kDecoupled) return;
  if (!command.on_plane || !command.force[2]) {
    impact_hold_left_ = 0;
    state_.force_loop_held = false;
    return;
  }
  const Eigen::Vector3d normal = state_.T_world_task.linear().col(2);
  const Eigen::Vector3d a_com = estimator_.comAcceleration(motion_);
  const bool impact = !tracking(normal.dot(a_com), normal.dot(accel_command_world_));
  const bool in_aftermath = impact_hold_left_ > 0 && !tracking(a_com, accel_command_world_);
  if (impact || in_aftermath) {
    impact_hold_left_ = impact_memory_steps_;
  } else if (impact_hold_left_ > 0) {
    --impact_hold_left_;
  }
  state_.force_loop_held = impact_hold_left_ > 0;
  if (state_.force_loop_held) ++impact_hold_total_;
}

void HybridController::transferMotionIntegral(const Matrix6d& A, const AxisCommand& command) {
  bool new_force_axis = false;
  for (int i = 0; i < 6; ++i) new_force_axis |= command.force[i] && !force_axes_prev_[i];
  if (!new_force_axis) return;
  // q̈* = J_o⁻¹ A a gives τ = M J_o⁻¹ A a = J_oᵀ Λ A a (for 7 joints through J̄, Khatib 1987,
  // eq. 51): the wrench in W the integral's acceleration produces at this pose. What it holds, a
  // weight error, is a wrench fixed in W, so all of it becomes the held wrench, the motion axes'
  // share too: kept as an acceleration, that share would act through Λ(q) as the pose changes,
  // and no longer sum with the force axes' fixed share to the error held at the switch. The
  // integral restarts from zero (docs/hybrid-control.md, "Integral action on the motion axes").
  // Once per phase switch, not per step.
  const Vector6d a_held = gains_.motion_ki.cwiseProduct(A.transpose() * integral_motion_world_);
  wrench_held_world_.noalias() += taskInertiaWorld() * (A * a_held);
  integral_motion_world_.setZero();
}

Matrix6d HybridController::taskInertiaWorld() const {
  // Λ = (J_o M⁻¹ J_oᵀ)⁻¹ (Khatib 1987, eq. 11), M⁻¹ J_oᵀ by Cholesky.
  const TaskJacobianTransposed Minv_Jt = M_.llt().solve(J_.transpose());
  return (J_ * Minv_Jt).inverse();
}

const JointVector& HybridController::step(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                          const Vector6d& sensor, const AxisCommand& command) {
  kinematics(q, qd);
  const Matrix6d A = spatial::rotate6(state_.T_world_task.linear());
  state_.twist_task.noalias() = A.transpose() * motion_.twist_world_o;
  const Vector6d& V = state_.twist_task;

  // Contact wrench estimate F̂: tared, payload-compensated, low-pass filtered (in W, then to T).
  estimateAcceleration(qd);
  estimateWrench(sensor, command);
  state_.payload_mass = mass_fit_.mass();
  state_.wrench_task_raw.noalias() = A.transpose() * estimator_.wrenchWorldRaw();
  state_.wrench_task.noalias() = A.transpose() * estimator_.wrenchWorld();
  holdThroughImpact(command);
  observeJointDisturbance(q, qd, sensor);

  // Motion errors e_T (docs/control-reference.md step 1).
  updateMotionErrors(command);

  using Law = task::ControllerSettings::Law;
  if (gains_.law == Law::kDecoupled) transferMotionIntegral(A, command);
  force_axes_prev_ = command.force;

  // Conditional integration (anti-windup against torque saturation; Åström & Murray, Feedback
  // Systems, 2008, §10.4): this step's integrator updates are undone if τ saturates below.
  const Vector6d force_integral_before = integral_force_world_;
  const Vector6d motion_integral_before = integral_motion_world_;
  // The force integral is kept in W, as the motion integral below: what it holds, a model error,
  // is fixed in W, and T turning along the path under it would rotate a held moment onto the
  // support (docs/hybrid-control.md, "The force integral in W").
  Vector6d force_integral_task = A.transpose() * integral_force_world_;
  // Through an impact the loop sees its reference: no proportional term, the integral held.
  const Vector6d& wrench_fed_back =
      state_.force_loop_held ? command.wrench_ref : state_.wrench_task;
  state_.wrench_command =
      forceCommand(command, wrench_fed_back, V, gains_, dt_, force_integral_task);
  integral_force_world_.noalias() = A * force_integral_task;
  // The motion integral is kept in W: what it holds, a weight error, is fixed in W while T turns
  // along the path.
  Vector6d e_motion = Vector6d::Zero();
  for (int i = 0; i < 6; ++i)
    if (!command.force[i]) e_motion[i] = state_.error_task[i];
  integral_motion_world_.noalias() += A * e_motion * dt_;
  const Vector6d integral_task = A.transpose() * integral_motion_world_;
  const Vector6d a_task = taskAcceleration(command, V, state_.error_task, integral_task, gains_);

  if (gains_.law == Law::kDecoupled) {
    decoupledTorque(q, qd, A, a_task, command);
  } else {
    // Impedance (Hogan 1985, "Impedance control", Part I; Siciliano et al., Robotics, 2009,
    // §9.3, the task inertia Λ₀ as the desired inertia): a mass–spring–damper on every axis, the
    // stiffness zero on the force axes (their desired pose follows the measured one) and the
    // force reference fed forward there, no force feedback: τ = J_oᵀ A (Λ₀ a_T + S_f F_d) + n.
    // Jacobian transpose (Takegaki & Arimoto 1981, with the force loop on S_f):
    // τ = J_oᵀ A (S_v Λ₀ (K_p e + K_d (V_d − V)) + S_f F*) + g(q).
    Vector6d w_task;
    for (int i = 0; i < 6; ++i) {
      const double force_axis = gains_.law == Law::kImpedance
                                    ? lambda0_[i] * a_task[i] + command.wrench_ref[i]
                                    : state_.wrench_command[i];
      w_task[i] = command.force[i] ? force_axis : lambda0_[i] * a_task[i];
    }
    tau_.noalias() = J_.transpose() * (A * w_task);
    tau_ += n_;
    state_.dls_active = false;
  }
  bool saturated = false;
  for (int j = 0; j < dof_; ++j) saturated |= tau_max_[j] > 0 && std::abs(tau_[j]) > tau_max_[j];
  if (saturated) {
    integral_force_world_ = force_integral_before;
    integral_motion_world_ = motion_integral_before;
  }
  state_.saturated = saturated;
  state_.finite = tau_.allFinite() && state_.wrench_task.allFinite();
  // Never a non-finite command (a non-finite q or q̇): the last finite one, and the runner stops.
  if (tau_.allFinite()) {
    tau_last_finite_ = tau_;
  } else {
    tau_ = tau_last_finite_;
  }
  // The runner clips at tau_max: the observer must see what the motors applied, or it would take
  // the clipped part for a disturbance and wind up against the limit.
  for (int j = 0; j < dof_; ++j)
    tau_applied_[j] = tau_max_[j] > 0 ? std::clamp(tau_[j], -tau_max_[j], tau_max_[j]) : tau_[j];
  return tau_;
}

}  // namespace taskframe::control
