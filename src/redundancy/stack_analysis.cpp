#include "taskframe/redundancy/stack_analysis.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "taskframe/redundancy/kinematic_run.hpp"
#include "taskframe/redundancy/pseudoinverse.hpp"

namespace taskframe::redundancy {
namespace {

constexpr double kReachedResidual = 1e-9;  ///< ‖e_A‖ below which q is on S(t)
constexpr int kMaxNewton = 100;
constexpr int kMaxAscent = 40;
constexpr std::size_t kMaxPoints = 6;  ///< configurations kept per path point

/// Revolute coordinates to (−π, π] (they are 2π-periodic in both coordinate conventions).
void normalize(const model::RobotModel& robot, Eigen::VectorXd& q) {
  for (int j = 0; j < robot.dof(); ++j) {
    if (robot.bodies[j].type == model::JointType::kRevolute) q(j) = wrapAngle(q(j));
  }
}

double distance(const model::RobotModel& robot, const Eigen::VectorXd& a,
                const Eigen::VectorXd& b) {
  double d2 = 0;
  for (int j = 0; j < robot.dof(); ++j) {
    double d = a(j) - b(j);
    if (robot.bodies[j].type == model::JointType::kRevolute) d = wrapAngle(d);
    d2 += d * d;
  }
  return std::sqrt(d2);
}

double sigmaMinAt(const KinematicTask& task, model::Workspace& ws, const Eigen::VectorXd& q,
                  double t) {
  return smallestSingularValue(evaluateStack(task.robot, ws, task.tasks, q, t).J_A);
}

/// Projected gradient ascent of σ_min(J_A) on S(t): the gradient along an orthonormal basis of
/// the tangent space N(J_A) by central differences, a step along it, a projection back, accepted
/// when σ_min grew (step halved otherwise).
double ascend(const KinematicTask& task, model::Workspace& ws, Eigen::VectorXd& q, double t) {
  const int n = task.robot.dof();
  double sigma = sigmaMinAt(task, ws, q, t);
  double step = 0.2;
  for (int iteration = 0; iteration < kMaxAscent && step > 1e-9; ++iteration) {
    const Eigen::MatrixXd J_A = evaluateStack(task.robot, ws, task.tasks, q, t).J_A;
    const int m = static_cast<int>(J_A.rows());
    if (m >= n) break;  // S(t) is a set of isolated points
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J_A, Eigen::ComputeFullV);
    const Eigen::MatrixXd tangent = svd.matrixV().rightCols(n - m);
    constexpr double h = 1e-6;
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(n);
    for (int c = 0; c < n - m; ++c) {
      const Eigen::VectorXd v = tangent.col(c);
      gradient +=
          (sigmaMinAt(task, ws, q + h * v, t) - sigmaMinAt(task, ws, q - h * v, t)) / (2 * h) * v;
    }
    if (gradient.norm() < 1e-12) break;
    bool improved = false;
    while (step > 1e-9) {
      Eigen::VectorXd trial = q + step * gradient.normalized();
      if (projectOntoTasks(task, ws, trial, t) < kReachedResidual) {
        const double s = sigmaMinAt(task, ws, trial, t);
        if (s > sigma) {
          q = trial;
          sigma = s;
          improved = true;
          step = std::min(0.5, 1.5 * step);
          break;
        }
      }
      step *= 0.5;
    }
    if (!improved) break;
  }
  normalize(task.robot, q);
  return sigma;
}

/// First t in (a, b] where S(t) is empty, by bisection (a reachable, b not).
double bisectExit(const KinematicTask& task, model::Workspace& ws, double a, double b,
                  std::vector<Eigen::VectorXd> seeds) {
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (a + b);
    bool reached = false;
    for (Eigen::VectorXd& s : seeds) {
      Eigen::VectorXd q = s;
      if (projectOntoTasks(task, ws, q, mid) < kReachedResidual) {
        s = q;
        reached = true;
        break;
      }
    }
    (reached ? a : b) = mid;
  }
  return a;
}

