#include "taskframe/control/gripped_payload.hpp"

namespace taskframe::control {
namespace {

/// The solid cylinder or sphere of the task's payload, with `mass` (kg).
model::PayloadInertial payloadInertial(const task::SceneSettings::Payload& spec, double mass) {
  return spec.shape == task::SceneSettings::Payload::Shape::kSphere
             ? model::solidSphere(mass, spec.radius)
             : model::solidCylinder(mass, spec.radius, spec.height);
}

}  // namespace

GrippedPayload grippedPayload(const task::SceneSettings::Payload& spec) {
  GrippedPayload payload;
  payload.inertial = payloadInertial(spec, spec.mass);
  payload.T_tool_payload = spec.T_tool_payload;
  payload.p_payload_origin = spec.basePoint();
  return payload;
}

Eigen::Vector3d taskOriginInPayload(const task::TaskFrameSpec& frame,
                                    const task::SceneSettings::Payload& spec,
                                    const Eigen::Isometry3d& T_world_payload_start) {
  switch (frame.origin) {
    case task::TaskFrameSpec::Origin::kPayloadBaseCenter:
      return spec.basePoint();
    case task::TaskFrameSpec::Origin::kTool:
      return spec.T_tool_payload.inverse().translation();
    case task::TaskFrameSpec::Origin::kWorldPoint:
      return T_world_payload_start.inverse() * frame.origin_world;
  }
  return Eigen::Vector3d::Zero();
}

GrippedPayload modelPayload(const task::SceneSettings::Payload& spec,
                            const task::ControllerSettings::ModelPayload& model) {
  GrippedPayload payload = grippedPayload(spec);
  const model::PayloadInertial plant = payload.inertial;
  const double mass = model.mass.value_or(spec.mass * model.mass_scale.value_or(1.0));
  payload.inertial = payloadInertial(spec, mass);
  if (model.com) payload.inertial.com = *model.com;
  if (model.com_offset) payload.inertial.com = plant.com + *model.com_offset;
  if (model.inertia) payload.inertial.inertia = model.inertia->asDiagonal();
  if (model.inertia_scale) payload.inertial.inertia = *model.inertia_scale * plant.inertia;
  return payload;
}

}  // namespace taskframe::control
