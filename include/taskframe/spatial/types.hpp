#pragma once
/// @file Fixed-size types for rigid-body quantities. Twist order is [v; ω] (linear first), wrench
/// order is [f; μ] (force first), both as 6-vectors; see docs and docs/design.md.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace taskframe::spatial {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix36d = Eigen::Matrix<double, 3, 6>;

/// [v]×, so that skew(a) * b = a × b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// Twist transform for a twist written [v; ω] at the origin of frame B in B's axes into one at the
/// origin of A in A's axes: Ad_T = [R, [p]× R; 0, R] (Murray–Li–Sastry eq. 2.58, reordered).
inline Matrix6d adjoint(const Eigen::Isometry3d& T_a_b) {
  const Eigen::Matrix3d& R = T_a_b.linear();
  Matrix6d ad = Matrix6d::Zero();
  ad.topLeftCorner<3, 3>() = R;
  ad.topRightCorner<3, 3>() = skew(T_a_b.translation()) * R;
  ad.bottomRightCorner<3, 3>() = R;
  return ad;
}

/// Wrench transform [f; μ] from B to A: the transpose of the inverse adjoint, so that power
/// wrenchᵀ twist is the same in both frames: [R, 0; [p]× R, R].
inline Matrix6d coadjoint(const Eigen::Isometry3d& T_a_b) {
  const Eigen::Matrix3d& R = T_a_b.linear();
  Matrix6d co = Matrix6d::Zero();
  co.topLeftCorner<3, 3>() = R;
  co.bottomLeftCorner<3, 3>() = skew(T_a_b.translation()) * R;
  co.bottomRightCorner<3, 3>() = R;
  return co;
}

/// blockdiag(R, R): changes the coordinates of a twist or wrench without moving its point.
inline Matrix6d rotate6(const Eigen::Matrix3d& R) {
  Matrix6d m = Matrix6d::Zero();
  m.topLeftCorner<3, 3>() = R;
  m.bottomRightCorner<3, 3>() = R;
  return m;
}

}  // namespace taskframe::spatial
