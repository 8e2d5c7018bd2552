#pragma once
/// @file Reference trajectories r_d(t), ṙ_d(t) of one task: constant, circle, line.

#include <Eigen/Core>

namespace taskframe::redundancy {

struct Reference {
  enum class Type { kConstant, kCircle, kLine };
  Type type = Type::kConstant;
  Eigen::VectorXd value;  ///< constant: r_d (task units; rpy in rad for orientation tasks)
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< circle: centre, m
  double radius = 0;                                 ///< circle: m
  double start_angle = 0;      ///< circle: angle of the start point from the first axis, rad
  double speed = 0;            ///< circle and line: path speed, m/s
  bool ccw = true;             ///< circle: counterclockwise in the task's two components
  Eigen::VectorXd start, end;  ///< line: from `start` to `end`, then holds `end`
};

struct ReferenceSample {
  Eigen::VectorXd r;     ///< r_d(t)
  Eigen::VectorXd rdot;  ///< ṙ_d(t)
};

/// r_d(t) and ṙ_d(t). Circle: r = C + R (cos φ, sin φ), φ = φ0 ± v t / R (the exam's Ex. 2).
ReferenceSample evaluate(const Reference& reference, double t);

/// Size of r_d.
int dimension(const Reference& reference);

/// The time after which the reference repeats (circle: 2πR/v), or 0 when it does not.
double period(const Reference& reference);

}  // namespace taskframe::redundancy
