// `taskframe run|check` for `kind: time-scaling` (issue 6): uniform time scaling under torque
// bounds (the exam's Exercise 4) and, for a whole trajectory, the time-optimal retiming.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "joint_limits_report.hpp"
#include "taskframe/model/workspace.hpp"
#include "taskframe/timing/path_dynamics.hpp"
#include "taskframe/timing/time_scaling.hpp"
#include "taskframe/timing/time_scaling_task_reader.hpp"
#include "taskframe/timing/topp.hpp"

namespace taskframe::app {
namespace {

using timing::TimeScalingTask;
using timing::UniformScalingResult;

/// Everything a trajectory run computes beyond uniform scaling.
struct TimeOptimal {
  timing::PathDynamics dynamics;
  timing::ToppResult result;
  timing::RetimingCheck check;
};

std::string vectorText(const Eigen::VectorXd& v, int precision = 4) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << "[";
  for (int i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
  out << "]";
  return out.str();
}

std::string number(double value, int precision = 4) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << value;
  return out.str();
}

/// "torque", "velocity", or null when nothing bounds k.
Json constraintName(timing::ScalingConstraint c) {
  switch (c) {
    case timing::ScalingConstraint::kTorque:
      return "torque";
    case timing::ScalingConstraint::kVelocity:
      return "velocity";
    case timing::ScalingConstraint::kNone:
      break;
  }
  return Json();
}

/// max_t |θ̇_j(t)| / qd_max_j after uniform scaling: the velocity k_j over the overall k.
Eigen::VectorXd scaledSpeedRatios(const UniformScalingResult& uniform) {
  const bool scaled = uniform.feasible && uniform.k > 0;
  return scaled ? Eigen::VectorXd(uniform.k_velocity_per_joint / uniform.k)
                : uniform.k_velocity_per_joint;
}

/// Grid points where the time-optimal profile is at the velocity limit curve.
int velocityLimitedPoints(const timing::ToppResult& result) {
  int count = 0;
  for (char c : result.velocity_limited) count += c ? 1 : 0;
  return count;
}

/// Intervals where some joint's torque is at a bound (relative slack ≤ 1e-6).
int torqueLimitedIntervals(const timing::RetimingCheck& check) {
  int count = 0;
  for (int i = 0; i < check.slack.size(); ++i) count += check.slack[i] <= 1e-6 ? 1 : 0;
  return count;
}

/// The robot's joint limits against the uniformly scaled motion: q_i at t' = k t_i with q̇_i / k.
model::JointLimitReport scaledLimits(const TimeScalingTask& task,
                                     const timing::TrajectorySamples& samples, double k) {
  model::JointLimitWatch watch(task.robot, 1e-9);
  for (int i = 0; i < samples.t.size(); ++i) {
    watch.observe(k * samples.t[i], samples.q.col(i), samples.qd.col(i) / k);
  }
  return watch.report();
}

void writeUniformLog(const std::filesystem::path& dir, const TimeScalingTask& task,
                     const timing::TrajectorySamples& samples, double k) {
  const int n = task.robot.dof();
  std::ofstream log(dir / "log.csv");
  log << "t";
  for (int j = 1; j <= n; ++j) log << ",q_" << j;
  for (int j = 1; j <= n; ++j) log << ",tau_" << j;
  for (int j = 1; j <= n; ++j) log << ",tau_" << j << "_min,tau_" << j << "_max";
  log << "\n" << std::setprecision(10);
  for (int i = 0; i < samples.t.size(); ++i) {
    log << k * samples.t[i];
    for (int j = 0; j < n; ++j) log << "," << samples.q(j, i);
    for (int j = 0; j < n; ++j) {
      log << "," << timing::scaledTorque(samples.tau(j, i), samples.g(j, i), k);
    }
    for (int j = 0; j < n; ++j)
      log << "," << task.bounds.tau_min[j] << "," << task.bounds.tau_max[j];
    log << "\n";
  }
}

void writeTimeOptimalLog(const std::filesystem::path& dir, const TimeScalingTask& task,
                         const TimeOptimal& topp) {
  const int n = task.robot.dof();
  std::ofstream log(dir / "log_time_optimal.csv");
  log << "t,s,s_dot";
  for (int j = 1; j <= n; ++j) log << ",tau_" << j;
  for (int j = 1; j <= n; ++j) log << ",tau_" << j << "_min,tau_" << j << "_max";
  log << "\n" << std::setprecision(10);
  for (int i = 0; i < topp.dynamics.s.size(); ++i) {
    log << topp.result.t[i] << "," << topp.dynamics.s[i] << "," << std::sqrt(topp.result.x[i]);
    for (int j = 0; j < n; ++j) log << "," << topp.check.tau(j, i);
    for (int j = 0; j < n; ++j)
      log << "," << task.bounds.tau_min[j] << "," << task.bounds.tau_max[j];
    log << "\n";
  }
}

/// The velocity limits, what each joint needs of k for them, and the speeds once scaled.
void printVelocityScaling(const TimeScalingTask& task, const UniformScalingResult& uniform) {
  if (!(task.qd_max.maxCoeff() > 0)) {
    std::cout << "  velocity limits: none in the robot file\n";
    return;
  }
  std::cout << "  velocity limits qd_max [rad/s or m/s, 0 = none]: " << vectorText(task.qd_max)
            << "\n";
  std::cout << "  k per joint (velocity, max |qd_j| / qd_max_j): "
            << vectorText(uniform.k_velocity_per_joint) << "\n";
  std::cout << "  max |qd_j| / qd_max_j at t' = k t: " << vectorText(scaledSpeedRatios(uniform))
            << "\n";
}

void printReport(const TimeScalingTask& task, const UniformScalingResult& uniform,
                 const TimeOptimal* topp, const model::JointLimitReport& limits) {
  const int n = task.robot.dof();
  std::cout << "time scaling '" << task.name << "': robot " << task.robot.name << " (" << n
            << " joints), T = " << number(task.duration) << " s, "
            << (task.trajectory ? task.trajectory_type + " trajectory on " +
                                      std::to_string(task.grid) + " samples"
                                : std::to_string(task.peaks.size()) + " peaks")
            << "\n";
  std::cout << "  bounds [N·m]:";
  for (int j = 0; j < n; ++j) {
    std::cout << "  joint " << j + 1 << " [" << task.bounds.tau_min[j] << ", "
              << task.bounds.tau_max[j] << "]";
  }
  std::cout << "\n\n  " << (task.trajectory ? "critical instants (one per joint)" : "peaks")
            << ":\n";
  std::cout << "    joint  " << (task.trajectory ? "t [s]    " : "") << "q [rad]"
            << std::string(std::max(0, 9 * n - 5), ' ') << "tau [N·m]   g(q) [N·m]  k needed\n";
  for (const timing::Demand& d : uniform.demands) {
    std::cout << "    " << std::setw(5) << d.joint + 1 << "  ";
    if (task.trajectory) std::cout << std::setw(7) << number(d.t, 3) << "  ";
    const std::string q = vectorText(d.q);
    std::cout << q << std::string(std::max<int>(2, 9 * n + 2 - static_cast<int>(q.size())), ' ')
              << std::setw(10) << number(d.tau) << "  " << std::setw(10) << number(d.gravity)
              << "  " << (std::isinf(d.k) ? "none works" : number(d.k)) << "\n";
  }
  std::cout << "\n";
  if (!uniform.feasible) {
    const int j = uniform.limiting_joint;
    std::cout << "  infeasible: gravity alone, g_" << j + 1 << " = "
              << number(uniform.infeasible_gravity) << " N·m, is outside ["
              << task.bounds.tau_min[j] << ", " << task.bounds.tau_max[j] << "] "
              << (task.trajectory ? "at t = " + number(uniform.infeasible_t, 3) + " s"
                                  : "at peak " + std::to_string(uniform.infeasible_sample + 1))
              << ": no time scaling can make the motion feasible\n";
    return;
  }
  std::cout << "  k per joint (torque): " << vectorText(uniform.k_per_joint) << "\n";
  if (task.trajectory) printVelocityScaling(task, uniform);
  std::cout << "  uniform scaling: k = " << number(uniform.k) << " (joint "
            << uniform.limiting_joint + 1 << "'s "
            << (uniform.limiting == timing::ScalingConstraint::kVelocity ? "velocity" : "torque")
            << " limit), T' = k T = " << number(uniform.k * task.duration) << " s"
            << (uniform.k < 1 ? " (k < 1: the motion can be made faster)" : "") << "\n";
  std::cout << "  torques at t' = k t [N·m]:";
  for (const timing::Demand& d : uniform.demands) {
    std::cout << "  tau_" << d.joint + 1 << " = " << number(d.tau_scaled);
  }
  std::cout << "\n";
  if (task.trajectory) printJointLimits(std::cout, task.robot, limits, "  ");
  if (topp) {
    std::cout << "\n  time-optimal retiming (TOPP-RA, " << topp->dynamics.s.size()
              << " grid points) along the same path:\n";
    if (!topp->result.feasible) {
      std::cout << "    failed: " << topp->result.reason << "\n";
      return;
    }
    const double t_opt = topp->result.duration();
    const double t_uni = uniform.k * task.duration;
    std::cout << "    duration " << number(t_opt) << " s vs uniform " << number(t_uni) << " s ("
              << number(100.0 * t_opt / t_uni, 1) << " %)\n"
              << "    re-checked by inverse dynamics: largest bound violation " << std::scientific
              << std::setprecision(2) << topp->check.max_violation << std::defaultfloat
              << " (relative)\n"
              << "    active: a torque bound on " << torqueLimitedIntervals(topp->check) << " of "
              << topp->check.slack.size() << " intervals, the velocity limit on "
              << velocityLimitedPoints(topp->result) << " of " << topp->dynamics.s.size()
              << " grid points\n";
    if (task.qd_max.maxCoeff() > 0) {
      std::cout << "    max |qd_j| / qd_max_j: " << vectorText(topp->check.speed_ratio) << "\n";
    }
  }
}

/// The exit code and its reason: the first of the scaled motion's failures.
void judge(const yaml::Reader& reader, const TimeScalingTask& task,
           const UniformScalingResult& uniform, const model::JointLimitReport& limits,
           const TimeOptimal* topp, RunRecord& record) {
  std::ostringstream why;
  why << reader.path().string() << ": ";
  record.code = kExitExpectationFailed;
  if (!uniform.feasible) {
    why << "infeasible: gravity alone exceeds the bound of joint " << uniform.limiting_joint + 1
        << "; no time scaling helps";
  } else if (limits.crossed()) {
    why << "the uniformly scaled motion " << crossingText(task.robot, limits);
  } else if (topp && !topp->result.feasible) {
    record.code = kExitRunFailed;
    why << "time-optimal retiming failed: " << topp->result.reason;
  } else if (topp && topp->check.max_speed_ratio > 1 + 1e-6) {
    why << "the retimed trajectory moves joint " << topp->check.speed_joint + 1 << " at "
        << topp->check.max_speed_ratio << " times its velocity limit (> 1 + 1e-6)";
  } else if (topp && topp->check.max_violation > 1e-6) {
    why << "the retimed trajectory exceeds a bound by " << topp->check.max_violation
        << " (relative) > 1e-6";
  } else {
    record.code = kExitOk;
    return;
  }
  record.reason = why.str();
}

}  // namespace