/// Minimises m(t) on [a, b] by golden-section search (Kiefer 1953), continuing S(t) from the
/// configurations of the best sample so far.
SelfMotionSample minimizeOverTime(const KinematicTask& task, model::Workspace& ws, double a,
                                  double b, SelfMotionSample best) {
  const double ratio = (std::sqrt(5.0) - 1) / 2;
  double x1 = b - ratio * (b - a);
  double x2 = a + ratio * (b - a);
  SelfMotionSample f1 = sampleSelfMotion(task, ws, x1, best.points);
  SelfMotionSample f2 = sampleSelfMotion(task, ws, x2, best.points);
  auto value = [](const SelfMotionSample& s) {
    return s.reachable ? s.max_sigma_min : std::numeric_limits<double>::infinity();
  };
  for (int i = 0; i < 60 && b - a > 1e-12; ++i) {
    if (value(f1) <= value(f2)) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - ratio * (b - a);
      f1 = sampleSelfMotion(task, ws, x1, f2.points);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + ratio * (b - a);
      f2 = sampleSelfMotion(task, ws, x2, f1.points);
    }
  }
  const SelfMotionSample& found = value(f1) <= value(f2) ? f1 : f2;
  return value(found) < value(best) ? found : best;
}

UnavoidableSingularity describe(const KinematicTask& task, model::Workspace& ws,
                                const SelfMotionSample& sample) {
  const double tolerance = task.resolution.tolerance;
  UnavoidableSingularity out;
  out.max_sigma_min = sample.max_sigma_min;
  // Distinct configurations at a coarser tolerance: near a necessarily singular point Newton
  // converges only linearly, so copies of one configuration differ by ~1e-8.
  for (const Eigen::VectorXd& q : sample.points) {
    bool known = false;
    for (const Eigen::VectorXd& c : out.configurations) {
      known = known || distance(task.robot, q, c) < 1e-4;
    }
    if (!known) out.configurations.push_back(q);
  }
  const Eigen::VectorXd& q = sample.points.front();
  const StackState state = evaluateStack(task.robot, ws, task.tasks, q, sample.t);
  Singularity& s = out.singularity;
  s.t = sample.t;
  s.q = q;
  s.p = toolPoint(task, ws, q);
  for (const Task& t : task.tasks) {
    if (t.type == Task::Type::kPosition) {
      s.p = evaluate(t.reference, sample.t).r;  // the path point itself
      break;
    }
  }
  classify(state, tolerance, false, std::vector<bool>(task.tasks.size(), false), s);
  // The exam's question: min-norm solutions of the augmented task and of task 1 alone.
  out.qdot_augmented = pseudoinverse(state.J_A, tolerance) * state.rdot_d;
  const Eigen::MatrixXd J_1 = taskRows(state, state.J_A, 0);
  out.qdot_task1 = pseudoinverse(J_1, tolerance) * taskRows(state, state.rdot_d, 0);
  out.task_velocity_error = (state.J_A * out.qdot_augmented - state.rdot_d).norm();
  // With priorities, lower tasks are relaxed when ṙ_i − J_i q̇_{i−1} ∉ R(J_i P_{A,i−1}).
  std::vector<Eigen::MatrixXd> jacobians;
  std::vector<Eigen::VectorXd> velocities;
  for (std::size_t i = 0; i < task.tasks.size(); ++i) {
    jacobians.push_back(taskRows(state, state.J_A, static_cast<int>(i)));
    velocities.push_back(taskRows(state, state.rdot_d, static_cast<int>(i)));
  }
  const Eigen::VectorXd qdot_priority = taskPriority(jacobians, velocities, tolerance);
  const int m_1 = state.offsets[1];
  const Eigen::VectorXd lower_error =
      (state.J_A * qdot_priority - state.rdot_d).tail(state.J_A.rows() - m_1);
  out.task2_relaxed =
      lower_error.size() > 0 && lower_error.norm() > tolerance * std::max(1.0, state.rdot_d.norm());
  return out;
}

}  // namespace

double projectOntoTasks(const KinematicTask& task, model::Workspace& ws, Eigen::VectorXd& q,
                        double t) {
  StackState state = evaluateStack(task.robot, ws, task.tasks, q, t);
  double residual = state.error.norm();
  for (int iteration = 0; iteration < kMaxNewton && residual > 1e-15; ++iteration) {
    // Gauss–Newton step Δq = J_A⁺ e (Ben-Israel 1966), halved until ‖e‖ decreases.
    const Eigen::VectorXd dq = pseudoinverse(state.J_A, 1e-10) * state.error;
    double alpha = 1.0;
    bool accepted = false;
    while (alpha > 1e-6) {
      const Eigen::VectorXd trial = q + alpha * dq;
      StackState trial_state = evaluateStack(task.robot, ws, task.tasks, trial, t);
      const double r = trial_state.error.norm();
      if (r < residual) {
        q = trial;
        state = std::move(trial_state);
        accepted = residual - r > 1e-3 * residual || r < kReachedResidual;
        residual = r;
        break;
      }
      alpha *= 0.5;
    }
    if (!accepted && residual >= kReachedResidual) break;  // stalled away from S(t)
    if (dq.norm() * alpha < 1e-14 * (1 + q.norm())) break;
  }
  return residual;
}

