// Properties of the dynamics that any correct implementation has, checked on every robot file
// and a random 7-dof chain (test_robots.hpp). Each expected value comes from a second algorithm
// or from finite differences of a first one; the tolerances are set by the finite-difference
// truncation (O(h²)) and rounding (O(ε/h)) errors, stated at each check.
#include <catch2/catch.hpp>

#include "dynamics/test_robots.hpp"
#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/dynamics/rnea.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"

namespace {

using namespace taskframe;

double maxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

}  // namespace

TEST_CASE("CRBA equals RNEA columns: M e_i = RNEA(q, 0, e_i) − g", "[dynamics][properties]") {
  std::mt19937 rng(11);
  for (const auto& robot : testing::propertyRobots()) {
    INFO(robot.name);
    model::Workspace ws(robot);
    const int n = robot.dof();
    for (int k = 0; k < 10; ++k) {
      Eigen::VectorXd q, qd;
      testing::randomState(robot, rng, q, qd);
      const Eigen::MatrixXd M = dynamics::crba(robot, ws, q);
      const Eigen::VectorXd g = dynamics::gravity(robot, ws, q);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
      Eigen::MatrixXd M_rnea(n, n);
      for (int i = 0; i < n; ++i) {
        M_rnea.col(i) = dynamics::rnea(robot, ws, q, zero, Eigen::VectorXd::Unit(n, i)) - g;
      }
      CHECK(maxAbs(M - M_rnea) <= 1e-12 * maxAbs(M));
      CHECK(maxAbs(M - M.transpose()) <= 1e-14 * maxAbs(M));
      CHECK(Eigen::LLT<Eigen::MatrixXd>(M).info() == Eigen::Success);
    }
  }
}

TEST_CASE("kinetic energy from link velocities equals ½ q̇ᵀ M q̇", "[dynamics][properties]") {
  std::mt19937 rng(12);
  for (const auto& robot : testing::propertyRobots()) {
    INFO(robot.name);
    model::Workspace ws(robot);
    for (int k = 0; k < 10; ++k) {
      Eigen::VectorXd q, qd;
      testing::randomState(robot, rng, q, qd);
      const double from_links = dynamics::kineticEnergy(robot, ws, q, qd);
      const double from_M = 0.5 * qd.dot(dynamics::crba(robot, ws, q) * qd);
      CHECK(std::abs(from_links - from_M) <= 1e-12 * from_M);
    }
  }
}

TEST_CASE("g(q) = ∂U/∂q by central differences of the potential energy", "[dynamics][properties]") {
  std::mt19937 rng(13);
  const double h = 1e-5;  // truncation ~h² |U'''| ~ 1e-10, rounding ~ε|U|/h ~ 1e-10
  for (const auto& robot : testing::propertyRobots()) {
    INFO(robot.name);
    model::Workspace ws(robot);
    const int n = robot.dof();
    for (int k = 0; k < 10; ++k) {
      Eigen::VectorXd q, qd;
      testing::randomState(robot, rng, q, qd);
      Eigen::VectorXd dU(n);
      for (int i = 0; i < n; ++i) {
        const Eigen::VectorXd e = h * Eigen::VectorXd::Unit(n, i);
        dU[i] = (dynamics::potentialEnergy(robot, ws, q + e) -
                 dynamics::potentialEnergy(robot, ws, q - e)) /
                (2 * h);
      }
      const Eigen::VectorXd g = dynamics::gravity(robot, ws, q);
      CHECK(maxAbs(g - dU) <= 1e-7 * (1 + maxAbs(g)));
    }
  }
}

TEST_CASE("Ṁ − 2C is skew-symmetric, C = ½ ∂c/∂q̇ (Christoffel form)", "[dynamics][properties]") {
  // c(q, q̇) = Σ_jk Γ_ijk q̇_j q̇_k with Γ_ijk = Γ_ikj (Christoffel symbols of the first kind), so
  // ∂c_i/∂q̇_j = 2 Σ_k Γ_ijk q̇_k = 2 C_ij for the Christoffel C (Siciliano et al., eq. 7.45).
  // c is quadratic in q̇, so its central difference is exact up to rounding; Ṁ is the central
  // difference of CRBA along q̇ (truncation ~h² |q̇|³ |M'''|).
  std::mt19937 rng(14);
  for (const auto& robot : testing::propertyRobots()) {
    INFO(robot.name);
    model::Workspace ws(robot);
    const int n = robot.dof();
    for (int k = 0; k < 10; ++k) {
      Eigen::VectorXd q, qd;
      testing::randomState(robot, rng, q, qd);
      const double h_q = 1e-6, h_qd = 1e-3;
      // The algorithms return references into ws: copy before the next call overwrites them.
      const Eigen::MatrixXd M_plus = dynamics::crba(robot, ws, q + h_q * qd);
      const Eigen::MatrixXd M_minus = dynamics::crba(robot, ws, q - h_q * qd);
      const Eigen::MatrixXd M_dot = (M_plus - M_minus) / (2 * h_q);
      Eigen::MatrixXd C(n, n);
      for (int j = 0; j < n; ++j) {
        const Eigen::VectorXd e = h_qd * Eigen::VectorXd::Unit(n, j);
        const Eigen::VectorXd c_plus = dynamics::coriolis(robot, ws, q, qd + e);
        const Eigen::VectorXd c_minus = dynamics::coriolis(robot, ws, q, qd - e);
        C.col(j) = 0.5 * (c_plus - c_minus) / (2 * h_qd);
      }
      const Eigen::MatrixXd N = M_dot - 2 * C;
      const double scale = maxAbs(dynamics::crba(robot, ws, q)) * qd.norm();
      CHECK(maxAbs(N + N.transpose()) <= 1e-7 * scale);
      // The same C reproduces c (C q̇ = c): exact for a quadratic form.
      CHECK(maxAbs(C * qd - dynamics::coriolis(robot, ws, q, qd)) <= 1e-9 * scale * qd.norm());
      // Not trivially true: N itself is far from zero on these robots.
      CHECK(maxAbs(N) > 1e-3 * scale);
    }
  }
}

