#include "base_support.hpp"

#include <algorithm>
#include <cmath>

namespace taskframe::task {

std::optional<SupportExcess> momentSupportExcess(
    const std::array<ArtificialConstraint, kAxisCount>& a, double radius, double horizon,
    const std::array<double, kAxisCount>& offset) {
  const auto force = [&](Axis axis) { return a[index(axis)].quantity == Quantity::kWrench; };
  if (!force(Axis::kZ) || (!force(Axis::kRx) && !force(Axis::kRy))) return std::nullopt;
  const auto value = [&](Axis axis, double t) {
    return force(axis) ? a[index(axis)].reference.value(t) + offset[index(axis)] : 0.0;
  };
  const int samples = static_cast<int>(std::ceil(horizon / 1e-3));
  for (int k = 0; k <= samples; ++k) {
    SupportExcess e;
    e.t = std::min(horizon, k * 1e-3);
    e.moment = std::hypot(value(Axis::kRx, e.t), value(Axis::kRy, e.t));
    e.normal_force = value(Axis::kZ, e.t);
    e.limit = radius * std::abs(e.normal_force);
    if (e.moment > e.limit + 1e-12) return e;
  }
  return std::nullopt;
}

}  // namespace taskframe::task
