#include "taskframe/redundancy/stack.hpp"

#include "taskframe/redundancy/pseudoinverse.hpp"

namespace taskframe::redundancy {

StackState evaluateStack(const model::RobotModel& model, model::Workspace& ws,
                         const std::vector<Task>& tasks, const Eigen::VectorXd& q, double t) {
  StackState state;
  state.offsets.push_back(0);
  for (const Task& task : tasks) state.offsets.push_back(state.offsets.back() + dimension(task));
  const int m = state.offsets.back();
  state.J_A.resize(m, model.dof());
  state.r_d.resize(m);
  state.rdot_d.resize(m);
  state.error.resize(m);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const int row = state.offsets[i];
    const int m_i = state.offsets[i + 1] - row;
    const ReferenceSample sample = evaluate(tasks[i].reference, t);
    state.r_d.segment(row, m_i) = sample.r;
    state.rdot_d.segment(row, m_i) = sample.rdot;
    state.error.segment(row, m_i) = taskError(model, ws, tasks[i], q, sample.r);
    state.J_A.middleRows(row, m_i) = taskJacobian(model, ws, tasks[i], q);
  }
  return state;
}

Eigen::MatrixXd taskRows(const StackState& state, const Eigen::MatrixXd& stacked, int i) {
  return stacked.middleRows(state.offsets[i], state.offsets[i + 1] - state.offsets[i]);
}

Eigen::VectorXd taskPriority(const std::vector<Eigen::MatrixXd>& jacobians,
                             const std::vector<Eigen::VectorXd>& velocities, double tolerance) {
  const Eigen::Index n = jacobians.front().cols();
  Eigen::VectorXd qdot = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd J_augmented(0, n);
  for (std::size_t i = 0; i < jacobians.size(); ++i) {
    const Eigen::MatrixXd& J = jacobians[i];
    qdot += pseudoinverse(J * P, tolerance) * (velocities[i] - J * qdot);
    Eigen::MatrixXd stacked(J_augmented.rows() + J.rows(), n);
    stacked << J_augmented, J;
    J_augmented = stacked;
    P = nullSpaceProjector(J_augmented, tolerance);
  }
  return qdot;
}

Eigen::VectorXd resolve(const StackState& state, const ResolutionSettings& settings) {
  const Eigen::VectorXd rdot = state.rdot_d + settings.feedback_gain * state.error;
  switch (settings.method) {
    case Resolution::kAugmentedPseudoinverse:
      return pseudoinverse(state.J_A, settings.tolerance) * rdot;
    case Resolution::kDampedLeastSquares: {
      const Eigen::VectorXd sigma = singularValues(state.J_A);
      const double sigma_min = sigma.size() < state.J_A.rows() ? 0.0 : sigma(sigma.size() - 1);
      const double lambda = dampingFromSmallestSingularValue(sigma_min, settings.dls_epsilon,
                                                             settings.dls_lambda_max);
      return dampedPseudoinverse(state.J_A, lambda) * rdot;
    }
    case Resolution::kTaskPriority: {
      std::vector<Eigen::MatrixXd> jacobians;
      std::vector<Eigen::VectorXd> velocities;
      for (std::size_t i = 0; i + 1 < state.offsets.size(); ++i) {
        jacobians.push_back(taskRows(state, state.J_A, static_cast<int>(i)));
        velocities.push_back(taskRows(state, rdot, static_cast<int>(i)));
      }
      return taskPriority(jacobians, velocities, settings.tolerance);
    }
  }
  return Eigen::VectorXd::Zero(state.J_A.cols());
}

std::string resolutionName(Resolution method) {
  switch (method) {
    case Resolution::kAugmentedPseudoinverse:
      return "augmented-pseudoinverse";
    case Resolution::kDampedLeastSquares:
      return "damped-least-squares";
    case Resolution::kTaskPriority:
      return "task-priority";
  }
  return "";
}

}  // namespace taskframe::redundancy