TEST_CASE("forward dynamics inverts RNEA", "[dynamics][properties]") {
  std::mt19937 rng(15);
  for (const auto& robot : testing::propertyRobots()) {
    INFO(robot.name);
    model::Workspace ws(robot);
    for (int k = 0; k < 10; ++k) {
      Eigen::VectorXd q, qd;
      testing::randomState(robot, rng, q, qd);
      const Eigen::VectorXd tau = Eigen::VectorXd::Random(robot.dof()) * 10;
      const Eigen::VectorXd qdd = dynamics::forwardDynamics(robot, ws, q, qd, tau);
      CHECK(maxAbs(dynamics::rnea(robot, ws, q, qd, qdd) - tau) <= 1e-9 * (1 + maxAbs(tau)));
      const Eigen::VectorXd c = dynamics::coriolis(robot, ws, q, qd);
      const Eigen::VectorXd g = dynamics::gravity(robot, ws, q);
      CHECK(maxAbs(dynamics::nonlinearEffects(robot, ws, q, qd) - (c + g)) <=
            1e-12 * (1 + maxAbs(c + g)));
    }
  }
}

namespace {

/// One RK4 step of q̈ = FD(q, q̇, 0) (Hairer–Nørsett–Wanner, Solving ODEs I, §II.1).
void rk4Step(const model::RobotModel& robot, model::Workspace& ws, Eigen::VectorXd& q,
             Eigen::VectorXd& qd, double dt) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.dof());
  auto acc = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& v) {
    return Eigen::VectorXd(dynamics::forwardDynamics(robot, ws, x, v, zero));
  };
  const Eigen::VectorXd k1q = qd, k1v = acc(q, qd);
  const Eigen::VectorXd k2q = qd + 0.5 * dt * k1v, k2v = acc(q + 0.5 * dt * k1q, k2q);
  const Eigen::VectorXd k3q = qd + 0.5 * dt * k2v, k3v = acc(q + 0.5 * dt * k2q, k3q);
  const Eigen::VectorXd k4q = qd + dt * k3v, k4v = acc(q + dt * k3q, k4q);
  q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
  qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
}

}  // namespace

TEST_CASE("zero-torque forward dynamics conserves T + U over 2 s (RK4)", "[dynamics][properties]") {
  // The drift is measured against the largest kinetic energy of the run (the energy that the
  // motion exchanges; T + U alone has an arbitrary zero). RK4's global error is O(dt⁴).
  std::mt19937 rng(16);
  for (const auto& robot : testing::propertyRobots()) {
    INFO(robot.name);
    model::Workspace ws(robot);
    Eigen::VectorXd q, qd;
    testing::randomState(robot, rng, q, qd, 1.0);
    const double dt = 5e-4;
    auto energy = [&] {
      return dynamics::kineticEnergy(robot, ws, q, qd) + dynamics::potentialEnergy(robot, ws, q);
    };
    const double e0 = energy();
    double max_kinetic = dynamics::kineticEnergy(robot, ws, q, qd), max_drift = 0;
    for (int step = 0; step < 4000; ++step) {
      rk4Step(robot, ws, q, qd, dt);
      max_drift = std::max(max_drift, std::abs(energy() - e0));
      max_kinetic = std::max(max_kinetic, dynamics::kineticEnergy(robot, ws, q, qd));
    }
    INFO("max |ΔE| = " << max_drift << " J, max T = " << max_kinetic << " J");
    CHECK(max_drift <= 1e-6 * max_kinetic);
  }
}

TEST_CASE(
    "the …AtPose terms after one forward kinematics equal the self-contained ones, to the bit",
    "[dynamics][properties]") {
  // The hybrid controller runs forwardKinematics once per step and reads J, J̇ q̇, M and n from
  // its poses; they must be the very numbers the functions that take q compute.
  std::mt19937 rng(47);
  for (const auto& robot : testing::propertyRobots()) {
    INFO(robot.name);
    model::Workspace ws(robot), own(robot);
    Eigen::VectorXd q, qd;
    testing::randomState(robot, rng, q, qd);
    const int last = robot.dof() - 1;
    const Eigen::Vector3d point(0.1, -0.05, 0.2);
    kinematics::forwardKinematics(robot, ws, q);
    CHECK(kinematics::pointJacobianAtPose(robot, ws, last, point) ==
          kinematics::pointJacobian(robot, own, q, last, point));
    CHECK(kinematics::pointJdotQdotAtPose(robot, ws, qd, last, point) ==
          kinematics::pointJdotQdot(robot, own, q, qd, last, point));
    CHECK(dynamics::crbaAtPose(robot, ws) == dynamics::crba(robot, own, q));
    CHECK(dynamics::nonlinearEffectsAtPose(robot, ws, qd) ==
          dynamics::nonlinearEffects(robot, own, q, qd));
    CHECK(dynamics::gravityAtPose(robot, ws) == dynamics::gravity(robot, own, q));
    const Eigen::VectorXd qdd = Eigen::VectorXd::Constant(robot.dof(), 0.4);
    CHECK(dynamics::rneaAtPose(robot, ws, qd, qdd, false) ==
          dynamics::rnea(robot, own, q, qd, qdd, false));
  }
}
