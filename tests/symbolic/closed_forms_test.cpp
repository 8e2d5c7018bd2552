// The closed forms of taskframe_symbolic against independent sources: CRBA and RNEA (themselves
// checked against KDL and the exam in tests/dynamics/) at random states, the exam's printed
// M(q) of Exercise 1 and M, c, g of Exercise 5 (errata: docs/exam-errata.md), and the
// structural properties of the Lagrange model (Siciliano et al. 2009, §7.3).
#include <catch2/catch.hpp>
#include <random>

#include "symbolic/symbolic_test_robots.hpp"
#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/symbolic/dynamics.hpp"

namespace {

using namespace taskframe;
using GiNaC::ex;

/// |a − b| ≤ 1e-12 · max(1, |b|).
bool close(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); }

const std::string kRobots = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/";

}  // namespace

TEST_CASE("symbolic M, c, g equal CRBA and RNEA at random states on every robot", "[symbolic]") {
  for (const model::RobotModel& robot : testing::symbolicTestRobots()) {
    INFO(robot.name);
    const symbolic::JointVariables vars = symbolic::jointVariables(robot);
    const symbolic::SymbolicDynamics d =
        symbolic::symbolicDynamics(robot, vars, symbolic::fileParameters(robot));
    model::Workspace ws(robot);
    std::mt19937 rng(3);
    Eigen::VectorXd q, qd;
    const int n = robot.dof();
    for (int sample = 0; sample < 10; ++sample) {
      testing::randomState(robot, rng, q, qd);
      const GiNaC::exmap at = symbolic::stateValues(vars, q, qd);
      const Eigen::MatrixXd M = dynamics::crba(robot, ws, q);
      const Eigen::VectorXd c = dynamics::coriolis(robot, ws, q, qd);
      const Eigen::VectorXd g = dynamics::gravity(robot, ws, q);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) CHECK(close(symbolic::evaluate(d.M(i, j), at), M(i, j)));
        CHECK(close(symbolic::evaluate(d.c(i, 0), at), c[i]));
        CHECK(close(symbolic::evaluate(d.g(i, 0), at), g[i]));
      }
    }
  }
}

TEST_CASE("M is symmetric and Mdot - 2C is skew-symmetric, exactly", "[symbolic]") {
  for (const model::RobotModel& robot : testing::symbolicTestRobots()) {
    INFO(robot.name);
    const symbolic::JointVariables vars = symbolic::jointVariables(robot);
    const GiNaC::matrix M =
        symbolic::inertiaMatrixLaurent(robot, vars, symbolic::fileParameters(robot));
    const GiNaC::matrix C = symbolic::christoffelMatrixLaurent(vars, M);
    const int n = robot.dof();
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        CHECK((M(i, j) - M(j, i)).expand().is_zero());
        // N = Ṁ − 2C with Ṁ = Σ_k ∂M/∂q_k q̇_k; N + Nᵀ = 0 (Siciliano et al. §7.3.1).
        ex N_ij = -2 * (C(i, j) + C(j, i));
        for (int k = 0; k < n; ++k) {
          N_ij +=
              (symbolic::diffQ(vars, M(i, j), k) + symbolic::diffQ(vars, M(j, i), k)) * vars.qd[k];
        }
        CHECK(N_ij.expand().is_zero());
      }
    }
  }
}

namespace {

/// The parameter symbol called `name` in `params`.
ex parameter(const symbolic::Parameters& params, const std::string& name) {
  for (const auto& s : params.symbols) {
    if (s.get_name() == name) return s;
  }
  FAIL("no parameter " << name);
  return 0;
}

/// Exercise 1's M(q) (solution of the exam, the ten entries M_ij) in the physical symbols of
/// rail-3r.yaml, ℓ = 1 (the file's link length); `q` are absolute angles.
GiNaC::matrix examM(const symbolic::Parameters& p, const std::vector<ex>& q) {
  const ex l = 1;
  const ex m1 = parameter(p, "m1"), m2 = parameter(p, "m2"), m3 = parameter(p, "m3"),
           m4 = parameter(p, "m4");
  const ex dc2 = parameter(p, "dc2"), dc3 = parameter(p, "dc3"), dc4 = parameter(p, "dc4");
  const ex I2 = parameter(p, "I2zz"), I3 = parameter(p, "I3zz"), I4 = parameter(p, "I4zz");
  GiNaC::matrix M(4, 4);
  M(0, 0) = m1 + m2 + m3 + m4;
  M(0, 1) = -(m2 * dc2 + (m3 + m4) * l) * sin(q[1]);
  M(0, 2) = -(m3 * dc3 + m4 * l) * sin(q[2]);
  M(0, 3) = -m4 * dc4 * sin(q[3]);
  M(1, 1) = I2 + m2 * dc2 * dc2 + (m3 + m4) * l * l;
  M(1, 2) = (m3 * dc3 + m4 * l) * l * cos(q[2] - q[1]);
  M(1, 3) = m4 * dc4 * l * cos(q[3] - q[1]);
  M(2, 2) = I3 + m3 * dc3 * dc3 + m4 * l * l;
  M(2, 3) = m4 * dc4 * l * cos(q[3] - q[2]);
  M(3, 3) = I4 + m4 * dc4 * dc4;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < i; ++j) M(i, j) = M(j, i);
  }
  return M;
}

}  // namespace

