#include "taskframe/control/regulation_bounds.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "taskframe/dynamics/dynamics.hpp"

namespace taskframe::control {
namespace {

double spectralNorm(const Eigen::MatrixXd& H) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(H, Eigen::EigenvaluesOnly);
  return eigen.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace

Eigen::MatrixXd gravityHessian(const model::RobotModel& model, model::Workspace& ws,
                               const Eigen::VectorXd& q) {
  const int n = model.dof();
  const double h = 1e-5;
  Eigen::MatrixXd H(n, n);
  Eigen::VectorXd qp = q, qm = q;
  for (int j = 0; j < n; ++j) {
    qp[j] = q[j] + h;
    qm[j] = q[j] - h;
    const Eigen::VectorXd gp = dynamics::gravity(model, ws, qp);
    const Eigen::VectorXd gm = dynamics::gravity(model, ws, qm);
    H.col(j) = (gp - gm) / (2 * h);
    qp[j] = qm[j] = q[j];
  }
  return 0.5 * (H + H.transpose());
}

GravityHessianBound gravityHessianBound(const model::RobotModel& model, model::Workspace& ws,
                                        int samples, double prismatic_range) {
  const int n = model.dof();
  const double pi = std::numbers::pi;
  std::vector<double> range(n);
  for (int i = 0; i < n; ++i) {
    range[i] = model.bodies[i].type == model::JointType::kRevolute ? pi : prismatic_range;
  }
  std::vector<std::pair<double, Eigen::VectorXd>> candidates;
  GravityHessianBound bound;
  auto evaluate = [&](const Eigen::VectorXd& q) {
    ++bound.evaluations;
    return spectralNorm(gravityHessian(model, ws, q));
  };
  auto consider = [&](const Eigen::VectorXd& q) { candidates.emplace_back(evaluate(q), q); };

  // Axis-aligned configurations (where gravity terms of planar arms peak), then random ones.
  if (n <= 6) {
    const double levels[] = {0, 0.5, -0.5, 1};  // × range
    int combinations = 1;
    for (int i = 0; i < n; ++i) combinations *= 4;
    for (int c = 0; c < combinations; ++c) {
      Eigen::VectorXd q(n);
      for (int i = 0, code = c; i < n; ++i, code /= 4) q[i] = levels[code % 4] * range[i];
      consider(q);
    }
  }
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int s = 0; s < samples; ++s) {
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = unit(rng) * range[i];
    consider(q);
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  candidates.resize(std::min<std::size_t>(candidates.size(), 5));

  // Local refinement: compass search with a shrinking step, kept inside the box.
  for (auto& [value, q] : candidates) {
    for (double step = 0.2; step > 1e-6; step *= 0.5) {
      bool improved = true;
      while (improved) {
        improved = false;
        for (int i = 0; i < n; ++i) {
          for (double sign : {1.0, -1.0}) {
            Eigen::VectorXd trial = q;
            trial[i] = std::clamp(q[i] + sign * step * range[i], -range[i], range[i]);
            const double v = evaluate(trial);
            if (v > value) {
              value = v;
              q = trial;
              improved = true;
            }
          }
        }
      }
    }
    if (value > bound.alpha) {
      bound.alpha = value;
      bound.q_at_max = q;
    }
  }
  return bound;
}

}  // namespace taskframe::control
