#pragma once
/// @file Per-call scratch for the kinematics and dynamics algorithms (Pinocchio's Data). Create
/// one per thread from a model; afterwards the algorithms allocate nothing.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "taskframe/model/robot_model.hpp"

namespace taskframe::model {

struct Workspace {
  explicit Workspace(const RobotModel& model);

  // Joint variables θ = A q and their rates (the algorithms run in θ, then map back to q).
  Eigen::VectorXd theta, theta_dot, theta_ddot, tau_theta;

  // Per body, after kinematics::forwardKinematics: the joint frame in its parent and in the base.
  std::vector<Eigen::Isometry3d> T_parent_body, T_world_body;

  // Per body, in its joint frame, after a forward pass: angular velocity and acceleration,
  // velocity and acceleration of the frame origin.
  std::vector<Eigen::Vector3d> omega, omega_dot, velocity, acceleration;
  // Per body, RNEA backward pass: force and moment (about the origin) from the parent.
  std::vector<Eigen::Vector3d> force, moment;
  // Per body, CRBA: the joint's motion subspace in world coordinates, the twist [v_O; ω] of unit
  // joint rate with v_O the velocity of the point at the world origin (dynamics/crba.cpp).
  std::vector<Eigen::Matrix<double, 6, 1>> subspace_world;

  Eigen::VectorXd tau;        ///< result of dynamics::rnea / gravity / coriolis, q-coordinates
  Eigen::VectorXd qdd;        ///< result of dynamics::forwardDynamics
  Eigen::MatrixXd M;          ///< result of dynamics::crba, q-coordinates
  Eigen::MatrixXd M_theta;    ///< inertia matrix in θ-coordinates (unused when θ = q: M holds it)
  Eigen::MatrixXd M_scratch;  ///< n×n scratch for M_q = Aᵀ M_θ A
  Eigen::MatrixXd jacobian;   ///< 6×n, result of the kinematics::…Jacobian functions
  Eigen::LLT<Eigen::MatrixXd> llt;
};

}  // namespace taskframe::model
