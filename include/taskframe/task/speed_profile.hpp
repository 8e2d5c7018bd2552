#pragma once
/// @file The nominal progress s(t) along a path: what `path: {speed, accel}` and the `path-speed`
/// reference mean (docs/task-language.md, "Paths").

#include <vector>

#include "taskframe/task/path.hpp"

namespace taskframe::task {

/// Progress along a path from rest to rest: ṡ ≤ `speed`, |s̈| ≤ `accel`, and on a curve of
/// curvature κ the speed held to √(accel / |κ|), so that the normal acceleration ṡ² |κ| stays
/// within `accel` too. The fastest such profile with piecewise constant s̈ ∈ {accel, 0, −accel}
/// over intervals of constant curvature bound: the forward and backward passes of time-optimal
/// scaling along a path for a point mass (Bobrow, Dubowsky & Gibson 1985; Biagiotti &
/// Melchiorri, Trajectory Planning for Automatic Machines and Robots, 2008, §3.2 for each
/// interval's trapezoid). Each component of the acceleration is within `accel`; the braking
/// for a curve is done on the straight before it, so where a curve is taken at its limit the
/// acceleration is purely normal. Where the speed changes on a curve (a circle started from rest,
/// a blend reached below its limit) both components act and the magnitude is ≤ √2 accel. On a
/// spline κ varies along each piece: each 1/64 of a piece is held to the largest |κ| of five of
/// its points. `accel` = 0 means speed steps (an infinite acceleration): the speed is `speed`
/// along the whole path, curves included. Built once; the queries allocate nothing and never
/// throw.
class SpeedProfile {
 public:
  /// Nothing to traverse: duration 0, at rest.
  SpeedProfile() = default;
  /// Along a straight distance `length` (m, > 0): the trapezoid. `speed` > 0 (m/s), `accel` ≥ 0.
  SpeedProfile(double speed, double accel, double length);
  /// Along `path`, with its curves' speed limits.
  SpeedProfile(double speed, double accel, const Path& path);

  double speed() const { return speed_; }    ///< m/s, the cruise speed
  double accel() const { return accel_; }    ///< m/s², 0 = speed steps
  double length() const { return length_; }  ///< m
  /// The lowest speed the curves impose (m/s): `speed` when none binds.
  double curveSpeed() const { return curve_speed_; }

  double duration() const;  ///< s, rest to rest
  /// s(t), ṡ(t), s̈(t) for any t (before 0: at the start; past the end: s = length, at rest).
  double progress(double t) const;
  double speedAt(double t) const;
  double accelAt(double t) const;

 private:
  /// From t0 on: s = s0 + v0 (t − t0) + a (t − t0)² / 2.
  struct Piece {
    double t0, s0, v0, a;
  };
  /// An interval of the path with one speed limit.
  struct Interval {
    double length, v_max;
  };
  void plan(const std::vector<Interval>& intervals);
  const Piece* pieceAt(double t) const;

  double speed_ = 0, accel_ = 0, length_ = 0, curve_speed_ = 0, duration_ = 0;
  std::vector<Piece> pieces_;
};

}  // namespace taskframe::task
