// `taskframe run|check` for `kind: kinematic` (issue 5): multi-task kinematic control, its
// singularities, the first necessarily singular path point and the workspace exit.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "joint_limits_report.hpp"
#include "taskframe/redundancy/kinematic_run.hpp"
#include "taskframe/redundancy/kinematic_task_reader.hpp"
#include "taskframe/redundancy/pseudoinverse.hpp"
#include "taskframe/redundancy/stack_analysis.hpp"

namespace taskframe::app {
namespace {

using redundancy::KinematicTask;

std::string vec(const Eigen::VectorXd& v, int precision = 4) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double x = std::abs(v(i)) < 0.5 * std::pow(10.0, -precision) ? 0.0 : v(i);
    out << (i ? ", " : "") << x;
  }
  out << ")";
  return out.str();
}

Json intList(const std::vector<int>& values) {
  Json::Array a;
  for (int v : values) a.emplace_back(v);
  return Json(a);
}

Json singularityJson(const redundancy::Singularity& s) {
  Json j = Json::object();
  j["t"] = s.t;
  j["p"] = Json(s.p);
  j["q"] = Json(s.q);
  j["kind"] = s.kind;
  j["rank"] = s.rank;
  j["task_ranks"] = intList(s.task_ranks);
  return j;
}

std::string typeName(redundancy::Task::Type type) {
  using T = redundancy::Task::Type;
  switch (type) {
    case T::kPosition:
      return "position";
    case T::kPoint:
      return "point";
    case T::kJoint:
      return "joint";
    case T::kLinkAngle:
      return "link-angle";
    case T::kOrientation:
      return "orientation";
  }
  return "";
}

void printStack(const KinematicTask& task, std::ostream& out) {
  out << "robot '" << task.robot.name << "', " << task.robot.dof() << " joints, "
      << (task.robot.usesJointCoordinates() ? "joint" : "absolute") << " coordinates\n";
  out << "stack (priority order), resolution " << redundancy::resolutionName(task.resolution.method)
      << ", feedback gain " << task.resolution.feedback_gain << " 1/s, tolerance "
      << task.resolution.tolerance << ":\n";
  model::Workspace ws(task.robot);
  const redundancy::StackState state =
      redundancy::evaluateStack(task.robot, ws, task.tasks, task.initial_q, 0.0);
  for (std::size_t i = 0; i < task.tasks.size(); ++i) {
    const redundancy::Task& t = task.tasks[i];
    out << "  " << i + 1 << ". " << t.name << ": " << typeName(t.type) << " [";
    const auto names = redundancy::componentNames(task.robot, t);
    for (std::size_t c = 0; c < names.size(); ++c) out << (c ? ", " : "") << names[c];
    const Eigen::MatrixXd J_i = redundancy::taskRows(state, state.J_A, static_cast<int>(i));
    out << "], m = " << redundancy::dimension(t)
        << ", rank at q0 = " << redundancy::rank(J_i, task.resolution.tolerance) << "\n";
  }
  out << "J_A(q0) = [J_1; J_2; ...], " << state.J_A.rows() << "x" << state.J_A.cols() << ", rank "
      << redundancy::rank(state.J_A, task.resolution.tolerance) << ":\n";
  Eigen::IOFormat format(4, 0, ", ", "\n", "  [", "]");
  out << state.J_A.format(format) << "\n";
}

void writeLog(const std::filesystem::path& file, const std::vector<std::string>& columns,
              const std::vector<std::vector<double>>& rows) {
  std::ofstream out(file);
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c];
  out << "\n" << std::setprecision(12);
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "," : "") << row[c];
    out << "\n";
  }
}

