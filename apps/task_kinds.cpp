// `taskframe run` and `taskframe check` dispatch on a task file's `kind:`; each kind registers
// its runner and checker here.
#include <cmath>
#include <iostream>

#include "commands.hpp"
#include "report.hpp"
#include "taskframe/control/regulation_task_reader.hpp"
#include "taskframe/model/joint_limits.hpp"
#include "taskframe/model/robot_reader.hpp"
#include "taskframe/redundancy/kinematic_task_reader.hpp"
#include "taskframe/task/hybrid_task_reader.hpp"
#include "taskframe/timing/time_scaling_task_reader.hpp"

namespace taskframe::app {

int checkHybrid(const yaml::Reader& reader);                                     // check_hybrid.cpp
RunRecord runHybridTask(const yaml::Reader& reader, const RunOptions& options);  // run_hybrid.cpp

RunRecord runKinematic(const yaml::Reader& reader, const RunOptions& options);  // run_kinematic.cpp
int checkKinematic(const yaml::Reader& reader);

RunRecord runTimeScaling(const yaml::Reader& reader,
                         const RunOptions& options);  // run_time_scaling.cpp
int checkTimeScaling(const yaml::Reader& reader);

RunRecord runRegulation(const yaml::Reader& reader,
                        const RunOptions& options);  // run_regulation.cpp
int checkRegulation(const yaml::Reader& reader);

RunRecord runCampaignFile(const yaml::Reader& reader,
                          const RunOptions& options);  // sweep_command.cpp
int checkCampaign(const yaml::Reader& reader);
void validateCampaign(const yaml::Reader& reader);

namespace {

// One line per task kind.
constexpr TaskKind kTaskKinds[] = {
    {"time-scaling", runTimeScaling, checkTimeScaling,
     [](const yaml::Reader& r) { (void)timing::readTimeScalingTask(r); }},
    {"kinematic", runKinematic, checkKinematic,
     [](const yaml::Reader& r) { (void)redundancy::readKinematicTask(r); }},
    {"hybrid", runHybridTask, checkHybrid,
     [](const yaml::Reader& r) { (void)task::readHybridTask(r); }},
    {"regulation", runRegulation, checkRegulation,
     [](const yaml::Reader& r) { (void)control::readRegulationTask(r); }},
    {"campaign", runCampaignFile, checkCampaign, validateCampaign},
    {nullptr, nullptr, nullptr, nullptr},
};

}  // namespace

const TaskKind& findKind(const yaml::Reader& reader) {
  const YAML::Node kind_node = reader.require(reader.root(), "kind", "the task");
  const std::string kind = reader.string(kind_node, "kind");
  std::string known;
  for (const TaskKind& k : kTaskKinds) {
    if (!k.name) continue;
    if (kind == k.name) return k;
    known += (known.empty() ? "" : ", ") + std::string(k.name);
  }
  reader.fail(kind_node, "unknown task kind '" + kind + "' (known: " + known + ")");
}

int runCommand(const RunOptions& options) {
  const yaml::Reader reader = yaml::Reader::load(options.file);
  return runWithReport(reader, options, findKind(reader).run);
}

namespace {

/// `taskframe check ROBOT`: the chain, one line per joint (type, axis, limits, mass).
int printRobot(const std::filesystem::path& file, const model::RobotModel& robot) {
  std::cout << file.string() << ": robot '" << robot.name << "', " << robot.dof() << " joints, "
            << (robot.usesJointCoordinates() ? "joint" : "absolute") << " coordinates: ok\n";
  if (!robot.base_link.empty()) {
    std::cout << "  chain: " << robot.base_link;
    for (const model::Body& b : robot.bodies) std::cout << " -> " << b.name;
    if (robot.tool_link != robot.bodies.back().name) std::cout << " -> " << robot.tool_link;
    std::cout << " (tool)\n";
  }
  const Eigen::IOFormat vector(6, Eigen::DontAlignCols, ", ", ", ", "", "", "[", "]");
  std::cout << "  gravity " << robot.gravity.transpose().format(vector)
            << " m/s² in the base frame\n";
  for (const model::Body& b : robot.bodies) {
    const bool revolute = b.type == model::JointType::kRevolute;
    std::cout << "  " << b.name << ": ";
    if (!b.joint_name.empty()) std::cout << "joint '" << b.joint_name << "', ";
    std::cout << (revolute ? "revolute" : "prismatic") << ", axis "
              << b.axis.transpose().format(vector) << ", mass " << b.inertial.mass << " kg";
    if (b.merged_links.size() > 1) {
      std::cout << " (links";
      for (const std::string& l : b.merged_links) std::cout << " " << l;
      std::cout << ")";
    }
    if (std::isfinite(b.q_min) || std::isfinite(b.q_max)) {
      std::cout << ", q in [" << b.q_min << ", " << b.q_max << "]" << model::jointUnit(b, false);
    }
    if (b.qd_max > 0) std::cout << ", |qd| <= " << b.qd_max << model::jointUnit(b, true);
    if (b.tau_max > 0) std::cout << ", |tau| <= " << b.tau_max << (revolute ? " N·m" : " N");
    std::cout << "\n";
  }
  return kExitOk;
}

}  // namespace

int checkCommand(const std::filesystem::path& file, const model::UrdfChain& chain) {
  if (model::isUrdfFile(file)) return printRobot(file, readRobotArgument(file, chain));
  if (!chain.base.empty() || !chain.tool.empty()) (void)readRobotArgument(file, chain);  // refused
  const yaml::Reader reader = yaml::Reader::load(file);
  if (!reader.root().IsMap() || !reader.root()["kind"]) {
    // Not a task: a robot file.
    return printRobot(file, model::readRobot(reader, reader.root()));
  }
  return findKind(reader).check(reader);
}

}  // namespace taskframe::app
