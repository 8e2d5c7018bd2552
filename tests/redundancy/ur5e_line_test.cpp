// tasks/ur5e_line.yaml: a non-redundant stack (position + orientation on 6 joints), where S(t) is
// the finite set of inverse-kinematics solutions. Each configuration the search finds at t = 0 is
// checked with the UR5e's standard DH forward kinematics written out here (Siciliano et al.
// eq. 2.52, parameters from tasks/robots/ur5e.yaml), not with our kinematics code.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "taskframe/redundancy/kinematic_task_reader.hpp"
#include "taskframe/redundancy/stack_analysis.hpp"
#include "taskframe/yaml/reader.hpp"

using namespace taskframe;
using namespace taskframe::redundancy;

namespace {

Eigen::Isometry3d ur5eDh(const Eigen::VectorXd& q) {
  const double pi = std::numbers::pi;
  const double a[] = {0, -0.425, -0.3922, 0, 0, 0};
  const double d[] = {0.1625, 0, 0, 0.1333, 0.0997, 0.0996};
  const double alpha[] = {pi / 2, 0, 0, pi / 2, -pi / 2, 0};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    Eigen::Isometry3d A = Eigen::Isometry3d::Identity();
    const double ct = std::cos(q(i)), st = std::sin(q(i));
    const double ca = std::cos(alpha[i]), sa = std::sin(alpha[i]);
    A.matrix() << ct, -st * ca, st * sa, a[i] * ct, st, ct * ca, -ct * sa, a[i] * st, 0, sa, ca,
        d[i], 0, 0, 0, 1;
    T = T * A;
  }
  return T;
}

}  // namespace

TEST_CASE("ur5e line: the search finds several IK solutions, each realizing both tasks",
          "[redundancy]") {
  KinematicTask task = readKinematicTask(
      yaml::Reader::load(std::string(TASKFRAME_SOURCE_DIR) + "/tasks/ur5e_line.yaml"));
  task.analysis.samples = 3;
  task.analysis.duration = 0.2;
  const StackAnalysis analysis = analyzeStack(task);
  REQUIRE(!analysis.samples.empty());
  const SelfMotionSample& first = analysis.samples.front();
  CHECK(first.points.size() >= 2);
  const Eigen::Isometry3d T0 = ur5eDh(task.initial_q);
  for (const Eigen::VectorXd& q : first.points) {
    const Eigen::Isometry3d T = ur5eDh(q);
    CHECK((T.translation() - T0.translation()).norm() < 1e-8);
    CHECK((T.linear() - T0.linear()).norm() < 1e-8);
  }
  CHECK_FALSE(analysis.unavoidable.has_value());
  CHECK_FALSE(analysis.leaves_workspace_at.has_value());
}
