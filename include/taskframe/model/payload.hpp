#pragma once
/// @file A rigidly gripped payload merged into the robot's last link as one composite body, and a
/// robot placed at a pose in the world (the controller's model of the arm holding the cylinder).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "taskframe/model/robot_model.hpp"

namespace taskframe::model {

/// Mass properties of a payload in its own frame.
struct PayloadInertial {
  double mass = 0;                                    ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< m, payload frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< kg·m², about the COM, payload axes
};

/// A solid cylinder of `mass` (kg), `radius` and `height` (m), centred on its frame with the axis
/// along z: I_zz = m r²/2, I_xx = I_yy = m (3 r² + h²)/12 (any table of moments of inertia).
PayloadInertial solidCylinder(double mass, double radius, double height);

/// A solid sphere of `mass` (kg) and `radius` (m), centred on its frame: I = 2 m r²/5 about any
/// axis through the centre (any table of moments of inertia).
PayloadInertial solidSphere(double mass, double radius);

/// The robot with `payload` (placed at T_tool_payload in the tool frame) merged into its last
/// body: composite mass, centre of mass and inertia by the parallel-axis theorem (Steiner;
/// Featherstone, Rigid Body Dynamics Algorithms, §2.13).
RobotModel withPayload(const RobotModel& robot, const PayloadInertial& payload,
                       const Eigen::Isometry3d& T_tool_payload);

/// The robot with its base at T_world_base: the first joint frame moves by T_world_base and
/// gravity is rotated into the new base (= world) axes, so that every kinematic and dynamic
/// quantity comes out in world coordinates.
RobotModel placedAt(const RobotModel& robot, const Eigen::Isometry3d& T_world_base);

/// A point given in the tool frame, expressed in the last body's *file* link frame (the frame
/// kinematics::pointJacobian takes).
Eigen::Vector3d toolPointInLastLink(const RobotModel& robot, const Eigen::Vector3d& p_tool);

}  // namespace taskframe::model
