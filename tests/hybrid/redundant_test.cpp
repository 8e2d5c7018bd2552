// The hybrid controller on a 7-joint arm (issue 15): the task acceleration through the
// dynamically consistent generalized inverse, the posture task in its null space, the Panda's
// cylinder slide, and the arms the hybrid laws refuse.
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <random>

#include "hybrid_fixture.hpp"
#include "support/taskframe_cli.hpp"
#include "taskframe/control/hybrid_controller.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/kinematics/jacobian.hpp"

using namespace taskframe;

namespace {

std::string pandaTaskFile() {
  std::ostringstream f;  // a stream: GCC 12 -O3 warns falsely on chained string + (PR 105329)
  f << TASKFRAME_SOURCE_DIR << "/tasks/panda_cylinder_slide.yaml";
  return f.str();
}

/// A Panda posture near the task's start (the payload above the plane, tool down), not the
/// posture's rest: the posture task has something to do.
Eigen::VectorXd pandaQ() {
  Eigen::VectorXd q(7);
  q << 0.25, 0.35, -0.2, -2.05, 0.15, 2.2, 0.6;
  return q;
}

/// A joint velocity of the Panda for the single-step checks (rad/s).
Eigen::VectorXd pandaQd() {
  Eigen::VectorXd qd(7);
  qd << 0.1, -0.2, 0.15, 0.05, -0.1, 0.2, -0.15;
  return qd;
}

/// The controller of the Panda's task with the motion gains zero: a_T = V̇_d exactly, so the
/// commanded task acceleration is known from the command alone.
control::HybridController feedForwardController(const task::HybridTask& task) {
  task::ControllerSettings gains = task.settings.controller;
  gains.motion_kp.setZero();
  gains.motion_kd.setZero();
  gains.motion_ki.setZero();
  gains.joint_observer_hz = 0;  // τ a function of (q, q̇) alone: no observer state
  return control::HybridController(task.robot, Eigen::Isometry3d::Identity(),
                                   control::grippedPayload(task.settings.scene.payload), gains,
                                   task.task_frame, nullptr, task.settings.sim.dt);
}

/// o_T in the last body's link frame of the controller's model.
Eigen::Vector3d taskOriginInLastLink(const task::HybridTask& task,
                                     const control::HybridController& c) {
  const control::GrippedPayload payload = control::grippedPayload(task.settings.scene.payload);
  return model::toolPointInLastLink(c.model(), payload.T_tool_payload * payload.p_payload_origin);
}

/// `text` with the first `from` replaced by `to` (streams, not string + or replace: GCC 12 -O3
/// warns falsely on them, PR 105329).
std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) return text;
  std::ostringstream out;
  out << text.substr(0, at) << to << text.substr(at + from.size());
  return out.str();
}

/// The Panda's task with `from` replaced by `to` (once), written to a file of its own; the robot
/// file relative to tasks/ named by its absolute path.
std::filesystem::path editedTask(const std::string& name, const std::string& from,
                                 const std::string& to) {
  const std::string text = hybrid_test::readText(pandaTaskFile());
  REQUIRE(text.find(from) != std::string::npos);
  std::ostringstream robots, dir_name;
  robots << "robot: " << TASKFRAME_SOURCE_DIR << "/tasks/robots/";
  const std::string edited = replaced(replaced(text, from, to), "robot: robots/", robots.str());
  dir_name << "taskframe-redundant-" << ::getpid();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / dir_name.str();
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / name;
  std::ofstream(file) << edited;
  return file;
}

/// The 1-based line of the first occurrence of `what` in a file.
int lineOf(const std::filesystem::path& file, const std::string& what) {
  const std::string text = hybrid_test::readText(file.string());
  const std::size_t at = text.find(what);
  return at == std::string::npos
             ? -1
             : 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

}  // namespace

