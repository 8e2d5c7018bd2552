#include "taskframe/control/hybrid_laws.hpp"

#include <algorithm>
#include <cmath>

namespace taskframe::control {

bool onRim(const AxisCommand& command, const Vector6d& wrench_task, double rim_fraction) {
  if (command.support_radius <= 0) return false;
  return std::hypot(wrench_task[3], wrench_task[4]) >
         rim_fraction * std::abs(wrench_task[2]) * command.support_radius;
}

bool turningBackFromRim(const AxisCommand& command, const Vector6d& wrench_task,
                        const Vector6d& twist_task, double rim_fraction) {
  return onRim(command, wrench_task, rim_fraction) &&
         twist_task[3] * wrench_task[3] + twist_task[4] * wrench_task[4] < 0;
}

Vector6d forceCommand(const AxisCommand& command, const Vector6d& wrench_task,
                      const Vector6d& twist_task, const task::ControllerSettings& gains, double dt,
                      Vector6d& integral) {
  // A face's moments: no proportional term while the base is flat, and no integration while it
  // turns back from its rim (docs/hybrid-control.md, "Default gains").
  const bool flat = command.support_radius > 0 && !onRim(command, wrench_task, gains.rim_fraction);
  const bool hold_moments =
      gains.hold_moments_turning_back &&
      turningBackFromRim(command, wrench_task, twist_task, gains.rim_fraction);
  Vector6d F_star = Vector6d::Zero();
  for (int i = 0; i < 6; ++i) {
    if (!command.force[i]) {
      integral[i] = 0;
      continue;
    }
    const double err = command.wrench_ref[i] - wrench_task[i];
    const bool support_moment = i == 3 || i == 4;  // about T's x and y (z: the plane's normal)
    if (!(hold_moments && support_moment))
      integral[i] =
          std::clamp(integral[i] + err * dt, -gains.force_windup[i], gains.force_windup[i]);
    const double kp = flat && support_moment ? 0.0 : gains.force_kp[i];
    F_star[i] = command.wrench_ref[i] + kp * err + gains.force_ki[i] * integral[i];
  }
  return F_star;
}

Vector6d taskAcceleration(const AxisCommand& command, const Vector6d& twist_task,
                          const Vector6d& error_task, const Vector6d& error_integral_task,
                          const task::ControllerSettings& gains) {
  Vector6d a_task;
  for (int i = 0; i < 6; ++i) {
    a_task[i] =
        command.force[i]
            ? -gains.force_kd[i] * twist_task[i] + gains.motion_ki[i] * error_integral_task[i]
            : command.accel_ref[i] + gains.motion_kd[i] * (command.twist_ref[i] - twist_task[i]) +
                  gains.motion_kp[i] * error_task[i] + gains.motion_ki[i] * error_integral_task[i];
  }
  return a_task;
}

Vector6d movingFrameTerm(const Eigen::Matrix3d& R_world_task, const Vector6d& twist_task,
                         double curvature, double lateral) {
  // ṡ guarded where 1 − κ d → 0 (o_T at the centre of curvature).
  const double s_dot = twist_task[0] / std::max(1e-3, 1.0 - curvature * lateral);
  const Eigen::Vector3d w_frame(0, 0, curvature * s_dot);
  Vector6d a_dot_v;
  a_dot_v.head<3>() = R_world_task * w_frame.cross(twist_task.head<3>());
  a_dot_v.tail<3>() = R_world_task * w_frame.cross(twist_task.tail<3>());
  return a_dot_v;
}

}  // namespace taskframe::control
