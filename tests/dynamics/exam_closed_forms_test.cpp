// The exam's closed forms (Robotics 2, 15 July 2020): Exercise 1's inertia
// matrix of the rail-3r robot in absolute coordinates, Exercise 5's M, c, g, J, J̇ of the 2R arm,
// and Exercise 4's gravity torques. Every expected value below is the exam's expression,
// evaluated here; docs/exam-errata.md lists the two misprints it corrects.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <random>

#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"
#include "taskframe/model/robot_reader.hpp"

namespace {

using namespace taskframe;

const std::string kRobots = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/";

/// Free parameters of Exercise 1 (the exam's symbols; index i = 1..4 as in the exam).
struct RailParameters {
  double h = 1, l = 1;
  double m[5] = {0, 10, 2, 2, 1};
  double dc[5] = {0, 0, 0.5, 0.5, 0.5};  ///< d_ci, distance of COM i from joint i (i = 2..4)
  double I[5] = {0, 0, 1.0 / 6, 1.0 / 6, 1.0 / 12};  ///< about the COM, about z
};

/// Exercise 1's robot built in code: a cart on a rail at height h along x0, then three revolute
/// links of length l with absolute angles. The links also get random inertia about their own x
/// and y axes, which must not show up in the planar M.
model::RobotModel railRobot(const RailParameters& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> extra(0.01, 0.5);
  model::RobotModel robot;
  robot.name = "rail-3r-random";
  robot.gravity = Eigen::Vector3d(0, -9.81, 0);
  model::Body cart;
  cart.name = "cart";
  cart.type = model::JointType::kPrismatic;
  cart.axis = Eigen::Vector3d::UnitX();
  cart.T_parent_joint.translation() = Eigen::Vector3d(0, p.h, 0);
  cart.inertial.mass = p.m[1];
  robot.bodies.push_back(cart);
  for (int i = 2; i <= 4; ++i) {
    model::Body link;
    link.name = "link" + std::to_string(i);
    link.type = model::JointType::kRevolute;
    link.axis = Eigen::Vector3d::UnitZ();
    if (i > 2) link.T_parent_joint.translation() = Eigen::Vector3d(p.l, 0, 0);
    link.inertial.mass = p.m[i];
    link.inertial.com = Eigen::Vector3d(p.dc[i], 0, 0);
    const double ixx = extra(rng);
    link.inertial.inertia = Eigen::Vector3d(ixx, ixx + p.I[i], p.I[i]).asDiagonal();
    robot.bodies.push_back(link);
  }
  robot.T_last_tool.translation() = Eigen::Vector3d(p.l, 0, 0);
  robot.coordinates = model::Coordinates::kAbsolute;
  model::finalize(robot);
  return robot;
}

/// Exercise 1, the solution's ten entries M_ij (1-based q as in the exam).
Eigen::Matrix4d exerciseOneM(const RailParameters& p, const Eigen::Vector4d& q_exam) {
  const double q2 = q_exam[1], q3 = q_exam[2], q4 = q_exam[3], l = p.l;
  const double *m = p.m, *dc = p.dc, *I = p.I;
  Eigen::Matrix4d M;
  M(0, 0) = m[1] + m[2] + m[3] + m[4];
  M(0, 1) = -(m[2] * dc[2] + (m[3] + m[4]) * l) * std::sin(q2);
  M(0, 2) = -(m[3] * dc[3] + m[4] * l) * std::sin(q3);
  M(0, 3) = -m[4] * dc[4] * std::sin(q4);
  M(1, 1) = I[2] + m[2] * dc[2] * dc[2] + (m[3] + m[4]) * l * l;
  M(1, 2) = (m[3] * dc[3] + m[4] * l) * l * std::cos(q3 - q2);
  M(1, 3) = m[4] * dc[4] * l * std::cos(q4 - q2);
  M(2, 2) = I[3] + m[3] * dc[3] * dc[3] + m[4] * l * l;
  M(2, 3) = m[4] * dc[4] * l * std::cos(q4 - q3);
  M(3, 3) = I[4] + m[4] * dc[4] * dc[4];
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < i; ++j) M(i, j) = M(j, i);
  }
  return M;
}

/// max |a − b| over the largest entry of b (entries such as M_12 pass through zero, so an
/// entry-wise ratio would be meaningless there).
double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

void checkRailM(const model::RobotModel& robot, const RailParameters& p, std::mt19937& rng,
                int configurations) {
  model::Workspace ws(robot);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rail(-5.0, 5.0);
  for (int k = 0; k < configurations; ++k) {
    const Eigen::Vector4d q(rail(rng), angle(rng), angle(rng), angle(rng));
    INFO("q = " << q.transpose());
    const Eigen::MatrixXd& M = dynamics::crba(robot, ws, q);
    CHECK(relativeError(M, exerciseOneM(p, q)) <= 1e-12);
    CHECK(relativeError(M, M.transpose()) <= 1e-15);  // symmetric up to rounding
    const Eigen::Vector4d eigenvalues =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(Eigen::Matrix4d(M)).eigenvalues();
    CHECK(eigenvalues.minCoeff() > 0);
  }
}

}  // namespace