TEST_CASE("7 joints: J_o q̈ equals the commanded task acceleration (forward dynamics of τ)") {
  const task::HybridTask task = hybrid_test::taskFromFile(pandaTaskFile());
  control::HybridController c = feedForwardController(task);
  const Eigen::VectorXd q = pandaQ();
  const Eigen::VectorXd qd = pandaQd();
  c.reset(q, qd, spatial::Vector6d::Zero());
  control::AxisCommand command;  // every axis motion-controlled: F* = 0, τ = M q̈* + n
  command.accel_ref << 0.3, -0.2, 0.5, 0.4, -0.6, 0.8;
  const Eigen::VectorXd tau = c.step(q, qd, spatial::Vector6d::Zero(), command);
  // Independent of the controller's algebra: the model's forward dynamics under τ, then the
  // task point's acceleration J_o q̈ + J̇_o q̇ against A a_T (no path: the frame does not turn).
  model::Workspace ws(c.model());
  const Eigen::VectorXd qdd = dynamics::forwardDynamics(c.model(), ws, q, qd, tau);
  const Eigen::Vector3d p_link_o = taskOriginInLastLink(task, c);
  const Eigen::MatrixXd J = kinematics::pointJacobian(c.model(), ws, q, 6, p_link_o);
  const spatial::Vector6d accel =
      J * qdd + kinematics::pointJdotQdot(c.model(), ws, q, qd, 6, p_link_o);
  const spatial::Matrix6d A = spatial::rotate6(c.state().T_world_task.linear());
  const spatial::Vector6d expected = A * command.accel_ref;
  INFO("J q̈ + J̇ q̇ = " << accel.transpose() << "\nA a_T     = " << expected.transpose());
  CHECK((accel - expected).norm() <= 1e-9 * (1 + expected.norm()));
  // The posture task was active (q is away from its rest), so the check covers its term too.
  CHECK(c.postureAcceleration().norm() > 1.0);
}

TEST_CASE(
    "7 joints: the posture task alone moves the arm in the null space, the task frame stays") {
  // The closed loop integrated (RK4, 1 ms) on the controller's own model with the task
  // acceleration commanded zero: only the posture term q̈₀ acts. Through the null-space projector
  // the payload does not move while the joints go toward their rest; without it, it would.
  const task::HybridTask task = hybrid_test::taskFromFile(pandaTaskFile());
  control::HybridController c = feedForwardController(task);
  Eigen::VectorXd q = pandaQ();
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(7);
  const Eigen::VectorXd q_start = q;
  c.reset(q, qd, spatial::Vector6d::Zero());
  const control::AxisCommand command;  // all axes motion-controlled, V̇_d = 0, gains zero
  model::Workspace ws(c.model());
  const Eigen::Vector3d p_link_o = taskOriginInLastLink(task, c);
  // With no path, no force axis and zero motion gains, τ is a function of (q, q̇) alone, so
  // stepping the controller at the RK4 stages is exact.
  auto accel = [&](const Eigen::VectorXd& q_s, const Eigen::VectorXd& qd_s) {
    const Eigen::VectorXd tau = c.step(q_s, qd_s, spatial::Vector6d::Zero(), command);
    return Eigen::VectorXd(dynamics::forwardDynamics(c.model(), ws, q_s, qd_s, tau));
  };
  c.step(q, qd, spatial::Vector6d::Zero(), command);
  const double posture_error_start = c.state().posture_error;
  const Eigen::Vector3d p_start = c.state().T_world_task.translation();
  const double h = 1e-3;
  double twist_max = 0;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::VectorXd a1 = accel(q, qd);
    const Eigen::VectorXd v2 = qd + 0.5 * h * a1;
    const Eigen::VectorXd a2 = accel(q + 0.5 * h * qd, v2);
    const Eigen::VectorXd v3 = qd + 0.5 * h * a2;
    const Eigen::VectorXd a3 = accel(q + 0.5 * h * v2, v3);
    const Eigen::VectorXd v4 = qd + h * a3;
    const Eigen::VectorXd a4 = accel(q + h * v3, v4);
    q += h / 6 * (qd + 2 * v2 + 2 * v3 + v4);
    qd += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    const Eigen::MatrixXd& J = kinematics::pointJacobian(c.model(), ws, q, 6, p_link_o);
    twist_max = std::max(twist_max, (J * qd).norm());
  }
  c.step(q, qd, spatial::Vector6d::Zero(), command);
  const double moved = (c.state().T_world_task.translation() - p_start).norm();
  INFO("posture error " << posture_error_start << " -> " << c.state().posture_error
                        << " rad; joints moved " << (q - q_start).norm() << " rad; task twist max "
                        << twist_max << "; o_T moved " << moved << " m");
  CHECK((q - q_start).norm() >= 0.05);                          // the self-motion happened
  CHECK(c.state().posture_error <= 0.2 * posture_error_start);  // toward the rest posture
  CHECK(twist_max <= 1e-6);                                     // m/s and rad/s
  CHECK(moved <= 1e-6);                                         // m
}

