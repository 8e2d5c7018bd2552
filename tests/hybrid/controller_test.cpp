// The controller's pieces outside the closed loop: payload merge, contact-wrench estimation,
// σ_min, the integrals' frames.
#include <Eigen/SVD>
#include <algorithm>
#include <catch2/catch.hpp>
#include <utility>

#include "hybrid_fixture.hpp"
#include "taskframe/control/hybrid_controller.hpp"
#include "taskframe/control/hybrid_ik.hpp"
#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/kinematics/jacobian.hpp"
#include "taskframe/model/payload.hpp"

using namespace taskframe;

namespace {

control::GrippedPayload payloadOf(const task::HybridTask& task) {
  return control::grippedPayload(task.settings.scene.payload);
}

/// The gains with the joint disturbance observer off: τ of the law's terms alone, a function of
/// the step's inputs (the observer is tested in tests/control/joint_disturbance_observer_test.cpp).
task::ControllerSettings lawOnly(task::ControllerSettings gains) {
  gains.joint_observer_hz = 0;
  return gains;
}

Eigen::VectorXd someQ() {
  Eigen::VectorXd q(6);
  q << 2.53, -1.22, 2.23, -2.58, -1.57, 2.53;  // near the task's start pose
  return q;
}

}  // namespace

TEST_CASE("the merged payload adds exactly its own gravity torque J_cᵀ m g") {
  const task::HybridTask task = hybrid_test::taskWithPath("");
  const control::GrippedPayload p = payloadOf(task);
  const model::RobotModel merged = model::withPayload(task.robot, p.inertial, p.T_tool_payload);
  model::Workspace ws_arm(task.robot), ws_merged(merged);
  const Eigen::VectorXd q = someQ();
  const Eigen::VectorXd g_arm = dynamics::gravity(task.robot, ws_arm, q);
  const Eigen::VectorXd g_merged = dynamics::gravity(merged, ws_merged, q);
  // Independent: the payload's centre as a point mass on the last link, τ = −J_cᵀ m g.
  const Eigen::Vector3d c_link =
      model::toolPointInLastLink(task.robot, p.T_tool_payload.translation());
  const Eigen::MatrixXd J_c = kinematics::pointJacobian(task.robot, ws_arm, q, 5, c_link);
  const Eigen::VectorXd expected =
      g_arm - J_c.topRows<3>().transpose() * (p.inertial.mass * task.robot.gravity);
  CHECK((g_merged - expected).norm() <= 1e-12 * (1 + expected.norm()));
}

TEST_CASE("a free payload's predicted reading maps to zero contact wrench, and σ_min matches SVD") {
  const task::HybridTask task = hybrid_test::taskWithPath("");
  control::HybridController c(task.robot, Eigen::Isometry3d::Identity(), payloadOf(task),
                              task.settings.controller, task.task_frame, &*task.path, 0.001);
  const Eigen::VectorXd q = someQ();
  Eigen::VectorXd qd(6);
  qd << 0.1, -0.2, 0.15, 0.05, -0.1, 0.2;
  control::AxisCommand hold;
  const control::Vector6d zero = control::Vector6d::Zero();
  c.reset(q, qd, zero);
  for (int i = 0; i < 50; ++i) c.step(q, qd, zero, hold);
  control::PayloadMotion motion = c.payloadMotion();
  motion.accel_world_o << 0.3, -0.1, 0.2, 1.0, -0.5, 0.7;
  const control::WrenchEstimator& estimator = c.estimator();
  const control::Vector6d reading = estimator.freeSensorReading(motion);
  // Static check of the sign convention: hanging at rest the payload pulls the flange down by
  // its weight (tool axes): |f| = m g.
  CHECK(reading.head<3>().norm() > 0);
  CHECK(estimator.contactWrenchWorld(reading, motion).norm() <= 1e-12);
  // A known contact force F (payload on environment, world) at o_T: Newton–Euler on the payload
  // gives f_flange→payload = (free) + F, so the reading (payload on flange) shifts by −F and its
  // moment about the tool origin by −(o_T − t) × F; the estimate must return F.
  control::Vector6d pushed = reading;
  const Eigen::Matrix3d R_wt = c.state().T_world_tool.linear();
  const Eigen::Vector3d F(0.5, -1.0, -10.0);
  pushed.head<3>() -= R_wt.transpose() * F;
  const Eigen::Vector3d r =
      c.state().T_world_task.translation() - c.state().T_world_tool.translation();
  pushed.tail<3>() -= R_wt.transpose() * r.cross(F);
  const control::Vector6d est = estimator.contactWrenchWorld(pushed, motion);
  CHECK((est.head<3>() - F).norm() <= 1e-12);
  CHECK(est.tail<3>().norm() <= 1e-12);  // applied at o_T: no moment about o_T
  // σ_min by warm-started power iteration equals the SVD's after 50 steps at a fixed q.
  model::Workspace ws(c.model());
  const Eigen::Vector3d p_link = model::toolPointInLastLink(
      c.model(), payloadOf(task).T_tool_payload * payloadOf(task).p_payload_origin);
  const Eigen::MatrixXd J = kinematics::pointJacobian(c.model(), ws, q, 5, p_link);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  CHECK(c.state().sigma_min == Approx(svd.singularValues()[5]).epsilon(1e-6));
}

