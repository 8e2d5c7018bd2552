#pragma once
// Shared set-up of the velocity-interface tests (issue 17): tasks/cylinder_slide_velocity.yaml
// read through the real reader, made short (tare 0.2 s, 2 mm start clearance, the corner path).
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "hybrid/hybrid_fixture.hpp"
#include "taskframe/sim/hybrid_evaluation.hpp"
#include "taskframe/sim/hybrid_run.hpp"
#include "taskframe/task/hybrid_task.hpp"
#include "taskframe/task/hybrid_task_reader.hpp"
#include "taskframe/yaml/reader.hpp"

namespace velocity_test {

inline std::string sourceFile(const char* relative) {
  std::ostringstream f;  // a stream: GCC 12 -O3 warns falsely on chained string + (PR 105329)
  f << TASKFRAME_SOURCE_DIR << "/" << relative;
  return f.str();
}

using hybrid_test::kCornerPath;
using hybrid_test::readText;
using hybrid_test::shortOptions;
using hybrid_test::slideStart;

/// `text` with the first occurrence of `from` replaced by `to` (must occur).
inline std::string replaced(const std::string& text, const std::string& from,
                            const std::string& to) {
  const std::size_t a = text.find(from);
  if (a == std::string::npos) return text;
  std::ostringstream o;
  o << text.substr(0, a) << to << text.substr(a + from.size());
  return o.str();
}

/// The task file's text with its path points replaced and a short tare; parsed.
inline taskframe::task::HybridTask parse(const std::string& text, const std::string& file) {
  const auto reader = taskframe::yaml::Reader::fromString(text, file);
  taskframe::task::HybridTask task = taskframe::task::readHybridTask(reader);
  if (!task.phases.empty() && task.phases[0].until.type == taskframe::task::Condition::Type::kTime)
    task.phases[0].until.threshold = 0.2;
  return task;
}

/// tasks/cylinder_slide_velocity.yaml on the corner path, with `edit(text)` applied first.
template <class Edit>
taskframe::task::HybridTask velocityTask(Edit edit) {
  const std::string file = sourceFile("tasks/cylinder_slide_velocity.yaml");
  std::string text = readText(file);
  const std::size_t a = text.find("points: [[");
  const std::size_t b = text.find("]]", a);
  std::ostringstream edited;
  edited << text.substr(0, a) << "points: " << kCornerPath << text.substr(b + 2);
  return parse(edit(edited.str()), file);
}

inline taskframe::task::HybridTask velocityTask() {
  return velocityTask([](const std::string& s) { return s; });
}

/// rms and max of |column − reference| over (t0, t1].
struct Window {
  double rms = NAN, max = NAN;
  std::size_t n = 0;
};
inline Window window(const taskframe::sim::HybridLog& log, const std::string& column, double t0,
                     double t1, const std::string& reference = "") {
  Window w;
  taskframe::sim::windowStats(log, log.find(column), reference.empty() ? -1 : log.find(reference),
                              t0, t1, w.rms, w.max, w.n);
  return w;
}

/// The slide's figures on the ground truth (10 ms f_z average, 0.3 s settling).
struct Figures {
  double fz_rms = NAN, fz_max = NAN, path_max = NAN;
  bool completed = false, lost = false;
};
inline Figures figures(const taskframe::task::HybridTask& task,
                       const taskframe::sim::HybridRunResult& run) {
  Figures f;
  f.completed = run.completed && !run.diverged;
  f.lost = run.contact_lost;
  if (!f.completed) return f;
  const taskframe::sim::HybridEvaluation ev = taskframe::sim::evaluateHybrid(task, run, 0.3);
  for (const auto& a : ev.artificial) {
    if (a.quantity == "f_z") {
      f.fz_rms = a.rms_error;
      f.fz_max = a.max_error;
    }
  }
  f.path_max = ev.path_error_max;
  return f;
}

}  // namespace velocity_test