TEST_CASE(
    "7 joints: J̄ is the inertia-weighted inverse, the posture torque is not felt by the task") {
  const task::HybridTask task = hybrid_test::taskFromFile(pandaTaskFile());
  control::HybridController c = feedForwardController(task);
  const Eigen::VectorXd q = pandaQ();
  const Eigen::VectorXd qd = pandaQd();
  c.reset(q, qd, spatial::Vector6d::Zero());
  control::AxisCommand command;
  command.accel_ref << 0.3, -0.2, 0.5, 0.4, -0.6, 0.8;
  const Eigen::VectorXd tau = c.step(q, qd, spatial::Vector6d::Zero(), command);
  const Eigen::MatrixXd J = c.jacobian();
  const Eigen::MatrixXd M = c.massMatrix();
  const Eigen::MatrixXd J_bar = c.dynamicallyConsistentInverse();
  REQUIRE(J.cols() == 7);
  // Independent: the inertia-weighted pseudoinverse M^(−1/2) (J M^(−1/2))⁺ by an eigen
  // decomposition and an SVD, the form that minimizes the kinetic energy q̇ᵀ M q̇ (Khatib 1987).
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
  const Eigen::MatrixXd M_inv_half = eig.operatorInverseSqrt();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J * M_inv_half,
                                              Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::MatrixXd weighted_pinv =
      svd.matrixV() * svd.singularValues().cwiseInverse().asDiagonal() * svd.matrixU().transpose();
  const Eigen::MatrixXd J_bar_expected = M_inv_half * weighted_pinv;
  CHECK((J_bar - J_bar_expected).norm() <= 1e-9 * J_bar_expected.norm());
  const Eigen::MatrixXd N = Eigen::MatrixXd::Identity(7, 7) - J_bar * J;
  // For any task wrench F: (I − J̄ J)ᵀ J_oᵀ F = 0 (the identity holds for any generalized
  // inverse), and the condition only the dynamically consistent one meets: a null-space torque
  // (I − J̄ J)ᵀ τ₀, for any τ₀, gives no task acceleration, J_o M⁻¹ (I − J̄ J)ᵀ τ₀ = 0.
  const Eigen::MatrixXd J_pinv = J.transpose() * (J * J.transpose()).inverse();
  const Eigen::MatrixXd N_pinv = Eigen::MatrixXd::Identity(7, 7) - J_pinv * J;
  const Eigen::MatrixXd M_inv = M.inverse();
  std::srand(15);
  for (int trial = 0; trial < 20; ++trial) {
    const spatial::Vector6d F = spatial::Vector6d::Random() * 10;
    CHECK((N.transpose() * J.transpose() * F).norm() <= 1e-9 * (J.transpose() * F).norm());
    const Eigen::VectorXd tau0 = Eigen::VectorXd::Random(7) * 10;
    const spatial::Vector6d task_accel = J * M_inv * N.transpose() * tau0;
    CHECK(task_accel.norm() <= 1e-9 * (J * M_inv * tau0).norm());
    // The Moore–Penrose projector is not dynamically consistent: the check discriminates.
    CHECK((J * M_inv * N_pinv.transpose() * tau0).norm() >= 1e-3 * (J * M_inv * tau0).norm());
  }
  // The controller's own posture torque: the same state with the posture task off differs by a
  // torque that the model's forward dynamics shows to give no task acceleration.
  task::HybridTask no_posture = task;
  no_posture.settings.controller.posture.kp = 0;
  no_posture.settings.controller.posture.kd = 0;
  control::HybridController c0 = feedForwardController(no_posture);
  c0.reset(q, qd, spatial::Vector6d::Zero());
  const Eigen::VectorXd tau_no_posture = c0.step(q, qd, spatial::Vector6d::Zero(), command);
  const Eigen::VectorXd delta_tau = tau - tau_no_posture;
  model::Workspace ws(c.model());
  const Eigen::VectorXd qdd = dynamics::forwardDynamics(c.model(), ws, q, qd, tau);
  const Eigen::VectorXd qdd0 = dynamics::forwardDynamics(c.model(), ws, q, qd, tau_no_posture);
  INFO("posture torque " << delta_tau.transpose());
  CHECK(delta_tau.norm() >= 0.1);  // N·m: the posture task acts
  CHECK((J * (qdd - qdd0)).norm() <= 1e-9 * (1 + (qdd - qdd0).norm()));
  CHECK((J_bar.transpose() * delta_tau).norm() <= 1e-9 * delta_tau.norm());
}

