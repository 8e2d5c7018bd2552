// The exam's Exercise 2 (Robotics 2, 15 July 2020) with tasks/rail_circle.yaml: every number of
// issue 5. Expected values come from the exam's closed forms (ℓ = h = 1): f_1, J_1 and J_A below,
// pseudoinverses of those closed-form matrices by Eigen's complete orthogonal decomposition (not
// our SVD code), and the geometry of the circle.
#include <Eigen/QR>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "taskframe/redundancy/kinematic_run.hpp"
#include "taskframe/redundancy/kinematic_task_reader.hpp"
#include "taskframe/redundancy/stack_analysis.hpp"
#include "taskframe/yaml/reader.hpp"

using namespace taskframe;
using namespace taskframe::redundancy;
using std::numbers::pi;

namespace {

constexpr double kEll = 1, kH = 1, kR = 3, kV = 1;
const Eigen::Vector2d kC(7, 0);

/// Exam, solution of Ex. 2: r_1 = f_1(q).
Eigen::Vector2d examF1(const Eigen::Vector4d& q) {
  return {q(0) + kEll * (std::cos(q(1)) + std::cos(q(2)) + std::cos(q(3))),
          kH + kEll * (std::sin(q(1)) + std::sin(q(2)) + std::sin(q(3)))};
}

/// Exam: J_1(q) = ∂f_1/∂q.
Eigen::Matrix<double, 2, 4> examJ1(const Eigen::Vector4d& q) {
  Eigen::Matrix<double, 2, 4> J;
  J << 1, -kEll * std::sin(q(1)), -kEll * std::sin(q(2)), -kEll * std::sin(q(3)), 0,
      kEll * std::cos(q(1)), kEll * std::cos(q(2)), kEll * std::cos(q(3));
  return J;
}

/// Exam: J_A = [J_1; J_2], J_2 = (0 1 0 0).
Eigen::Matrix<double, 3, 4> examJA(const Eigen::Vector4d& q) {
  Eigen::Matrix<double, 3, 4> J;
  J << examJ1(q), Eigen::RowVector4d(0, 1, 0, 0);
  return J;
}

Eigen::MatrixXd codPinv(const Eigen::MatrixXd& J) {
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(J);
  cod.setThreshold(1e-9);
  return cod.pseudoInverse();
}

/// Exam: ṙ_1d(t) = v (−sin(vt/R), cos(vt/R)).
Eigen::Vector2d examCircleVelocity(double t) {
  return kV * Eigen::Vector2d(-std::sin(kV * t / kR), std::cos(kV * t / kR));
}

KinematicTask railCircle() {
  return readKinematicTask(
      yaml::Reader::load(std::string(TASKFRAME_SOURCE_DIR) + "/tasks/rail_circle.yaml"));
}

const StackAnalysis& railCircleAnalysis() {
  static const StackAnalysis analysis = analyzeStack(railCircle());
  return analysis;
}

}  // namespace

TEST_CASE("rail-3r task Jacobian is the exam's closed-form J_1 and matches finite differences",
          "[redundancy][exam]") {
  const KinematicTask task = railCircle();
  model::Workspace ws(task.robot);
  for (const Eigen::Vector4d& q :
       {Eigen::Vector4d(8, 0, 0, -pi / 2), Eigen::Vector4d(6, 0, pi / 2, pi / 2),
        Eigen::Vector4d(0.3, 0.7, -1.1, 2.5)}) {
    const Eigen::MatrixXd J = taskJacobian(task.robot, ws, task.tasks[0], q);
    CHECK((J - examJ1(q)).norm() < 1e-12);
    CHECK((taskValue(task.robot, ws, task.tasks[0], q) - examF1(q)).norm() < 1e-12);
    // Central differences of our own f_1.
    for (int j = 0; j < 4; ++j) {
      const double h = 1e-6;
      const Eigen::Vector4d dq = Eigen::Vector4d::Unit(j) * h;
      const Eigen::VectorXd column = (taskValue(task.robot, ws, task.tasks[0], q + dq) -
                                      taskValue(task.robot, ws, task.tasks[0], q - dq)) /
                                     (2 * h);
      CHECK((J.col(j) - column).norm() < 1e-8);
    }
    const Eigen::MatrixXd J2 = taskJacobian(task.robot, ws, task.tasks[1], q);
    CHECK((J2 - Eigen::RowVector4d(0, 1, 0, 0)).norm() == 0.0);
  }
}

TEST_CASE("exam: min-norm augmented solution at t = 0 is (0, 0, 1, 0)", "[redundancy][exam]") {
  const KinematicTask task = railCircle();
  const Eigen::Vector4d q0(8, 0, 0, -pi / 2);
  REQUIRE((task.initial_q - q0).norm() < 1e-15);
  REQUIRE((examF1(q0) - Eigen::Vector2d(10, 0)).norm() < 1e-12);  // q0 realizes P0 with q2 = 0
  Eigen::Vector3d rdot;
  rdot << examCircleVelocity(0), 0;
  const Eigen::VectorXd expected = codPinv(examJA(q0)) * rdot;
  CHECK((expected - Eigen::Vector4d(0, 0, 1, 0)).norm() < 1e-12);  // the exam's number
  const KinematicRun run = runKinematic(task);
  CHECK((run.qdot0 - expected).norm() < 1e-12);
  // The run tracks both tasks (RK4, no feedback) and meets exactly one singularity, algorithmic,
  // at the top of the circle t = (π/2) R / v.
  CHECK(run.tracking_error_max < 1e-6);
  REQUIRE(run.singularities.size() == 1);
  const Singularity& s = run.singularities.front();
  CHECK(s.kind == "algorithmic");
  CHECK(s.t == Approx(pi / 2 * kR / kV).margin(2 * task.dt));
  CHECK(s.rank == 2);
  CHECK(s.task_ranks == std::vector<int>{2, 1});
  CHECK((s.p - Eigen::Vector2d(7, 3)).norm() < 1e-2);
}

