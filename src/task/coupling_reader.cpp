// Reader of `coupling:` (coupling_request.hpp).
#include "coupling_reader.hpp"

#include <array>
#include <optional>
#include <string>

#include "base_support.hpp"
#include "number_text.hpp"

namespace taskframe::task {
namespace {

const Phase& phaseToStep(const yaml::Reader& r, const YAML::Node& node, const HybridTask& task,
                         std::string& name) {
  if (auto v = r.optional(node, "phase")) {
    name = r.string(*v, "coupling phase");
    for (const Phase& p : task.phases) {
      if (p.name != name) continue;
      if (!p.in_contact) r.fail(*v, "coupling phase '" + name + "' is not in contact");
      return p;
    }
    r.fail(*v, "coupling phase '" + name + "' is not one of the task's phases");
  }
  for (const Phase& p : task.phases) {
    if (!p.in_contact) continue;
    name = p.name;
    return p;
  }
  r.fail(node, "coupling needs a phase in contact; the task has none");
}

}  // namespace

CouplingRequest readCouplingRequest(const yaml::Reader& r, const YAML::Node& node,
                                    const HybridTask& task) {
  r.expectKeys(node, "coupling", {"phase", "after", "observe", "steps", "max"});
  CouplingRequest c;
  const Phase& phase = phaseToStep(r, node, task, c.phase);
  if (auto v = r.optional(node, "after")) c.after = r.positive(*v, "coupling after");
  if (auto v = r.optional(node, "observe")) c.observe = r.positive(*v, "coupling observe");
  if (auto v = r.optional(node, "max")) c.max = r.positive(*v, "coupling max");
  if (phase.nominal_duration > 0 && c.after + c.observe > phase.nominal_duration) {
    const YAML::Node at = r.optional(node, "after") ? *r.optional(node, "after") : node;
    r.fail(at, "coupling after + observe = " + str(c.after + c.observe) +
                   " s is longer than phase '" + c.phase + "' (" + str(phase.nominal_duration) +
                   " s)");
  }

  const YAML::Node steps = r.require(node, "steps", "coupling");
  if (!steps.IsMap()) r.fail(steps, "coupling steps must be a map like {v_x: 0.01, f_z: -2}");
  for (const auto& kv : steps) {
    const std::string key = kv.first.Scalar();
    const std::optional<AxisQuantity> q = parseAxisQuantity(key);
    if (!q) r.fail(kv.first, "coupling steps: '" + key + "' is not an axis quantity (v_x … m_z)");
    const int i = index(q->axis);
    const ArtificialConstraint& a = phase.artificial[i];
    if (a.quantity != q->quantity) {
      r.fail(kv.first, "coupling steps: " + key + " is a natural constraint in phase '" + c.phase +
                           "'; the artificial quantity on axis " + std::string(axisName(q->axis)) +
                           " is " + std::string(quantityName(a.quantity, q->axis)));
    }
    if (c.step[i]) r.fail(kv.first, "coupling steps: " + key + " is given twice");
    const double step = r.number(kv.second, "coupling step " + key);
    if (step == 0) r.fail(kv.second, "coupling step " + key + " must not be zero");
    if (isPlaneContact(task.contact.type) && q->quantity == Quantity::kWrench &&
        q->axis == Axis::kZ) {
      double lo = 0, hi = 0;
      const double horizon =
          phase.nominal_duration > 0 ? phase.nominal_duration : task.settings.sim.duration;
      a.reference.range(horizon, 0, task.path_speed.speed(), lo, hi);
      if (hi + step >= 0) {
        r.fail(kv.second, "coupling step f_z = " + str(step) + " N takes the normal force to " +
                              str(hi + step) +
                              " N >= 0, which would pull on the plane (f_z < 0 presses)");
      }
    }
    c.step[i] = step;
  }
  // A moment step must keep the phase's references inside the base's support (one step at a
  // time, as the run makes them).
  if (task.contact.type == ContactType::kFaceOnPlane) {
    const double horizon =
        phase.nominal_duration > 0 ? phase.nominal_duration : task.settings.sim.duration;
    for (const Axis axis : {Axis::kRx, Axis::kRy}) {
      const int i = index(axis);
      if (!c.step[i] || phase.artificial[i].quantity != Quantity::kWrench) continue;
      std::array<double, kAxisCount> offset{};
      offset[i] = *c.step[i];
      const std::optional<SupportExcess> e = momentSupportExcess(
          phase.artificial, task.settings.scene.payload.radius, horizon, offset);
      if (e) {
        const std::string key(quantityName(Quantity::kWrench, axis));
        r.fail(steps[key], "coupling step " + key + " = " + str(*c.step[i]) +
                               " N·m takes the moment to " + str(e->moment) +
                               " N·m, more than the base holds (r |f_z| = " + str(e->limit) +
                               " N·m): the payload would tip");
      }
    }
  }
  for (int i = 0; i < kAxisCount; ++i) {
    const ArtificialConstraint& a = phase.artificial[i];
    if (!c.step[i]) {
      r.fail(steps, "coupling steps: missing a step for " +
                        std::string(quantityName(a.quantity, axisAt(i))) +
                        " (every artificial axis of phase '" + c.phase + "' needs one)");
    }
  }
  return c;
}

}  // namespace taskframe::task
