#pragma once
/// @file The hybrid law's per-axis pieces, free functions of the task-frame quantities
/// (docs/hybrid-control.md, "The law"; docs/control-reference.md steps 1–3): what the phase
/// sequencer asks per axis, the force law F*, the task acceleration a_T, and the moving frame's
/// term Ȧ V_T. T coordinates throughout unless a name says otherwise.

#include <Eigen/Core>
#include <array>

#include "taskframe/spatial/types.hpp"
#include "taskframe/task/hybrid_settings.hpp"

namespace taskframe::control {

using spatial::Vector6d;

/// What the phase sequencer asks of the controller for one step, per axis of T.
struct AxisCommand {
  std::array<bool, 6> force{};             ///< S_f diagonal: true = force-controlled
  Vector6d twist_ref = Vector6d::Zero();   ///< V_d on motion axes, T coordinates
  Vector6d accel_ref = Vector6d::Zero();   ///< V̇_d on motion axes
  Vector6d wrench_ref = Vector6d::Zero();  ///< F_d on force axes
  /// Follow the path: the x error is s_ref − s and the y error the lateral offset; otherwise x and
  /// y track a desired point integrated from the reference twist.
  bool follow_path = false;
  double s_ref = 0;  ///< m, progress reference along the path
  /// In contact: the contact model says the wrench on the motion axes is zero, so what the sensor
  /// measures there is a disturbance, which the decoupled law may cancel.
  bool in_contact = false;
  /// In contact: the translational axes of T whose force the contact model cannot transmit (its
  /// natural constraint f_i = 0: a frictionless plane's x and y). The decoupled law's estimate
  /// leaves what it finds there out of the contact moment and fits the payload's mass from it
  /// (docs/hybrid-control.md, "The natural constraints in the estimate").
  std::array<bool, 3> untransmitted_force{};
  /// In contact on a plane (its normal T's z): the contact model's Coulomb coefficient μ. Where
  /// it is > 0 the decoupled law feeds the sliding friction forward (docs/hybrid-control.md,
  /// "Friction feed-forward").
  double friction = 0;
  /// In contact on a plane (its normal T's z), which blocks the payload's motion along the
  /// normal: an acceleration there is an impact (HybridController's hold).
  bool on_plane = false;
  /// In contact with a face on a plane: the radius of the face (m), whose support bounds the
  /// moments about T's x and y to |f_z| r; 0 otherwise (see forceCommand).
  double support_radius = 0;
};

/// Whether the estimated wrench puts the centre of pressure of a face's support beyond
/// `rim_fraction` of its radius, |(m_x, m_y)| > rim_fraction |f_z| r: the base is on its rim or
/// close to it. False without a support (command.support_radius = 0).
bool onRim(const AxisCommand& command, const Vector6d& wrench_task, double rim_fraction);

/// Whether a face's base on its rim (onRim) is turning back towards flat: its rotation about T's
/// x and y against the rim's moment, ω · m < 0. The rim's moment about the base centre is
/// m = ρ f_z (u × z) for the contact point ρ u (f_z < 0 pressing), and the face tilts further
/// onto that point while ω · (z × u) > 0, so ω · m < 0 is the rotation back.
bool turningBackFromRim(const AxisCommand& command, const Vector6d& wrench_task,
                        const Vector6d& twist_task, double rim_fraction);

/// Force axes: F* = F_d + K_P (F_d − F̂) + K_I ∫ (F_d − F̂) dt with the integral clamped to
/// ±force_windup (docs/control-reference.md 3); on motion axes F* = 0 and the integral is
/// cleared. `integral` (N·s, N·m·s) is advanced by one step of `dt` (s). On the moment axes of a
/// face's support (command.support_radius > 0) the proportional term acts only while onRim, and
/// the integral holds while turningBackFromRim (`twist_task` V_T, m/s and rad/s, T coordinates).
Vector6d forceCommand(const AxisCommand& command, const Vector6d& wrench_task,
                      const Vector6d& twist_task, const task::ControllerSettings& gains, double dt,
                      Vector6d& integral);

/// The commanded task acceleration (m/s², rad/s²). Motion axes: the PID
/// a_T = V̇_d + K_d (V_d − V_T) + K_p e_T + K_i ∫ e_T dt; force axes: velocity damping
/// a_T = −K_vf V_T (Khatib 1987, §5), which a rigid contact makes zero, plus K_i ∫ e_T dt as the
/// motion axes left it (the integral no longer advances there): the model error it took over in
/// free space stays compensated when the axis becomes force-controlled (bumpless transfer,
/// Åström & Hägglund, PID Controllers, 1995, §3.5; docs/hybrid-control.md).
Vector6d taskAcceleration(const AxisCommand& command, const Vector6d& twist_task,
                          const Vector6d& error_task, const Vector6d& error_integral_task,
                          const task::ControllerSettings& gains);

/// Ȧ V_T in W for a task frame that turns with the path (docs/control-reference.md 2): the frame
/// turns about its z at ω_f = κ ṡ with ṡ = V_x / (1 − κ d) (curvature κ in 1/m, d the lateral
/// offset in m, left positive), and Ȧ = A blockdiag([ω_f]×, [ω_f]×).
Vector6d movingFrameTerm(const Eigen::Matrix3d& R_world_task, const Vector6d& twist_task,
                         double curvature, double lateral);

}  // namespace taskframe::control
