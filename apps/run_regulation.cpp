// `taskframe run|check` for `kind: regulation` (issue 7): the exam's Exercise 5 laws on the Bullet
// plant, with the designed transients, the gravity-compensation bound α and the Cartesian
// decay rate.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "joint_limits_report.hpp"
#include "taskframe/control/regulation_bounds.hpp"
#include "taskframe/control/regulation_task.hpp"
#include "taskframe/control/regulation_task_reader.hpp"
#include "taskframe/sim/regulation_run.hpp"

namespace taskframe::app {
namespace {

using control::RegulationLaw;
using control::RegulationTask;
using sim::RegulationOutcome;

std::string num(double x, int precision = 4) {
  std::ostringstream out;
  out << std::setprecision(precision) << x;
  return out.str();
}

std::string vec(const Eigen::VectorXd& v, int precision = 4) {
  std::ostringstream out;
  out << "[";
  for (int i = 0; i < v.size(); ++i) out << (i ? ", " : "") << num(v[i], precision);
  return out.str() + "]";
}

std::string formulaOf(const control::RegulationLawSpec& spec) {
  switch (spec.law) {
    case RegulationLaw::kFeedbackLinearization:
      return "u = M(q)(Kp (q_d - q) - Kd qd) + c(q, qd) + g(q)";
    case RegulationLaw::kPdGravityCancellation:
      return "u = Kp (q_d - q) - Kd qd + g(q)";
    case RegulationLaw::kPdGravityCompensation:
      return "u = Kp (q_d - q) - Kd qd + g(q_d)";
    case RegulationLaw::kCartesianFeedbackLinearization:
      return "u = M J^-1 (Kp (p_d - p) - Kd J qd - Jdot qd) + c + g";
  }
  return "";
}

std::string poleText(const control::SecondOrderDesign& d) {
  auto one = [](std::complex<double> p) {
    if (p.imag() == 0) return num(p.real());
    return num(p.real()) + (p.imag() > 0 ? "+" : "-") + num(std::abs(p.imag())) + "j";
  };
  return one(d.p1) + ", " + one(d.p2);
}

/// Lines describing the gains and designed transients of one law (shared by run and check).
void printDesign(std::ostream& out, const RegulationTask& task,
                 const control::RegulationLawSpec& spec) {
  const bool cart = spec.cartesian();
  const std::string axis = cart ? "axis " : "joint ";
  for (int i = 0; i < spec.kp.size(); ++i) {
    out << "  " << axis << i + 1 << ": Kp " << num(spec.kp[i]) << ", Kd " << num(spec.kd[i]);
    if (!spec.designs.empty()) {
      const std::string e0 = (cart ? "ep" : "e") + std::to_string(i + 1) + "(0)";
      out << ", poles " << poleText(spec.designs[i]) << ": " << (cart ? "ep" : "e") << i + 1
          << "(t) = " << control::transientFormula(spec.designs[i], e0);
    }
    out << "\n";
  }
  if (cart) {
    out << "  goal p_d = " << vec(spec.p_goal) << " m (reached at q = " << vec(spec.q_goal)
        << "), stop when |det J| < " << num(spec.det_min) << "\n";
  } else {
    out << "  goal q_d = " << vec(spec.q_goal) << ", from q(0) = " << vec(task.q0) << "\n";
  }
}

void writeLog(const std::filesystem::path& dir, const RegulationTask& task,
              const std::vector<RegulationOutcome>& outcomes) {
  std::ofstream log(dir / "log.csv");
  const int n = task.robot.dof();
  std::size_t rows = 0;
  log << "t";
  for (const auto& o : outcomes) {
    const std::string k = control::lawKey(o.spec.law) + ".";
    const int m = static_cast<int>(o.trace.e.front().size());
    for (int i = 1; i <= n; ++i) log << "," << k << "q_" << i;
    for (int i = 1; i <= n; ++i) log << "," << k << "q_" << i << "_ref";
    for (int i = 1; i <= m; ++i) log << "," << k << "e_" << i;
    for (int i = 1; i <= m; ++i) log << "," << k << "e_" << i << "_designed";
    for (int i = 1; i <= n; ++i) log << "," << k << "tau_" << i;
    if (o.spec.cartesian()) log << "," << k << "det_J";
    rows = std::max(rows, o.trace.t.size());
  }
  log << "\n" << std::setprecision(12);
  for (std::size_t j = 0; j < rows; ++j) {
    log << static_cast<double>(j) * task.dt;
    for (const auto& o : outcomes) {
      const int m = static_cast<int>(o.trace.e.front().size());
      const int columns = 3 * n + 2 * m + (o.spec.cartesian() ? 1 : 0);
      if (j >= o.trace.t.size()) {
        for (int c = 0; c < columns; ++c) log << ",";
        continue;
      }
      const sim::RegulationTrace& tr = o.trace;
      for (int i = 0; i < n; ++i) log << "," << tr.q[j][i];
      for (int i = 0; i < n; ++i) log << "," << o.spec.q_goal[i];
      for (int i = 0; i < m; ++i) log << "," << tr.e[j][i];
      for (int i = 0; i < m; ++i) {
        log << ",";
        if (std::isfinite(tr.e_designed[j][i])) log << tr.e_designed[j][i];
      }
      for (int i = 0; i < n; ++i) log << "," << tr.tau[j][i];
      if (o.spec.cartesian()) log << "," << tr.det_J[j];
    }
    log << "\n";
  }
}

}  // namespace

RunRecord runRegulation(const yaml::Reader& reader, const RunOptions& options) {
  const RegulationTask task = control::readRegulationTask(reader);
  std::vector<RegulationOutcome> outcomes;
  for (const auto& spec : task.laws) outcomes.push_back(sim::runRegulationLaw(task, spec));
  RunRecord record;
  const std::filesystem::path dir = record.dir = outputDir(options, task.name);
  writeLog(dir, task, outcomes);

  bool failed_run = false, expectations_ok = true;
  Json summary = Json::object();
  summary["name"] = task.name;
  summary["kind"] = "regulation";
  summary["robot"] = task.robot.name;
  summary["dt"] = task.dt;
  summary["substeps"] = task.substeps;
  summary["hold"] = task.hold == control::HoldCompensation::kMidpoint ? "midpoint" : "none";
  summary["duration"] = task.duration;
  Json laws = Json::object();
  std::ostringstream report, why;  // why: one line per failure, for stderr
  report << task.name << ": " << task.robot.name << " (" << task.robot.dof() << " joints) on the "
         << "Bullet plant, control every " << num(task.dt * 1e3) << " ms (torque held, "
         << (task.hold == control::HoldCompensation::kMidpoint ? "midpoint-predicted state"
                                                               : "no hold compensation")
         << "), " << task.substeps << " Bullet steps per period, " << num(task.duration) << " s\n";
  for (const auto& o : outcomes) {
    const control::RegulationLawSpec& spec = o.spec;
    const bool cart = spec.cartesian();
    const std::string unit = cart ? " m" : " rad";
    Json law = Json::object();
    law["Kp"] = Json(spec.kp);
    law["Kd"] = Json(spec.kd);
    law["final_error"] = o.final_error;
    report << "\n" << control::lawName(spec.law) << ": " << formulaOf(spec) << "\n";
    printDesign(report, task, spec);
    if (!spec.designs.empty()) {
      Json formulas = Json(Json::Array{});
      for (std::size_t i = 0; i < spec.designs.size(); ++i) {
        formulas.push(control::transientFormula(
            spec.designs[i], (cart ? "ep" : "e") + std::to_string(i + 1) + "(0)"));
      }
      law["designed"] = formulas;
      law["max_deviation"] = o.max_deviation;
      report << "  max |e(t) - e_designed(t)| / |e(0)| = " << num(o.max_deviation, 3) << "\n";
      if (task.expect.max_deviation && !(o.max_deviation <= *task.expect.max_deviation)) {
        expectations_ok = false;
        report << "  EXPECTATION FAILED: max_deviation <= " << num(*task.expect.max_deviation)
               << "\n";
        why << control::lawName(spec.law)
            << ": max |e - e_designed| / |e(0)| = " << num(o.max_deviation, 3) << " > "
            << num(*task.expect.max_deviation) << "\n";
      }
    }
    if (spec.law == RegulationLaw::kPdGravityCompensation) {
      law["alpha"] = o.alpha;
      law["alpha_q"] = Json(o.alpha_q);
      law["condition_holds"] = o.condition_holds;
      report << "  alpha = max_q ||d2U/dq2|| = " << num(o.alpha)
             << " N·m/rad (at q = " << vec(o.alpha_q)
             << "); lambda_min(Kp) = " << num(spec.kp.minCoeff())
             << (o.condition_holds ? " > alpha: q_d is the unique, globally stable equilibrium\n"
                                   : " <= alpha: CONDITION FAILS, q_d need not be the equilibrium "
                                     "(see the final error)\n");
    }
    if (cart) {
      law["decay_rate"] = o.decay_rate;
      law["designed_decay_rate"] = o.designed_decay_rate;
      law["stopped_near_singularity"] = o.stopped_near_singularity;
      report << "  fitted decay rate of ||p_d - p|| = " << num(o.decay_rate, 5) << " 1/s (designed "
             << num(o.designed_decay_rate, 5) << ")\n";
      if (task.expect.decay_rate_tolerance &&
          !(std::abs(o.decay_rate - o.designed_decay_rate) <=
            *task.expect.decay_rate_tolerance * o.designed_decay_rate)) {
        expectations_ok = false;
        report << "  EXPECTATION FAILED: decay rate within "
               << num(100 * *task.expect.decay_rate_tolerance) << " %\n";
        why << control::lawName(spec.law) << ": decay rate " << num(o.decay_rate, 5)
            << " 1/s, not within " << num(100 * *task.expect.decay_rate_tolerance) << " % of "
            << num(o.designed_decay_rate, 5) << "\n";
      }
      if (o.stopped_near_singularity) {
        failed_run = true;
        law["stop_time"] = o.stop_time;
        report << "  STOPPED at t = " << num(o.stop_time)
               << " s: |det J| = " << num(o.trace.det_J.back(), 3) << " < det_min "
               << num(spec.det_min) << "\n";
        why << control::lawName(spec.law)
            << ": stopped near a singularity at t = " << num(o.stop_time)
            << " s (|det J| < det_min " << num(spec.det_min) << ")\n";
      }
    }
    if (o.diverged) {
      failed_run = true;
      law["diverged_at"] = o.stop_time;
      report << "  DIVERGED at t = " << num(o.stop_time) << " s\n";
      why << control::lawName(spec.law) << ": diverged at t = " << num(o.stop_time) << " s\n";
    }
    report << "  final error max_i |e_i(T)| = " << num(o.final_error, 3) << unit << "\n";
    law["joint_limits"] = jointLimitsJson(task.robot, o.limits);
    printJointLimits(report, task.robot, o.limits, "  ");
    if (o.limits.crossed()) {
      expectations_ok = false;
      why << control::lawName(spec.law) << ": " << crossingText(task.robot, o.limits) << "\n";
    }
    if (task.expect.final_error && o.condition_holds && !o.stopped_near_singularity &&
        !(o.final_error <= *task.expect.final_error)) {
      expectations_ok = false;
      report << "  EXPECTATION FAILED: final_error <= " << num(*task.expect.final_error) << "\n";
      why << control::lawName(spec.law) << ": final error " << num(o.final_error, 3) << unit
          << " > " << num(*task.expect.final_error) << "\n";
    }
    laws[control::lawKey(spec.law)] = law;
  }
  summary["laws"] = laws;
  summary["expectations_ok"] = expectations_ok;
  if (!options.json && !options.quiet) {
    std::cout << report.str() << "\nwrote " << (dir / "log.csv").string() << " and "
              << (dir / "summary.json").string() << "\n";
  }
  record.summary = summary;
  if (failed_run) {
    record.code = kExitRunFailed;
    record.reason = "run failed:\n" + why.str();
  } else if (!expectations_ok) {
    record.code = kExitExpectationFailed;
    record.reason =
        "run finished, but an expectation of " + task.robot.name + " failed:\n" + why.str();
  }
  return record;
}

int checkRegulation(const yaml::Reader& reader) {
  const RegulationTask task = control::readRegulationTask(reader);
  std::cout << reader.path().string() << ": regulation task '" << task.name << "' on "
            << task.robot.name << ", " << task.laws.size() << " laws: ok\n";
  for (const auto& spec : task.laws) {
    std::cout << control::lawName(spec.law) << ": " << formulaOf(spec) << "\n";
    printDesign(std::cout, task, spec);
    if (spec.law == RegulationLaw::kPdGravityCompensation) {
      model::Workspace ws(task.robot);
      const auto bound = control::gravityHessianBound(task.robot, ws);
      std::cout << "  alpha = " << num(bound.alpha)
                << " N·m/rad; lambda_min(Kp) = " << num(spec.kp.minCoeff())
                << (spec.kp.minCoeff() > bound.alpha ? " > alpha\n"
                                                     : " <= alpha: condition fails\n");
    }
  }
  return kExitOk;
}

}  // namespace taskframe::app
