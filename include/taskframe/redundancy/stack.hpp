#pragma once
/// @file A stack of tasks in priority order: the augmented Jacobian J_A = [J_1; J_2; …], the
/// stacked references and errors, and the three redundancy resolutions (min-norm augmented
/// pseudoinverse, damped least squares, task priority).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"
#include "taskframe/redundancy/task.hpp"

namespace taskframe::redundancy {

enum class Resolution { kAugmentedPseudoinverse, kDampedLeastSquares, kTaskPriority };

struct ResolutionSettings {
  Resolution method = Resolution::kAugmentedPseudoinverse;
  double tolerance = 1e-6;      ///< singular values at or below it count as zero
  double dls_epsilon = 0.05;    ///< damped least squares: size of the singular region
  double dls_lambda_max = 0.1;  ///< damped least squares: damping at σ_min = 0
  double feedback_gain = 0;     ///< K in q̇ = J⁺ (ṙ_d + K e), 1/s
};

/// The stack evaluated at (t, q).
struct StackState {
  Eigen::MatrixXd J_A;       ///< m_A × n, rows of task i from offsets[i]
  Eigen::VectorXd r_d;       ///< stacked references
  Eigen::VectorXd rdot_d;    ///< stacked reference velocities
  Eigen::VectorXd error;     ///< stacked errors r_d − f(q)
  std::vector<int> offsets;  ///< first row of each task; offsets.back() = m_A
};

/// Evaluates every task at (t, q). O(k n) kinematics for k tasks.
StackState evaluateStack(const model::RobotModel& model, model::Workspace& ws,
                         const std::vector<Task>& tasks, const Eigen::VectorXd& q, double t);

/// Rows of task i in a stacked quantity.
Eigen::MatrixXd taskRows(const StackState& state, const Eigen::MatrixXd& stacked, int i);

/// Task priority by recursive null-space projection (Siciliano–Slotine 1991, eq. 13):
/// q̇_1 = J_1⁺ ṙ_1, q̇_i = q̇_{i−1} + (J_i P_{A,i−1})⁺ (ṙ_i − J_i q̇_{i−1}),
/// P_{A,i} = I − J_{A,i}⁺ J_{A,i} with J_{A,i} = [J_1; …; J_i].
Eigen::VectorXd taskPriority(const std::vector<Eigen::MatrixXd>& jacobians,
                             const std::vector<Eigen::VectorXd>& velocities, double tolerance);

/// q̇ from the stack with `settings`: ṙ = ṙ_d + K e per task, then
/// augmented pseudoinverse q̇ = J_A⁺ ṙ, damped least squares q̇ = J_A*ᵀ ṙ (λ from σ_min(J_A)), or
/// task priority.
Eigen::VectorXd resolve(const StackState& state, const ResolutionSettings& settings);

std::string resolutionName(Resolution method);

}  // namespace taskframe::redundancy
