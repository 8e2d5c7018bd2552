#include "taskframe/control/regulation.hpp"

#include <cmath>
#include <limits>

#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"

namespace taskframe::control {

std::string lawName(RegulationLaw law) {
  switch (law) {
    case RegulationLaw::kFeedbackLinearization:
      return "feedback-linearization";
    case RegulationLaw::kPdGravityCancellation:
      return "pd-gravity-cancellation";
    case RegulationLaw::kPdGravityCompensation:
      return "pd-gravity-compensation";
    case RegulationLaw::kCartesianFeedbackLinearization:
      return "cartesian-feedback-linearization";
  }
  return "?";
}

std::string lawKey(RegulationLaw law) {
  std::string key = lawName(law);
  for (char& c : key) {
    if (c == '-') c = '_';
  }
  return key;
}

Eigen::VectorXd cartesianPosition(const model::RobotModel& model, model::Workspace& ws,
                                  const Eigen::VectorXd& q, int m) {
  kinematics::forwardKinematics(model, ws, q);
  return kinematics::toolPose(model, ws).translation().head(m);
}

RegulationController::RegulationController(const model::RobotModel& model,
                                           const RegulationLawSpec& spec, double control_dt,
                                           HoldCompensation hold)
    : model_(model),
      spec_(spec),
      dt_(control_dt),
      hold_(hold),
      ws_(model),
      n_(model.dof()),
      m_(spec.cartesian() ? static_cast<int>(spec.p_goal.size()) : model.dof()),
      last_det_(std::numeric_limits<double>::quiet_NaN()),
      lu_(model.dof()) {
  tau_previous_.setZero(n_);
  q_hat_.setZero(n_);
  qd_hat_.setZero(n_);
  qdd_hat_.setZero(n_);
  a_.setZero(m_);
  e_.setZero(m_);
  p_.setZero(m_);
  pd_.setZero(m_);
  rhs_.setZero(m_);
  qdd_star_.setZero(n_);
  n_terms_.setZero(n_);
  J_.setZero(m_, n_);
  if (spec_.law == RegulationLaw::kPdGravityCompensation) {
    g_goal_ = dynamics::gravity(model_, ws_, spec_.q_goal);
  }
}

ControlStatus RegulationController::torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                           Eigen::VectorXd& tau) {
  if (hold_ == HoldCompensation::kNone) return law(q, qd, tau);
  if (!has_previous_) {
    // First sample: predict with the law's own torque at the measured state.
    const ControlStatus status = law(q, qd, tau_previous_);
    if (status != ControlStatus::kOk) return status;
    has_previous_ = true;
  }
  // The torque is held over [t, t + T]. Evaluating the law at the state predicted for t + T/2
  // (model forward dynamics under the previous command, a Taylor step) makes the sampled loop
  // follow the continuous design to O(T²) instead of O(T): the midpoint rule.
  qdd_hat_ = dynamics::forwardDynamics(model_, ws_, q, qd, tau_previous_);
  q_hat_.noalias() = q + (0.5 * dt_) * qd + (0.125 * dt_ * dt_) * qdd_hat_;
  qd_hat_.noalias() = qd + (0.5 * dt_) * qdd_hat_;
  const ControlStatus status = law(q_hat_, qd_hat_, tau);
  tau_previous_ = tau;
  return status;
}

ControlStatus RegulationController::law(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                        Eigen::VectorXd& tau) {
  switch (spec_.law) {
    case RegulationLaw::kFeedbackLinearization: {
      // Exam Ex. 5a: u = M(q) a + c + g, a = K_P (q_d − q) − K_D q̇.
      a_.noalias() = spec_.kp.cwiseProduct(spec_.q_goal - q) - spec_.kd.cwiseProduct(qd);
      n_terms_ = dynamics::nonlinearEffects(model_, ws_, q, qd);
      const Eigen::MatrixXd& M = dynamics::crba(model_, ws_, q);
      tau.noalias() = M * a_;
      tau += n_terms_;
      return ControlStatus::kOk;
    }
    case RegulationLaw::kPdGravityCancellation:
      // Exam Ex. 5b: u = K_P (q_d − q) − K_D q̇ + g(q).
      tau = dynamics::gravity(model_, ws_, q);
      tau.noalias() += spec_.kp.cwiseProduct(spec_.q_goal - q) - spec_.kd.cwiseProduct(qd);
      return ControlStatus::kOk;
    case RegulationLaw::kPdGravityCompensation:
      // Exam Ex. 5b: u = K_P (q_d − q) − K_D q̇ + g(q_d).
      tau.noalias() = spec_.kp.cwiseProduct(spec_.q_goal - q) - spec_.kd.cwiseProduct(qd);
      tau += g_goal_;
      return ControlStatus::kOk;
    case RegulationLaw::kCartesianFeedbackLinearization: {
      // Exam Ex. 5c: u = M J⁻¹ (a − J̇ q̇) + c + g, a = K_P (p_d − p) − K_D J q̇.
      J_ = kinematics::toolJacobian(model_, ws_, q).topRows(m_);
      lu_.compute(J_);
      last_det_ = std::abs(lu_.determinant());
      if (!(last_det_ >= spec_.det_min)) {
        tau.setZero();
        return ControlStatus::kNearSingularity;
      }
      p_ = kinematics::toolPose(model_, ws_).translation().head(m_);
      a_.noalias() = spec_.kp.cwiseProduct(spec_.p_goal - p_);
      pd_.noalias() = J_ * qd;
      a_ -= spec_.kd.cwiseProduct(pd_);
      rhs_ = a_ - kinematics::toolJdotQdot(model_, ws_, q, qd).head(m_);
      qdd_star_.noalias() = lu_.solve(rhs_);
      n_terms_ = dynamics::nonlinearEffects(model_, ws_, q, qd);
      const Eigen::MatrixXd& M = dynamics::crba(model_, ws_, q);
      tau.noalias() = M * qdd_star_;
      tau += n_terms_;
      return ControlStatus::kOk;
    }
  }
  return ControlStatus::kOk;
}

}  // namespace taskframe::control
