#pragma once
/// @file The arm's links as colliders and the check that none touches the environment (issue 14):
/// a capsule along each link, from its joint frame's origin to the next one's (the last link's
/// to the tool origin), so a run whose arm passes through the table, the hole's block or any
/// other environment body is stopped and says which link touched what, and when.
///
/// The capsules are a thin envelope (kLinkRadius), inside the real links of arms like the UR5e:
/// a collision they report is real, a graze of the real link's surface may go unseen. Body 0
/// (mounted on the base, which stands on the table) has none.

#include <string>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/sim/robot_body.hpp"
#include "taskframe/sim/world.hpp"

namespace taskframe::sim {

inline constexpr double kLinkRadius = 0.03;  ///< m

/// Gives bodies 1 … n−1 of `robot` (built from `arm`) their capsule, colliding with the
/// environment group only.
void addLinkColliders(RobotBody& robot, const model::RobotModel& arm, double radius = kLinkRadius);

/// After a step: the first link found touching an environment body (a contact point at zero or
/// negative distance), or −1.
int linkTouchingEnvironment(const World& world, const RobotBody& robot);

/// The same at the bodies' current poses, before any step (runs Bullet's collision pass).
int linkTouchingEnvironmentNow(World& world, const RobotBody& robot);

}  // namespace taskframe::sim
