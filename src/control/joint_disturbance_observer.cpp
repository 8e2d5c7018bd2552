#include "taskframe/control/joint_disturbance_observer.hpp"

#include <numbers>

#include "taskframe/control/wrench_estimator.hpp"
#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"
#include "taskframe/model/payload.hpp"

namespace taskframe::control {

bool observerCancelsJoint(double inertia, double cutoff_hz) {
  constexpr double kRouthMargin = 8.0;  // g − 1 < 8 (the declaration's derivation)
  const double omega_o = 2.0 * std::numbers::pi * cutoff_hz;
  return kObserverFrictionBound < kRouthMargin * omega_o * inertia;
}

JointDisturbanceObserver::JointDisturbanceObserver(const model::RobotModel& arm,
                                                   const Eigen::Isometry3d& T_world_base,
                                                   double cutoff_hz, double dt)
    : arm_(model::placedAt(arm, T_world_base)),
      ws_(arm_),
      p_link_tool_(model::toolPointInLastLink(arm_, Eigen::Vector3d::Zero())),
      alpha_(lowPassAlpha(dt, cutoff_hz)),
      dt_(dt) {
  qd_prev_.setZero(arm_.dof());
  qdd_.setZero(arm_.dof());
  residual_.setZero(arm_.dof());
  estimate_.setZero(arm_.dof());
}

void JointDisturbanceObserver::reset(const Eigen::VectorXd& qd) {
  qd_prev_ = qd;
  estimate_.setZero();
  primed_ = false;
  first_sample_ = false;
}

const JointVector& JointDisturbanceObserver::update(const Eigen::VectorXd& q,
                                                    const Eigen::VectorXd& qd,
                                                    const spatial::Vector6d& sensor_tool,
                                                    const JointVector& tau_applied) {
  const int last = arm_.dof() - 1;
  kinematics::forwardKinematics(arm_, ws_, q);
  const Eigen::Matrix3d R_world_tool = (ws_.T_world_body[last] * arm_.T_last_tool).linear();
  spatial::Vector6d wrench_world;  // the payload's on the flange, about the tool origin
  wrench_world.head<3>() = R_world_tool * sensor_tool.head<3>();
  wrench_world.tail<3>() = R_world_tool * sensor_tool.tail<3>();
  for (int i = 0; i <= last; ++i) qdd_[i] = (qd[i] - qd_prev_[i]) / dt_;
  qd_prev_ = qd;
  // ρ = M̂ q̈ + n̂ − J_tᵀ W − τ (the file's header).
  residual_.noalias() =
      kinematics::pointJacobianAtPose(arm_, ws_, last, p_link_tool_).transpose() * wrench_world;
  residual_ = -residual_ - tau_applied;
  residual_ += dynamics::nonlinearEffectsAtPose(arm_, ws_, qd);
  residual_.noalias() += dynamics::crbaAtPose(arm_, ws_) * qdd_;
  first_sample_ = !primed_;
  if (primed_) {
    estimate_ += alpha_ * (residual_ - estimate_);
  } else {
    // Primed with the first residual: what is there at once (a weight, the links' gravity errors)
    // the caller hands over from its integrals (HybridController::handOverToObserver).
    estimate_ = residual_;
    primed_ = true;
  }
  return estimate_;
}

}  // namespace taskframe::control
