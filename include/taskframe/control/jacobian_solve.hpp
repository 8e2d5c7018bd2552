#pragma once
/// @file Solving J x = b for a square 6×6 Jacobian with damped least squares near its
/// singularities (Nakamura & Hanafusa 1986; Chiaverini 1997): the step both hybrid laws share,
/// the torque law for q̈* and the velocity law for q̇. For a redundant arm (6×n, n = 7) the
/// torque law's solve with the dynamically consistent generalized inverse (Khatib 1987).
/// Preallocated, allocation-free.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include "taskframe/spatial/types.hpp"

namespace taskframe::control {

/// The most joints the hybrid controller takes (a 6-joint arm, or a 7-joint one with one
/// redundant degree of freedom). Joint-space quantities are Eigen types of dynamic size with this
/// compile-time maximum, so they live on the stack and the step allocates nothing.
inline constexpr int kMaxJoints = 7;
/// q, q̇, q̈, τ of an arm of at most kMaxJoints joints.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
/// n×n joint-space matrices (M, the null-space projector).
using JointMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;
/// 6×n task Jacobians, [v; ω] rows.
using TaskJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>;
/// n×6: Jᵀ, M⁻¹ Jᵀ, J̄.
using TaskJacobianTransposed = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxJoints, 6>;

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

/// The task acceleration of a redundant arm (6×n J_o, 6 < n ≤ kMaxJoints) resolved with the
/// dynamically consistent generalized inverse (Khatib 1987, eqs. 51–52):
///   Λ = (J M⁻¹ Jᵀ)⁻¹,  J̄ = M⁻¹ Jᵀ Λ,  q̈ = J̄ b + (I − J̄ J) q̈₀,
/// so J q̈ = b for any q̈₀, and the torque M (I − J̄ J) q̈₀ = (I − Jᵀ J̄ᵀ) M q̈₀ of the null-space
/// term is one that the task frame does not feel (Khatib 1987, eq. 55). Near singularities of J
/// (σ_min(J) < JacobianSolver::kDlsThreshold) damped least squares as for the square case:
/// Λ = (J M⁻¹ Jᵀ + λ² μ I)⁻¹ with λ² = λ_max² (1 − (σ/ε)²) (Chiaverini 1997) and μ = tr(M⁻¹)/n
/// (so that M = I gives the unweighted damped least squares). Preallocated, allocation-free.
class RedundantJacobianSolver {
 public:
  /// For an arm of `dof` joints (6 < dof ≤ kMaxJoints, i.e. 7; compute() needs dof = 7).
  explicit RedundantJacobianSolver(int dof);

  /// Factorizes M (n×n, symmetric positive definite) and J M⁻¹ Jᵀ for J (6×n, W rows).
  void compute(const TaskJacobian& J, const JointMatrix& M, double lambda_max);
  /// q̈ = J̄ b + (I − J̄ J) q̈₀ for the J, M of the last compute(): `b` the task acceleration minus
  /// J̇ q̇ (W, m/s², rad/s²), `qdd_null` q̈₀ (rad/s²).
  void solve(const spatial::Vector6d& b, const JointVector& qdd_null, JointVector& qdd);

  /// J̄ = M⁻¹ Jᵀ Λ (n×6) of the last compute().
  const TaskJacobianTransposed& inverse() const { return J_bar_; }
  /// Λ = (J M⁻¹ Jᵀ)⁻¹ (6×6, kg and kg·m² on the diagonal) of the last compute().
  const spatial::Matrix6d& taskInertia() const { return lambda_; }
  double sigmaMin() const { return sigma_min_; }
  bool dampedActive() const { return dls_active_; }

 private:
  // The factorizations and products at compile-time size n = kMaxJoints = 7, the one redundant
  // arm size (Eigen unrolls them; the same operations as at run-time size).
  static_assert(kMaxJoints == 7, "one redundant degree of freedom");
  using ArmMatrix = Eigen::Matrix<double, kMaxJoints, kMaxJoints>;
  using ArmJacobian = Eigen::Matrix<double, 6, kMaxJoints>;
  using ArmJacobianTransposed = Eigen::Matrix<double, kMaxJoints, 6>;

  /// σ_min(J), warm-starting from and updating singular_vector_.
  double sigmaMinOf(const ArmJacobian& J);

  int dof_;
  ArmJacobian J_;
  ArmMatrix L_M_;  // M = L Lᵀ, L in the lower triangle
  ArmJacobianTransposed Minv_Jt_;
  TaskJacobianTransposed J_bar_;
  spatial::Matrix6d lambda_;
  spatial::Vector6d singular_vector_;  // left singular vector estimate of σ_min(J)
  double sigma_min_ = 0;
  bool dls_active_ = false;
};

}  // namespace taskframe::control
