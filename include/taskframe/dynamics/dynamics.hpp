#pragma once
/// @file The terms of M(q) q̈ + c(q, q̇) + g(q) = τ one by one, forward dynamics and energy.

#include <Eigen/Core>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"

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
