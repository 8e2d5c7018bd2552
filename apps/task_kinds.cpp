// `taskframe run` and `taskframe check` dispatch on a task file's `kind:`; each kind registers
// its runner and checker here.
#include <iostream>

#include "commands.hpp"
#include "report.hpp"
#include "taskframe/control/regulation_task_reader.hpp"
#include "taskframe/model/robot_reader.hpp"
#include "taskframe/redundancy/kinematic_task_reader.hpp"
#include "taskframe/task/hybrid_task_reader.hpp"
#include "taskframe/timing/time_scaling_task_reader.hpp"

namespace taskframe::app {

int checkHybrid(const yaml::Reader& reader);                               // check_hybrid.cpp
int runHybridTask(const yaml::Reader& reader, const RunOptions& options);  // run_hybrid.cpp

int runKinematic(const yaml::Reader& reader, const RunOptions& options);  // run_kinematic.cpp
int checkKinematic(const yaml::Reader& reader);

int runTimeScaling(const yaml::Reader& reader, const RunOptions& options);  // run_time_scaling.cpp
int checkTimeScaling(const yaml::Reader& reader);

int runRegulation(const yaml::Reader& reader, const RunOptions& options);  // run_regulation.cpp
int checkRegulation(const yaml::Reader& reader);

int runCampaignFile(const yaml::Reader& reader, const RunOptions& options);  // sweep_command.cpp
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

int checkCommand(const std::filesystem::path& file) {
  const yaml::Reader reader = yaml::Reader::load(file);
  if (!reader.root().IsMap() || !reader.root()["kind"]) {
    // Not a task: a robot file.
    const model::RobotModel robot = model::readRobot(reader, reader.root());
    std::cout << file.string() << ": robot '" << robot.name << "', " << robot.dof() << " joints, "
              << (robot.usesJointCoordinates() ? "joint" : "absolute") << " coordinates: ok\n";
    for (const model::Body& b : robot.bodies) {
      std::cout << "  " << b.name << ": "
                << (b.type == model::JointType::kRevolute ? "revolute" : "prismatic") << ", mass "
                << b.inertial.mass << " kg";
      if (b.tau_max > 0) std::cout << ", limit " << b.tau_max;
      std::cout << "\n";
    }
    return kExitOk;
  }
  return findKind(reader).check(reader);
}

}  // namespace taskframe::app