TEST_CASE("7 joints: J̄ and Λ are those of Eigen's Cholesky solves, to the bit") {
  // RedundantJacobianSolver solves with M and Λ⁻¹ in its own loops, in the order of operations of
  // Eigen's LLT::solve (jacobian_solve.cpp), so that the controller's results are Eigen's.
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(-1, 1);
  control::RedundantJacobianSolver solver(7);
  int checked = 0;
  for (int trial = 0; trial < 50; ++trial) {
    control::JointMatrix A(7, 7);
    control::TaskJacobian J(6, 7);
    for (int i = 0; i < A.size(); ++i) A.data()[i] = u(rng);
    for (int i = 0; i < J.size(); ++i) J.data()[i] = u(rng);
    const control::JointMatrix M = A * A.transpose() + 0.1 * control::JointMatrix::Identity(7, 7);
    solver.compute(J, M, 0.05);
    if (solver.dampedActive()) continue;  // Λ damped: not the plain inverse
    ++checked;
    const Eigen::LLT<control::JointMatrix> llt_M(M);
    const control::TaskJacobianTransposed Minv_Jt = llt_M.solve(J.transpose());
    spatial::Matrix6d lambda_inv;
    lambda_inv.noalias() = J * Minv_Jt;
    const spatial::Matrix6d lambda =
        Eigen::LLT<spatial::Matrix6d>(lambda_inv).solve(spatial::Matrix6d::Identity());
    control::TaskJacobianTransposed J_bar(7, 6);
    J_bar.noalias() = Minv_Jt * lambda;
#ifdef EIGEN_VECTORIZE_FMA  // Eigen's kernels fuse multiply-adds: the same to round-off only
    CHECK((solver.taskInertia() - lambda).norm() <= 1e-12 * lambda.norm());
    CHECK((solver.inverse() - J_bar).norm() <= 1e-12 * J_bar.norm());
#else
    CHECK(solver.taskInertia() == lambda);
    CHECK(solver.inverse() == J_bar);
#endif
  }
  CHECK(checked >= 40);  // random J: rarely within the damping region
}