TEST_CASE(
    "the hybrid controller's step allocates nothing (decoupled, with disturbance compensation, "
    "Jacobian transpose)") {
  // docs/style.md: no allocation in the control loop; counted by tests/support/allocation_counter.
  const task::HybridTask task = hybrid_test::taskWithPath("");
  using Law = task::ControllerSettings::Law;
  const std::pair<Law, bool> variants[] = {
      {Law::kDecoupled, false}, {Law::kDecoupled, true}, {Law::kJacobianTranspose, false}};
  for (const auto& [law, compensation] : variants) {
    task::ControllerSettings gains = task.settings.controller;
    gains.law = law;
    gains.disturbance_compensation = compensation;
    control::HybridController c(task.robot, Eigen::Isometry3d::Identity(), payloadOf(task), gains,
                                task.task_frame, &*task.path, 0.001);
    const Eigen::VectorXd q = someQ();
    Eigen::VectorXd qd(6);
    qd << 0.1, -0.2, 0.15, 0.05, -0.1, 0.2;
    hybrid_test::checkStepAllocatesNothing(c, q, qd);
  }
}

TEST_CASE("near the wrist singularity the joint acceleration is the damped least-squares one") {
  // UR5e wrist singularity: q5 = 0 aligns the axes of joints 4 and 6, so J_o loses rank. Close to
  // it (q5 = 1e-4 rad) σ_min(J_o) is below the DLS threshold ε = 0.02 (docs/hybrid-control.md,
  // "The law" step 4) and q̈* = Σ σ_i / (σ_i² + λ²) v_i u_iᵀ b with λ² = λ_max² (1 − (σ_min/ε)²)
  // (Chiaverini 1997), computed here from the SVD — a second algorithm to the controller's
  // Cholesky solve of (J Jᵀ + λ² I) y = b.
  const task::HybridTask task = hybrid_test::taskWithPath("");
  const task::ControllerSettings gains = lawOnly(task.settings.controller);
  control::HybridController c(task.robot, Eigen::Isometry3d::Identity(), payloadOf(task), gains,
                              task.task_frame, nullptr, 0.001);
  Eigen::VectorXd q = someQ();
  q[4] = 1e-4;
  const Eigen::VectorXd qd = Eigen::VectorXd::Zero(6);
  c.reset(q, qd, control::Vector6d::Zero());
  control::AxisCommand command;  // every axis motion-controlled, at rest: a_T = V̇_d
  command.accel_ref << 0.2, -0.1, 0.3, 0.5, -0.4, 0.6;
  // σ_min is tracked by one power iteration per step: 50 steps at this q let it converge.
  control::Vector6d tau;
  for (int i = 0; i < 50; ++i) tau = c.step(q, qd, control::Vector6d::Zero(), command);
  REQUIRE(c.state().dls_active);
  CHECK(c.dlsSteps() > 0);

  model::Workspace ws(c.model());
  const Eigen::Vector3d p_link = model::toolPointInLastLink(
      c.model(), payloadOf(task).T_tool_payload * payloadOf(task).p_payload_origin);
  const Eigen::MatrixXd J = kinematics::pointJacobian(c.model(), ws, q, 5, p_link);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd sigma = svd.singularValues();
  constexpr double kEpsilon = 0.02;
  REQUIRE(sigma[5] < kEpsilon);
  CHECK(c.state().sigma_min == Approx(sigma[5]).epsilon(1e-9));
  const double ratio = sigma[5] / kEpsilon;
  const double lambda2 = gains.dls_damping * gains.dls_damping * (1 - ratio * ratio);
  const Eigen::Matrix3d R = task.task_frame.R_world_task;
  Eigen::VectorXd b(6);
  b << R * command.accel_ref.head<3>(), R * command.accel_ref.tail<3>();
  Eigen::VectorXd qdd = Eigen::VectorXd::Zero(6);
  for (int i = 0; i < 6; ++i)
    qdd += sigma[i] / (sigma[i] * sigma[i] + lambda2) * svd.matrixV().col(i) *
           svd.matrixU().col(i).dot(b);
  const Eigen::MatrixXd M = dynamics::crba(c.model(), ws, q);
  const Eigen::VectorXd g = dynamics::gravity(c.model(), ws, q);
  const Eigen::VectorXd expected = M * qdd + g;
  CHECK((tau - expected).norm() <= 1e-9 * expected.norm());
  // The undamped solution J⁻¹ b is much larger: damping is what keeps τ bounded here.
  const Eigen::VectorXd qdd_exact = J.fullPivLu().solve(b);
  CHECK(qdd_exact.norm() > 3 * qdd.norm());
}

