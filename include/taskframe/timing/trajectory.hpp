#pragma once
/// @file Joint trajectories for time scaling: a geometric path q(s) (a natural cubic spline,
/// vector valued) and a time law s(t). The same path is what the time-optimal retiming re-times.

#include <Eigen/Core>
#include <vector>

namespace taskframe::timing {

/// A natural cubic spline q(s) through `points` at strictly increasing `knots` (de Boor, A
/// Practical Guide to Splines, ch. IV; second derivatives zero at both ends). Two points give the
/// straight segment between them.
class CubicSpline {
 public:
  CubicSpline(std::vector<double> knots, std::vector<Eigen::VectorXd> points);

  int dof() const { return static_cast<int>(points_.front().size()); }
  double start() const { return knots_.front(); }
  double end() const { return knots_.back(); }
  /// q(s), q'(s) = dq/ds and q''(s); s is clamped to [start, end]. Allocates nothing when the
  /// outputs already have dof() entries.
  void evaluate(double s, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) const;

 private:
  std::vector<double> knots_;
  std::vector<Eigen::VectorXd> points_;
  std::vector<Eigen::VectorXd> second_;  ///< q'' at the knots
};

/// How the path parameter moves in time.
enum class TimeLaw {
  kQuintic,  ///< s(t) = s0 + (s1 − s0) (10τ³ − 15τ⁴ + 6τ⁵), τ = t/T: rest to rest, q̈(0) = q̈(T) = 0
  kIdentity,  ///< s = t (the path's knots are times, as for a CSV trajectory)
};

/// q(t) = path(s(t)) over [0, duration] (an identity time law starts at the path's first knot).
class Trajectory {
 public:
  Trajectory(CubicSpline path, TimeLaw law, double duration);

  const CubicSpline& path() const { return path_; }
  TimeLaw law() const { return law_; }
  double duration() const { return duration_; }
  int dof() const { return path_.dof(); }
  /// q, q̇, q̈ at time t ∈ [0, duration] (rad, rad/s, rad/s²): q̇ = q' ṡ, q̈ = q' s̈ + q'' ṡ².
  void sample(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const;
  /// s, ṡ, s̈ at time t.
  void timeLaw(double t, double& s, double& sd, double& sdd) const;

 private:
  CubicSpline path_;
  TimeLaw law_;
  double duration_;
};

/// A rest-to-rest quintic from q_start to q_end in `duration` s (a straight joint-space segment).
Trajectory quinticTrajectory(const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_end,
                             double duration);
/// A natural cubic spline through `waypoints` with chord-length knots (rad), traversed with the
/// quintic time law in `duration` s: smooth (C²) and at rest at both ends.
Trajectory waypointTrajectory(const std::vector<Eigen::VectorXd>& waypoints, double duration);
/// A natural cubic spline through samples (t_k, q_k) (times strictly increasing), s = t − t_0.
Trajectory sampledTrajectory(const std::vector<double>& times,
                             const std::vector<Eigen::VectorXd>& samples);

}  // namespace taskframe::timing
