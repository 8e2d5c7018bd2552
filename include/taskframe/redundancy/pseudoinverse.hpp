#pragma once
/// @file Pseudoinverse by SVD with an absolute singular-value tolerance, damped least squares with
/// damping from the smallest singular value, and null-space projectors. Sizes are dynamic (m×n
/// task Jacobians); each call does one SVD, O(m n min(m, n)).

#include <Eigen/Core>

namespace taskframe::redundancy {

/// Singular values of `J`, in decreasing order.
Eigen::VectorXd singularValues(const Eigen::MatrixXd& J);

/// Number of singular values of `J` larger than `tolerance`.
int rank(const Eigen::MatrixXd& J, double tolerance);

/// Moore–Penrose pseudoinverse J⁺ = V Σ⁺ Uᵀ, keeping only σ_i > `tolerance` (Golub–Van Loan,
/// Matrix Computations, §5.5.2). J⁺ ṙ is the minimum-norm least-squares solution of J q̇ = ṙ.
Eigen::MatrixXd pseudoinverse(const Eigen::MatrixXd& J, double tolerance);

/// Damped least-squares inverse J*ᵀ = Jᵀ (J Jᵀ + λ² I)⁻¹ = V diag(σ_i / (σ_i² + λ²)) Uᵀ
/// (Nakamura–Hanafusa 1986, eq. 19; Wampler 1986).
Eigen::MatrixXd dampedPseudoinverse(const Eigen::MatrixXd& J, double damping);

/// Variable damping from the smallest singular value: λ² = (1 − (σ_min/ε)²) λ_max² inside the
/// singular region σ_min < ε, 0 outside (Deo–Walker 1995; Chiaverini 1997, eq. 14). Returns λ.
double dampingFromSmallestSingularValue(double sigma_min, double epsilon, double lambda_max);

/// Null-space projector P = I − J⁺ J (orthogonal projector onto N(J)), with J⁺ at `tolerance`.
Eigen::MatrixXd nullSpaceProjector(const Eigen::MatrixXd& J, double tolerance);

}  // namespace taskframe::redundancy
