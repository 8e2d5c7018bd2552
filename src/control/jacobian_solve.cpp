#include "taskframe/control/jacobian_solve.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace taskframe::control {
namespace {

// Y := Y A⁻¹ for A = L Lᵀ (n×n, its Cholesky factor L in the lower triangle of `factor`) and Y
// (m×n): m right-hand sides, one per row, so that every step below is an operation on m-vectors
// (a column of Y holds one unknown of every right-hand side; Eigen vectorizes it). The transpose
// of A⁻¹ Yᵀ by forward substitution L Z = Yᵀ, then back substitution Lᵀ X = Z, to the bit as
// Eigen::LLT::solve(Yᵀ) gives it, at a fraction of its cost for n ≤ 7: Eigen's blocked solver
// (Core/products/TriangularSolverMatrix.h) packs both operands for its matrix-product kernel, which
// costs more than the n²m multiply-adds themselves. The order of operations is that solver's, so
// that the controller's results do not change: unknowns in panels of kPanelRows (its panel width
// for doubles, max(mr, nr) = 4, without FMA); inside a panel each solved unknown is multiplied by
// the pivot's reciprocal and subtracted from the panel's later ones (backward: a dot product with
// them); the unknowns past the panel get the panel's contribution summed first, then subtracted.
// Allocation-free. The outer loops here and in choleskyInPlace are unrolled by the compiler
// (`#pragma GCC unroll 7`: n ≤ kMaxJoints = 7 is known at compile time, so the inner loops'
// bounds become constants and they unroll too): at n ≤ 7 the counters and the triangular bounds
// cost more than the arithmetic. Unrolling keeps every operation and its order.
constexpr int kPanelRows = 4;

/// An m-vector of the right-hand sides (one column of Y).
template <typename Rhs>
using RhsColumn = Eigen::Matrix<double, Rhs::RowsAtCompileTime, 1, 0, Rhs::MaxRowsAtCompileTime, 1>;

/// Y := Y L⁻ᵀ (forward substitution for the rows of Y).
template <typename Factor, typename Rhs>
void rightSolveLowerTransposed(const Factor& factor, Rhs& Y) {
  const int n = static_cast<int>(factor.rows());
#pragma GCC unroll 7  // fully (n ≤ 7): see the note above kPanelRows
  for (int p0 = 0; p0 < n; p0 += kPanelRows) {
    const int p1 = std::min(p0 + kPanelRows, n);  // this panel: unknowns p0 .. p1 − 1
    for (int i = p0; i < p1; ++i) {
      Y.col(i) *= 1.0 / factor(i, i);
      for (int r = i + 1; r < p1; ++r) Y.col(r) -= factor(r, i) * Y.col(i);
    }
    for (int r = p1; r < n; ++r) {
      RhsColumn<Rhs> sum = RhsColumn<Rhs>::Zero(Y.rows());
      for (int k = p0; k < p1; ++k) sum += factor(r, k) * Y.col(k);
      Y.col(r) -= sum;
    }
  }
}

/// Y := Y L⁻¹ (back substitution for the rows of Y, panels from the last unknown down).
template <typename Factor, typename Rhs>
void rightSolveLower(const Factor& factor, Rhs& Y) {
  const int n = static_cast<int>(factor.rows());
#pragma GCC unroll 7  // fully (n ≤ 7): see the note above kPanelRows
  for (int p1 = n; p1 > 0; p1 -= kPanelRows) {
    const int p0 = std::max(p1 - kPanelRows, 0);  // this panel: unknowns p0 .. p1 − 1
    for (int i = p1 - 1; i >= p0; --i) {
      RhsColumn<Rhs> sum = RhsColumn<Rhs>::Zero(Y.rows());
      for (int c = i + 1; c < p1; ++c) sum += factor(c, i) * Y.col(c);  // (Lᵀ)(i, c) = L(c, i)
      Y.col(i) = (Y.col(i) - sum) * (1.0 / factor(i, i));
    }
    for (int r = 0; r < p0; ++r) {
      RhsColumn<Rhs> sum = RhsColumn<Rhs>::Zero(Y.rows());
      for (int k = p0; k < p1; ++k) sum += factor(k, r) * Y.col(k);
      Y.col(r) -= sum;
    }
  }
}

/// Y := Y A⁻¹ for A = L Lᵀ, L in the lower triangle of `factor`.
template <typename Factor, typename Rhs>
void choleskyRightSolveInPlace(const Factor& factor, Rhs& Y) {
  rightSolveLowerTransposed(factor, Y);
  rightSolveLower(factor, Y);
}

/// A = L Lᵀ: L in the lower triangle of A (n×n symmetric, n ≤ 7; the strict upper triangle is
/// left as it was). Cholesky–Crout, column by column (Golub & Van Loan, Matrix Computations,
/// §4.2.5), with the operations and the order of Eigen's LLT below 32 × 32
/// (Cholesky/LLT.h, llt_inplace::unblocked): L_kk = √(a_kk − Σ_j L_kj²), then
/// L_ik = (a_ik − Σ_j L_ij L_kj) / L_kk, every sum over j < k in increasing j, so that L is
/// Eigen's to the bit; without the dynamic-size blocks and the matrix-vector kernel that it runs
/// them through, nor the L1 norm that LLT::compute also takes (for rcond(), unused here). Returns
/// false, L unfinished, where A is not positive definite.
template <typename Matrix>
bool choleskyInPlace(Matrix& A) {
  const int n = static_cast<int>(A.rows());
#pragma GCC unroll 7  // fully (n ≤ 7): see the note above kPanelRows
  for (int k = 0; k < n; ++k) {
    double squares = 0;
    for (int j = 0; j < k; ++j) squares += A(k, j) * A(k, j);
    const double pivot = A(k, k) - squares;
    if (!(pivot > 0)) return false;
    const double L_kk = std::sqrt(pivot);
    A(k, k) = L_kk;
    for (int i = k + 1; i < n; ++i) {
      double products = 0;
      for (int j = 0; j < k; ++j) products += A(i, j) * A(k, j);
      A(i, k) = (A(i, k) - products) / L_kk;
    }
  }
  return true;
}

}  // namespace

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

