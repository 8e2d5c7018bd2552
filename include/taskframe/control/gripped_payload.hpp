#pragma once
/// @file The rigidly gripped payload as the controller knows it: its inertia, where it sits on the
/// tool, and the task origin o_T on it (docs/hybrid-control.md, "Frames and signs").

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "taskframe/model/payload.hpp"
#include "taskframe/task/hybrid_settings.hpp"
#include "taskframe/task/hybrid_task.hpp"

namespace taskframe::control {

/// The rigidly gripped payload as the controller knows it.
struct GrippedPayload {
  model::PayloadInertial inertial;  ///< payload frame
  Eigen::Isometry3d T_tool_payload = Eigen::Isometry3d::Identity();
  /// o_T in the payload frame, m: a point fixed on the payload (task_frame.origin; see
  /// taskOriginInPayload).
  Eigen::Vector3d p_payload_origin = Eigen::Vector3d::Zero();
};

/// o_T in the payload frame for `task_frame.origin` (m): the base centre (0, 0, −height/2), the
/// tool origin, or the payload point at the world point `origin: [x, y, z]` when the payload is
/// at `T_world_payload_start` (so a frame on a crank's axle stays there as the handle turns).
Eigen::Vector3d taskOriginInPayload(const task::TaskFrameSpec& frame,
                                    const task::SceneSettings::Payload& spec,
                                    const Eigen::Isometry3d& T_world_payload_start);

/// The task file's gripped cylinder as the controller knows it: a solid cylinder whose base
/// centre (the task origin) is at z = −height/2 in the payload frame.
GrippedPayload grippedPayload(const task::SceneSettings::Payload& spec);

/// The payload as the controller's model has it: the task's cylinder with the fields of
/// `controller.model.payload` that are set (mass, COM, principal inertia, or the plant's scaled
/// or offset by them) replacing the plant's. Without an inertia field the inertia is the solid's
/// of the model's mass.
GrippedPayload modelPayload(const task::SceneSettings::Payload& spec,
                            const task::ControllerSettings::ModelPayload& model);

}  // namespace taskframe::control
