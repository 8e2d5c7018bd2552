#include "taskframe/redundancy/reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace taskframe::redundancy {

ReferenceSample evaluate(const Reference& reference, double t) {
  ReferenceSample out;
  switch (reference.type) {
    case Reference::Type::kConstant:
      out.r = reference.value;
      out.rdot = Eigen::VectorXd::Zero(reference.value.size());
      break;
    case Reference::Type::kCircle: {
      const double sign = reference.ccw ? 1.0 : -1.0;
      const double phi = reference.start_angle + sign * reference.speed * t / reference.radius;
      out.r = reference.center + reference.radius * Eigen::Vector2d(std::cos(phi), std::sin(phi));
      out.rdot = sign * reference.speed * Eigen::Vector2d(-std::sin(phi), std::cos(phi));
      break;
    }
    case Reference::Type::kLine: {
      const Eigen::VectorXd delta = reference.end - reference.start;
      const double length = delta.norm();
      const double s = std::min(reference.speed * t, length);
      const Eigen::VectorXd direction =
          length > 0 ? Eigen::VectorXd(delta / length) : Eigen::VectorXd::Zero(delta.size());
      out.r = reference.start + s * direction;
      out.rdot = reference.speed * t < length ? Eigen::VectorXd(reference.speed * direction)
                                              : Eigen::VectorXd::Zero(delta.size());
      break;
    }
  }
  return out;
}

int dimension(const Reference& reference) {
  switch (reference.type) {
    case Reference::Type::kConstant:
      return static_cast<int>(reference.value.size());
    case Reference::Type::kCircle:
      return 2;
    case Reference::Type::kLine:
      return static_cast<int>(reference.start.size());
  }
  return 0;
}

double period(const Reference& reference) {
  if (reference.type == Reference::Type::kCircle && reference.speed > 0) {
    return 2 * std::numbers::pi * reference.radius / reference.speed;
  }
  return 0;
}

}  // namespace taskframe::redundancy