TEST_CASE("the friction feed-forward is Coulomb's friction summed over the base") {
  // With the contact's μ the decoupled law adds J_oᵀ A F_μ (docs/hybrid-control.md, "Friction
  // feed-forward"). Oracle: a ring of points on the base under the linear pressure that gives the
  // commanded F*_z, m*_x, m*_y, each point's force μ p_i along the sliding direction (the
  // payload's on the plane), summed into a force and a moment about o_T — not the closed form's
  // centre of pressure. The sliding speed is regularized, |v| / hypot(|v|, 1 mm/s).
  const task::HybridTask task = hybrid_test::taskWithPath("");
  const task::ControllerSettings& gains = task.settings.controller;
  control::HybridController with(task.robot, Eigen::Isometry3d::Identity(), payloadOf(task), gains,
                                 task.task_frame, nullptr, 0.001);
  control::HybridController without(task.robot, Eigen::Isometry3d::Identity(), payloadOf(task),
                                    gains, task.task_frame, nullptr, 0.001);
  const Eigen::VectorXd q = someQ();
  Eigen::VectorXd qd(6);
  qd << 0.1, -0.2, 0.15, 0.05, -0.1, 0.2;
  control::AxisCommand command;
  command.in_contact = true;
  command.force = {false, false, true, true, true, false};
  command.wrench_ref << 0, 0, -15, 0.02, -0.01, 0;
  const control::Vector6d zero = control::Vector6d::Zero();
  with.reset(q, qd, zero);
  without.reset(q, qd, zero);
  const control::JointVector tau_without = without.step(q, qd, zero, command);
  command.friction = 0.3;
  const control::JointVector tau_with = with.step(q, qd, zero, command);

  const control::Vector6d F = with.state().wrench_command;
  const control::Vector6d V = with.state().twist_task;
  REQUIRE(F[2] < 0);
  const double f_n = -F[2];
  const Eigen::Vector2d v(V[0], V[1]);
  const Eigen::Vector2d direction = v / std::hypot(v.norm(), 1e-3);
  constexpr int kPoints = 360;
  constexpr double kRing = 0.03;                          // m: any ring gives the same sums
  const double alpha = 2 * F[4] / (f_n * kRing * kRing);  // Σ x_i p_i = m*_y
  const double beta = -2 * F[3] / (f_n * kRing * kRing);  // Σ y_i p_i = −m*_x
  control::Vector6d friction = control::Vector6d::Zero();
  for (int i = 0; i < kPoints; ++i) {
    const double angle = 2 * 3.14159265358979323846 * i / kPoints;
    const double x = kRing * std::cos(angle), y = kRing * std::sin(angle);
    const double p = f_n / kPoints * (1 + alpha * x + beta * y);
    const Eigen::Vector2d f = 0.3 * p * direction;
    friction[0] += f.x();
    friction[1] += f.y();
    friction[5] += x * f.y() - y * f.x();
  }
  INFO("friction (T) " << friction.transpose());
  CHECK(std::abs(friction[5]) > 1e-3);  // N·m: the pressure's offset gives a moment about z
  model::Workspace ws(with.model());
  const Eigen::Vector3d p_link = model::toolPointInLastLink(
      with.model(), payloadOf(task).T_tool_payload * payloadOf(task).p_payload_origin);
  const Eigen::MatrixXd J = kinematics::pointJacobian(with.model(), ws, q, 5, p_link);
  const control::Vector6d friction_world =
      spatial::rotate6(with.state().T_world_task.linear()) * friction;
  const Eigen::VectorXd expected = J.transpose() * friction_world;
  CHECK(((tau_with - tau_without) - expected).norm() <= 1e-9 * expected.norm());
}

