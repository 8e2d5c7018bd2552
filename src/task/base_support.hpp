#pragma once
// The base-support check of a face on a plane (private to the task readers): the contact holds a
// moment about the face's centre only while the centre of pressure stays on the face,
// |m| ≤ r |f_z| for a disc of radius r; beyond it the payload tips.
#include <array>
#include <optional>

#include "taskframe/task/hybrid_task.hpp"

namespace taskframe::task {

/// The first instant the moment references leave the support.
struct SupportExcess {
  double t = 0;             ///< s since the phase start
  double moment = 0;        ///< N·m, |m| = √(m_x² + m_y²) there
  double normal_force = 0;  ///< N, f_z there
  double limit = 0;         ///< N·m, r |f_z| there
};

/// Checks the references `a` every 1 ms over [0, horizon] with `offset` added (a coupling step);
/// nullopt when the support holds, or when f_z or both moments are not force-controlled.
std::optional<SupportExcess> momentSupportExcess(
    const std::array<ArtificialConstraint, kAxisCount>& a, double radius, double horizon,
    const std::array<double, kAxisCount>& offset = {});

}  // namespace taskframe::task
