#include "taskframe/task/hybrid_task.hpp"

#include <cmath>
#include <numbers>

namespace taskframe::task {

Eigen::Matrix3d TaskFrameSpec::rotationAt(const PathPoint& point) const {
  if (!moves_with_path) return R_world_task;
  // x_T = path tangent (in the plane), z_T = the plane normal, y_T = z_T × x_T
  // (docs/control-reference.md, "Frames").
  const Eigen::Matrix3d& R_wp = T_world_plane.linear();
  Eigen::Matrix3d R;
  R.col(0) = R_wp.col(0) * point.tangent.x() + R_wp.col(1) * point.tangent.y();
  R.col(2) = R_wp.col(2);
  R.col(1) = R.col(2).cross(R.col(0));
  return R;
}

namespace {
Matrix6d blockRotation(const Eigen::Matrix3d& R) {
  Matrix6d A = Matrix6d::Zero();
  A.topLeftCorner<3, 3>() = R;
  A.bottomRightCorner<3, 3>() = R;
  return A;
}
}  // namespace

// A selection matrix is a projector in T; in W it is A S Aᵀ with A = blockdiag(R_WT, R_WT)
// (Siciliano et al., Robotics, §9.6: the selection is defined in the constraint frame).
Matrix6d Selection::forceWorld(const Eigen::Matrix3d& R_world_task) const {
  const Matrix6d A = blockRotation(R_world_task);
  return A * S_f * A.transpose();
}

Matrix6d Selection::motionWorld(const Eigen::Matrix3d& R_world_task) const {
  const Matrix6d A = blockRotation(R_world_task);
  return A * S_v * A.transpose();
}

Selection selectionOf(const std::array<ArtificialConstraint, kAxisCount>& artificial) {
  Selection s;
  for (int i = 0; i < kAxisCount; ++i) {
    s.S_f(i, i) = artificial[i].quantity == Quantity::kWrench ? 1.0 : 0.0;
  }
  s.S_v = Matrix6d::Identity() - s.S_f;
  return s;
}

bool conditionHolds(const Condition& c, double phase_time, bool path_end,
                    const Vector6d& twist_task, const Vector6d& wrench_task) {
  switch (c.type) {
    case Condition::Type::kBelow:
    case Condition::Type::kAbove: {
      const Vector6d& v = c.quantity.quantity == Quantity::kTwist ? twist_task : wrench_task;
      const double x = v(index(c.quantity.axis));
      return c.type == Condition::Type::kBelow ? x < c.threshold : x > c.threshold;
    }
    case Condition::Type::kPathEnd:
      return path_end;
    case Condition::Type::kTime:
      return phase_time >= c.threshold;
    case Condition::Type::kAny:
      for (const Condition& k : c.children) {
        if (conditionHolds(k, phase_time, path_end, twist_task, wrench_task)) return true;
      }
      return false;
    case Condition::Type::kAll:
      for (const Condition& k : c.children) {
        if (!conditionHolds(k, phase_time, path_end, twist_task, wrench_task)) return false;
      }
      return true;
  }
  return false;
}

double rigidContactForceIntegral(double kp, double filter_hz, double dt) {
  constexpr double kPi = std::numbers::pi;
  const double tau = 1.0 / (2 * kPi * filter_hz);
  // The phase the filter and the delay cost grows monotonically with ω: bisect for π/6.
  auto lag = [&](double w) { return std::atan(w * tau) + 2 * dt * w; };
  double lo = 0, hi = 1.0;
  while (lag(hi) < kPi / 6) hi *= 2;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (lag(mid) < kPi / 6 ? lo : hi) = mid;
  }
  return std::sqrt(1 - kp * kp) * 0.5 * (lo + hi);
}

double forceRotationDamping(double dt) { return 1.0 / (4 * dt); }

}  // namespace taskframe::task