TEST_CASE("compensating friction: a reading equal to the model a step late adds nothing") {
  // F_μ(k) + LPF(F̂(k) − F_μ(k − 1)) (docs/hybrid-control.md, "Friction feed-forward"): where the
  // sensor reads exactly the model's friction of the previous step's command, the compensated law
  // commands what the feed-forward alone does, also right after the normal force steps. Without
  // the step's lag (LPF(F̂(k) − F_μ(k))) the two part at the step.
  const task::HybridTask task = hybrid_test::taskWithPath("");
  task::ControllerSettings gains = task.settings.controller;
  control::HybridController feedforward(task.robot, Eigen::Isometry3d::Identity(), payloadOf(task),
                                        gains, task.task_frame, nullptr, 0.001);
  gains.disturbance_compensation = true;
  control::HybridController compensated(task.robot, Eigen::Isometry3d::Identity(), payloadOf(task),
                                        gains, task.task_frame, nullptr, 0.001);
  const Eigen::VectorXd q = someQ();
  Eigen::VectorXd qd(6);
  qd << 0.1, -0.2, 0.15, 0.05, -0.1, 0.2;  // held: the payload's motion is the same every step
  control::Vector6d reading = control::Vector6d::Zero();
  feedforward.reset(q, qd, reading);
  compensated.reset(q, qd, reading);
  // Free space first, until the estimator's filters forget the reset.
  const control::AxisCommand free_space;
  for (int k = 0; k < 300; ++k) {
    feedforward.step(q, qd, reading, free_space);
    compensated.step(q, qd, reading, free_space);
    reading = compensated.estimator().freeSensorReading(compensated.payloadMotion());
  }
  control::AxisCommand command;
  command.in_contact = true;
  command.force = {false, false, true, true, true, false};
  command.wrench_ref << 0, 0, -15, 0.02, -0.01, 0;
  command.friction = 0.3;
  const control::Vector6d free_reading = reading;
  double largest = 0, largest_friction = 0;
  for (int k = 0; k < 60; ++k) {
    if (k == 30) command.wrench_ref[2] = -17;  // the friction steps by μ · 2 N
    const control::JointVector tau_ff = feedforward.step(q, qd, reading, command);
    const control::JointVector tau_comp = compensated.step(q, qd, reading, command);
    largest = std::max(largest, (tau_comp - tau_ff).norm() / tau_ff.norm());
    // The next reading: the contact force of this step's friction model at o_T (Coulomb,
    // μ f_n v̂, closed form) on top of the free payload's reading.
    const control::ControllerState& s = feedforward.state();
    const double f_n = -s.wrench_command[2];
    const Eigen::Vector2d v = s.twist_task.head<2>();
    const Eigen::Vector2d f_t = 0.3 * f_n * v / std::hypot(v.norm(), 1e-3);
    const Eigen::Vector3d F_world = s.T_world_task.linear() * Eigen::Vector3d(f_t.x(), f_t.y(), 0);
    largest_friction = std::max(largest_friction, F_world.norm());
    const Eigen::Matrix3d R_wt = s.T_world_tool.linear();
    const Eigen::Vector3d r = s.T_world_task.translation() - s.T_world_tool.translation();
    reading = free_reading;
    reading.head<3>() -= R_wt.transpose() * F_world;
    reading.tail<3>() -= R_wt.transpose() * r.cross(F_world);
  }
  INFO("largest relative difference of τ " << largest);
  CHECK(largest_friction > 4);  // N
  CHECK(largest <= 1e-9);
}

