#pragma once
/// @file The bound α on ‖∂²U/∂q²‖ that PD control with gravity compensation g(q_d) needs:
/// λ_min(K_P) > α makes q_d the unique, globally asymptotically stable equilibrium (Tomei 1991;
/// Siciliano et al., Robotics, §8.5.2). ∂²U/∂q² = ∂g/∂q.

#include <Eigen/Core>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"

namespace taskframe::control {

/// ∂g/∂q at q (symmetric, N·m/rad), by central differences of dynamics::gravity (step 1e-5;
/// truncation ~1e-10·|g|, rounding ~1e-11·|g|).
Eigen::MatrixXd gravityHessian(const model::RobotModel& model, model::Workspace& ws,
                               const Eigen::VectorXd& q);

struct GravityHessianBound {
  double alpha = 0;          ///< max over the searched q of the spectral norm of ∂g/∂q
  Eigen::VectorXd q_at_max;  ///< where it was found
  int evaluations = 0;
};

/// α = max_q ‖∂g/∂q (q)‖₂, found by sampling (`samples` random configurations plus every
/// combination of {0, ±π/2, π} for n ≤ 6) and then a pattern search from the best few samples.
/// Revolute angles range over [−π, π]; prismatic coordinates over ±`prismatic_range` m (the
/// Hessian can grow without bound with a prismatic coordinate, so the box is part of the claim).
GravityHessianBound gravityHessianBound(const model::RobotModel& model, model::Workspace& ws,
                                        int samples = 2000, double prismatic_range = 1.0);

}  // namespace taskframe::control
