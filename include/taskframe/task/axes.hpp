#pragma once
/// @file The six task-frame axes and the two kinds of quantity on each (docs/design.md: twist [v;
/// ω], wrench [f; μ]; names in files `v_x v_y v_z w_x w_y w_z` and `f_x f_y f_z m_x m_y m_z`).

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace taskframe::task {

/// Index into [x y z rx ry rz] of the task frame (the order of twists and wrenches).
enum class Axis : int { kX = 0, kY = 1, kZ = 2, kRx = 3, kRy = 4, kRz = 5 };
inline constexpr int kAxisCount = 6;

/// What a constraint on an axis is about: a component of the payload's twist (v_*, w_*) or of the
/// wrench it applies to the environment (f_*, m_*).
enum class Quantity { kTwist, kWrench };

/// A quantity on an axis, e.g. f_z = {kWrench, kZ}.
struct AxisQuantity {
  Quantity quantity = Quantity::kTwist;
  Axis axis = Axis::kX;
};

/// Name in files: "v_x" … "w_z", "f_x" … "m_z".
std::string_view quantityName(Quantity quantity, Axis axis);
/// Name of an axis for tables: "x", "y", "z", "rx", "ry", "rz".
std::string_view axisName(Axis axis);
/// Parses "v_x" … "m_z"; nullopt for anything else.
std::optional<AxisQuantity> parseAxisQuantity(std::string_view name);
/// The other quantity of the same axis (twist ↔ wrench).
inline Quantity complement(Quantity q) {
  return q == Quantity::kTwist ? Quantity::kWrench : Quantity::kTwist;
}
inline int index(Axis a) { return static_cast<int>(a); }
inline Axis axisAt(int i) { return static_cast<Axis>(i); }
/// True for x, y, z (translation / force); false for rotations / moments.
inline bool isLinear(Axis a) { return index(a) < 3; }

}  // namespace taskframe::task
