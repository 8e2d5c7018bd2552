// The joint disturbance observer alone (control/joint_disturbance_observer.hpp): on the UR5e
// stepped by its own forward dynamics under a viscous friction and a wrench on the flange that the
// sensor reads, and the rule for the joints it may cancel against the stepped loop of one joint.
#include "taskframe/control/joint_disturbance_observer.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "taskframe/control/wrench_estimator.hpp"
#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"
#include "taskframe/model/payload.hpp"
#include "taskframe/model/robot_reader.hpp"

using namespace taskframe;

namespace {

const double kDt = 1e-3;

model::RobotModel ur5e() {
  return model::readRobot(std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/ur5e.yaml");
}

}  // namespace

TEST_CASE("the observer finds the plant's joint friction and none of the wrench the sensor reads") {
  // The plant: the arm alone (the observer's own model, so τ_d is the friction only), stepped by
  // semi-implicit Euler, q̈ from forward dynamics at (q_k, q̇_k) under τ + J_tᵀ W − B q̇, τ a
  // computed torque along a sinusoid on every joint, W a time-varying wrench the payload would
  // apply to the flange, read exactly. The observer evaluates its model at the sample's end
  // (q_k+1, q̇_k+1), so by the plant's own equation its residual is the friction plus the pose's
  // first-order offset δ = (M_k+1 − M_k) q̈ + (n_k+1 − n_k) − (J_t,k+1 − J_t,k)ᵀ W. Expected: the
  // observer's low-pass of −B q̇ + δ, assembled here from the plant's terms; δ is reported
  // beside the friction (it is the observer's discretization, small against it).
  const model::RobotModel arm = ur5e();
  const int n = arm.dof();
  const double cutoff = 2.5;
  control::JointDisturbanceObserver observer(arm, Eigen::Isometry3d::Identity(), cutoff, kDt);
  model::Workspace ws(arm);
  Eigen::VectorXd q0(n);
  q0 << 2.5, -1.2, 2.2, -2.6, -1.6, 2.5;
  // N·m·s/rad: 0.6, but at most 50 M_jj, so that the explicit friction stays well inside its
  // step's stability (b dt / M_jj ≤ 0.05; the wrist's M_jj is about 1e-4 kg·m²).
  const Eigen::MatrixXd M0 = dynamics::crba(arm, ws, q0);
  Eigen::VectorXd b(n);
  for (int j = 0; j < n; ++j) b[j] = std::min(0.6, 50.0 * M0(j, j));
  const Eigen::Vector3d p_link_tool = model::toolPointInLastLink(arm, Eigen::Vector3d::Zero());
  // J_tᵀ W at q for the wrench in tool axes about the tool origin.
  const auto flangeTorque = [&](const Eigen::VectorXd& q, const spatial::Vector6d& w_tool) {
    kinematics::forwardKinematics(arm, ws, q);
    const Eigen::Matrix3d R = (ws.T_world_body[n - 1] * arm.T_last_tool).linear();
    spatial::Vector6d w_world;
    w_world << R * w_tool.head<3>(), R * w_tool.tail<3>();
    return Eigen::VectorXd(
        kinematics::pointJacobianAtPose(arm, ws, n - 1, p_link_tool).transpose() * w_world);
  };
  Eigen::VectorXd q = q0, qd = Eigen::VectorXd::Zero(n);
  observer.reset(qd);
  const double alpha = control::lowPassAlpha(kDt, cutoff);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(n);
  double largest_error = 0, largest_friction = 0, largest_wrench_torque = 0, largest_offset = 0;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * kDt;
    Eigen::VectorXd a(n);
    for (int j = 0; j < n; ++j) {
      const double ref = q0[j] + 0.2 * std::sin(2.0 * t + j);
      const double ref_dot = 0.4 * std::cos(2.0 * t + j);
      a[j] = 100.0 * (ref - q[j]) + 20.0 * (ref_dot - qd[j]);
    }
    const Eigen::MatrixXd M = dynamics::crba(arm, ws, q);
    const Eigen::VectorXd nle = dynamics::nonlinearEffects(arm, ws, q, qd);
    const Eigen::VectorXd tau = M * a + nle;  // computed torque, gains 100/s², 20/s
    spatial::Vector6d w_tool;                 // the payload's wrench on the flange
    w_tool << 5 * std::sin(3 * t), -4, 8 + 3 * std::cos(t), 0.3, -0.2 * std::sin(2 * t), 0.1;
    const Eigen::VectorXd tau_wrench = flangeTorque(q, w_tool);
    const Eigen::VectorXd friction = -(b.array() * qd.array()).matrix();
    const Eigen::VectorXd qdd =
        dynamics::forwardDynamics(arm, ws, q, qd, tau + tau_wrench + friction);
    qd += kDt * qdd;
    q += kDt * qd;
    const Eigen::VectorXd offset = (dynamics::crba(arm, ws, q) - M) * qdd +
                                   (dynamics::nonlinearEffects(arm, ws, q, qd) - nle) -
                                   (flangeTorque(q, w_tool) - tau_wrench);
    const control::JointVector tau_applied = tau;
    const control::JointVector& estimate = observer.update(q, qd, w_tool, tau_applied);
    // The first sample primes the estimate with its residual, then the low-pass.
    const Eigen::VectorXd disturbance = friction + offset;
    expected = k == 0 ? disturbance : Eigen::VectorXd(expected + alpha * (disturbance - expected));
    largest_error = std::max(largest_error, (estimate - expected).cwiseAbs().maxCoeff());
    if (t > 0.5) {
      largest_friction = std::max(largest_friction, friction.cwiseAbs().maxCoeff());
      largest_offset = std::max(largest_offset, offset.cwiseAbs().maxCoeff());
      largest_wrench_torque = std::max(largest_wrench_torque, tau_wrench.cwiseAbs().maxCoeff());
    }
  }
  INFO("largest error " << largest_error << " N·m; friction up to " << largest_friction
                        << " N·m, the pose offset up to " << largest_offset
                        << " N·m; the wrench's torque up to " << largest_wrench_torque << " N·m");
  CHECK(largest_friction > 0.1);                   // the friction is there to find,
  CHECK(largest_wrench_torque > 2.0);              // the wrench's torque is larger than it,
  CHECK(largest_offset < 0.1 * largest_friction);  // and the discretization small against it
  CHECK(largest_error <= 1e-9);
}

