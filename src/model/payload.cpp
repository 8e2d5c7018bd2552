#include "taskframe/model/payload.hpp"

#include "taskframe/spatial/types.hpp"

namespace taskframe::model {

PayloadInertial solidCylinder(double mass, double radius, double height) {
  PayloadInertial p;
  p.mass = mass;
  const double i_xy = mass * (3.0 * radius * radius + height * height) / 12.0;
  p.inertia.diagonal() << i_xy, i_xy, 0.5 * mass * radius * radius;
  return p;
}

PayloadInertial solidSphere(double mass, double radius) {
  PayloadInertial p;
  p.mass = mass;
  p.inertia = Eigen::Matrix3d::Identity() * (0.4 * mass * radius * radius);
  return p;
}

RobotModel withPayload(const RobotModel& robot, const PayloadInertial& payload,
                       const Eigen::Isometry3d& T_tool_payload) {
  RobotModel out = robot;
  Inertial& link = out.bodies.back().inertial;
  // Everything in the last joint frame J.
  const Eigen::Isometry3d T_joint_payload = robot.T_last_tool * T_tool_payload;
  const Eigen::Matrix3d& R = T_joint_payload.linear();
  const Eigen::Vector3d c_payload = T_joint_payload * payload.com;
  const Eigen::Matrix3d I_payload = R * payload.inertia * R.transpose();
  const double m = link.mass + payload.mass;
  const Eigen::Vector3d c = (link.mass * link.com + payload.mass * c_payload) / m;
  // Steiner: I_c = Σ I_i + m_i ([r_i]×)ᵀ [r_i]× with r_i = c_i − c.
  const auto shifted = [&](double mi, const Eigen::Matrix3d& Ii, const Eigen::Vector3d& ci) {
    const Eigen::Matrix3d S = spatial::skew(ci - c);
    return Eigen::Matrix3d(Ii + mi * S.transpose() * S);
  };
  link.inertia =
      shifted(link.mass, link.inertia, link.com) + shifted(payload.mass, I_payload, c_payload);
  link.mass = m;
  link.com = c;
  return out;
}

RobotModel placedAt(const RobotModel& robot, const Eigen::Isometry3d& T_world_base) {
  RobotModel out = robot;
  if (!out.bodies.empty())
    out.bodies.front().T_parent_joint = T_world_base * robot.bodies.front().T_parent_joint;
  out.gravity = T_world_base.linear() * robot.gravity;
  return out;
}

Eigen::Vector3d toolPointInLastLink(const RobotModel& robot, const Eigen::Vector3d& p_tool) {
  const Body& last = robot.bodies.back();
  return last.T_joint_link.inverse() * (robot.T_last_tool * p_tool);
}

}  // namespace taskframe::model
