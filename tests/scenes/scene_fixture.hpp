#pragma once
// Shared pieces of the scene tests (issue 14): an example of tasks/ read through the real reader
// with edits applied to its text, and statistics of a run's log.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hybrid/hybrid_fixture.hpp"

namespace scene_test {

using Edits = std::vector<std::pair<std::string, std::string>>;

/// tasks/`name` with each edit (text → replacement) applied once, read as that file.
inline taskframe::task::HybridTask editedTask(const std::string& name, const Edits& edits = {}) {
  std::ostringstream f;
  f << TASKFRAME_SOURCE_DIR << "/tasks/" << name;
  std::string text = hybrid_test::readText(f.str());
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  }
  return taskframe::task::readHybridTask(taskframe::yaml::Reader::fromString(text, f.str()));
}

/// Edits of tasks/peg_in_hole.yaml to a hole of the peg's radius: a fitted pair, on the axis, no
/// chamfer (docs/task-language.md, `scene.hole`).
inline const Edits kFittedPeg = {
    {"radius: 0.0103, depth: 0.06, chamfer: 0.003,", "radius: 0.01, depth: 0.06, chamfer: 0,"},
    {"misalignment: [0.002, -0.0015]", "misalignment: [0, 0]"}};

/// The phase named `name` in the run's timeline, or null.
inline const taskframe::control::PhaseRecord* phaseNamed(const taskframe::sim::HybridRunResult& run,
                                                         const std::string& name) {
  for (const auto& p : run.phases)
    if (p.name == name) return &p;
  return nullptr;
}

/// Mean of a log column over the rows whose time is in [t0, t1].
inline double mean(const taskframe::sim::HybridLog& log, const std::string& column, double t0,
                   double t1) {
  const int c = log.find(column), ct = log.find("t");
  double sum = 0;
  long n = 0;
  for (std::size_t r = 0; r < log.rows(); ++r) {
    const double t = log.at(r, ct);
    if (t >= t0 && t <= t1) sum += log.at(r, c), ++n;
  }
  return n ? sum / n : NAN;
}

/// The column's value in the log's last row.
inline double last(const taskframe::sim::HybridLog& log, const std::string& column) {
  REQUIRE(log.find(column) >= 0);
  return log.at(log.rows() - 1, log.find(column));
}

}  // namespace scene_test
