#include "taskframe/redundancy/singularity.hpp"

#include <algorithm>

#include "taskframe/redundancy/pseudoinverse.hpp"

namespace taskframe::redundancy {

double smallestSingularValue(const Eigen::MatrixXd& J) {
  if (J.rows() > J.cols()) return 0.0;
  const Eigen::VectorXd sigma = singularValues(J);
  return sigma.size() == 0 ? 0.0 : sigma(sigma.size() - 1);
}

bool vShapedMinimum(double previous, double middle, double next) {
  return middle <= previous && middle <= next && 4 * middle <= previous + next;
}

double vApex(double t_k, double dt, double previous, double middle, double next) {
  // σ_{k∓1} = c (dt ∓ u), u = t_k − t_s, so c = (σ_{k−1} + σ_{k+1}) / (2 dt).
  (void)middle;
  const double sum = previous + next;
  if (sum <= 0) return t_k;
  const double c = sum / (2 * dt);
  return t_k - (next - previous) / (2 * c);
}

void classify(const StackState& state, double tolerance, bool crossing_A,
              const std::vector<bool>& crossing_tasks, Singularity& out) {
  const int m_A = static_cast<int>(state.J_A.rows());
  const int k = static_cast<int>(state.offsets.size()) - 1;
  out.rank = rank(state.J_A, tolerance);
  if (crossing_A && out.rank == std::min<int>(m_A, static_cast<int>(state.J_A.cols()))) --out.rank;
  out.task_ranks.clear();
  bool task_deficient = false;
  for (int i = 0; i < k; ++i) {
    const Eigen::MatrixXd J_i = taskRows(state, state.J_A, i);
    int r = rank(J_i, tolerance);
    if (crossing_tasks[i] &&
        r == std::min<int>(static_cast<int>(J_i.rows()), static_cast<int>(J_i.cols()))) {
      --r;
    }
    out.task_ranks.push_back(r);
    task_deficient = task_deficient || r < J_i.rows();
  }
  out.kind = task_deficient ? "kinematic" : "algorithmic";
}

}  // namespace taskframe::redundancy