TEST_CASE("7 joints: near a singularity Λ is damped in the inertia metric, by tr(M⁻¹)/n") {
  // J = U Σ Vᵀ with σ_min = ε/2 (inside the damping region): Λ must be
  // (J M⁻¹ Jᵀ + λ² μ I)⁻¹, λ² = λ_max² (1 − (σ/ε)²), μ = tr(M⁻¹)/7, here from M's LU inverse
  // and the SVD's σ_min, independent of the solver's Cholesky factors and power iteration.
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> u(-1, 1);
  control::RedundantJacobianSolver solver(7);
  constexpr double kEpsilon = control::JacobianSolver::kDlsThreshold;
  const double lambda_max = 0.05;
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::Matrix<double, 7, 7> A;
    Eigen::Matrix<double, 6, 7> random_J;
    for (int i = 0; i < A.size(); ++i) A.data()[i] = u(rng);
    for (int i = 0; i < random_J.size(); ++i) random_J.data()[i] = u(rng);
    const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 7>> svd(
        random_J, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix<double, 6, 7> Sigma = Eigen::Matrix<double, 6, 7>::Zero();
    Sigma.diagonal() = svd.singularValues();
    const double sigma = 0.5 * kEpsilon;
    Sigma(5, 5) = sigma;
    const control::TaskJacobian J = svd.matrixU() * Sigma * svd.matrixV().transpose();
    const control::JointMatrix M = A * A.transpose() + 0.1 * control::JointMatrix::Identity(7, 7);
    solver.compute(J, M, lambda_max);
    REQUIRE(solver.dampedActive());
    CHECK(solver.sigmaMin() == Approx(sigma).epsilon(1e-9));
    const control::JointMatrix M_inv = M.lu().inverse();
    const double lambda2 =
        lambda_max * lambda_max * (1.0 - (sigma / kEpsilon) * (sigma / kEpsilon));
    spatial::Matrix6d lambda_inv = J * M_inv * J.transpose();
    lambda_inv.diagonal().array() += lambda2 * M_inv.trace() / 7.0;
    const spatial::Matrix6d lambda = lambda_inv.lu().inverse();
    INFO("trial " << trial);
    CHECK((solver.taskInertia() - lambda).norm() <= 1e-9 * lambda.norm());
    CHECK((solver.inverse() - M_inv * J.transpose() * lambda).norm() <= 1e-9 * lambda.norm());
  }
}

TEST_CASE("7 joints: the step allocates nothing") {
  const task::HybridTask task = hybrid_test::taskFromFile(pandaTaskFile());
  control::HybridController c(task.robot, Eigen::Isometry3d::Identity(),
                              control::grippedPayload(task.settings.scene.payload),
                              task.settings.controller, task.task_frame, &*task.path,
                              task.settings.sim.dt);
  const Eigen::VectorXd q = pandaQ();
  const Eigen::VectorXd qd = pandaQd();
  hybrid_test::checkStepAllocatesNothing(c, q, qd);
}

