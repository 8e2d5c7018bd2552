#pragma once
/// @file Detecting and classifying singularities of a task stack (issue 5): kinematic when a
/// single task loses rank, algorithmic when every task has full rank but J_A does not
/// (Chiaverini 1997, §II; the exam's Ex. 2).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "taskframe/redundancy/stack.hpp"

namespace taskframe::redundancy {

/// σ_m of an m×n matrix: its m-th singular value, 0 when m > n.
double smallestSingularValue(const Eigen::MatrixXd& J);

/// A sampled local minimum of a singular value that is V-shaped, σ_k ≤ (σ_{k−1} + σ_{k+1}) / 4:
/// along an analytic path a singular value is analytic up to its sign (Bunse-Gerstner et al.
/// 1991), so its modulus has a kink only where it crosses zero; a smooth minimum a + b τ² between
/// samples dt apart fails the test unless a ≲ b dt². For a crossing c |t − t_s| it always holds.
bool vShapedMinimum(double previous, double middle, double next);

/// The apex t_s of the V through three equally spaced samples (t_k − dt, t_k, t_k + dt).
double vApex(double t_k, double dt, double previous, double middle, double next);

struct Singularity {
  double t = 0;                 ///< s
  Eigen::VectorXd p;            ///< tool point (the first position task's components), m
  Eigen::VectorXd q;            ///< generalized coordinates
  std::string kind;             ///< "kinematic" or "algorithmic"
  int rank = 0;                 ///< rank of J_A
  std::vector<int> task_ranks;  ///< rank of each J_i
};

/// Ranks at a configuration (SVD at `tolerance`), with `crossing_A` and `crossing_tasks[i]`
/// marking a matrix whose smallest singular value crosses zero there (counted as lost rank), and
/// the classification.
void classify(const StackState& state, double tolerance, bool crossing_A,
              const std::vector<bool>& crossing_tasks, Singularity& out);

}  // namespace taskframe::redundancy