TEST_CASE("rail-3r: the symbolic M is Exercise 1's, entry by entry, in absolute coordinates",
          "[symbolic][exam]") {
  const model::RobotModel robot = model::readRobot(kRobots + "rail-3r.yaml");
  REQUIRE_FALSE(robot.usesJointCoordinates());
  const symbolic::JointVariables vars = symbolic::jointVariables(robot);
  const symbolic::Parameters p = symbolic::physicalParameters(robot);
  const GiNaC::matrix M = symbolic::symbolicDynamics(robot, vars, p).M;
  const GiNaC::matrix exam = examM(p, {vars.q[0], vars.q[1], vars.q[2], vars.q[3]});
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      INFO("M" << i + 1 << j + 1 << " = " << M(i, j) << ", exam: " << exam(i, j));
      CHECK((M(i, j) - exam(i, j)).expand().is_zero());
    }
  }
}

TEST_CASE("rail-3r: the symbolic M is Exercise 1's, entry by entry, in joint coordinates",
          "[symbolic][exam]") {
  model::RobotModel robot = model::readRobot(kRobots + "rail-3r.yaml");
  robot.coordinates = model::Coordinates::kJoint;  // θ: relative angles
  model::finalize(robot);
  const symbolic::JointVariables vars = symbolic::jointVariables(robot);
  const symbolic::Parameters p = symbolic::physicalParameters(robot);
  const GiNaC::matrix M_theta = symbolic::symbolicDynamics(robot, vars, p).M;
  // q = B θ with q1 = θ1 and the absolute angles the sums of the relative ones; M_θ = Bᵀ M_q B.
  const std::vector<ex> q = {vars.q[0], vars.q[1], vars.q[1] + vars.q[2],
                             vars.q[1] + vars.q[2] + vars.q[3]};
  const GiNaC::matrix B = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 1, 1, 0}, {0, 1, 1, 1}};
  const GiNaC::matrix exam = B.transpose().mul(examM(p, q)).mul(B);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      INFO("M" << i + 1 << j + 1 << " = " << M_theta(i, j) << ", exam: " << exam(i, j));
      CHECK((M_theta(i, j) - exam(i, j)).expand().is_zero());
    }
  }
}

TEST_CASE("planar-2r: the symbolic M, c, g are Exercise 5's, exactly", "[symbolic][exam]") {
  const model::RobotModel robot = model::readRobot(kRobots + "planar-2r.yaml");
  const symbolic::JointVariables vars = symbolic::jointVariables(robot);
  const symbolic::SymbolicDynamics d =
      symbolic::symbolicDynamics(robot, vars, symbolic::fileParameters(robot));
  // The exam's a1 … a5 for m = 5 kg, ℓ = 1/2 m, I = m ℓ²/12 about the COM, g0 = 981/100 m/s²,
  // with a4 = (3/2) m g0 ℓ (docs/exam-errata.md, Exercise 5).
  const ex m = 5, l = GiNaC::numeric(1, 2), I = m * l * l / 12, g0 = GiNaC::numeric(981, 100);
  const ex a1 = 2 * I + GiNaC::numeric(3, 2) * m * l * l, a2 = m * l * l / 2,
           a3 = I + m * l * l / 4, a4 = GiNaC::numeric(3, 2) * m * g0 * l, a5 = m * g0 * l / 2;
  const ex &q1 = vars.q[0], &q2 = vars.q[1], &dq1 = vars.qd[0], &dq2 = vars.qd[1];
  const GiNaC::matrix M = {{a1 + 2 * a2 * cos(q2), a3 + a2 * cos(q2)}, {a3 + a2 * cos(q2), a3}};
  const GiNaC::matrix c = {{-a2 * sin(q2) * (dq2 + 2 * dq1) * dq2}, {a2 * sin(q2) * dq1 * dq1}};
  const GiNaC::matrix g = {{a4 * sin(q1) + a5 * sin(q1 + q2)}, {a5 * sin(q1 + q2)}};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) CHECK((d.M(i, j) - M(i, j)).expand().is_zero());
    CHECK((d.c(i, 0) - c(i, 0)).expand().is_zero());
    CHECK((d.g(i, 0) - g(i, 0)).expand().is_zero());
  }
}
