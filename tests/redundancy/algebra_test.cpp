// Properties of the redundancy algebra (issue 5): Penrose conditions, projectors, damped least
// squares limit, and the strict priority of task priority. Expected values are the identities
// themselves and a second pseudoinverse (Eigen's complete orthogonal decomposition).
#include <Eigen/QR>
#include <catch2/catch.hpp>
#include <random>

#include "taskframe/redundancy/pseudoinverse.hpp"
#include "taskframe/redundancy/stack.hpp"

using namespace taskframe::redundancy;

namespace {

/// A random m×n matrix of rank r (product of random m×r and r×n factors).
Eigen::MatrixXd randomMatrix(int m, int n, int r, unsigned seed) {
  std::srand(seed);
  return Eigen::MatrixXd::Random(m, r) * Eigen::MatrixXd::Random(r, n);
}

}  // namespace

TEST_CASE("pseudoinverse satisfies the four Penrose conditions", "[redundancy]") {
  for (auto [m, n, r] : {std::tuple{3, 4, 3}, {3, 4, 2}, {2, 6, 1}, {6, 6, 5}, {5, 3, 3}}) {
    const Eigen::MatrixXd J = randomMatrix(m, n, r, 7 * m + n + r);
    const Eigen::MatrixXd Jp = pseudoinverse(J, 1e-9);
    CHECK((J * Jp * J - J).norm() < 1e-10);
    CHECK((Jp * J * Jp - Jp).norm() < 1e-10);
    CHECK(((J * Jp).transpose() - J * Jp).norm() < 1e-10);
    CHECK(((Jp * J).transpose() - Jp * J).norm() < 1e-10);
    CHECK(rank(J, 1e-9) == r);
    // Second algorithm: complete orthogonal decomposition (Eigen), same matrix.
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(J);
    cod.setThreshold(1e-9);
    CHECK((Jp - cod.pseudoInverse()).norm() < 1e-8);
  }
}

TEST_CASE("null-space projector is idempotent, symmetric and annihilated by J", "[redundancy]") {
  for (auto [m, n, r] : {std::tuple{3, 4, 3}, {3, 4, 2}, {2, 6, 2}}) {
    const Eigen::MatrixXd J = randomMatrix(m, n, r, 11 * m + n + r);
    const Eigen::MatrixXd P = nullSpaceProjector(J, 1e-9);
    CHECK((P * P - P).norm() < 1e-10);
    CHECK((P.transpose() - P).norm() < 1e-10);
    CHECK((J * P).norm() < 1e-10);
    // Orthogonal to the row space: P Jᵀ = 0; its trace is the null-space dimension n − r.
    CHECK((P * J.transpose()).norm() < 1e-10);
    CHECK(P.trace() == Approx(n - r).margin(1e-10));
  }
}

TEST_CASE("damped least squares tends to the pseudoinverse as the damping goes to 0",
          "[redundancy]") {
  const Eigen::MatrixXd J = randomMatrix(3, 5, 3, 3);
  const Eigen::MatrixXd Jp = pseudoinverse(J, 1e-12);
  double previous = std::numeric_limits<double>::infinity();
  for (double lambda : {1e-1, 1e-2, 1e-3, 1e-4}) {
    const double gap = (dampedPseudoinverse(J, lambda) - Jp).norm();
    CHECK(gap < previous);
    previous = gap;
  }
  // Exactly: σ/(σ² + λ²) − 1/σ = −λ² / (σ (σ² + λ²)) per singular value (Frobenius norm).
  const Eigen::VectorXd sigma = singularValues(J);
  const double lambda_small = 1e-4;
  const Eigen::ArrayXd d = lambda_small * lambda_small /
                           (sigma.array() * (sigma.array().square() + lambda_small * lambda_small));
  CHECK(previous == Approx(std::sqrt(d.square().sum())).epsilon(1e-6));
  // Closed form Jᵀ (J Jᵀ + λ² I)⁻¹ (Nakamura–Hanafusa 1986, eq. 19).
  const double lambda = 0.3;
  const Eigen::MatrixXd closed =
      J.transpose() *
      (J * J.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(3, 3)).inverse();
  CHECK((dampedPseudoinverse(J, lambda) - closed).norm() < 1e-12);
  // Damping law (Chiaverini 1997): 0 outside the region, λ_max at σ = 0, continuous at ε.
  CHECK(dampingFromSmallestSingularValue(0.2, 0.1, 0.05) == 0.0);
  CHECK(dampingFromSmallestSingularValue(0.0, 0.1, 0.05) == Approx(0.05));
  CHECK(dampingFromSmallestSingularValue(0.1 - 1e-12, 0.1, 0.05) < 1e-6);
}

TEST_CASE("task priority: the higher task's error is unaffected by lower tasks", "[redundancy]") {
  std::srand(5);
  const Eigen::MatrixXd J1 = Eigen::MatrixXd::Random(2, 5);
  const Eigen::VectorXd r1 = Eigen::VectorXd::Random(2);
  const Eigen::VectorXd only_first = taskPriority({J1}, {r1}, 1e-9);
  CHECK((J1 * only_first - r1).norm() < 1e-12);
  for (int trial = 0; trial < 5; ++trial) {
    // Conflicting lower tasks (4 rows plus 3 rows: more than the 3 remaining dofs).
    const Eigen::MatrixXd J2 = Eigen::MatrixXd::Random(4, 5);
    const Eigen::MatrixXd J3 = Eigen::MatrixXd::Random(3, 5);
    const Eigen::VectorXd qdot = taskPriority(
        {J1, J2, J3}, {r1, Eigen::VectorXd::Random(4), Eigen::VectorXd::Random(3)}, 1e-9);
    CHECK((J1 * qdot - r1).norm() < 1e-10);
  }
  // Compatible tasks: task priority realizes all, like the augmented pseudoinverse.
  const Eigen::MatrixXd J2 = Eigen::MatrixXd::Random(2, 5);
  const Eigen::VectorXd r2 = Eigen::VectorXd::Random(2);
  const Eigen::VectorXd qdot = taskPriority({J1, J2}, {r1, r2}, 1e-9);
  CHECK((J1 * qdot - r1).norm() < 1e-10);
  CHECK((J2 * qdot - r2).norm() < 1e-10);
}
