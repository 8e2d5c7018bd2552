#include "taskframe/task/axes.hpp"

namespace taskframe::task {
namespace {
constexpr std::string_view kTwistNames[] = {"v_x", "v_y", "v_z", "w_x", "w_y", "w_z"};
constexpr std::string_view kWrenchNames[] = {"f_x", "f_y", "f_z", "m_x", "m_y", "m_z"};
constexpr std::string_view kAxisNames[] = {"x", "y", "z", "rx", "ry", "rz"};
}  // namespace

std::string_view quantityName(Quantity quantity, Axis axis) {
  return quantity == Quantity::kTwist ? kTwistNames[index(axis)] : kWrenchNames[index(axis)];
}

std::string_view axisName(Axis axis) { return kAxisNames[index(axis)]; }

std::optional<AxisQuantity> parseAxisQuantity(std::string_view name) {
  for (int i = 0; i < kAxisCount; ++i) {
    if (name == kTwistNames[i]) return AxisQuantity{Quantity::kTwist, axisAt(i)};
    if (name == kWrenchNames[i]) return AxisQuantity{Quantity::kWrench, axisAt(i)};
  }
  return std::nullopt;
}

}  // namespace taskframe::task