SelfMotionSample sampleSelfMotion(const KinematicTask& task, model::Workspace& ws, double t,
                                  const std::vector<Eigen::VectorXd>& seeds) {
  SelfMotionSample out;
  out.t = t;
  std::vector<std::pair<double, Eigen::VectorXd>> found;
  for (const Eigen::VectorXd& seed : seeds) {
    Eigen::VectorXd q = seed;
    if (projectOntoTasks(task, ws, q, t) >= kReachedResidual) continue;
    normalize(task.robot, q);
    const double sigma = ascend(task, ws, q, t);
    bool known = false;
    for (auto& f : found) {
      if (distance(task.robot, f.second, q) < 1e-6) {
        known = true;
        if (sigma > f.first) f = {sigma, q};
      }
    }
    if (!known) found.emplace_back(sigma, q);
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  if (found.size() > kMaxPoints) found.resize(kMaxPoints);
  out.reachable = !found.empty();
  out.max_sigma_min = found.empty() ? 0.0 : found.front().first;
  for (auto& f : found) out.points.push_back(std::move(f.second));
  return out;
}

StackAnalysis analyzeStack(const KinematicTask& task) {
  const AnalysisSettings& settings = task.analysis;
  const double tolerance = task.resolution.tolerance;
  const model::RobotModel& robot = task.robot;
  model::Workspace ws(robot);
  std::mt19937 random(settings.seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  auto randomSeed = [&]() {
    Eigen::VectorXd q = task.initial_q;
    for (int j = 0; j < robot.dof(); ++j) {
      q(j) = robot.bodies[j].type == model::JointType::kRevolute
                 ? std::numbers::pi * uniform(random)
                 : task.initial_q(j) + 2.0 * uniform(random);
    }
    return q;
  };

  StackAnalysis out;
  const int count = settings.samples;
  const double dt = settings.duration / (count - 1);
  std::vector<Eigen::VectorXd> seeds{task.initial_q};
  for (int s = 0; s < settings.seeds; ++s) seeds.push_back(randomSeed());
  for (int j = 0; j < count; ++j) {
    const double t = j * dt;
    out.samples.push_back(sampleSelfMotion(task, ws, t, seeds));
    const SelfMotionSample& sample = out.samples.back();
    if (!sample.reachable) {
      out.leaves_workspace_at = PathPoint{0.0, {}};
      if (j > 0) {
        out.leaves_workspace_at->t = bisectExit(task, ws, t - dt, t, out.samples[j - 1].points);
      }
      break;
    }
    seeds = sample.points;
    seeds.push_back(randomSeed());
    seeds.push_back(randomSeed());
  }
  if (out.leaves_workspace_at) {
    const double t_exit = out.leaves_workspace_at->t;
    out.leaves_workspace_at->p = Eigen::VectorXd();
    for (const Task& t : task.tasks) {
      if (t.type == Task::Type::kPosition) {
        out.leaves_workspace_at->p = evaluate(t.reference, t_exit).r;
        break;
      }
    }
  }

  // The first necessarily singular point: a sample with m(t) ≤ tol, or a V-shaped minimum of
  // m(t) refined by golden section to m(t*) ≤ tol, or the workspace boundary itself.
  const std::size_t reached = out.samples.size() - (out.leaves_workspace_at ? 1 : 0);
  for (std::size_t j = 0; j < reached && !out.unavoidable; ++j) {
    const SelfMotionSample& s = out.samples[j];
    if (s.max_sigma_min <= tolerance) {
      out.unavoidable = describe(task, ws, s);
    } else if (j > 0 && j + 1 < reached &&
               vShapedMinimum(out.samples[j - 1].max_sigma_min, s.max_sigma_min,
                              out.samples[j + 1].max_sigma_min)) {
      const SelfMotionSample refined =
          minimizeOverTime(task, ws, out.samples[j - 1].t, out.samples[j + 1].t, s);
      if (refined.reachable && refined.max_sigma_min <= tolerance) {
        out.unavoidable = describe(task, ws, refined);
      }
    }
  }
  if (!out.unavoidable && out.leaves_workspace_at && reached > 0) {
    // A workspace boundary is singular for every configuration reaching it.
    std::vector<Eigen::VectorXd> last = out.samples[reached - 1].points;
    SelfMotionSample boundary = sampleSelfMotion(task, ws, out.leaves_workspace_at->t, last);
    if (boundary.reachable) out.unavoidable = describe(task, ws, boundary);
  }
  return out;
}

}  // namespace taskframe::redundancy
