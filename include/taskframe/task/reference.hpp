#pragma once
/// @file References (artificial-constraint values) as functions of time. Evaluation is
/// allocation-free and never throws; a reference is read once by the task reader.

#include <vector>

namespace taskframe::task {

/// One time function r(t), t in s since the start of the phase that uses it. Units are those of
/// the axis quantity (m/s, rad/s, N, N·m).
struct TimeFunction {
  enum class Type {
    kConstant,   ///< r = value
    kPathSpeed,  ///< r = the path's nominal speed profile (see HybridTask::path speed)
    kRamp,       ///< from `from` to `to` linearly over [start, start + duration], constant outside
    kTrapezoid,  ///< trapezoidal speed profile: 0 → `to` with |ṙ| ≤ accel, starting at `start`;
                 ///< with `duration` > 0 it decelerates back to 0 at start + duration
    kSinusoid,  ///< r = offset + amplitude sin(2π frequency (t − start) + phase)
  };
  Type type = Type::kConstant;
  double value = 0;      ///< constant value
  double from = 0;       ///< ramp start value
  double to = 0;         ///< ramp end value; trapezoid cruise value
  double start = 0;      ///< s
  double duration = 0;   ///< s; ramp duration; trapezoid total time (0: cruise forever)
  double accel = 0;      ///< trapezoid |ṙ| limit (unit/s), > 0
  double offset = 0;     ///< sinusoid
  double amplitude = 0;  ///< sinusoid
  double frequency = 0;  ///< Hz
  double phase = 0;      ///< rad

  /// r(t) and ṙ(t). For kPathSpeed, `path_speed` / `path_accel` are the path's nominal speed and
  /// its derivative at t (the caller evaluates HybridTask::path_speed).
  double valueAt(double t, double path_speed = 0) const;
  double rateAt(double t, double path_accel = 0) const;
};

/// A reference: one time function, or piecewise in time (`pieces[i]` applies from
/// `piece_start[i]`, times relative to the phase start, increasing, the first 0). Inside a piece
/// the time function's own t is also measured from the phase start.
struct Reference {
  std::vector<TimeFunction> pieces;  ///< at least one
  std::vector<double> piece_start;   ///< same size; piece_start[0] = 0

  bool isPathSpeed() const;
  /// Value and rate at t (s since phase start). Allocation-free.
  double value(double t, double path_speed = 0) const;
  double rate(double t, double path_accel = 0) const;
  /// The smallest and largest value over [0, horizon] (sampled every 1 ms, plus piece ends).
  void range(double horizon, double path_speed_min, double path_speed_max, double& lo,
             double& hi) const;

  static Reference constant(double v);
};

}  // namespace taskframe::task
