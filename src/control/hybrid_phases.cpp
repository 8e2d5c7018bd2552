#include "taskframe/control/hybrid_phases.hpp"

#include <algorithm>
#include <cmath>

namespace taskframe::control {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// {path: end} holds when the measured progress is this close to the path's length (m).
constexpr double kPathEndTolerance = 5e-4;

bool isTare(const std::string& name) { return name.find("tare") != std::string::npos; }

}  // namespace

HybridPhases::HybridPhases(const task::HybridTask& task, double dt, ContactLossRule loss)
    : task_(task), dt_(dt), loss_(loss) {
  timeline_.reserve(task.phases.size() + 2);
  const auto natural = task::naturalConstraintsOf(task.contact);
  // A plane contact's tangent directions (its normal is T's z); the other contacts' untransmitted
  // forces are not measured yet.
  for (int i = 0; i < 3; ++i)
    untransmitted_force_[i] =
        task::isPlaneContact(task.contact.type) && natural[i] == task::Quantity::kWrench;
  plane_contact_ = task::isPlaneContact(task.contact.type);
  clamp_touch_ = task.settings.controller.decoupledTorque();
  plane_friction_ = plane_contact_ ? task.contact.friction : 0.0;
  if (task.contact.type == task::ContactType::kFaceOnPlane)
    support_radius_ = task.settings.scene.payload.radius;
}

const std::string& HybridPhases::phaseName() const {
  if (holding_) return hold_name_;
  if (finished_ || index_ < 0) return done_name_;
  return task_.phases[index_].name;
}

void HybridPhases::enter(int index, double t, HybridController& controller) {
  if (!timeline_.empty()) timeline_.back().end = t;
  if (index_ >= 0 && !holding_ && isTare(task_.phases[index_].name))
    controller.estimator().endTare();
  index_ = index;
  phase_start_ = t;
  low_force_steps_ = 0;
  if (index >= static_cast<int>(task_.phases.size())) {
    finished_ = true;
    return;
  }
  const task::Phase& phase = task_.phases[index];
  timeline_.push_back({phase.name, t, t});
  if (isTare(phase.name)) controller.estimator().beginTare();
  controller.restartTargets();
  const ControllerState& s = controller.state();
  twist_start_ = s.twist_task;
  wrench_start_ = s.wrench_task;
  s_start_ = s.path_point.s;
  s_ref_ = s_start_;
  for (int i = 0; i < 6; ++i) {
    ref0_[i] = phase.artificial[i].reference.value(0.0, task_.path_speed.speedAt(0.0));
    // With the decoupled torque law an axis that becomes force-controlled (a touch) ramps up
    // from the measured wrench toward its reference, never from beyond it: a measurement past
    // the reference at a touch is the impact's, the estimate's inertial error (m − m̂) a_c
    // included, not a contact force the reference should start from (docs/hybrid-control.md,
    // "Phases").
    // command_ is still the last step's: its S_f is what the controller force-controlled so far.
    if (clamp_touch_ && phase.artificial[i].quantity == task::Quantity::kWrench &&
        !command_.force[i])
      wrench_start_[i] =
          std::clamp(wrench_start_[i], std::min(0.0, ref0_[i]), std::max(0.0, ref0_[i]));
  }
}

bool HybridPhases::holds(const task::Condition& c, double tp, const ControllerState& s) const {
  using Type = task::Condition::Type;
  switch (c.type) {
    case Type::kBelow:
    case Type::kAbove: {
      const int i = task::index(c.quantity.axis);
      const double v =
          c.quantity.quantity == task::Quantity::kTwist ? s.twist_task[i] : s.wrench_task[i];
      return c.type == Type::kBelow ? v < c.threshold : v > c.threshold;
    }
    case Type::kPathEnd:
      return task_.path && s.path_point.s >= task_.path->length() - kPathEndTolerance;
    case Type::kTime:
      return tp >= c.threshold - 0.5 * dt_;
    case Type::kAny:
      for (const task::Condition& child : c.children)
        if (holds(child, tp, s)) return true;
      return false;
    case Type::kAll:
      for (const task::Condition& child : c.children)
        if (!holds(child, tp, s)) return false;
      return !c.children.empty();
  }
  return false;
}

