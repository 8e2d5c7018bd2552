// dynamics::pointJdotQdotAndNonlinearEffectsAtPose (one velocity pass for J̇ q̇ and for c + g, the
// hybrid controller's step) against the separate functions it stands in for,
// kinematics::pointJdotQdot and dynamics::nonlinearEffects, each on a workspace of its own.
#include <catch2/catch.hpp>
#include <random>
#include <string>
#include <vector>

#include "dynamics/test_robots.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"
#include "taskframe/model/payload.hpp"
#include "taskframe/model/urdf_reader.hpp"

namespace {

using namespace taskframe;

/// max |a − b| relative to max(1, max |b|).
double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  REQUIRE(a.rows() == b.rows());
  REQUIRE(a.cols() == b.cols());
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

/// The Panda and the UR5e from their URDFs, each also on a tilted base (gravity not along a base
/// axis, as model::placedAt gives the controller), and the random chain with prismatic joints.
std::vector<model::RobotModel> sharedPassRobots() {
  const std::string dir = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/";
  const model::RobotModel panda = model::readUrdf(dir + "panda.urdf");
  const model::RobotModel ur5e = model::readUrdf(dir + "ur5e.urdf");
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  T_world_base.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).matrix();
  T_world_base.translation() = Eigen::Vector3d(0.3, -0.2, 0.8);
  return {panda, ur5e, model::placedAt(panda, T_world_base), model::placedAt(ur5e, T_world_base),
          testing::randomRobot(11)};
}

}  // namespace

TEST_CASE("the shared velocity pass gives the separate functions' J̇ q̇ and c + g",
          "[dynamics][kinematics][shared-pass]") {
  std::mt19937 rng(15);
  for (const model::RobotModel& robot : sharedPassRobots()) {
    INFO(robot.name << ", gravity " << robot.gravity.transpose());
    model::Workspace ws(robot), ws_separate(robot);
    const int last = robot.dof() - 1;
    const Eigen::Vector3d point(0.02, -0.01, 0.12);  // m, in the last link's file frame
    for (int k = 0; k < 20; ++k) {
      Eigen::VectorXd q, qd;
      testing::randomState(robot, rng, q, qd, 2.0);
      INFO("state " << k << ": q " << q.transpose() << ", qd " << qd.transpose());

      kinematics::forwardKinematics(robot, ws, q);
      const spatial::Vector6d jdot_qdot =
          dynamics::pointJdotQdotAndNonlinearEffectsAtPose(robot, ws, qd, last, point);
      const Eigen::VectorXd n = ws.tau;

      const spatial::Vector6d jdot_qdot_expected =
          kinematics::pointJdotQdot(robot, ws_separate, q, qd, last, point);
      const Eigen::VectorXd n_expected = dynamics::nonlinearEffects(robot, ws_separate, q, qd);
      CHECK(relativeError(jdot_qdot, jdot_qdot_expected) < 1e-12);
      CHECK(relativeError(n, n_expected) < 1e-12);
      // The link accelerations left in ws, gravity included, are RNEA's.
      for (int i = 0; i <= last; ++i) {
        CHECK(relativeError(ws.acceleration[i], ws_separate.acceleration[i]) < 1e-12);
      }
    }
  }
}
