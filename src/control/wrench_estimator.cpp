#include "taskframe/control/wrench_estimator.hpp"

#include <numbers>

namespace taskframe::control {

double lowPassTimeConstant(double cutoff_hz) { return 1.0 / (2.0 * std::numbers::pi * cutoff_hz); }

double lowPassAlpha(double dt, double cutoff_hz) {
  return dt / (dt + lowPassTimeConstant(cutoff_hz));
}

WrenchEstimator::WrenchEstimator(const GrippedPayload& payload, const Eigen::Vector3d& gravity,
                                 double dt, double wrench_filter_hz, double disturbance_filter_hz)
    : payload_(payload),
      gravity_(gravity),
      filter_alpha_(lowPassAlpha(dt, wrench_filter_hz)),
      disturbance_alpha_(lowPassAlpha(dt, disturbance_filter_hz)) {}

void WrenchEstimator::reset(const Vector6d& sensor) {
  filter_primed_ = false;
  wrench_filtered_.setZero();
  modelled_force_world_.setZero();
  sensor_last_finite_ = sensor.allFinite() ? sensor : Vector6d::Zero();
}

void WrenchEstimator::beginTare() {
  taring_ = true;
  bias_sum_.setZero();
  bias_count_ = 0;
}

void WrenchEstimator::endTare() {
  taring_ = false;
  if (bias_count_ > 0) bias_sensor_ = bias_sum_ / static_cast<double>(bias_count_);
  filter_primed_ = false;
}

void WrenchEstimator::update(const Vector6d& sensor_tool, const PayloadMotion& motion,
                             const Eigen::Matrix3d& P_untransmitted_world) {
  // A non-finite reading never reaches the estimate: the last finite one stands in for it (the
  // runner's FaultMonitor detects and reports it; this guard keeps the estimate finite).
  if (sensor_tool.allFinite()) sensor_last_finite_ = sensor_tool;
  const Vector6d& sensor = sensor_last_finite_;
  if (taring_) {
    bias_sum_ += sensor - freeSensorReading(motion);
    ++bias_count_;
  }
  wrench_raw_ = contactWrenchWorld(sensor - bias_sensor_, motion, P_untransmitted_world);
  const Eigen::Vector3d unmodelled = wrench_raw_.head<3>() - modelled_force_world_;
  if (!filter_primed_) {
    wrench_filtered_ = wrench_raw_;
    disturbance_force_world_ = unmodelled;
    filter_primed_ = true;
  } else {
    wrench_filtered_ += filter_alpha_ * (wrench_raw_ - wrench_filtered_);
    disturbance_force_world_ += disturbance_alpha_ * (unmodelled - disturbance_force_world_);
  }
}

WrenchEstimator::Demand WrenchEstimator::demand(const PayloadMotion& motion) const {
  // Newton–Euler on the payload (Siciliano et al., Robotics, eqs. 7.103–7.104), world axes: the
  // force and the moment about its COM that everything but gravity must apply for its motion.
  Demand d;
  d.p_com = comWorld(motion);
  const Eigen::Matrix3d& R_wp = motion.T_world_payload.linear();
  const Eigen::Matrix3d I_c = R_wp * payload_.inertial.inertia * R_wp.transpose();
  const double m = payload_.inertial.mass;
  const Eigen::Vector3d w = motion.twist_world_o.tail<3>();
  const Eigen::Vector3d w_dot = motion.accel_world_o.tail<3>();
  const Eigen::Vector3d a_c = comAcceleration(motion);
  // The identified mass moves with the COM; the weight's error stays in the tare's bias.
  d.force = (m + mass_correction_) * a_c - m * gravity_;
  d.moment_com = I_c * w_dot + w.cross(I_c * w);
  return d;
}

Vector6d WrenchEstimator::contactWrenchWorld(const Vector6d& sensor_tool,
                                             const PayloadMotion& motion,
                                             const Eigen::Matrix3d& P_untransmitted_world) const {
  const Demand d = demand(motion);
  const Eigen::Matrix3d& R_world_tool = motion.T_world_tool.linear();
  const Eigen::Vector3d p_t = motion.T_world_tool.translation();
  const Eigen::Vector3d r_oc = d.p_com - motion.p_world_o;
  // The flange's wrench on the payload is minus the sensor's (payload on flange).
  const Eigen::Vector3d f_fp = -(R_world_tool * sensor_tool.head<3>());
  const Eigen::Vector3d m_fp_t = -(R_world_tool * sensor_tool.tail<3>());
  const Eigen::Vector3d m_fp_c = m_fp_t + (p_t - d.p_com).cross(f_fp);
  // What the flange does not supply, the environment does: f_ep = demand − f_fp.
  const Eigen::Vector3d f_ep = d.force - f_fp;
  const Eigen::Vector3d m_ep_c = d.moment_com - m_fp_c;
  // The moment about o_T: the environment's force acts at o_T only in the directions it can
  // transmit; the rest of f_ep is the model's error at the COM.
  const Eigen::Vector3d f_ep_transmitted = f_ep - P_untransmitted_world * f_ep;
  Vector6d out;
  out.head<3>() = -f_ep;
  out.tail<3>() = -(m_ep_c + r_oc.cross(f_ep_transmitted));
  return out;
}

Eigen::Vector3d WrenchEstimator::comWorld(const PayloadMotion& motion) const {
  return motion.T_world_payload * payload_.inertial.com;
}

Eigen::Vector3d WrenchEstimator::comAcceleration(const PayloadMotion& motion) const {
  // a_c = a_o + ω̇ × r_oc + ω × (ω × r_oc) (rigid body).
  const Eigen::Vector3d w = motion.twist_world_o.tail<3>();
  const Eigen::Vector3d w_dot = motion.accel_world_o.tail<3>();
  const Eigen::Vector3d r_oc = comWorld(motion) - motion.p_world_o;
  return motion.accel_world_o.head<3>() + w_dot.cross(r_oc) + w.cross(w.cross(r_oc));
}

Vector6d WrenchEstimator::freeSensorReading(const PayloadMotion& motion) const {
  // A free payload gets all of its demand from the flange; the sensor reads the opposite.
  const Demand d = demand(motion);
  const Eigen::Matrix3d& R_world_tool = motion.T_world_tool.linear();
  const Eigen::Vector3d p_t = motion.T_world_tool.translation();
  const Eigen::Vector3d m_fp_t = d.moment_com + (d.p_com - p_t).cross(d.force);
  Vector6d out;
  out.head<3>() = -(R_world_tool.transpose() * d.force);
  out.tail<3>() = -(R_world_tool.transpose() * m_fp_t);
  return out;
}

}  // namespace taskframe::control
