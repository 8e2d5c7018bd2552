// The hybrid log's named columns (sim::HybridLogColumns): each name is the CSV header it writes,
// every column of log.csv has a name, and each quantity a task file may name (`expect:`, the
// coupling matrix) maps to its own column. Short runs of four tasks: the README's slide,
// the velocity interface (q̇* columns with the speed limits' band), a 7-joint arm (the posture
// error) and the peg (depth, axis offset).
#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <vector>

#include "hybrid_fixture.hpp"
#include "taskframe/task/axes.hpp"

using namespace taskframe;
using namespace hybrid_test;

namespace {

std::string taskPath(const char* name) {
  std::ostringstream f;
  f << TASKFRAME_SOURCE_DIR << "/tasks/" << name;
  return f.str();
}

/// a + b, through a stream (GCC 12 -O3 warns falsely on std::string +: PR 105329).
std::string joined(const std::string& a, const std::string& b) {
  std::ostringstream s;
  s << a << b;
  return s.str();
}

/// The header of column `c`, which must exist.
std::string header(const sim::HybridLog& log, int c) {
  REQUIRE(c >= 0);
  REQUIRE(c < log.columns());
  return log.names()[c];
}

/// Every index the struct names (−1: none), in no particular order.
std::vector<int> namedIndices(const sim::HybridLogColumns& c) {
  std::vector<int> all = {c.t,           c.phase,           c.s,
                          c.s_ref,       c.path_error,      c.curvature,
                          c.f_z_avg10ms, c.contact_points,  c.cop_margin,
                          c.tilt,        c.contact_moment,  c.path_error_est,
                          c.depth,       c.axis_offset,     c.posture_error,
                          c.dls_active,  c.saturated_joints};
  all.push_back(c.payload_mass);  // torque-law runs only
  for (const auto* axes :
       {&c.twist, &c.twist_ref, &c.wrench, &c.wrench_ref, &c.wrench_estimate, &c.sensor})
    all.insert(all.end(), axes->begin(), axes->end());
  for (const auto* joints : {&c.q, &c.tau, &c.tau_d, &c.qd_cmd, &c.qd_cmd_min, &c.qd_cmd_max})
    all.insert(all.end(), joints->begin(), joints->end());
  std::vector<int> named;
  for (int i : all)
    if (i >= 0) named.push_back(i);
  return named;
}

/// Runs `task` for 50 ms and checks its log's names; returns the run.
sim::HybridRunResult checkColumns(const task::HybridTask& task) {
  sim::HybridRunResult run = sim::runHybrid(task, shortOptions(0.05));
  REQUIRE_FALSE(run.refusal);
  const sim::HybridLog& log = run.log;
  const sim::HybridLogColumns& c = run.columns;
  REQUIRE(log.rows() > 0);

  // Each column named once, and every column named.
  const std::vector<int> named = namedIndices(c);
  const std::set<int> distinct(named.begin(), named.end());
  CHECK(distinct.size() == named.size());
  CHECK(static_cast<int>(distinct.size()) == log.columns());

  CHECK(header(log, c.t) == "t");
  CHECK(header(log, c.phase) == "phase");
  CHECK(header(log, c.path_error) == "path_error");
  CHECK(header(log, c.f_z_avg10ms) == "f_z_avg10ms");
  CHECK(header(log, c.contact_points) == "contact_points");
  for (int i = 0; i < 6; ++i) {
    const std::string v(task::quantityName(task::Quantity::kTwist, task::axisAt(i)));
    const std::string f(task::quantityName(task::Quantity::kWrench, task::axisAt(i)));
    CHECK(header(log, c.twist[i]) == v);
    CHECK(header(log, c.twist_ref[i]) == joined(v, "_ref"));
    CHECK(header(log, c.wrench[i]) == f);
    CHECK(header(log, c.wrench_ref[i]) == joined(f, "_ref"));
    CHECK(header(log, c.wrench_estimate[i]) == joined("est_", f));
    CHECK(header(log, c.sensor[i]) == joined("sensor_", f));
    // The quantities a file names: the column itself, its reference, and f_z judged on its
    // 10 ms average.
    for (const std::string& q : {v, f}) {
      CHECK(header(log, c.of(q)) == q);
      CHECK(header(log, c.referenceOf(q)) == joined(q, "_ref"));
      CHECK(header(log, c.of(q, true)) == (q == "f_z" ? "f_z_avg10ms" : q));
    }
  }
  for (const char* q : task::kExpectableQuantities) {
    CHECK(header(log, c.of(q)) == q);
    CHECK(c.referenceOf(q) == -1);
  }
  CHECK(c.of("depth") == -1);  // logged for the peg, but not a quantity `expect:` takes
  const int n = task.robot.dof();
  REQUIRE(static_cast<int>(c.q.size()) == n);
  for (int j = 0; j < n; ++j) {
    CHECK(header(log, c.q[j]) == joined("q", std::to_string(j + 1)));
    CHECK(header(log, c.tau[j]) == joined("tau", std::to_string(j + 1)));
  }
  return run;
}

}  // namespace

TEST_CASE(
    "the hybrid log's named columns are log.csv's headers, each quantity a file names its own") {
  SECTION("the README's slide: the joint disturbance observer's estimate per joint") {
    const sim::HybridRunResult run = checkColumns(taskFromFile(taskFile(), kCornerPath));
    REQUIRE(run.columns.tau_d.size() == 6);
    CHECK(header(run.log, run.columns.tau_d[0]) == "tau_d1");
    CHECK(header(run.log, run.columns.tau_d[5]) == "tau_d6");
  }
  SECTION("the observer off: no columns of it") {
    task::HybridTask task = taskFromFile(taskFile(), kCornerPath);
    task.settings.controller.joint_observer_hz = 0;
    CHECK(checkColumns(task).columns.tau_d.empty());
  }
  SECTION("the velocity interface: q̇* and the speed limits' band") {
    task::HybridTask task = taskFromFile(taskPath("cylinder_slide_velocity.yaml"));
    task.robot.bodies[0].qd_max = 3.0;  // a band for the first joint only (rad/s)
    const sim::HybridRunResult run = checkColumns(task);
    const sim::HybridLogColumns& c = run.columns;
    REQUIRE(c.qd_cmd.size() == 6);
    CHECK(header(run.log, c.qd_cmd[0]) == "qd_cmd1");
    CHECK(header(run.log, c.qd_cmd_min[0]) == "qd_cmd1_min");
    CHECK(header(run.log, c.qd_cmd_max[0]) == "qd_cmd1_max");
    CHECK(header(run.log, c.qd_cmd[1]) == "qd_cmd2");
    CHECK(c.qd_cmd_max[1] == -1);
  }
  SECTION("a 7-joint arm: the posture error") {
    const task::HybridTask task = taskFromFile(taskPath("panda_cylinder_slide.yaml"));
    const sim::HybridRunResult run = checkColumns(task);
    CHECK(header(run.log, run.columns.posture_error) == "posture_error");
  }
  SECTION("the peg: depth and axis offset") {
    const task::HybridTask task = taskFromFile(taskPath("peg_in_hole.yaml"));
    const sim::HybridRunResult run = checkColumns(task);
    CHECK(header(run.log, run.columns.depth) == "depth");
    CHECK(header(run.log, run.columns.axis_offset) == "axis_offset");
  }
}
