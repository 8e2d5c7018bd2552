#pragma once
/// @file The `faults:` section of a `kind: hybrid` task (issue 16; docs/task-language.md,
/// "Faults"; docs/reliability.md, "Faults"): faults injected into the control loop at given
/// simulated times. Plain structs, checked by the reader (src/task/fault_reader.cpp).
///
/// Sensor-side faults change what the controller sees (the wrist sensor's reading, tool axes,
/// [f; m] in N, N·m; the joint positions and velocities); plant faults change the scene.

#include <Eigen/Core>
#include <string_view>
#include <vector>

namespace taskframe::task {

struct FaultSpec {
  enum class Type {
    kSensorDropout,     ///< the sensor repeats its last packet for `duration`
    kSensorNaN,         ///< the sensor reads NaN for `duration`
    kSensorSpike,       ///< `value` is added to the reading for one cycle
    kSensorSaturation,  ///< every reading is clipped to ±`limit` (per component)
    kDelay,             ///< q, q̇ and the reading arrive `cycles` control periods late
    kEncoderNoise,      ///< zero-mean Gaussian noise of `sd` on every joint position
    kPayloadSlip,       ///< the grasp lets go of the payload
    kObstacle,          ///< a static box appears (centre `position`, edges `size`, world, m)
    kPlaneDrop,         ///< the plane falls by `depth` (m)
  };
  Type type = Type::kSensorDropout;
  double at = 0;  ///< s of simulated time when the fault starts
  /// s; for dropout and NaN the fault's length; for saturation, delay and encoder noise an
  /// optional end (< 0: to the end of the run); unused by the others.
  double duration = -1;
  Eigen::Matrix<double, 6, 1> value = Eigen::Matrix<double, 6, 1>::Zero();  ///< spike, N, N·m
  Eigen::Matrix<double, 6, 1> limit = Eigen::Matrix<double, 6, 1>::Zero();  ///< saturation, > 0
  int cycles = 0;                                      ///< delay, 0 … kMaxDelayCycles
  double sd = 0;                                       ///< encoder noise, rad (m for prismatic)
  unsigned long long seed = 16;                        ///< encoder noise's generator seed
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< obstacle centre, world, m
  Eigen::Vector3d size = Eigen::Vector3d::Zero();      ///< obstacle edge lengths, m, > 0
  double depth = 0.01;                                 ///< plane drop, m, > 0
  int line = 0;  ///< 1-based line of the entry in the task file (0: not from a file)

  /// The delay line's length: the longest delay a task may ask for (cycles).
  static constexpr int kMaxDelayCycles = 32;

  /// True while the fault acts at time t (s): from `at` (half a period early, as the runner's
  /// other scripted events) for `duration` when that is ≥ 0.
  bool activeAt(double t, double dt) const {
    if (t < at - 0.5 * dt) return false;
    return duration < 0 || t < at + duration - 0.5 * dt;
  }
};

/// The task file's name of a fault type (`sensor-dropout`, …, `plane-drop`).
std::string_view faultTypeName(FaultSpec::Type type);

}  // namespace taskframe::task
