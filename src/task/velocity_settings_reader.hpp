#pragma once
/// @file The keys of the velocity interface and of the compliant plane (issue 17):
/// `controller.interface`, `controller.rate`, `controller.servo_delay`, `controller.admittance`,
/// `scene.plane.stiffness` and `scene.plane.damping`, and the checks that tie them together.

#include "taskframe/task/hybrid_settings.hpp"
#include "taskframe/yaml/reader.hpp"

namespace taskframe::task {

/// A per-axis gain ≥ 0: one number for all six axes, or a list of six [x y z rx ry rz].
Vector6d axisGains(const yaml::Reader& r, const YAML::Node& node, const std::string& what);

/// The controller keys of the velocity interface in `node` (the `controller:` map).
void readVelocityInterface(const yaml::Reader& r, const YAML::Node& node, ControllerSettings& c);

/// `scene.plane.stiffness` and `scene.plane.damping` in `plane` (the `scene.plane:` map).
void readPlaneCompliance(const yaml::Reader& r, const YAML::Node& plane, SceneSettings::Plane& p);

/// Refuses combinations that make no sense (a law of the other interface, a rate that does not
/// divide 1/dt, velocity-interface keys on the torque interface, a compliant plane in a scene
/// without one), each at the key's position.
void checkVelocityInterface(const yaml::Reader& r, const YAML::Node& root, const HybridSettings& s);

}  // namespace taskframe::task