TEST_CASE("the motion integral becomes one wrench fixed in W when the contact begins") {
  // What the motion integral holds in free space is a model error: a weight, a wrench fixed in W.
  // When axes become force axes, the whole integral is moved into the held wrench
  // w = Λ(q₁) A K_i ∫ e (docs/hybrid-control.md, "Integral action on the motion axes"), so that
  // its torque at any later pose q is J_o(q)ᵀ w. Measured as the difference of τ from a controller
  // whose integral is zero, at the switch pose q₁ and at another pose q₂:
  // Δτ(q₂) = J_o(q₂)ᵀ J_o(q₁)⁻ᵀ Δτ(q₁). Had the motion axes' part stayed an acceleration, it would
  // act through Λ(q₂) at q₂, and the two would part.
  const task::HybridTask task = hybrid_test::taskWithPath("");
  const task::ControllerSettings gains = lawOnly(task.settings.controller);
  control::HybridController held(task.robot, Eigen::Isometry3d::Identity(), payloadOf(task), gains,
                                 task.task_frame, nullptr, 0.001);
  control::HybridController fresh(task.robot, Eigen::Isometry3d::Identity(), payloadOf(task), gains,
                                  task.task_frame, nullptr, 0.001);
  const Eigen::VectorXd q1 = someQ();
  Eigen::VectorXd q2 = q1;
  q2 << 2.30, -1.05, 2.05, -2.40, -1.45, 2.70;
  const Eigen::VectorXd qd = Eigen::VectorXd::Zero(6);
  const control::Vector6d zero = control::Vector6d::Zero();
  held.reset(q1, qd, zero);
  fresh.reset(q1, qd, zero);
  // Free space, the arm held at q₁ against a reference twist on every axis: the errors and
  // their integral grow in `held` only.
  control::AxisCommand moving, still;
  moving.twist_ref << 0.01, -0.02, 0.015, 0.05, -0.04, 0.03;
  for (int k = 0; k < 200; ++k) {
    held.step(q1, qd, zero, moving);
    fresh.step(q1, qd, zero, still);
  }
  held.restartTargets();
  fresh.restartTargets();
  control::AxisCommand contact;
  contact.in_contact = true;
  contact.force = {false, false, true, true, true, false};
  const Eigen::VectorXd tau_1 =
      held.step(q1, qd, zero, contact) - fresh.step(q1, qd, zero, contact);
  const Eigen::VectorXd tau_2 =
      held.step(q2, qd, zero, contact) - fresh.step(q2, qd, zero, contact);
  model::Workspace ws(held.model());
  const Eigen::Vector3d p_link = model::toolPointInLastLink(
      held.model(), payloadOf(task).T_tool_payload * payloadOf(task).p_payload_origin);
  const Eigen::MatrixXd J1 = kinematics::pointJacobian(held.model(), ws, q1, 5, p_link);
  const Eigen::MatrixXd J2 = kinematics::pointJacobian(held.model(), ws, q2, 5, p_link);
  const Eigen::VectorXd w = J1.transpose().fullPivLu().solve(tau_1);
  INFO("held wrench (W) " << w.transpose());
  CHECK(w.head<3>().norm() > 0.1);  // N: the integral held something
  const Eigen::VectorXd expected = J2.transpose() * w;
  CHECK((tau_2 - expected).norm() <= 1e-9 * expected.norm());
}

