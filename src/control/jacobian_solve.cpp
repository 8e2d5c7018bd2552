#include "taskframe/control/jacobian_solve.hpp"

#include <Eigen/SVD>
#include <cmath>

namespace taskframe::control {

JacobianSolver::JacobianSolver() { singular_vector_.setConstant(1.0 / std::sqrt(6.0)); }

void JacobianSolver::solve(const spatial::Matrix6d& J, const spatial::Vector6d& b,
                           double lambda_max, spatial::Vector6d& x) {
  // σ_min(J) by inverse power iteration on (Jᵀ J)⁻¹ = J⁻¹ J⁻ᵀ with the LU the solve needs
  // anyway, warm-started from the last call (one iteration per call: J changes little in one
  // control period; Golub & Van Loan, Matrix Computations, §7.6.1). Near the threshold the exact
  // SVD decides.
  lu_.compute(J);
  const spatial::Vector6d u = lu_.transpose().solve(singular_vector_);
  const double u_norm = u.norm();
  double sigma = std::isfinite(u_norm) && u_norm > 0 ? 1.0 / u_norm : 0.0;
  if (sigma > 0) {
    const spatial::Vector6d v = lu_.solve(u);
    if (v.allFinite() && v.norm() > 0) singular_vector_ = v.normalized();
  }
  if (sigma < 2.0 * kDlsThreshold) {
    const Eigen::JacobiSVD<spatial::Matrix6d> svd(J);
    sigma = svd.singularValues()[5];
  }
  sigma_min_ = sigma;
  dls_active_ = sigma < kDlsThreshold;
  if (dls_active_) {
    // Damped least squares, λ² = λ_max² (1 − (σ/ε)²) inside the region (Chiaverini 1997).
    const double ratio = sigma / kDlsThreshold;
    const double lambda2 = lambda_max * lambda_max * (1.0 - ratio * ratio);
    spatial::Matrix6d JJt = J * J.transpose();
    JJt.diagonal().array() += lambda2;
    llt_.compute(JJt);
    const spatial::Vector6d y = llt_.solve(b);
    x.noalias() = J.transpose() * y;
  } else {
    x = lu_.solve(b);
  }
}

}  // namespace taskframe::control