const AxisCommand& HybridPhases::update(double t, HybridController& controller) {
  if (index_ < 0) enter(0, t, controller);
  const ControllerState& s = controller.state();
  if (!finished_ && !holding_) {
    // Contact loss (a fault): the estimated normal force vanished while it was controlled.
    const task::Phase& phase = task_.phases[index_];
    const double tp = t - phase_start_;
    if (phase.in_contact && phase.selection.isForce(task::Axis::kZ) && tp > kBlendTime) {
      const double ref = command_.wrench_ref[2];
      const bool low = std::abs(s.wrench_task[2]) < loss_.fraction * std::abs(ref);
      low_force_steps_ = low ? low_force_steps_ + 1 : 0;
      if (low_force_steps_ >= loss_.steps) {
        lost_at_ = t;
        return enterHold(t, controller);
      }
    }
    if (hold_requested_) return enterHold(t, controller);
    if (holds(phase.until, tp, s)) enter(index_ + 1, t, controller);
  }
  if (finished_ || holding_) {
    // After the last phase (or a fault) hold the pose: every axis motion-controlled at rest.
    if (finished_ && command_.follow_path) controller.restartTargets();
    command_ = AxisCommand{};
    return command_;
  }
  const task::Phase& phase = task_.phases[index_];
  const double tp = t - phase_start_;
  const double path_speed = task_.path_speed.speedAt(tp);
  const double path_accel = task_.path_speed.accelAt(tp);
  // Half-cosine blend weight from the measured value into the reference, and its rate.
  double w = 0, w_dot = 0;
  if (tp < kBlendTime) {
    w = 0.5 * (1.0 + std::cos(kPi * tp / kBlendTime));
    w_dot = -0.5 * kPi / kBlendTime * std::sin(kPi * tp / kBlendTime);
  }
  command_.follow_path = phase.follows_path && task_.path.has_value();
  command_.in_contact = phase.in_contact;
  for (int i = 0; i < 3; ++i)
    command_.untransmitted_force[i] = phase.in_contact && untransmitted_force_[i];
  command_.friction = phase.in_contact ? plane_friction_ : 0.0;
  command_.on_plane = phase.in_contact && plane_contact_;
  command_.support_radius = phase.in_contact ? support_radius_ : 0.0;
  for (int i = 0; i < 6; ++i) {
    const task::ArtificialConstraint& a = phase.artificial[i];
    const double value = a.reference.value(tp, path_speed) + (phase.in_contact ? offset_[i] : 0.0);
    const double rate = a.reference.rate(tp, path_accel);
    const bool force = a.quantity == task::Quantity::kWrench;
    command_.force[i] = force;
    if (force) {
      command_.wrench_ref[i] = value + (wrench_start_[i] - ref0_[i]) * w;
      command_.twist_ref[i] = 0;
      command_.accel_ref[i] = 0;
    } else {
      command_.twist_ref[i] = value + (twist_start_[i] - ref0_[i]) * w;
      command_.accel_ref[i] = rate + (twist_start_[i] - ref0_[i]) * w_dot;
      command_.wrench_ref[i] = 0;
    }
  }
  if (command_.follow_path) {
    const double length = task_.path->length();
    s_ref_ = std::min(length, s_ref_ + command_.twist_ref[0] * dt_);
    command_.s_ref = s_ref_;
    // Past the end of the path the progress reference stops: so does its speed.
    if (s_ref_ >= length) {
      command_.twist_ref[0] = 0;
      command_.accel_ref[0] = 0;
    }
  }
  return command_;
}

const AxisCommand& HybridPhases::enterHold(double t, HybridController& controller) {
  holding_ = true;
  timeline_.back().end = t;
  timeline_.push_back({hold_name_, t, t});
  if (isTare(task_.phases[index_].name)) controller.estimator().endTare();
  controller.restartTargets();
  command_ = AxisCommand{};
  return command_;
}

void HybridPhases::close(double t) {
  if (!timeline_.empty()) timeline_.back().end = t;
}

}  // namespace taskframe::control
