#pragma once
/// @file The joint torques the controller's model of the arm misses, estimated from q, q̇, the
/// last command and the wrist sensor (docs/hybrid-control.md, "The joint disturbance observer").
///
/// The arm alone, without the payload, obeys M(q) q̈ + n(q, q̇) = τ + J_tᵀ W + τ_d, with W the
/// wrench the payload applies to the flange (what the sensor reads: tool origin, here in W axes),
/// J_t the flange's Jacobian and τ_d what the model misses: the joints' friction, the links' mass
/// errors. Its residual over the last period, ρ = M̂ q̈ + n̂ − J_tᵀ W − τ, with q̈ = Δq̇ / dt and
/// τ the last command as the motors could apply it, is τ_d. A first-order low-pass of ρ is the
/// estimate τ̂_d: the momentum observer ṙ = K_O (τ_d − r) (De Luca & Mattone, ICRA 2005;
/// Haddadin, De Luca & Albu-Schäffer, IEEE T-RO 2017, §IV) in discrete time, K_O = 2π f_c.
/// The payload is not in the model: its wrench is measured, so the errors of its model (mass,
/// inertia, centre of mass) never enter ρ; the contact's wrench passes through W and never does
/// either. Allocation-free after construction; never throws.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "taskframe/control/jacobian_solve.hpp"
#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"
#include "taskframe/spatial/types.hpp"

namespace taskframe::control {

/// N·m·s/rad: the largest viscous friction per joint the observer's cancellation is designed
/// for (the envelope's, docs/hybrid-control.md).
inline constexpr double kObserverFrictionBound = 1.0;

/// Whether cancelling τ̂_d on a joint of model inertia `inertia` (kg·m², M̂_jj) keeps the motion
/// loop stable. Through the low-pass at ω_o = 2π `cutoff_hz`, the cancelled friction b returns as
/// b (1 − Q) q̇ ≈ (b / ω_o) q̈ below ω_o: the joint looks g = 1 + b / (ω_o M̂_jj) times heavier
/// than the model says, and the motion loop's triple pole (s + ω_m)³ keeps Routh's a₂ a₁ > a₀ for
/// (3 ω_m / g)(3 ω_m² / g) > ω_m³ / g, g < 9. So: b_max / (ω_o M̂_jj) < 8, b_max =
/// kObserverFrictionBound.
bool observerCancelsJoint(double inertia, double cutoff_hz);

class JointDisturbanceObserver {
 public:
  /// `arm` without the payload, with its base at T_world_base; the low-pass cut-off `cutoff_hz`
  /// (Hz, > 0) at the control period `dt` (s).
  JointDisturbanceObserver(const model::RobotModel& arm, const Eigen::Isometry3d& T_world_base,
                           double cutoff_hz, double dt);

  /// Forgets the estimate; q̇ is the first sample's.
  void reset(const Eigen::VectorXd& qd);
  /// One sample at (q, q̇): `sensor_tool` the payload's wrench on the flange (tool axes, about the
  /// tool origin, tared), `tau_applied` the torque the motors applied over the last period (N·m).
  /// Returns τ̂_d (N·m, robot coordinates).
  const JointVector& update(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const spatial::Vector6d& sensor_tool, const JointVector& tau_applied);
  /// Whether the last update() was the first since reset(): it primed τ̂_d with its residual (what
  /// the model misses at that pose, at once), which the caller's integrals held until then.
  bool primedNow() const { return first_sample_; }
  /// A sample without a reading (a non-finite one): τ̂_d stays as it is, only q̇ is kept for the
  /// next q̈.
  void hold(const Eigen::VectorXd& qd) {
    qd_prev_ = qd;
    first_sample_ = false;
  }
  const JointVector& estimate() const { return estimate_; }

 private:
  model::RobotModel arm_;
  model::Workspace ws_;
  Eigen::Vector3d p_link_tool_;  // the tool origin in the last link's file frame
  double alpha_;
  double dt_;
  bool primed_ = false;
  bool first_sample_ = false;
  JointVector qd_prev_, qdd_, residual_, estimate_;
};

}  // namespace taskframe::control