RedundantJacobianSolver::RedundantJacobianSolver(int dof)
    : dof_(dof),
      J_(ArmJacobian::Zero()),
      L_M_(ArmMatrix::Identity()),
      Minv_Jt_(ArmJacobianTransposed::Zero()),
      J_bar_(TaskJacobianTransposed::Zero(dof, 6)),
      lambda_(spatial::Matrix6d::Identity()) {
  singular_vector_.setConstant(1.0 / std::sqrt(6.0));
}

void RedundantJacobianSolver::compute(const TaskJacobian& J, const JointMatrix& M,
                                      double lambda_max) {
  J_ = J;
  // M = L Lᵀ: positive definite for a physical model (a failed factorization leaves a factor
  // that is not one, as Eigen's LLT would).
  L_M_ = M;
  choleskyInPlace(L_M_);
  ArmJacobian J_Minv = J_;
  choleskyRightSolveInPlace(L_M_, J_Minv);  // J M⁻¹
  Minv_Jt_ = J_Minv.transpose();            // M⁻¹ Jᵀ (M symmetric)
  // Λ⁻¹ = J M⁻¹ Jᵀ (Khatib 1987, eq. 51).
  spatial::Matrix6d lambda_inv;
  lambda_inv.noalias() = J_ * Minv_Jt_;
  sigma_min_ = sigmaMinOf(J_);
  dls_active_ = sigma_min_ < JacobianSolver::kDlsThreshold;
  if (dls_active_) {
    // Damped least squares in the inertia metric: Λ = (J M⁻¹ Jᵀ + λ² μ I)⁻¹, μ = tr(M⁻¹)/n,
    // λ² = λ_max² (1 − (σ/ε)²) (Chiaverini 1997); tr(M⁻¹) = ‖L⁻¹‖²_F.
    const double ratio = sigma_min_ / JacobianSolver::kDlsThreshold;
    const double lambda2 = lambda_max * lambda_max * (1.0 - ratio * ratio);
    ArmMatrix L_inv = ArmMatrix::Identity();
    L_M_.triangularView<Eigen::Lower>().solveInPlace(L_inv);
    lambda_inv.diagonal().array() += lambda2 * L_inv.squaredNorm() / dof_;
  }
  // Λ⁻¹ = L Lᵀ in place (damped near singularities, so positive definite).
  choleskyInPlace(lambda_inv);
  // Λ = I (Λ⁻¹)⁻¹, solved by rows: what the column-wise solve (LLT::solve(I)) leaves in (i, j)
  // lands in (j, i). Λ is symmetric up to round-off; the transpose keeps that rounding.
  spatial::Matrix6d lambda_transposed = spatial::Matrix6d::Identity();
  choleskyRightSolveInPlace(lambda_inv, lambda_transposed);
  lambda_ = lambda_transposed.transpose();
  // J̄ = M⁻¹ Jᵀ Λ (Khatib 1987, eq. 52).
  J_bar_.noalias() = Minv_Jt_ * lambda_;
}

double RedundantJacobianSolver::sigmaMinOf(const ArmJacobian& J) {
  // σ_min(J)² = λ_min(J Jᵀ), by one warm-started inverse power iteration per call on (J Jᵀ)⁻¹
  // (Golub & Van Loan, Matrix Computations, §7.6.1); near the threshold, or where J Jᵀ is
  // singular, the exact eigenvalue. J Jᵀ's lower triangle only: all the factorization reads.
  spatial::Matrix6d JJt;
  for (int j = 0; j < 6; ++j)
    for (int i = j; i < 6; ++i) JJt(i, j) = J.row(i).dot(J.row(j));
  double sigma = 0;
  if (choleskyInPlace(JJt)) {
    spatial::Vector6d u = JJt.triangularView<Eigen::Lower>().solve(singular_vector_);
    JJt.triangularView<Eigen::Lower>().transpose().solveInPlace(u);
    const double u_norm = u.norm();
    if (std::isfinite(u_norm) && u_norm > 0) {
      sigma = std::sqrt(1.0 / u_norm);
      singular_vector_ = u / u_norm;
    }
  }
  if (sigma < 2.0 * JacobianSolver::kDlsThreshold) {
    spatial::Matrix6d JJt_full;
    JJt_full.noalias() = J * J.transpose();
    const Eigen::SelfAdjointEigenSolver<spatial::Matrix6d> eig(JJt_full, Eigen::EigenvaluesOnly);
    sigma = std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
  }
  return sigma;
}

void RedundantJacobianSolver::solve(const spatial::Vector6d& b, const JointVector& qdd_null,
                                    JointVector& qdd) {
  // q̈ = J̄ b + (I − J̄ J) q̈₀, evaluated as q̈₀ + J̄ (b − J q̈₀).
  spatial::Vector6d residual = b;
  residual.noalias() -= J_ * qdd_null;
  qdd = qdd_null;
  qdd.noalias() += J_bar_ * residual;
}

}  // namespace taskframe::control
