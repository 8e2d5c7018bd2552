// The bound α on ‖∂²U/∂q²‖ for PD + gravity compensation (issue 7). Expected values: the exam's
// Ex. 4 gravity vector g = (a4 s1 + a5 s12, a5 s12) with a4 = (3/2) m g0 ℓ, a5 = ½ m g0 ℓ (see
// docs/exam-errata.md: Ex. 5 prints a4 = ½ m g0 ℓ), differentiated by hand.
#include "taskframe/control/regulation_bounds.hpp"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/model/robot_reader.hpp"

using namespace taskframe;

namespace {
const double m = 5, l = 0.5, g0 = 9.81;
const double a4 = 1.5 * m * g0 * l, a5 = 0.5 * m * g0 * l;

model::RobotModel planar2r() {
  return model::readRobot(std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/planar-2r.yaml");
}
}  // namespace

TEST_CASE("the exam's Ex. 4 numbers need a4 = 3/2 m g0 l", "[regulation]") {
  // g1(π/4, 0) = 34.6836 and g2(−π/4, 3π/4) = 12.2625 N·m (exam Ex. 4).
  const double pi = std::acos(-1.0);
  CHECK(a4 * std::sin(pi / 4) + a5 * std::sin(pi / 4) == Approx(34.6836).epsilon(1e-6));
  CHECK(a5 * std::sin(pi / 2) == Approx(12.2625).epsilon(1e-6));
  // With the printed a4 = ½ m g0 ℓ, g1 would be half that.
  CHECK(0.5 * m * g0 * l * std::sin(pi / 4) * 2 == Approx(17.3418).epsilon(1e-5));
  // And the library's g agrees with the corrected a4.
  const model::RobotModel robot = planar2r();
  model::Workspace ws(robot);
  CHECK(dynamics::gravity(robot, ws, Eigen::Vector2d(pi / 4, 0))[0] ==
        Approx(34.6836).epsilon(1e-6));
}

TEST_CASE("the gravity Hessian equals the hand derivative of the exam's g", "[regulation]") {
  const model::RobotModel robot = planar2r();
  model::Workspace ws(robot);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3.2, 3.2);
  for (int k = 0; k < 30; ++k) {
    const Eigen::Vector2d q(u(rng), u(rng));
    const double c1 = std::cos(q[0]), c12 = std::cos(q[0] + q[1]);
    Eigen::Matrix2d expected;
    expected << a4 * c1 + a5 * c12, a5 * c12, a5 * c12, a5 * c12;
    const Eigen::MatrixXd H = control::gravityHessian(robot, ws, q);
    CHECK((H - expected).cwiseAbs().maxCoeff() < 1e-7);
  }
}

TEST_CASE("alpha for the 2R arm equals the closed-form bound at q = 0", "[regulation]") {
  // |∂g/∂q| ≤ ∂g/∂q(0) entrywise and the spectral norm is monotone on non-negative matrices,
  // so α = ‖[[a4 + a5, a5], [a5, a5]]‖ = ((a4 + 2 a5) + √(a4² + 4 a5²)) / 2 (attained at q = 0;
  // also at q1 = π, q2 = 0 where every cosine is −1).
  const double expected = 0.5 * ((a4 + 2 * a5) + std::sqrt(a4 * a4 + 4 * a5 * a5));
  const model::RobotModel robot = planar2r();
  model::Workspace ws(robot);
  const control::GravityHessianBound bound = control::gravityHessianBound(robot, ws);
  CHECK(bound.alpha == Approx(expected).epsilon(1e-8));
  CHECK(expected == Approx(52.7625).epsilon(1e-4));
  // Cross-check by plain sampling: nothing exceeds it.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-3.2, 3.2);
  double sampled = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector2d q(u(rng), u(rng));
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(control::gravityHessian(robot, ws, q));
    sampled = std::max(sampled, eig.eigenvalues().cwiseAbs().maxCoeff());
  }
  CHECK(sampled <= expected * (1 + 1e-8));
  CHECK(sampled > 0.95 * expected);
}
