// robot_dynamics ROBOT_FILE q1 … qn: M(q), g(q), the tool Jacobian and the tool pose of a robot
// file, with the installed taskframe library (taskframe::core).
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"
#include "taskframe/model/robot_reader.hpp"
#include "taskframe/model/workspace.hpp"
#include "taskframe/version.hpp"
#include "taskframe/yaml/spec_error.hpp"

namespace {

void print(const char* name, const Eigen::MatrixXd& m) {
  std::printf("%s =\n", name);
  for (int i = 0; i < m.rows(); ++i) {
    for (int j = 0; j < m.cols(); ++j) std::printf(" %12.6f", m(i, j));
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace taskframe;
  if (argc < 2) {
    std::fprintf(stderr, "usage: robot_dynamics ROBOT_FILE q1 ... qn\n");
    return 2;
  }
  try {
    const model::RobotModel robot = model::readRobot(argv[1]);  // immutable, shareable
    if (argc != 2 + robot.dof()) {
      std::fprintf(stderr, "%s has %d joints: give %d values of q\n", argv[1], robot.dof(),
                   robot.dof());
      return 2;
    }
    Eigen::VectorXd q(robot.dof());
    for (int j = 0; j < robot.dof(); ++j) q[j] = std::strtod(argv[2 + j], nullptr);

    model::Workspace ws(robot);  // the per-call scratch: create once, reuse in a loop
    std::printf("taskframe %s, robot %s, %d joints\n", kVersion, robot.name.c_str(), robot.dof());
    print("M(q) [kg m^2]", dynamics::crba(robot, ws, q));
    print("g(q) [N m]", dynamics::gravity(robot, ws, q).transpose());
    print("J(q), tool [v; w] in base axes", kinematics::toolJacobian(robot, ws, q));
    kinematics::forwardKinematics(robot, ws, q);
    print("T_base_tool", kinematics::toolPose(robot, ws).matrix());
  } catch (const yaml::SpecError& e) {
    std::fprintf(stderr, "%s\n", e.what());  // FILE:LINE:COL: error: message
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
