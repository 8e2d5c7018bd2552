// Reader of the scene/controller/sensor/sim sections of a hybrid task (hybrid_settings.hpp).
// The hybrid engineer may add keys here: see the header's note.
#include "hybrid_settings_reader.hpp"

#include <cmath>
#include <sstream>

#include "velocity_settings_reader.hpp"

namespace taskframe::task {
namespace {

/// A per-axis gain: one number for all six axes, or a list of six [x y z rx ry rz].
Vector6d gains(const yaml::Reader& r, const YAML::Node& node, const std::string& what) {
  return axisGains(r, node, what);
}

/// A direction (any non-zero length), normalised.
Eigen::Vector3d unitVector(const yaml::Reader& r, const YAML::Node& node, const std::string& what) {
  const Eigen::Vector3d v = r.vector3(node, what);
  if (!(v.norm() > 1e-9)) r.fail(node, what + " must be a non-zero vector");
  return v.normalized();
}

SceneSettings::Hole readHole(const yaml::Reader& r, const YAML::Node& node) {
  r.expectKeys(node, "scene.hole",
               {"center", "axis", "radius", "depth", "chamfer", "misalignment"});
  SceneSettings::Hole h;
  h.center = r.vector3(r.require(node, "center", "scene.hole"), "hole center");
  if (auto v = r.optional(node, "axis")) h.axis = unitVector(r, *v, "hole axis");
  h.radius = r.positive(r.require(node, "radius", "scene.hole"), "hole radius");
  h.depth = r.positive(r.require(node, "depth", "scene.hole"), "hole depth");
  if (auto v = r.optional(node, "chamfer")) h.chamfer = r.nonNegative(*v, "hole chamfer");
  if (auto v = r.optional(node, "misalignment")) {
    const Eigen::VectorXd m = r.vector(*v, "hole misalignment", 2);
    h.misalignment = m.head<2>();
  }
  return h;
}

SceneSettings::Crank readCrank(const yaml::Reader& r, const YAML::Node& node) {
  r.expectKeys(node, "scene.crank", {"center", "axis", "radius", "friction_torque"});
  SceneSettings::Crank c;
  c.center = r.vector3(r.require(node, "center", "scene.crank"), "crank center");
  if (auto v = r.optional(node, "axis")) c.axis = unitVector(r, *v, "crank axis");
  c.radius = r.positive(r.require(node, "radius", "scene.crank"), "crank radius");
  if (auto v = r.optional(node, "friction_torque"))
    c.friction_torque = r.nonNegative(*v, "crank friction_torque");
  return c;
}

SceneSettings readScene(const yaml::Reader& r, const YAML::Node& node) {
  SceneSettings s;
  r.expectKeys(node, "scene",
               {"plane", "payload", "base_ring", "solver_iterations", "contact_erp",
                "joint_friction", "hole", "crank"});
  if (auto hole = r.optional(node, "hole")) s.hole = readHole(r, *hole);
  if (auto crank = r.optional(node, "crank")) s.crank = readCrank(r, *crank);
  if (auto plane = r.optional(node, "plane")) {
    r.expectKeys(*plane, "scene.plane",
                 {"height", "friction", "normal", "point", "stiffness", "damping"});
    readPlaneCompliance(r, *plane, s.plane);
    if (auto v = r.optional(*plane, "height")) s.plane.height = r.number(*v, "plane height");
    s.plane.point = Eigen::Vector3d(0, 0, s.plane.height);
    if (auto v = r.optional(*plane, "point")) {
      if (r.optional(*plane, "height"))
        r.fail(*v, "scene.plane gives both height and point: a point of the plane fixes it");
      s.plane.point = r.vector3(*v, "plane point");
      s.plane.height = s.plane.point.z();
    }
    if (auto v = r.optional(*plane, "normal")) s.plane.normal = unitVector(r, *v, "plane normal");
    if (auto v = r.optional(*plane, "friction"))
      s.plane.friction = r.nonNegative(*v, "plane friction");
  }
  if (auto payload = r.optional(node, "payload")) {
    r.expectKeys(*payload, "scene.payload", {"shape", "radius", "height", "mass", "grasp"});
    if (auto v = r.optional(*payload, "shape")) {
      if (r.choice(*v, "payload shape", {"cylinder", "sphere"}) == "sphere")
        s.payload.shape = SceneSettings::Payload::Shape::kSphere;
    }
    if (s.payload.shape == SceneSettings::Payload::Shape::kSphere) {
      if (auto v = r.optional(*payload, "height")) r.fail(*v, "a sphere payload has no height");
      if (auto v = r.optional(node, "base_ring"))
        r.fail(*v, "scene.base_ring is a cylinder's base contact; the sphere touches at one point");
    }
    if (auto v = r.optional(*payload, "radius"))
      s.payload.radius = r.positive(*v, "payload radius");
    if (auto v = r.optional(*payload, "height"))
      s.payload.height = r.positive(*v, "payload height");
    if (auto v = r.optional(*payload, "mass")) s.payload.mass = r.positive(*v, "payload mass");
    if (auto v = r.optional(*payload, "grasp")) {
      if (v->IsScalar()) {
        r.choice(*v, "payload grasp", {"top-face"});
        s.payload.T_tool_payload = s.payload.topFaceGrasp();
      } else {
        s.payload.T_tool_payload = r.pose(*v, "payload grasp");
      }
    }
  }
  if (auto ring = r.optional(node, "base_ring")) {
    r.expectKeys(*ring, "scene.base_ring", {"spheres", "sphere_radius"});
    if (auto v = r.optional(*ring, "spheres")) {
      s.base_ring.spheres = r.integer(*v, "base_ring spheres");
      if (s.base_ring.spheres < 3)
        r.fail(*v,
               "base_ring spheres must be >= 3 (got " + std::to_string(s.base_ring.spheres) + ")");
    }
    if (auto v = r.optional(*ring, "sphere_radius")) {
      s.base_ring.sphere_radius = r.positive(*v, "base_ring sphere_radius");
      if (s.base_ring.sphere_radius >= s.payload.radius) {
        std::ostringstream o;
        o << "base_ring sphere_radius " << s.base_ring.sphere_radius
          << " m must be smaller than the payload radius " << s.payload.radius << " m";
        r.fail(*v, o.str());
      }
    }
  }
  if (auto v = r.optional(node, "solver_iterations")) {
    s.solver_iterations = r.integer(*v, "solver_iterations");
    if (s.solver_iterations < 1 || s.solver_iterations > 10000)
      r.fail(*v, "solver_iterations must be in 1..10000 (got " +
                     std::to_string(s.solver_iterations) + ")");
  }
  if (auto v = r.optional(node, "contact_erp")) {
    s.contact_erp = r.number(*v, "contact_erp");
    if (!(s.contact_erp > 0 && s.contact_erp <= 1)) {
      std::ostringstream o;
      o << "contact_erp must be in (0, 1] (got " << s.contact_erp << ")";
      r.fail(*v, o.str());
    }
  }
  if (auto v = r.optional(node, "joint_friction")) {
    // One coefficient for every joint or one per joint; the robot's joint count is checked by
    // the task reader, which knows the robot.
    s.joint_friction = v->IsScalar()
                           ? Eigen::VectorXd::Constant(1, r.nonNegative(*v, "joint_friction"))
                           : r.vector(*v, "joint_friction");
    for (int i = 0; i < s.joint_friction.size(); ++i) {
      if (s.joint_friction[i] < 0)
        r.fail(v->IsScalar() ? *v : (*v)[i], "joint_friction must be >= 0 N·m·s/rad (got " +
                                                 std::to_string(s.joint_friction[i]) + ")");
    }
  }
  return s;
}

/// `controller.model`: the controller's own model where it differs from the plant.
void readModel(const yaml::Reader& r, const YAML::Node& node, ControllerSettings& c) {
  r.expectKeys(node, "controller.model", {"payload", "link_mass_scale"});
  if (auto v = r.optional(node, "link_mass_scale")) {
    c.model_link_mass_scale = v->IsScalar()
                                  ? Eigen::VectorXd::Constant(1, r.positive(*v, "link_mass_scale"))
                                  : r.vector(*v, "link_mass_scale");
    for (int i = 0; i < c.model_link_mass_scale.size(); ++i) {
      if (!(c.model_link_mass_scale[i] > 0))
        r.fail(v->IsScalar() ? *v : (*v)[i], "link_mass_scale must be > 0 (got " +
                                                 std::to_string(c.model_link_mass_scale[i]) + ")");
    }
  }
  if (auto p = r.optional(node, "payload")) {
    r.expectKeys(*p, "controller.model.payload",
                 {"mass", "com", "inertia", "mass_scale", "inertia_scale", "com_offset"});
    // Each property is given as a value or relative to the plant's, not both.
    const auto one_of = [&](const char* absolute, const char* relative) {
      if (r.optional(*p, absolute) && r.optional(*p, relative)) {
        r.fail(*r.optional(*p, relative), std::string("controller.model.payload gives both ") +
                                              absolute + " and " + relative + ": one fixes it");
      }
    };
    one_of("mass", "mass_scale");
    one_of("inertia", "inertia_scale");
    one_of("com", "com_offset");
    if (auto v = r.optional(*p, "mass"))
      c.model_payload.mass = r.positive(*v, "model payload mass");
    if (auto v = r.optional(*p, "mass_scale"))
      c.model_payload.mass_scale = r.positive(*v, "model payload mass_scale");
    if (auto v = r.optional(*p, "inertia_scale"))
      c.model_payload.inertia_scale = r.positive(*v, "model payload inertia_scale");
    if (auto v = r.optional(*p, "com_offset"))
      c.model_payload.com_offset = r.vector(*v, "model payload com_offset", 3);
    if (auto v = r.optional(*p, "com")) c.model_payload.com = r.vector(*v, "model payload com", 3);
    if (auto v = r.optional(*p, "inertia")) {
      r.expectKeys(*v, "controller.model.payload.inertia", {"ixx", "iyy", "izz"});
      Eigen::Vector3d I;
      const char* keys[3] = {"ixx", "iyy", "izz"};
      for (int i = 0; i < 3; ++i)
        I[i] = r.positive(r.require(*v, keys[i], "controller.model.payload.inertia"), keys[i]);
      c.model_payload.inertia = I;
    }
  }
}

ControllerSettings readController(const yaml::Reader& r, const YAML::Node& node) {
  ControllerSettings c;
  r.expectKeys(
      node, "controller",
      {"law", "motion", "force", "force_filter_hz", "dls_damping", "disturbance_compensation",
       "disturbance_filter_hz", "friction_feedforward", "joint_observer_hz", "model", "interface",
       "rate", "servo_delay", "admittance", "posture"});
  if (auto v = r.optional(node, "law")) {
    if (v->IsScalar() && v->Scalar() == "raibert-craig") {
      r.fail(*v,
             "controller law 'raibert-craig' is now 'jacobian-transpose': the law is a "
             "Jacobian-transpose PD with the task inertia at the start and gravity compensation, "
             "not Raibert and Craig's (1981) hybrid law (docs/hybrid-control.md)");
    }
    const std::string law = r.choice(
        *v, "controller law", {"decoupled", "jacobian-transpose", "impedance", "admittance"});
    c.law = law == "decoupled"            ? ControllerSettings::Law::kDecoupled
            : law == "jacobian-transpose" ? ControllerSettings::Law::kJacobianTranspose
            : law == "impedance"          ? ControllerSettings::Law::kImpedance
                                          : ControllerSettings::Law::kAdmittance;
  }
  readVelocityInterface(r, node, c);
  if (auto m = r.optional(node, "motion")) {
    r.expectKeys(*m, "controller.motion", {"kp", "kd", "ki"});
    if (auto v = r.optional(*m, "kp")) c.motion_kp = gains(r, *v, "motion kp");
    if (auto v = r.optional(*m, "kd")) c.motion_kd = gains(r, *v, "motion kd");
    if (auto v = r.optional(*m, "ki")) {
      c.motion_ki = gains(r, *v, "motion ki");
    } else if (r.optional(*m, "kp") || r.optional(*m, "kd")) {
      // Hand-written K_p, K_d without K_i: the PD as written (the default K_i belongs to the
      // default K_p, K_d; with others it may not even be stable: Routh needs K_i < K_p K_d).
      c.motion_ki.setZero();
    }
  }
  if (auto f = r.optional(node, "force")) {
    r.expectKeys(*f, "controller.force", {"kp", "ki", "kd", "windup"});
    if (auto v = r.optional(*f, "kd")) c.force_kd = gains(r, *v, "force kd");
    if (auto v = r.optional(*f, "kp")) c.force_kp = gains(r, *v, "force kp");
    if (auto v = r.optional(*f, "ki")) c.force_ki = gains(r, *v, "force ki");
    if (auto v = r.optional(*f, "windup")) c.force_windup = gains(r, *v, "force windup");
  }
  if (auto v = r.optional(node, "force_filter_hz"))
    c.force_filter_hz = r.positive(*v, "force_filter_hz");
  if (auto v = r.optional(node, "dls_damping")) c.dls_damping = r.nonNegative(*v, "dls_damping");
  if (auto v = r.optional(node, "disturbance_compensation"))
    c.disturbance_compensation = r.boolean(*v, "disturbance_compensation");
  if (auto v = r.optional(node, "disturbance_filter_hz"))
    c.disturbance_filter_hz = r.positive(*v, "disturbance_filter_hz");
  if (auto v = r.optional(node, "friction_feedforward"))
    c.friction_feedforward = r.boolean(*v, "friction_feedforward");
  if (auto v = r.optional(node, "joint_observer_hz"))
    c.joint_observer_hz = r.nonNegative(*v, "joint_observer_hz");
  if (auto v = r.optional(node, "model")) readModel(r, *v, c);
  if (auto p = r.optional(node, "posture")) {
    // The null-space posture task of a 7-joint arm (a 6-joint arm refuses it: readHybridTask).
    r.expectKeys(*p, "controller.posture", {"kp", "kd"});
    if (auto v = r.optional(*p, "kp")) c.posture.kp = r.nonNegative(*v, "posture kp");
    if (auto v = r.optional(*p, "kd")) c.posture.kd = r.nonNegative(*v, "posture kd");
  }
  return c;
}

SensorSettings readSensor(const yaml::Reader& r, const YAML::Node& node) {
  SensorSettings s;
  r.expectKeys(node, "sensor", {"bias", "noise", "filter_hz", "delay_steps", "sampling"});
  if (auto v = r.optional(node, "bias")) s.bias = r.vector(*v, "sensor bias", 6);
  if (auto n = r.optional(node, "noise")) {
    r.expectKeys(*n, "sensor.noise", {"force_sd", "torque_sd"});
    if (auto v = r.optional(*n, "force_sd")) s.noise_force_sd = r.nonNegative(*v, "force_sd");
    if (auto v = r.optional(*n, "torque_sd")) s.noise_torque_sd = r.nonNegative(*v, "torque_sd");
  }
  if (auto v = r.optional(node, "filter_hz")) s.filter_hz = r.nonNegative(*v, "sensor filter_hz");
  if (auto v = r.optional(node, "delay_steps")) {
    s.delay_steps = r.integer(*v, "sensor delay_steps");
    if (s.delay_steps < 0 || s.delay_steps > SensorSettings::kMaxDelaySteps)
      r.fail(*v, "sensor delay_steps must be in 0.." +
                     std::to_string(SensorSettings::kMaxDelaySteps) + " (got " +
                     std::to_string(s.delay_steps) + ")");
  }
  if (auto v = r.optional(node, "sampling"))
    if (r.choice(*v, "sensor sampling", {"instant", "period-mean"}) == "period-mean")
      s.sampling = SensorSettings::Sampling::kPeriodMean;
  return s;
}

SimSettings readSim(const yaml::Reader& r, const YAML::Node& node) {
  SimSettings s;
  r.expectKeys(node, "sim", {"dt", "duration"});
  if (auto v = r.optional(node, "dt")) s.dt = r.positive(*v, "sim dt");
  if (auto v = r.optional(node, "duration")) s.duration = r.positive(*v, "sim duration");
  if (s.dt > s.duration) r.fail(node, "sim dt must not exceed the duration");
  return s;
}

}  // namespace

HybridSettings readHybridSettings(const yaml::Reader& reader, const YAML::Node& root) {
  HybridSettings settings;
  if (auto n = reader.optional(root, "scene")) settings.scene = readScene(reader, *n);
  if (auto n = reader.optional(root, "controller"))
    settings.controller = readController(reader, *n);
  if (auto n = reader.optional(root, "sensor")) settings.sensor = readSensor(reader, *n);
  if (auto n = reader.optional(root, "sim")) settings.sim = readSim(reader, *n);
  checkVelocityInterface(reader, root, settings);
  return settings;
}

}  // namespace taskframe::task