TEST_CASE("the force integral is kept in W while the task frame turns through the corner") {
  // What the force integral holds is a model error fixed in W (a link's weight misjudged: its
  // moment about o_T). T turns with the path, 90° through the corner; kept in T's axes, the
  // moment the integral holds turned with T, onto the support, which tipped a light payload on a
  // 1 cm base there (docs/hybrid-control.md, "The force integral in W"). Measured as the
  // difference of τ from a controller whose integral differs: the wrench it makes,
  // Δw = J_o⁻ᵀ Δτ, must be the same in W before and after the corner.
  const task::HybridTask task = hybrid_test::taskWithPath(hybrid_test::kCornerPath);
  const sim::HybridStart start = sim::planHybridStart(task);
  REQUIRE_FALSE(start.refusal);
  const control::GrippedPayload payload = payloadOf(task);
  control::LastBodyFrame frame;
  frame.p_joint = task.robot.T_last_tool * (payload.T_tool_payload * payload.p_payload_origin);
  frame.R_joint = task.robot.T_last_tool.linear() * payload.T_tool_payload.linear();
  const control::PathTrace trace =
      control::tracePath(task.robot, frame, *task.path, task.task_frame.T_world_plane,
                         start.T_world_base_face.linear(), start.q);
  REQUIRE_FALSE(trace.unreachable);
  REQUIRE(trace.samples.size() > 10);

  const task::ControllerSettings gains = lawOnly(task.settings.controller);
  control::HybridController held(task.robot, Eigen::Isometry3d::Identity(), payload, gains,
                                 task.task_frame, &*task.path, 0.001);
  control::HybridController fresh(task.robot, Eigen::Isometry3d::Identity(), payload, gains,
                                  task.task_frame, &*task.path, 0.001);
  const Eigen::VectorXd qd = Eigen::VectorXd::Zero(6);
  const control::Vector6d zero = control::Vector6d::Zero();
  const Eigen::VectorXd& q_first = trace.samples.front().q;
  held.reset(q_first, qd, zero);
  fresh.reset(q_first, qd, zero);
  // In contact on z, m_x, m_y; `held` is asked for other moments for 0.1 s, so its integral holds
  // more than `fresh`'s from then on (both integrate the same errors afterwards).
  control::AxisCommand contact;
  contact.in_contact = true;
  contact.force = {false, false, true, true, true, false};
  control::AxisCommand asking = contact;
  asking.wrench_ref[3] = 0.02;
  asking.wrench_ref[4] = -0.01;
  for (int k = 0; k < 100; ++k) {
    held.step(q_first, qd, zero, asking);
    fresh.step(q_first, qd, zero, contact);
  }
  auto heldWrench = [&](const Eigen::VectorXd& q) {
    const Eigen::VectorXd d_tau =
        held.step(q, qd, zero, contact) - fresh.step(q, qd, zero, contact);
    return control::Vector6d(held.jacobian().transpose().fullPivLu().solve(d_tau));
  };
  const control::Vector6d w_first = heldWrench(q_first);
  const Eigen::Matrix3d R_first = held.state().T_world_task.linear();
  control::Vector6d w_last = w_first;
  for (const control::PathTrace::Sample& sample : trace.samples) w_last = heldWrench(sample.q);
  const Eigen::Matrix3d R_last = held.state().T_world_task.linear();
  const double turned = std::acos(std::clamp(R_first.col(0).dot(R_last.col(0)), -1.0, 1.0));
  INFO("T turned " << turned << " rad; held wrench (W) before " << w_first.transpose() << ", after "
                   << w_last.transpose());
  CHECK(turned > 1.4);                     // the corner's quarter turn
  CHECK(w_first.tail<3>().norm() > 1e-3);  // N·m: the integral held a moment
  CHECK((w_last - w_first).norm() <= 1e-6 * w_first.norm());
}