TEST_CASE("rail-3r: M(q) equals Exercise 1's closed form for random parameters",
          "[dynamics][exam]") {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> mass(0.5, 20), length(0.3, 2), fraction(0.05, 0.95),
      inertia(0.001, 2);
  for (int set = 0; set < 5; ++set) {
    RailParameters p;
    p.h = length(rng);
    p.l = length(rng);
    for (int i = 1; i <= 4; ++i) p.m[i] = mass(rng);
    for (int i = 2; i <= 4; ++i) {
      p.dc[i] = fraction(rng) * p.l;
      p.I[i] = inertia(rng);
    }
    INFO("parameter set " << set);
    checkRailM(railRobot(p, rng), p, rng, 25);
  }
}

TEST_CASE("rail-3r.yaml: M(q) equals Exercise 1's closed form with the file's numbers",
          "[dynamics][exam]") {
  // The file: l = h = 1, m = (10, 2, 2, 1), uniform rods (d_ci = l/2, I_i = m_i l²/12).
  RailParameters p;
  std::mt19937 rng(2);
  checkRailM(model::readRobot(kRobots + "rail-3r.yaml"), p, rng, 25);
}

namespace {

/// Exercise 5's dynamic coefficients of the 2R arm with l = 0.5 m, m = 5 kg uniform rods
/// (I = m l²/12 about the COM), g0 = 9.81 m/s². a4 is (3/2) m g0 l as in Exercise 4's eq. (1);
/// the exam's Exercise 5 prints ½ m g0 l (erratum, docs/exam-errata.md).
struct TwoRCoefficients {
  double l = 0.5, m = 5, g0 = 9.81;
  double I = m * l * l / 12;
  double a1 = 2 * I + 1.5 * m * l * l, a2 = 0.5 * m * l * l, a3 = I + 0.25 * m * l * l;
  double a4 = 1.5 * m * g0 * l, a5 = 0.5 * m * g0 * l;
};

}  // namespace

TEST_CASE("planar-2r: M, c, g, J and J̇ q̇ equal Exercise 5's expressions", "[dynamics][exam]") {
  const model::RobotModel robot = model::readRobot(kRobots + "planar-2r.yaml");
  model::Workspace ws(robot);
  const TwoRCoefficients a;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3, 3);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector2d q(angle(rng), angle(rng)), qd(rate(rng), rate(rng));
    INFO("q = " << q.transpose() << ", qd = " << qd.transpose());
    const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
    const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
    const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);

    Eigen::Matrix2d M_exam;
    M_exam << a.a1 + 2 * a.a2 * c2, a.a3 + a.a2 * c2, a.a3 + a.a2 * c2, a.a3;
    CHECK(relativeError(dynamics::crba(robot, ws, q), M_exam) <= 1e-12);

    const Eigen::Vector2d c_exam(-a.a2 * s2 * (qd[1] + 2 * qd[0]) * qd[1],
                                 a.a2 * s2 * qd[0] * qd[0]);
    CHECK((dynamics::coriolis(robot, ws, q, qd) - c_exam).cwiseAbs().maxCoeff() <=
          1e-12 * (a.a2 * qd.squaredNorm()));

    const Eigen::Vector2d g_exam(a.a4 * s1 + a.a5 * s12, a.a5 * s12);
    CHECK((dynamics::gravity(robot, ws, q) - g_exam).cwiseAbs().maxCoeff() <= 1e-12 * a.a4);

    // The planar rows (x0, y0) of the tool Jacobian and of J̇ q̇.
    Eigen::Matrix2d J_exam;
    J_exam << -a.l * (s1 + s12), -a.l * s12, a.l * (c1 + c12), a.l * c12;
    const Eigen::MatrixXd& J = kinematics::toolJacobian(robot, ws, q);
    CHECK((J.topRows<2>() - J_exam).cwiseAbs().maxCoeff() <= 1e-12);
    CHECK(J.row(2).cwiseAbs().maxCoeff() <= 1e-12);  // no motion out of the plane
    Eigen::Matrix2d Jdot_exam;
    Jdot_exam << -a.l * (c1 * qd[0] + c12 * (qd[0] + qd[1])), -a.l * c12 * (qd[0] + qd[1]),
        -a.l * (s1 * qd[0] + s12 * (qd[0] + qd[1])), -a.l * s12 * (qd[0] + qd[1]);
    const Eigen::Vector2d jdot_qdot = kinematics::toolJdotQdot(robot, ws, q, qd).head<2>();
    CHECK((jdot_qdot - Jdot_exam * qd).cwiseAbs().maxCoeff() <= 1e-12 * (1 + qd.squaredNorm()));
  }
}

TEST_CASE("planar-2r: g at Exercise 4's configurations is 34.6836 and 12.2625 N·m",
          "[dynamics][exam]") {
  const model::RobotModel robot = model::readRobot(kRobots + "planar-2r.yaml");
  model::Workspace ws(robot);
  // The exam prints four decimals: the value must round to them.
  const double g1 = dynamics::gravity(robot, ws, Eigen::Vector2d(M_PI / 4, 0))[0];
  const double g2 = dynamics::gravity(robot, ws, Eigen::Vector2d(-M_PI / 4, 3 * M_PI / 4))[1];
  CHECK(std::round(g1 * 1e4) / 1e4 == Approx(34.6836).margin(1e-9));
  CHECK(std::round(g2 * 1e4) / 1e4 == Approx(12.2625).margin(1e-9));
  CHECK(std::abs(g1 - 34.6836) < 0.5e-4);
  CHECK(std::abs(g2 - 12.2625) < 0.5e-4);
}
