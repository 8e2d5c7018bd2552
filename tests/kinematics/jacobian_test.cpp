// Jacobians and J̇ q̇ against central finite differences of forward kinematics, on every robot
// file and a random 7-dof chain. Truncation error ~h² (h = 1e-6 gives ~1e-12), rounding ~ε/h
// (~1e-10): tolerances 1e-8.
#include "taskframe/kinematics/jacobian.hpp"

#include <catch2/catch.hpp>

#include "dynamics/test_robots.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/spatial/types.hpp"

namespace {

using namespace taskframe;

double maxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

/// Pose of a point on link `body` (in its file frame) with the link's orientation; body = −1
/// means the tool frame.
Eigen::Isometry3d pointPose(const model::RobotModel& robot, model::Workspace& ws,
                            const Eigen::VectorXd& q, int body, const Eigen::Vector3d& point_link) {
  kinematics::forwardKinematics(robot, ws, q);
  if (body < 0) return kinematics::toolPose(robot, ws);
  Eigen::Isometry3d T = kinematics::linkPose(robot, ws, body);
  T.translation() = T * point_link;
  return T;
}

/// The 6×n Jacobian by central differences: linear part ∂p/∂q_j, angular part vee(Ṙ Rᵀ)
/// (Siciliano et al., eq. 3.7) with Ṙ by central differences.
Eigen::MatrixXd numericJacobian(const model::RobotModel& robot, model::Workspace& ws,
                                const Eigen::VectorXd& q, int body,
                                const Eigen::Vector3d& point_link, double h = 1e-6) {
  const int n = robot.dof();
  Eigen::MatrixXd J(6, n);
  const Eigen::Matrix3d R = pointPose(robot, ws, q, body, point_link).linear();
  for (int j = 0; j < n; ++j) {
    const Eigen::VectorXd e = h * Eigen::VectorXd::Unit(n, j);
    const Eigen::Isometry3d plus = pointPose(robot, ws, q + e, body, point_link);
    const Eigen::Isometry3d minus = pointPose(robot, ws, q - e, body, point_link);
    J.col(j).head<3>() = (plus.translation() - minus.translation()) / (2 * h);
    const Eigen::Matrix3d W = (plus.linear() - minus.linear()) / (2 * h) * R.transpose();
    J.col(j).tail<3>() = Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0));
  }
  return J;
}

}  // namespace

TEST_CASE("tool and point Jacobians equal finite differences of forward kinematics",
          "[kinematics]") {
  std::mt19937 rng(21);
  const Eigen::Vector3d point_link(0.05, -0.1, 0.02);
  for (const auto& robot : testing::propertyRobots()) {
    INFO(robot.name);
    model::Workspace ws(robot);
    for (int k = 0; k < 10; ++k) {
      Eigen::VectorXd q, qd;
      testing::randomState(robot, rng, q, qd);
      const Eigen::MatrixXd J_tool = kinematics::toolJacobian(robot, ws, q);
      CHECK(maxAbs(J_tool - numericJacobian(robot, ws, q, -1, point_link)) <= 1e-8);
      for (int body = 0; body < robot.dof(); ++body) {
        INFO("body " << body);
        const Eigen::MatrixXd J = kinematics::pointJacobian(robot, ws, q, body, point_link);
        CHECK(maxAbs(J - numericJacobian(robot, ws, q, body, point_link)) <= 1e-8);
      }
    }
  }
}

TEST_CASE("J̇ q̇ equals the central difference of J along q̇, times q̇", "[kinematics]") {
  // d/dt J(q(t)) = lim (J(q + h q̇) − J(q − h q̇)) / 2h; J̇ q̇ is that times q̇.
  std::mt19937 rng(22);
  const Eigen::Vector3d point_link(-0.03, 0.04, 0.1);
  const double h = 1e-6;
  for (const auto& robot : testing::propertyRobots()) {
    INFO(robot.name);
    model::Workspace ws(robot);
    for (int k = 0; k < 10; ++k) {
      Eigen::VectorXd q, qd;
      testing::randomState(robot, rng, q, qd);
      const double scale = 1 + qd.squaredNorm();
      {
        const Eigen::MatrixXd plus = kinematics::toolJacobian(robot, ws, q + h * qd);
        const Eigen::MatrixXd minus = kinematics::toolJacobian(robot, ws, q - h * qd);
        const spatial::Vector6d expected = (plus - minus) / (2 * h) * qd;
        CHECK(maxAbs(kinematics::toolJdotQdot(robot, ws, q, qd) - expected) <= 1e-7 * scale);
      }
      for (int body = 0; body < robot.dof(); ++body) {
        INFO("body " << body);
        const Eigen::MatrixXd plus =
            kinematics::pointJacobian(robot, ws, q + h * qd, body, point_link);
        const Eigen::MatrixXd minus =
            kinematics::pointJacobian(robot, ws, q - h * qd, body, point_link);
        const spatial::Vector6d expected = (plus - minus) / (2 * h) * qd;
        CHECK(maxAbs(kinematics::pointJdotQdot(robot, ws, q, qd, body, point_link) - expected) <=
              1e-7 * scale);
      }
    }
  }
}

TEST_CASE("link poses compose: linkPose = T_world_body · T_joint_link and the tool follows",
          "[kinematics]") {
  // rail-3r's tool in absolute coordinates is the exam's Exercise 2 position
  // p = (q1 + l Σ cos q_i, h + l Σ sin q_i) with l = h = 1.
  const model::RobotModel robot =
      model::readRobot(std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/rail-3r.yaml");
  model::Workspace ws(robot);
  std::mt19937 rng(23);
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd q, qd;
    testing::randomState(robot, rng, q, qd);
    q[0] *= 10;
    kinematics::forwardKinematics(robot, ws, q);
    const Eigen::Vector3d p = kinematics::toolPose(robot, ws).translation();
    const double x = q[0] + std::cos(q[1]) + std::cos(q[2]) + std::cos(q[3]);
    const double y = 1 + std::sin(q[1]) + std::sin(q[2]) + std::sin(q[3]);
    CHECK(std::abs(p.x() - x) <= 1e-12 * (1 + std::abs(x)));
    CHECK(std::abs(p.y() - y) <= 1e-12);
    CHECK(std::abs(p.z()) <= 1e-12);
    // Exercise 2's Jacobian J_1 = [1, −sin q2, −sin q3, −sin q4; 0, cos q2, cos q3, cos q4].
    const Eigen::MatrixXd& J = kinematics::toolJacobian(robot, ws, q);
    Eigen::Matrix<double, 2, 4> J1;
    J1 << 1, -std::sin(q[1]), -std::sin(q[2]), -std::sin(q[3]), 0, std::cos(q[1]), std::cos(q[2]),
        std::cos(q[3]);
    CHECK(maxAbs(J.topRows<2>() - J1) <= 1e-12);
  }
}
