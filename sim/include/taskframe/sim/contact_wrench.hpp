#pragma once
/// @file Ground truth of the payload's base contact, read from Bullet's contact manifolds after a
/// step (docs/bullet-notes.md, "Contact wrench"). For evaluation only: the controller never sees
/// it.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace taskframe::sim {

/// The contact of the payload with the environment during the last step. Wrenches are what the
/// payload applies to the environment (docs/design.md), world axes; moments about the base centre
/// o.
struct ContactWrench {
  Eigen::Vector3d force_world = Eigen::Vector3d::Zero();   ///< N
  Eigen::Vector3d moment_world = Eigen::Vector3d::Zero();  ///< N·m, about o (pre-step pose)
  Eigen::Vector3d cop_world = Eigen::Vector3d::Zero();     ///< centre of pressure (m)
  int points = 0;           ///< contact points carrying a normal force
  double normal_force = 0;  ///< N, Σ normal forces (≥ 0: the plane pushes back)
  /// Distance (m) of the centre of pressure inside the support polygon (< 0: outside; −1 when
  /// there is no contact).
  double cop_margin = -1;
};

}  // namespace taskframe::sim
