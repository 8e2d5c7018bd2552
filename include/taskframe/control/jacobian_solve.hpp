#pragma once
/// @file Solving J x = b for a square 6×6 Jacobian with damped least squares near its
/// singularities (Nakamura & Hanafusa 1986; Chiaverini 1997): the step both hybrid laws share,
/// the torque law for q̈* and the velocity law for q̇. Preallocated, allocation-free.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include "taskframe/spatial/types.hpp"

namespace taskframe::control {

class JacobianSolver {
 public:
  /// Below this smallest singular value of J the solve is damped, with a damping that grows as
  /// σ_min falls.
  static constexpr double kDlsThreshold = 0.02;

  JacobianSolver();

  /// x = J⁻¹ b away from singularities; near them (σ_min < kDlsThreshold) damped least squares,
  /// x = Jᵀ (J Jᵀ + λ² I)⁻¹ b with λ² = λ_max² (1 − (σ/ε)²) (Chiaverini 1997). σ_min comes from
  /// one warm-started inverse power iteration per call (exact SVD near the threshold).
  void solve(const spatial::Matrix6d& J, const spatial::Vector6d& b, double lambda_max,
             spatial::Vector6d& x);

  double sigmaMin() const { return sigma_min_; }
  bool dampedActive() const { return dls_active_; }

 private:
  Eigen::PartialPivLU<spatial::Matrix6d> lu_;
  Eigen::LLT<spatial::Matrix6d> llt_;
  spatial::Vector6d singular_vector_;  // right singular vector estimate of σ_min
  double sigma_min_ = 0;
  bool dls_active_ = false;
};

}  // namespace taskframe::control
