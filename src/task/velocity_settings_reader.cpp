#include "velocity_settings_reader.hpp"

#include <cmath>
#include <initializer_list>
#include <sstream>

namespace taskframe::task {
namespace {

const char* lawName(ControllerSettings::Law law) {
  switch (law) {
    case ControllerSettings::Law::kDecoupled:
      return "decoupled";
    case ControllerSettings::Law::kJacobianTranspose:
      return "jacobian-transpose";
    case ControllerSettings::Law::kImpedance:
      return "impedance";
    case ControllerSettings::Law::kAdmittance:
      return "admittance";
  }
  return "";
}

/// Refuses the first of `keys` that `controller` has: "controller KEY `why`".
void refuseKeys(const yaml::Reader& r, const YAML::Node& controller,
                std::initializer_list<const char*> keys, const std::string& why) {
  for (const char* key : keys) {
    if (r.optional(controller, key))
      r.fail(r.keyNode(controller, key), std::string("controller ") + key + " " + why);
  }
}

}  // namespace

Vector6d axisGains(const yaml::Reader& r, const YAML::Node& node, const std::string& what) {
  if (node.IsScalar()) return Vector6d::Constant(r.nonNegative(node, what));
  const Eigen::VectorXd v = r.vector(node, what, 6);
  for (int i = 0; i < 6; ++i) {
    if (v(i) < 0) r.fail(node[i], what + " must be >= 0 (got " + std::to_string(v(i)) + ")");
  }
  return v;
}

void readVelocityInterface(const yaml::Reader& r, const YAML::Node& node, ControllerSettings& c) {
  if (auto v = r.optional(node, "interface")) {
    c.interface = r.choice(*v, "controller interface", {"torque", "velocity"}) == "velocity"
                      ? ControllerSettings::Interface::kVelocity
                      : ControllerSettings::Interface::kTorque;
    // The velocity interface's own law unless the file names one (checked below).
    if (c.interface == ControllerSettings::Interface::kVelocity && !r.optional(node, "law"))
      c.law = ControllerSettings::Law::kAdmittance;
  }
  if (auto v = r.optional(node, "rate")) c.rate = r.positive(*v, "controller rate");
  if (auto v = r.optional(node, "servo_delay")) {
    c.servo_delay = r.integer(*v, "controller servo_delay");
    if (c.servo_delay < 0 || c.servo_delay > ControllerSettings::kMaxServoDelay) {
      std::ostringstream m;
      m << "controller servo_delay must be in 0.." << ControllerSettings::kMaxServoDelay
        << " control periods (got " << c.servo_delay << ")";
      r.fail(*v, m.str());
    }
  }
  if (auto a = r.optional(node, "admittance")) {
    r.expectKeys(*a, "controller.admittance",
                 {"kp", "ki", "kf", "kfi", "loop_gain", "inertial_margin", "max_acceleration"});
    ControllerSettings::Admittance& g = c.admittance;
    if (auto v = r.optional(*a, "kp")) g.motion_kp = axisGains(r, *v, "admittance kp");
    if (auto v = r.optional(*a, "ki")) g.motion_ki = axisGains(r, *v, "admittance ki");
    if (auto v = r.optional(*a, "kf")) g.kf = axisGains(r, *v, "admittance kf");
    if (auto v = r.optional(*a, "kfi")) g.kfi = axisGains(r, *v, "admittance kfi");
    if (auto v = r.optional(*a, "inertial_margin"))
      g.inertial_margin = r.positive(*v, "admittance inertial_margin");
    if (auto v = r.optional(*a, "loop_gain")) g.loop_gain = r.positive(*v, "admittance loop_gain");
    if (auto v = r.optional(*a, "max_acceleration"))
      g.max_acceleration = axisGains(r, *v, "admittance max_acceleration");
  }
}

void readPlaneCompliance(const yaml::Reader& r, const YAML::Node& plane, SceneSettings::Plane& p) {
  if (auto v = r.optional(plane, "stiffness")) p.stiffness = r.positive(*v, "plane stiffness");
  if (auto v = r.optional(plane, "damping")) {
    p.damping = r.nonNegative(*v, "plane damping");
    if (!p.stiffness)
      r.fail(r.keyNode(plane, "damping"),
             "plane damping needs a plane stiffness (the rigid plane has no damping to set)");
  }
}

void checkVelocityInterface(const yaml::Reader& r, const YAML::Node& root,
                            const HybridSettings& s) {
  const ControllerSettings& c = s.controller;
  const bool velocity = c.interface == ControllerSettings::Interface::kVelocity;
  if (auto scene = r.optional(root, "scene")) {
    if (auto plane = r.optional(*scene, "plane")) {
      if ((s.scene.hole || s.scene.crank) && r.optional(*plane, "stiffness"))
        r.fail(r.keyNode(*plane, "stiffness"),
               "plane stiffness needs the plane scene (this scene has a hole or a crank instead)");
    }
  }
  const auto controller = r.optional(root, "controller");
  if (!controller) return;
  if (auto law = r.optional(*controller, "law")) {
    const bool admittance = c.law == ControllerSettings::Law::kAdmittance;
    if (velocity && !admittance) {
      std::ostringstream m;
      m << "controller law " << lawName(c.law)
        << " commands joint torques; interface velocity needs law admittance";
      r.fail(*law, m.str());
    }
    if (!velocity && admittance)
      r.fail(*law,
             "controller law admittance commands joint velocities: it needs interface velocity");
  }
  if (!velocity) {
    refuseKeys(r, *controller, {"rate", "servo_delay", "admittance"},
               "belongs to interface velocity (the torque interface runs every physics step)");
  }
  if (c.law != ControllerSettings::Law::kDecoupled) {
    // What only the decoupled torque law does (docs/hybrid-control.md).
    refuseKeys(r, *controller,
               {"disturbance_compensation", "disturbance_filter_hz", "friction_feedforward",
                "joint_observer_hz"},
               std::string("belongs to law decoupled (this task's law is ") + lawName(c.law) + ")");
  }
  if (auto v = r.optional(*controller, "rate")) {
    // The controller runs every m-th physics step: m = 1 / (rate·dt) must be a whole number ≥ 1.
    const double m = 1.0 / (*c.rate * s.sim.dt);
    const double whole = std::round(m);
    if (whole < 1 || std::abs(m - whole) > 1e-6 * whole) {
      std::ostringstream o;
      o << "controller rate " << *c.rate
        << " Hz does not divide the physics rate 1/dt = " << 1.0 / s.sim.dt
        << " Hz (1/(rate·dt) = " << m << " must be a whole number >= 1)";
      r.fail(*v, o.str());
    }
  }
}

}  // namespace taskframe::task