RunRecord runKinematicTask(const yaml::Reader& reader, const RunOptions& options) {
  const KinematicTask task = redundancy::readKinematicTask(reader);
  const redundancy::KinematicRun run = redundancy::runKinematic(task);
  RunRecord record;
  if (!run.finite) {
    record.code = kExitRunFailed;
    record.reason = "run failed: the kinematic run diverged (q or qdot not finite)";
    return record;
  }
  const redundancy::StackAnalysis analysis = redundancy::analyzeStack(task);
  const std::filesystem::path dir = record.dir = outputDir(options, task.name);
  writeLog(dir / "log.csv", run.columns, run.rows);
  std::vector<std::vector<double>> scan;
  for (const auto& s : analysis.samples) {
    scan.push_back(
        {s.t, s.reachable ? 1.0 : 0.0, s.max_sigma_min, static_cast<double>(s.points.size())});
  }
  writeLog(dir / "analysis.csv", {"t", "reachable", "max_sigma_min", "configurations"}, scan);

  Json summary = Json::object();
  summary["name"] = task.name;
  summary["resolution"] = redundancy::resolutionName(task.resolution.method);
  summary["qdot0"] = Json(run.qdot0);
  Json::Array singularities;
  for (const auto& s : run.singularities) singularities.push_back(singularityJson(s));
  summary["singularities"] = Json(singularities);
  if (analysis.unavoidable) {
    const auto& u = *analysis.unavoidable;
    Json j = singularityJson(u.singularity);
    j["qdot_augmented"] = Json(u.qdot_augmented);
    j["qdot_task1"] = Json(u.qdot_task1);
    j["task2_relaxed"] = u.task2_relaxed;
    j["task_velocity_error"] = u.task_velocity_error;
    j["max_sigma_min"] = u.max_sigma_min;
    Json::Array configurations;
    for (const auto& q : u.configurations) configurations.emplace_back(Json(q));
    j["configurations"] = Json(configurations);
    summary["unavoidable_singularity"] = j;
  } else {
    summary["unavoidable_singularity"] = nullptr;
  }
  summary["tracking_error_max"] = run.tracking_error_max;
  Json per_task = Json::object();
  for (std::size_t i = 0; i < task.tasks.size(); ++i) {
    per_task[task.tasks[i].name] = run.task_error_max[i];
  }
  summary["task_error_max"] = per_task;
  if (analysis.leaves_workspace_at) {
    Json j = Json::object();
    j["t"] = analysis.leaves_workspace_at->t;
    j["p"] = Json(analysis.leaves_workspace_at->p);
    summary["leaves_workspace_at"] = j;
  } else {
    summary["leaves_workspace_at"] = nullptr;
  }
  summary["analysis_duration"] = task.analysis.duration;
  summary["joint_limits"] = jointLimitsJson(task.robot, run.limits);
  record.summary = summary;
  if (run.limits.crossed()) {
    record.code = kExitExpectationFailed;
    record.reason = "run finished, but " + crossingText(task.robot, run.limits) +
                    ": the commanded motion leaves the robot's joint limits";
  }
  if (options.json || options.quiet) return record;

  std::ostream& out = std::cout;
  out << "kinematic task '" << task.name << "'\n";
  printStack(task, out);
  out << "\nt = 0: q0 = " << vec(task.initial_q) << ", min-norm solution qdot0 = " << vec(run.qdot0)
      << "\n";
  out << "run: " << task.duration << " s, dt " << task.dt << " s (RK4); max task error "
      << std::scientific << std::setprecision(2) << run.tracking_error_max << std::defaultfloat
      << "\n";
  printJointLimits(out, task.robot, run.limits, "");
  out << "singularities met on the run: " << run.singularities.size() << "\n";
  for (const auto& s : run.singularities) {
    out << "  t = " << std::fixed << std::setprecision(4) << s.t << std::defaultfloat << " s, "
        << s.kind << ": p = " << vec(s.p) << ", q = " << vec(s.q) << ", rank(J_A) = " << s.rank
        << ", task ranks";
    for (int r : s.task_ranks) out << " " << r;
    out << "\n";
  }
  out << "\nsearch of the self-motion sets S(t) over [0, " << task.analysis.duration << "] s ("
      << task.analysis.samples << " path points):\n";
  if (analysis.unavoidable) {
    const auto& u = *analysis.unavoidable;
    const auto& s = u.singularity;
    out << "  first necessarily singular point: P_s = " << vec(s.p) << " at t = " << std::fixed
        << std::setprecision(6) << s.t << std::defaultfloat << " s (" << s.kind
        << "; max over S(t) of sigma_min(J_A) = " << u.max_sigma_min << ")\n";
    out << "  configurations realizing all tasks there: " << u.configurations.size() << "\n";
    for (const auto& q : u.configurations) out << "    q = " << vec(q) << "\n";
    out << "  rank(J_A) = " << s.rank << ", task ranks";
    for (int r : s.task_ranks) out << " " << r;
    out << "\n  min-norm augmented solution J_A^+ rdot_d = " << vec(u.qdot_augmented) << "\n";
    out << "  min-norm solution of task 1 alone J_1^+ rdot_1d = " << vec(u.qdot_task1) << "\n";
    out << "  ||J_A qdot - rdot_d|| = " << u.task_velocity_error << ": rdot_d is "
        << (u.task_velocity_error <= task.resolution.tolerance ? "" : "not ")
        << "in the range of J_A; task 2 " << (u.task2_relaxed ? "is" : "is not") << " relaxed\n";
  } else {
    out << "  no necessarily singular point on the path\n";
  }
  if (analysis.leaves_workspace_at) {
    out << "  the path leaves the workspace of the stack after t = " << std::fixed
        << std::setprecision(6) << analysis.leaves_workspace_at->t << std::defaultfloat
        << " s, at p = " << vec(analysis.leaves_workspace_at->p) << "\n";
  } else {
    out << "  the path stays in the workspace of the stack\n";
  }
  out << "\nwrote " << (dir / "log.csv").string() << ", " << (dir / "analysis.csv").string() << ", "
      << (dir / "summary.json").string() << "\n";
  return record;
}

int checkKinematicTask(const yaml::Reader& reader) {
  const KinematicTask task = redundancy::readKinematicTask(reader);
  std::cout << reader.path().string() << ": kinematic task '" << task.name << "': ok\n";
  printStack(task, std::cout);
  return kExitOk;
}

}  // namespace

RunRecord runKinematic(const yaml::Reader& reader, const RunOptions& options) {
  return runKinematicTask(reader, options);
}
int checkKinematic(const yaml::Reader& reader) { return checkKinematicTask(reader); }

}  // namespace taskframe::app