TEST_CASE("exam: the first necessarily singular point is P_s = (7, 3) at t = 3π/2 s",
          "[redundancy][exam]") {
  const StackAnalysis& analysis = railCircleAnalysis();
  REQUIRE(analysis.unavoidable.has_value());
  const UnavoidableSingularity& u = *analysis.unavoidable;
  // With q2 = 0, y = h + ℓ (sin q3 + sin q4) ≤ h + 2ℓ = 3 = C_y + R: the top of the circle is the
  // stack's workspace boundary, reached after a quarter turn, only with q3 = q4 = π/2.
  const double t_s = (pi / 2) * kR / kV;
  const Eigen::Vector2d P_s = kC + Eigen::Vector2d(0, kR);
  const Eigen::Vector4d q_s(P_s.x() - kEll * (1 + 0 + 0), 0, pi / 2, pi / 2);
  CHECK(P_s.y() == Approx(kH + 2 * kEll));
  CHECK(u.singularity.t == Approx(t_s).margin(1e-6));
  CHECK((u.singularity.p - P_s).norm() < 1e-6);
  REQUIRE(u.configurations.size() == 1);
  CHECK((u.singularity.q - q_s).norm() < 1e-4);
  CHECK((q_s - Eigen::Vector4d(6, 0, pi / 2, pi / 2)).norm() < 1e-15);  // the exam's q_s
  CHECK(u.max_sigma_min <= 1e-6);
  // Algorithmic: rank J_A(q_s) = 2 < 3 while rank J_1 = 2, rank J_2 = 1 (closed forms).
  CHECK(Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(examJA(q_s)).rank() == 2);
  CHECK(Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(examJ1(q_s)).rank() == 2);
  CHECK(u.singularity.kind == "algorithmic");
  CHECK(u.singularity.rank == 2);
  CHECK(u.singularity.task_ranks == std::vector<int>{2, 1});
}

TEST_CASE("exam: at P_s the min-norm solution is (−1, 0, 1, 1)/3 and task 2 is not relaxed",
          "[redundancy][exam]") {
  const UnavoidableSingularity& u = *railCircleAnalysis().unavoidable;
  const Eigen::Vector4d q_s(6, 0, pi / 2, pi / 2);
  const Eigen::Vector2d rdot1 = examCircleVelocity(pi / 2 * kR / kV);  // (−1, 0)
  Eigen::Vector3d rdot;
  rdot << rdot1, 0;
  const Eigen::VectorXd augmented = codPinv(examJA(q_s)) * rdot;
  const Eigen::VectorXd task1 = codPinv(examJ1(q_s)) * rdot1;
  CHECK((augmented - Eigen::Vector4d(-1, 0, 1, 1) / 3).norm() < 1e-12);  // the exam's number
  CHECK((task1 - augmented).norm() < 1e-12);
  CHECK((u.qdot_augmented - augmented).norm() < 1e-6);
  CHECK((u.qdot_task1 - task1).norm() < 1e-6);
  // ṙ_d ∈ R(J_A(q_s)): the augmented solution realizes the whole task (closed form, then ours).
  CHECK((examJA(q_s) * augmented - rdot).norm() < 1e-12);
  CHECK(u.task_velocity_error < 1e-6);
  CHECK_FALSE(u.task2_relaxed);
}

TEST_CASE("exam: the lower part of the circle is outside the stack's workspace",
          "[redundancy][exam]") {
  const StackAnalysis& analysis = railCircleAnalysis();
  REQUIRE(analysis.leaves_workspace_at.has_value());
  // With q2 = 0, y ≥ h − 2ℓ = −1: the circle leaves where C_y + R sin φ = −1 with φ ∈ (π, 3π/2),
  // φ = π + asin(1/3), at t = R φ / v and x = C_x − R cos(asin(1/3)) = 7 − 2√2.
  const double phi = pi + std::asin((kH - 2 * kEll - kC.y()) / -kR);
  CHECK(analysis.leaves_workspace_at->t == Approx(kR * phi / kV).margin(1e-6));
  CHECK((analysis.leaves_workspace_at->p - Eigen::Vector2d(7 - 2 * std::sqrt(2.0), -1)).norm() <
        1e-6);
  // The scan found no configuration for the bottom of the circle, t = (3π/2) R / v.
  bool bottom_seen = false;
  for (const SelfMotionSample& s : analysis.samples) bottom_seen = bottom_seen || s.t > kR * phi;
  CHECK(bottom_seen);
  CHECK_FALSE(analysis.samples.back().reachable);
}

TEST_CASE("task priority and damped least squares on the exam's stack", "[redundancy][exam]") {
  KinematicTask task = railCircle();
  task.duration = 6;  // past the singularity at 3π/2 s
  task.resolution.method = Resolution::kTaskPriority;
  const KinematicRun priority = runKinematic(task);
  CHECK(priority.finite);
  CHECK(priority.task_error_max[0] < 1e-6);  // task 1 keeps its priority through P_s
  task.resolution.method = Resolution::kDampedLeastSquares;
  const KinematicRun dls = runKinematic(task);
  CHECK(dls.finite);
  // Away from the singular region DLS is the pseudoinverse: q̇0 = (0, 0, 1, 0).
  CHECK((dls.qdot0 - Eigen::Vector4d(0, 0, 1, 0)).norm() < 1e-12);
}
