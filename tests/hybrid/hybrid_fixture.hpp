#pragma once
// Shared set-up of the hybrid tests: the README's task (tasks/cylinder_slide.yaml) read through
// the real reader, made short for CI (tare 0.2 s, 2 mm start clearance, a short path), and run.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "support/allocation_counter.hpp"
#include "taskframe/control/hybrid_controller.hpp"
#include "taskframe/sim/hybrid_coupling.hpp"
#include "taskframe/sim/hybrid_evaluation.hpp"
#include "taskframe/sim/hybrid_run.hpp"
#include "taskframe/task/hybrid_task.hpp"
#include "taskframe/task/hybrid_task_reader.hpp"
#include "taskframe/yaml/reader.hpp"

namespace hybrid_test {

inline std::string taskFile() {
  std::ostringstream f;  // a stream: GCC 12 -O3 warns falsely on chained string + (PR 105329)
  f << TASKFRAME_SOURCE_DIR << "/tasks/cylinder_slide.yaml";
  return f.str();
}

inline std::string readText(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A task file of tasks/ with its `path:` points replaced by `points` (YAML flow text; empty:
/// kept) and a short tare.
inline taskframe::task::HybridTask taskFromFile(const std::string& file,
                                                const std::string& points = "") {
  std::string text = readText(file);
  const std::string key = "points: [[";
  const std::size_t a = text.find(key);
  const std::size_t b = text.find("]]", a);
  if (a != std::string::npos && !points.empty()) {
    // (Built with a stream: GCC 12 at -O3 warns falsely on chained std::string +, PR 105329.)
    std::ostringstream edited;
    edited << text.substr(0, a) << "points: " << points << text.substr(b + 2);
    text = edited.str();
  }
  const auto reader = taskframe::yaml::Reader::fromString(text, file);
  taskframe::task::HybridTask task = taskframe::task::readHybridTask(reader);
  // Short tare (the weld settles within a few ms; 0.2 s still averages 200 readings).
  if (!task.phases.empty() && task.phases[0].until.type == taskframe::task::Condition::Type::kTime)
    task.phases[0].until.threshold = 0.2;
  return task;
}

/// The README's task with its `path:` points replaced by `points` (YAML flow text).
inline taskframe::task::HybridTask taskWithPath(const std::string& points) {
  return taskFromFile(taskFile(), points);
}

/// tasks/cylinder_coupling.yaml: the coupling-matrix task (decoupling test 4).
inline std::string couplingTaskFile() {
  std::ostringstream f;
  f << TASKFRAME_SOURCE_DIR << "/tasks/cylinder_coupling.yaml";
  return f.str();
}

/// A short path through the first corner: 5 cm straight, the 3 cm blend, 5 cm straight.
inline const char* kCornerPath = "[[0.45, 0.10], [0.45, 0.15], [0.40, 0.15]]";

inline taskframe::sim::HybridRunOptions shortOptions(double stop_time) {
  taskframe::sim::HybridRunOptions o;
  o.start_clearance = 0.002;
  o.stop_time = stop_time;
  return o;
}

/// Start of the slide phase (s), or -1.
inline double slideStart(const taskframe::sim::HybridRunResult& run) {
  for (const auto& p : run.phases)
    if (p.name == "slide") return p.start;
  return -1;
}

/// The coupling matrix of `task` for `request`, as `taskframe run` measures it, on runs cut short:
/// a first run to `search_until` (s) finds the start of the request's phase, the unstepped run
/// then ends just after the last observed instant.
inline taskframe::sim::CouplingMatrix couplingOf(const taskframe::task::HybridTask& task,
                                                 const taskframe::task::CouplingRequest& request,
                                                 taskframe::sim::HybridRunOptions options,
                                                 double search_until) {
  options.stop_time = search_until;
  double start = -1;
  for (const auto& p : taskframe::sim::runHybrid(task, options).phases)
    if (p.name == request.phase) start = p.start;
  REQUIRE(start >= 0);
  options.stop_time = start + request.after + request.observe + 0.05;
  return taskframe::sim::measureCoupling(task, request, options,
                                         taskframe::sim::runHybrid(task, options));
}

/// max |column| − or |column − reference column| − over (t0, t1].
inline double maxAbs(const taskframe::sim::HybridLog& log, const std::string& column, double t0,
                     double t1, const std::string& reference = "") {
  double rms = 0, max = 0;
  std::size_t n = 0;
  taskframe::sim::windowStats(log, log.find(column), reference.empty() ? -1 : log.find(reference),
                              t0, t1, rms, max, n);
  return n ? max : NAN;
}

/// Steps `c` 100 times at (q, q̇) in a contact command (f_z, m_x, m_y on force control, the path
/// followed) and checks that no step allocates and the torques stay finite.
inline void checkStepAllocatesNothing(taskframe::control::HybridController& c,
                                      const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  taskframe::control::AxisCommand command;
  command.force = {false, false, true, true, true, false};
  command.wrench_ref << 0, 0, -10, 0, 0, 0;
  command.follow_path = true;
  command.in_contact = true;
  taskframe::spatial::Vector6d sensor = taskframe::spatial::Vector6d::Zero();
  sensor(2) = 5;
  c.reset(q, qd, sensor);
  double sink = 0;
  CHECK(taskframe::test::allocationsIn([&] {
          for (int i = 0; i < 100; ++i) sink += c.step(q, qd, sensor, command)(0);
        }) == 0);
  CHECK(std::isfinite(sink));
}

}  // namespace hybrid_test
