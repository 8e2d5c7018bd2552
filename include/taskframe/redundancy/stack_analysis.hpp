#pragma once
/// @file Where a task stack is *necessarily* singular along its references, and where the path
/// leaves the stack's workspace (issue 5; method in docs/redundancy.md). At each path time t the
/// set S(t) = {q : f_i(q) = r_i,d(t) for every task} is sampled by projected Newton from many
/// seeds and continued in time; on it σ_min(J_A) is maximised by projected gradient ascent. The
/// point is necessarily singular when that maximum m(t) is at most the tolerance.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "taskframe/model/workspace.hpp"
#include "taskframe/redundancy/kinematic_task.hpp"
#include "taskframe/redundancy/singularity.hpp"

namespace taskframe::redundancy {

/// The configurations of S(t) found, and the largest σ_min(J_A) over them.
struct SelfMotionSample {
  double t = 0;
  bool reachable = false;
  double max_sigma_min = 0;             ///< m(t)
  std::vector<Eigen::VectorXd> points;  ///< distinct configurations of S(t), best first
};

struct UnavoidableSingularity {
  Singularity singularity;                      ///< t, p, q (best), kind, ranks
  std::vector<Eigen::VectorXd> configurations;  ///< the distinct configurations found in S(t)
  double max_sigma_min = 0;                     ///< m(t) there
  Eigen::VectorXd qdot_augmented;               ///< J_A⁺ ṙ_d (min-norm augmented solution)
  Eigen::VectorXd qdot_task1;      ///< J_1⁺ ṙ_1,d (min-norm solution of task 1 alone)
  double task_velocity_error = 0;  ///< ‖J_A q̇_aug − ṙ_d‖: 0 when ṙ_d ∈ R(J_A)
  bool task2_relaxed = false;      ///< a lower-priority task's velocity is not realized
};

struct PathPoint {
  double t = 0;
  Eigen::VectorXd p;
};

struct StackAnalysis {
  std::vector<SelfMotionSample> samples;              ///< the scan, for the log
  std::optional<UnavoidableSingularity> unavoidable;  ///< the first one
  std::optional<PathPoint> leaves_workspace_at;       ///< last reachable path point
};

/// Projects q onto S(t) by Gauss–Newton with the pseudoinverse and backtracking; returns the
/// residual ‖e_A‖ at the result.
double projectOntoTasks(const KinematicTask& task, model::Workspace& ws, Eigen::VectorXd& q,
                        double t);

/// Samples S(t) from `seeds` and maximises σ_min(J_A) over it.
SelfMotionSample sampleSelfMotion(const KinematicTask& task, model::Workspace& ws, double t,
                                  const std::vector<Eigen::VectorXd>& seeds);

/// The scan over [0, analysis.duration]. Cost: samples × seeds × (Newton + ascent), each step one
/// SVD of J_A and one forward kinematics per task.
StackAnalysis analyzeStack(const KinematicTask& task);

}  // namespace taskframe::redundancy
