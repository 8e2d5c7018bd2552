#include "fuzz_entry.hpp"

#include <sstream>
#include <string>

#include "taskframe/campaign/campaign_reader.hpp"
#include "taskframe/control/regulation_task_reader.hpp"
#include "taskframe/model/robot_reader.hpp"
#include "taskframe/model/urdf_reader.hpp"
#include "taskframe/redundancy/kinematic_task_reader.hpp"
#include "taskframe/task/hybrid_task_reader.hpp"
#include "taskframe/timing/time_scaling_task_reader.hpp"
#include "taskframe/yaml/reader.hpp"

namespace taskframe::fuzz {
namespace {

constexpr std::pair<std::string_view, Target> kTargets[] = {
    {"robot", Target::kRobot},
    {"hybrid", Target::kHybrid},
    {"kinematic", Target::kKinematic},
    {"time-scaling", Target::kTimeScaling},
    {"regulation", Target::kRegulation},
    {"campaign", Target::kCampaign},
    {"csv", Target::kCsv},
    {"urdf", Target::kUrdf},
};

/// The input as a file of tasks/: relative paths in it (robot files) resolve there.
yaml::Reader readerOf(const std::string& text) {
  const std::string tasks = std::string(TASKFRAME_SOURCE_DIR) + "/tasks";
  return yaml::Reader::fromString(text, tasks + "/fuzz-input.yaml", tasks);
}

void read(Target target, const std::string& text) {
  if (target == Target::kCsv) {
    std::istringstream in(text);
    std::vector<double> times;
    std::vector<Eigen::VectorXd> samples;
    timing::readTrajectoryCsv(in, "fuzz-input.csv", 2, times, samples);
    return;
  }
  if (target == Target::kUrdf) {
    (void)model::readUrdfString(text, "fuzz-input.urdf");
    return;
  }
  const yaml::Reader reader = readerOf(text);
  switch (target) {
    case Target::kRobot:
      (void)model::readRobot(reader, reader.root());
      break;
    case Target::kHybrid:
      (void)task::readHybridTask(reader);
      break;
    case Target::kKinematic:
      (void)redundancy::readKinematicTask(reader);
      break;
    case Target::kTimeScaling:
      (void)timing::readTimeScalingTask(reader);
      break;
    case Target::kRegulation:
      (void)control::readRegulationTask(reader);
      break;
    case Target::kCampaign:
      (void)campaign::readCampaign(reader);
      break;
    case Target::kCsv:
    case Target::kUrdf:
      break;
  }
}

}  // namespace

bool targetNamed(std::string_view name, Target& target) {
  for (const auto& [n, t] : kTargets) {
    if (n == name) {
      target = t;
      return true;
    }
  }
  return false;
}

void feed(Target target, const std::uint8_t* data, std::size_t size) {
  try {
    read(target, std::string(reinterpret_cast<const char*>(data), size));
  } catch (const yaml::SpecError&) {
    // a refusal with a position: the reader did its job
  }
}

}  // namespace taskframe::fuzz