RunRecord runTimeScaling(const yaml::Reader& reader, const RunOptions& options) {
  const TimeScalingTask task = timing::readTimeScalingTask(reader);
  model::Workspace ws(task.robot);
  RunRecord record;
  const std::filesystem::path dir = record.dir = outputDir(options, task.name);

  UniformScalingResult uniform;
  timing::TrajectorySamples samples;
  model::JointLimitReport limits;
  std::unique_ptr<TimeOptimal> topp;
  if (task.trajectory) {
    samples = timing::sampleTrajectory(task.robot, ws, *task.trajectory, task.grid);
    uniform = timing::scaleSamples(samples, task.bounds, task.qd_max);
    writeUniformLog(dir, task, samples, uniform.feasible ? uniform.k : 1.0);
    if (task.time_optimal && uniform.feasible) {
      topp = std::make_unique<TimeOptimal>();
      timing::pathDynamics(task.robot, ws, task.trajectory->path(), task.grid, topp->dynamics);
      timing::ToppSolver solver(task.robot.dof());
      solver.solve(topp->dynamics, task.bounds, task.qd_max, topp->result);
      if (topp->result.feasible) {
        topp->check = timing::checkRetiming(task.robot, ws, task.trajectory->path(), topp->dynamics,
                                            topp->result, task.bounds, task.qd_max);
        writeTimeOptimalLog(dir, task, *topp);
      }
    }
  } else {
    uniform = timing::scalePeaks(task.robot, ws, task.peaks, task.bounds);
  }

  Json summary = Json::object();
  summary["name"] = task.name;
  summary["kind"] = "time-scaling";
  Json gravity(Json::Array{}), tau_scaled(Json::Array{});
  for (const timing::Demand& d : uniform.demands) {
    gravity.push(d.gravity);
    tau_scaled.push(d.tau_scaled);
  }
  summary["gravity"] = gravity;
  summary["k_per_joint"] = uniform.k_per_joint;
  summary["k"] = uniform.k;
  summary["duration"] = task.duration;
  summary["duration_scaled"] = uniform.k * task.duration;
  summary["limiting_joint"] = uniform.limiting_joint + 1;
  summary["limiting_constraint"] = constraintName(uniform.limiting);
  summary["qd_max"] = task.qd_max;
  summary["k_velocity_per_joint"] = uniform.k_velocity_per_joint;
  summary["speed_ratio_scaled"] = scaledSpeedRatios(uniform);
  if (task.trajectory) {
    limits = scaledLimits(task, samples, uniform.feasible ? uniform.k : 1.0);
    summary["joint_limits"] = jointLimitsJson(task.robot, limits);
  }
  summary["tau_scaled"] = tau_scaled;
  summary["feasible"] = uniform.feasible;
  if (!uniform.feasible) {
    Json why = Json::object();
    const int j = uniform.limiting_joint;
    why["joint"] = j + 1;
    if (task.trajectory) {
      why["t"] = uniform.infeasible_t;
    } else {
      why["peak"] = uniform.infeasible_sample + 1;
    }
    why["gravity"] = uniform.infeasible_gravity;
    why["tau_min"] = task.bounds.tau_min[j];
    why["tau_max"] = task.bounds.tau_max[j];
    summary["infeasible"] = why;
  }
  if (topp) {
    Json optimal = Json::object();
    optimal["feasible"] = topp->result.feasible;
    optimal["duration"] = topp->result.feasible ? Json(topp->result.duration()) : Json();
    optimal["max_violation"] = topp->result.feasible ? Json(topp->check.max_violation) : Json();
    optimal["grid"] = static_cast<int>(topp->dynamics.s.size());
    if (topp->result.feasible) {
      optimal["speed_ratio"] = topp->check.speed_ratio;
      optimal["max_speed_ratio"] = topp->check.max_speed_ratio;
      optimal["velocity_limited_points"] = velocityLimitedPoints(topp->result);
      optimal["torque_limited_intervals"] = torqueLimitedIntervals(topp->check);
    }
    if (!topp->result.feasible) optimal["reason"] = topp->result.reason;
    summary["time_optimal"] = optimal;
  }
  if (!options.quiet && !options.json) printReport(task, uniform, topp.get(), limits);
  record.summary = summary;
  judge(reader, task, uniform, limits, topp.get(), record);
  return record;
}

int checkTimeScaling(const yaml::Reader& reader) {
  const TimeScalingTask task = timing::readTimeScalingTask(reader);
  const int n = task.robot.dof();
  std::cout << reader.path().string() << ": time-scaling task '" << task.name << "', robot "
            << task.robot.name << " (" << n << " joints), T = " << task.duration << " s: ok\n";
  for (int j = 0; j < n; ++j) {
    std::cout << "  joint " << j + 1 << ": " << task.bounds.tau_min[j]
              << " <= tau <= " << task.bounds.tau_max[j] << "\n";
  }
  if (task.trajectory) {
    std::cout << "  trajectory: " << task.trajectory_type << ", " << task.grid << " samples"
              << (task.time_optimal ? ", with time-optimal retiming" : "") << "\n";
  }
  for (std::size_t p = 0; p < task.peaks.size(); ++p) {
    const timing::Peak& peak = task.peaks[p];
    std::cout << "  peak " << p + 1 << ": joint " << peak.joint + 1
              << ", q = " << vectorText(peak.q) << ", tau = " << peak.tau << "\n";
  }
  return kExitOk;
}

}  // namespace taskframe::app
