// The linear parametrization τ = Y(q, q̇, q̈) a: Y a against RNEA at random states, and the
// number of dynamic coefficients against the minimal counts that Gautier & Khalil's grouping
// rules give by hand ("Direct calculation of minimum set of inertial parameters of serial
// robots", IEEE Trans. Robotics and Automation 6(3), 1990; Khalil & Dombre, Modeling,
// Identification and Control of Robots, 2002).
#include "taskframe/symbolic/regressor.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "symbolic/symbolic_test_robots.hpp"
#include "taskframe/dynamics/rnea.hpp"

namespace {

using namespace taskframe;
using GiNaC::ex;

const std::string kRobots = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/";

/// The number of dynamic coefficients of `robot` with its file's structure.
std::size_t coefficientCount(const model::RobotModel& robot) {
  return symbolic::linearParametrization(robot, symbolic::jointVariables(robot),
                                         symbolic::physicalParameters(robot))
      .names.size();
}

/// A planar 2R arm built in code: links of length 0.7 and 0.4 along x, revolute z joints,
/// centres of mass off the link axis (c_y ≠ 0) and full inertia tensors, gravity `g`.
model::RobotModel generalPlanar2R(const Eigen::Vector3d& g) {
  model::RobotModel robot;
  robot.name = "planar-2r-general";
  robot.gravity = g;
  for (int i = 0; i < 2; ++i) {
    model::Body b;
    b.name = "link" + std::to_string(i + 1);
    if (i == 1) b.T_parent_joint.translation() = Eigen::Vector3d(0.7, 0, 0);
    b.inertial.mass = 1.5 + i;
    b.inertial.com = Eigen::Vector3d(0.3 - 0.1 * i, 0.05 + 0.02 * i, 0.01);
    b.inertial.inertia << 0.02, 0.001, 0.002, 0.001, 0.03, 0.003, 0.002, 0.003, 0.04;
    robot.bodies.push_back(b);
  }
  robot.T_last_tool.translation() = Eigen::Vector3d(0.4, 0, 0);
  model::finalize(robot);
  return robot;
}

}  // namespace

TEST_CASE("Y a equals RNEA at random states on every robot", "[symbolic]") {
  for (const model::RobotModel& robot : testing::symbolicTestRobots()) {
    INFO(robot.name);
    const symbolic::JointVariables vars = symbolic::jointVariables(robot);
    const symbolic::Parameters physical = symbolic::physicalParameters(robot);
    const symbolic::LinearParametrization lp =
        symbolic::linearParametrization(robot, vars, physical);
    std::vector<double> a;  // the file's values of a_1 … a_k
    for (const ex& coefficient : lp.coefficients) {
      a.push_back(symbolic::evaluate(coefficient, physical.values));
    }
    model::Workspace ws(robot);
    std::mt19937 rng(5);
    Eigen::VectorXd q, qd, qdd, unused;
    for (int sample = 0; sample < 5; ++sample) {
      testing::randomState(robot, rng, q, qd);
      testing::randomState(robot, rng, unused, qdd, 2.0);
      const Eigen::VectorXd tau = dynamics::rnea(robot, ws, q, qd, qdd);
      const GiNaC::exmap at = symbolic::stateValues(vars, q, qd, qdd);
      for (int i = 0; i < robot.dof(); ++i) {
        double Ya = 0;
        for (std::size_t r = 0; r < a.size(); ++r) Ya += symbolic::evaluate(lp.Y(i, r), at) * a[r];
        CHECK(std::abs(Ya - tau[i]) <= 1e-12 * std::max(1.0, std::abs(tau[i])));
      }
    }
  }
}

TEST_CASE("rail-3r: the dynamic coefficients are Exercise 1's seven groups", "[symbolic][exam]") {
  // Gautier & Khalil's rules on the exam's robot (prismatic cart, then three parallel revolute
  // joints ⊥ to it, gravity in the plane): the masses of links 3, 4 group into link 2's and
  // link 3's first moment and inertia, the cart keeps only the total mass; with the exam's
  // symbols (ℓ = 1 in the file) these are the seven distinct groups of its M(q):
  // Σ m, m2 dc2 + (m3 + m4) ℓ, I2 + m2 dc2² + (m3 + m4) ℓ², m3 dc3 + m4 ℓ, I3 + m3 dc3² + m4 ℓ²,
  // m4 dc4, I4 + m4 dc4². Gravity adds none (it acts through the same first moments).
  const model::RobotModel robot = model::readRobot(kRobots + "rail-3r.yaml");
  const symbolic::JointVariables vars = symbolic::jointVariables(robot);
  const symbolic::Parameters p = symbolic::physicalParameters(robot);
  const symbolic::LinearParametrization lp = symbolic::linearParametrization(robot, vars, p);
  auto s = [&](const std::string& name) -> ex {
    for (const auto& symbol : p.symbols) {
      if (symbol.get_name() == name) return symbol;
    }
    FAIL("no parameter " << name);
    return 0;
  };
  const std::vector<ex> exam = {s("m1") + s("m2") + s("m3") + s("m4"),
                                s("m2") * s("dc2") + s("m3") + s("m4"),
                                s("I2zz") + s("m2") * s("dc2") * s("dc2") + s("m3") + s("m4"),
                                s("m3") * s("dc3") + s("m4"),
                                s("I3zz") + s("m3") * s("dc3") * s("dc3") + s("m4"),
                                s("m4") * s("dc4"),
                                s("I4zz") + s("m4") * s("dc4") * s("dc4")};
  REQUIRE(lp.coefficients.size() == exam.size());
  for (std::size_t r = 0; r < exam.size(); ++r) {
    INFO("a" << r + 1 << " = " << lp.coefficients[r] << ", exam: " << exam[r]);
    CHECK((lp.coefficients[r] - exam[r]).expand().is_zero());
  }
}

TEST_CASE("the number of dynamic coefficients is the minimal one", "[symbolic]") {
  // Planar 2R, in the plane of gravity, general centres of mass: link 2 keeps ZZ2, MX2, MY2,
  // its mass groups into link 1 (ZZ1R = ZZ1 + m2 ℓ1², MX1R = MX1 + m2 ℓ1), and link 1 keeps
  // ZZ1R, MX1R, MY1 (gravity acts on both first moments): 6. In a horizontal plane (gravity
  // along the joint axes) link 1's first moments have no effect: 4 (Gautier & Khalil 1990).
  CHECK(coefficientCount(generalPlanar2R(Eigen::Vector3d(0, -9.81, 0))) == 6);
  CHECK(coefficientCount(generalPlanar2R(Eigen::Vector3d(0, 0, -9.81))) == 4);
  // tasks/robots/planar-2r.yaml has its centres of mass on the link axes (MY1 = MY2 = 0): 4,
  // which is why Exercise 5's five coefficients are not independent: a2 = ½ m ℓ² and
  // a5 = ½ m g0 ℓ are ℓ and g0 times the same first moment of link 2.
  CHECK(coefficientCount(model::readRobot(kRobots + "planar-2r.yaml")) == 4);
  // The exam's rail robot: the seven groups of the test above.
  CHECK(coefficientCount(model::readRobot(kRobots + "rail-3r.yaml")) == 7);
}
