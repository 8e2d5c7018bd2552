// `taskframe dynamics ROBOT --q Q [--qd QD] [--json]`: M(q), c(q, q̇), g(q) (and, in JSON, the
// tool Jacobian J and pose T_base_tool).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"
#include "taskframe/model/robot_reader.hpp"

namespace taskframe::app {
namespace {

/// Parses "a,b,c" into exactly `size` finite numbers, or throws SpecError naming the option.
Eigen::VectorXd parseVector(const std::string& text, const std::string& option, int size) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (item.empty() || used != item.size() || !std::isfinite(value)) {
      throw yaml::SpecError({option, 0, 0}, "'" + item + "' is not a finite number");
    }
    values.push_back(value);
  }
  if (static_cast<int>(values.size()) != size) {
    throw yaml::SpecError({option, 0, 0}, "expected " + std::to_string(size) +
                                              " comma-separated values (one per joint), got " +
                                              std::to_string(values.size()));
  }
  return Eigen::Map<Eigen::VectorXd>(values.data(), size);
}

}  // namespace

model::RobotModel readRobotArgument(const std::filesystem::path& robot_file,
                                    const model::UrdfChain& chain) {
  if (model::isUrdfFile(robot_file)) return model::readUrdf(robot_file, chain);
  if (!chain.base.empty() || !chain.tool.empty()) {
    throw yaml::SpecError({chain.base.empty() ? "--tool" : "--base", 0, 0},
                          "only a URDF robot (.urdf) has a choice of base and tool links");
  }
  return model::readRobot(robot_file);
}

int dynamicsCommand(const std::filesystem::path& robot_file, const model::UrdfChain& chain,
                    const std::string& q_text, const std::string& qd_text, bool json) {
  const model::RobotModel robot = readRobotArgument(robot_file, chain);
  const Eigen::VectorXd q = parseVector(q_text, "--q", robot.dof());
  const Eigen::VectorXd qd = qd_text.empty() ? Eigen::VectorXd::Zero(robot.dof())
                                             : parseVector(qd_text, "--qd", robot.dof());
  model::Workspace ws(robot);
  const Eigen::MatrixXd M = dynamics::crba(robot, ws, q);
  const Eigen::VectorXd c = dynamics::coriolis(robot, ws, q, qd);
  const Eigen::VectorXd g = dynamics::gravity(robot, ws, q);

  if (json) {
    Json out = Json::object();
    out["robot"] = robot.name;
    out["q"] = q;
    out["qd"] = qd;
    out["M"] = Json::rows(M);
    out["c"] = c;
    out["g"] = g;
    // The tool's Jacobian and pose too (issue 18: the oracle of the Python module's results).
    out["J"] = Json::rows(kinematics::toolJacobian(robot, ws, q));
    kinematics::forwardKinematics(robot, ws, q);
    out["T_base_tool"] = Json::rows(kinematics::toolPose(robot, ws).matrix());
    std::cout << out.dump() << "\n";
    return kExitOk;
  }
  const Eigen::IOFormat format(6, 0, "  ", "\n", "    [", "]");
  std::cout << "robot " << robot.name << " (" << robot.dof() << " dof, "
            << (robot.usesJointCoordinates() ? "joint" : "absolute") << " coordinates)\n"
            << "q   = " << q.transpose().format(Eigen::IOFormat(6, 0, ", ", "", "", "", "[", "]"))
            << "\nqd  = "
            << qd.transpose().format(Eigen::IOFormat(6, 0, ", ", "", "", "", "[", "]")) << "\n"
            << "M(q) [kg, kg·m, kg·m²]:\n"
            << M.format(format) << "\n"
            << "c(q, qd) [N, N·m]:\n"
            << c.transpose().format(format) << "\n"
            << "g(q) [N, N·m]:\n"
            << g.transpose().format(format) << "\n";
  return kExitOk;
}

}  // namespace taskframe::app