TEST_CASE(
    "the observer's rule: a joint it cancels keeps its motion loop stable, one it leaves out would "
    "not") {
  // One joint of inertia I with viscous friction b (implicit, as the plant's:
  // sim/joint_friction.hpp), under the motion loop's triple pole at ω_m = 25 rad/s (PID on I),
  // the observer's residual I q̈ − τ low-passed at 2.5 Hz and cancelled. observerCancelsJoint
  // allows it while b_max / (ω_o I) < 8 (Routh, g < 9). Stepped 20 s from a 1 cm error: at
  // b_max / (ω_o I) = 7 (inside the rule) the error decays; at 30 (a UR5e wrist, 1e-4 kg·m²,
  // with 0.5 N·m·s/rad would be over 300) it grows: the rule is what keeps such joints out.
  const double cutoff = 2.5;
  const double omega_o = 2 * std::numbers::pi * cutoff;
  const auto finalError = [&](double inertia, double b) {
    const double alpha = control::lowPassAlpha(kDt, cutoff);
    const double w = 25, kp = 3 * w * w, kd = 3 * w, ki = w * w * w;
    double q = 0.01, qd = 0, qd_prev = 0, integral = 0, estimate = 0, tau_prev = 0, largest = 0;
    bool primed = false;
    for (int k = 0; k < 20000; ++k) {
      const double residual = inertia * (qd - qd_prev) / kDt - tau_prev;
      if (primed) estimate += alpha * (residual - estimate);
      primed = true;
      integral += -q * kDt;
      const double tau = inertia * (-kp * q - kd * qd + ki * integral) - estimate;
      qd_prev = qd;
      qd = (inertia * qd + kDt * tau) / (inertia + kDt * b);  // backward Euler on the friction
      q += kDt * qd;
      tau_prev = tau;
      if (k > 17000) largest = std::max(largest, std::abs(q));
      if (!std::isfinite(q) || std::abs(q) > 1.0) return 1.0;
    }
    return largest;
  };
  const double inside = control::kObserverFrictionBound / (7.0 * omega_o);    // I for g − 1 = 7
  const double outside = control::kObserverFrictionBound / (30.0 * omega_o);  // g − 1 = 30
  CHECK(control::observerCancelsJoint(inside, cutoff));
  CHECK_FALSE(control::observerCancelsJoint(outside, cutoff));
  const double decayed = finalError(inside, control::kObserverFrictionBound);
  const double grown = finalError(outside, control::kObserverFrictionBound);
  INFO("|q| over the last 3 s: " << decayed << " m inside the rule, " << grown << " m outside");
  CHECK(decayed < 1e-6);
  CHECK(grown > 0.01);
}