TEST_CASE("the Panda's cylinder slide meets the 6-dof targets and the posture converges") {
  // Through the first corner, as tests/hybrid/slide_test.cpp (kCornerPath), 10 cm out along x
  // as the Panda's task has its path.
  const task::HybridTask task =
      hybrid_test::taskFromFile(pandaTaskFile(), "[[0.55, 0.10], [0.55, 0.15], [0.50, 0.15]]");
  sim::HybridRunResult run = sim::runHybrid(task, hybrid_test::shortOptions(-1));
  REQUIRE_FALSE(run.refusal);
  REQUIRE(run.completed);
  REQUIRE_FALSE(run.diverged);
  REQUIRE_FALSE(run.contact_lost);
  REQUIRE(run.phases.size() == 4);
  CHECK(run.saturated_steps == 0);  // the Panda's effort limits (87 / 12 N·m)
  const sim::HybridEvaluation ev = sim::evaluateHybrid(task, run, 0.3);
  REQUIRE(ev.samples > 1000);
  auto art = [&](const std::string& name) {
    for (const auto& a : ev.artificial)
      if (a.quantity == name) return a;
    FAIL("no artificial " << name);
    return sim::AxisStat{};
  };
  // The targets of tests/hybrid/slide_test.cpp (issue 4), on the physics ground truth.
  CHECK(art("f_z").rms_error <= 0.1);
  CHECK(art("f_z").max_error <= 0.5);
  CHECK(ev.path_error_max <= 0.5e-3);
  CHECK(art("v_y").rms_error <= 1e-3);
  CHECK(art("w_z").rms_error <= 0.01);
  CHECK(ev.v_x_relative_rms_straight <= 0.01);
  CHECK(ev.contact_moment_rms <= 0.005);
  // The posture (null-space part of q_rest − q): the run starts from the IK's posture, the
  // posture task takes it down within the tare and approach, and it stays down in the slide.
  const sim::HybridLog& log = run.log;
  const int c_posture = log.find("posture_error");
  REQUIRE(c_posture >= 0);
  const double t_slide = hybrid_test::slideStart(run);
  const double start = log.at(0, c_posture);
  const double at_slide = hybrid_test::maxAbs(log, "posture_error", t_slide - 0.01, t_slide);
  const double slide_max = hybrid_test::maxAbs(log, "posture_error", t_slide, 1e9);
  INFO("posture error: start " << start << " rad, at the slide " << at_slide << " rad, slide max "
                               << slide_max << " rad");
  CHECK(at_slide <= 0.1 * start);
  CHECK(slide_max <= 0.1 * start);
  // Every joint away from its limits (robots/panda.urdf).
  for (int j = 0; j < 7; ++j) {
    const model::Body& body = task.robot.bodies[j];
    std::ostringstream name;
    name << "q" << j + 1;
    const int column = log.find(name.str());
    double q_min = 1e9, q_max = -1e9;
    for (std::size_t r = 0; r < log.rows(); ++r) {
      q_min = std::min(q_min, log.at(r, column));
      q_max = std::max(q_max, log.at(r, column));
    }
    INFO("joint " << j + 1 << ": " << q_min << " .. " << q_max << " rad");
    CHECK(q_min >= body.q_min + 0.2);
    CHECK(q_max <= body.q_max - 0.2);
  }
}

TEST_CASE("an arm of 5 joints, the velocity interface on 7, a posture on 6 are refused") {
  struct Case {
    std::string name, from, to, key, message;
  };
  std::ostringstream robot5, ur5e;
  robot5 << "robot: {urdf: " << TASKFRAME_SOURCE_DIR << "/tasks/robots/panda.urdf"
         << ", tool: panda_link5}";
  ur5e << "robot: " << TASKFRAME_SOURCE_DIR << "/tasks/robots/ur5e.yaml";
  const Case cases[] = {
      {"five.yaml", "robot: robots/panda.urdf", robot5.str(), "robot:",
       "error: a hybrid task needs an arm of 6 to 7 joints (the task frame has six axes); this "
       "robot has 5 joints"},
      {"velocity.yaml", "controller:\n", "controller:\n  interface: velocity\n", "interface:",
       "error: controller interface velocity takes a 6-joint arm only; this robot has 7 joints"},
      {"law.yaml", "controller:\n", "controller:\n  law: jacobian-transpose\n",
       "law:", "error: a redundant arm needs controller law decoupled"},
      {"posture6.yaml", "robot: robots/panda.urdf", ur5e.str(), "posture:",
       "error: controller.posture is the null-space task of a redundant arm; this robot has 6 "
       "joints"},
  };
  for (const Case& k : cases) {
    const std::filesystem::path file = editedTask(k.name, k.from, k.to);
    std::ostringstream where;
    where << file.string() << ":" << lineOf(file, k.key) << ":";
    for (const char* command : {"check ", "run --no-report --quiet "}) {
      std::ostringstream arguments;  // a stream: GCC 12 -O3 warns falsely on string + (PR 105329)
      arguments << command << "'" << file.string() << "'";
      const testing::CliResult r = testing::runTaskframe(arguments.str());
      INFO(command << k.name << ": " << r.err);
      CHECK(r.exit_code == 2);
      CHECK(r.err.find(where.str()) != std::string::npos);
      CHECK(r.err.find(k.message) != std::string::npos);
    }
  }
}
