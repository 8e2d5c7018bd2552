#pragma once
// Robots the property tests run on: the three files of tasks/robots/ and a random 7-dof chain
// built in code (mixed prismatic and revolute joints, skewed axes, full inertia tensors), so that
// no property holds only because of a special geometry.
#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include "taskframe/model/robot_reader.hpp"

namespace taskframe::testing {

inline model::RobotModel randomRobot(unsigned seed, int dof = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), positive(0.2, 1.0);
  auto unit = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized(); };
  auto rotation = [&] {
    return Eigen::Matrix3d(Eigen::AngleAxisd(M_PI * u(rng), unit()).toRotationMatrix());
  };
  model::RobotModel robot;
  robot.name = "random-" + std::to_string(dof);
  robot.gravity = 9.81 * unit();
  for (int i = 0; i < dof; ++i) {
    model::Body b;
    b.name = "body" + std::to_string(i);
    b.type = (i % 3 == 1) ? model::JointType::kPrismatic : model::JointType::kRevolute;
    b.axis = unit();
    b.T_parent_joint.linear() = rotation();
    b.T_parent_joint.translation() = 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    b.T_joint_link.linear() = rotation();
    b.T_joint_link.translation() = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    b.inertial.mass = 0.5 + 2 * positive(rng);
    b.inertial.com = 0.2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    // Principal moments from a positive mass distribution: I_x = B + C etc. (triangle holds).
    const Eigen::Vector3d second_moments(0.05 * positive(rng), 0.05 * positive(rng),
                                         0.05 * positive(rng));
    const Eigen::Vector3d principal(second_moments[1] + second_moments[2],
                                    second_moments[0] + second_moments[2],
                                    second_moments[0] + second_moments[1]);
    const Eigen::Matrix3d R = rotation();
    b.inertial.inertia = R * principal.asDiagonal() * R.transpose();
    robot.bodies.push_back(b);
  }
  robot.T_last_tool.linear() = rotation();
  robot.T_last_tool.translation() = 0.1 * unit();
  model::finalize(robot);
  return robot;
}

/// Every robot file in tasks/robots/ plus a random chain.
inline std::vector<model::RobotModel> propertyRobots() {
  const std::string dir = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/";
  return {model::readRobot(dir + "ur5e.yaml"), model::readRobot(dir + "planar-2r.yaml"),
          model::readRobot(dir + "rail-3r.yaml"), randomRobot(7)};
}

/// A random state: angles in [−π, π], prismatic positions in [−0.5, 0.5] m, rates in [−r, r].
inline void randomState(const model::RobotModel& robot, std::mt19937& rng, Eigen::VectorXd& q,
                        Eigen::VectorXd& qd, double rate = 1.5) {
  std::uniform_real_distribution<double> u(-1, 1);
  q.resize(robot.dof());
  qd.resize(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    q[i] = (robot.bodies[i].type == model::JointType::kRevolute ? M_PI : 0.5) * u(rng);
    qd[i] = rate * u(rng);
  }
}

}  // namespace taskframe::testing
