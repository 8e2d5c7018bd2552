#pragma once
/// @file The terms of M(q) q̈ + c(q, q̇) + g(q) = τ one by one, forward dynamics and energy.

#include <Eigen/Core>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"
#include "taskframe/spatial/types.hpp"

namespace taskframe::dynamics {

/// g(q) = ∂U/∂q, N·m. Result in ws.tau.
const Eigen::VectorXd& gravity(const model::RobotModel& model, model::Workspace& ws,
                               const Eigen::VectorXd& q);

/// c(q, q̇): Coriolis and centrifugal torques (RNEA with q̈ = 0, no gravity). Result in ws.tau.
const Eigen::VectorXd& coriolis(const model::RobotModel& model, model::Workspace& ws,
                                const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

/// c(q, q̇) + g(q). Result in ws.tau.
const Eigen::VectorXd& nonlinearEffects(const model::RobotModel& model, model::Workspace& ws,
                                        const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

/// gravity and nonlinearEffects at the joint poses that ws holds from the last
/// kinematics::forwardKinematics(model, ws, q), running none of their own (for a caller that needs
/// several terms at one q). Result in ws.tau.
const Eigen::VectorXd& gravityAtPose(const model::RobotModel& model, model::Workspace& ws);
const Eigen::VectorXd& nonlinearEffectsAtPose(const model::RobotModel& model, model::Workspace& ws,
                                              const Eigen::VectorXd& qd);

/// kinematics::pointJdotQdotAtPose and nonlinearEffectsAtPose together, from one velocity pass,
/// at the joint poses of the last kinematics::forwardKinematics(model, ws, q). Returns J̇(q, q̇) q̇
/// of the point `point_link` (m, in link `body`'s file frame) as [a; ω̇] in base axes (m/s²,
/// rad/s²); leaves n = c(q, q̇) + g(q) in ws.tau (N, N·m, generalized coordinates).
///
/// The forward pass runs once with q̈ = 0 and no gravity, which is J̇ q̇'s pass. Gravity enters
/// RNEA linearly as a base acceleration −g (Siciliano et al., Robotics, 2009, §7.5, initial
/// condition p̈₀ − g₀; Featherstone, Rigid Body Dynamics Algorithms, 2008, §5.3, a₀ = −a_g): the
/// angular velocities and accelerations and the origins' velocities do not depend on it, and the
/// origin of joint frame i accelerates by R_0iᵀ (−g) more (R_0i: frame i in the base, g in base
/// axes), which is added before the backward pass. ws then holds what rneaAtPose(qd, 0, true)
/// leaves (to rounding). O(n), allocation-free.
spatial::Vector6d pointJdotQdotAndNonlinearEffectsAtPose(const model::RobotModel& model,
                                                         model::Workspace& ws,
                                                         const Eigen::VectorXd& qd, int body,
                                                         const Eigen::Vector3d& point_link);

/// q̈ = M⁻¹ (τ − c − g) by CRBA, RNEA and a Cholesky factorization. Result in ws.qdd.
const Eigen::VectorXd& forwardDynamics(const model::RobotModel& model, model::Workspace& ws,
                                       const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       const Eigen::VectorXd& tau);

/// ½ Σ (m |v_c|² + ωᵀ I_c ω) from the links' velocities (not from M), J.
double kineticEnergy(const model::RobotModel& model, model::Workspace& ws, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd);

/// −Σ m gᵀ p_c, J (zero at the base origin).
double potentialEnergy(const model::RobotModel& model, model::Workspace& ws,
                       const Eigen::VectorXd& q);

}  // namespace taskframe::dynamics
