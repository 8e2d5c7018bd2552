#include "taskframe/sim/hybrid_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "taskframe/control/hybrid_controller.hpp"
#include "taskframe/control/hybrid_ik.hpp"
#include "taskframe/control/static_torque.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/model/payload.hpp"
#include "taskframe/sim/arm_collision.hpp"
#include "taskframe/sim/cylinder_scene.hpp"
#include "taskframe/sim/fault_injector.hpp"
#include "taskframe/sim/joint_friction.hpp"
#include "taskframe/sim/moving_average.hpp"
#include "taskframe/sim/replay_recorder.hpp"
#include "taskframe/sim/robot_body.hpp"
#include "taskframe/sim/velocity_plant.hpp"
#include "taskframe/sim/world.hpp"
#include "taskframe/sim/wrist_sensor.hpp"

namespace taskframe::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The velocity interface commands no torque: the motors carry the arm.
const control::JointVector kZeroTorque = control::JointVector::Zero(control::kMaxJoints);
constexpr double kPi = 3.14159265358979323846;
/// After a contact loss the run goes on this long (s) to show the safe hold.
constexpr double kHoldShowTime = 0.5;

using Clock = std::chrono::steady_clock;
/// This thread's CPU time in µs: the per-part breakdown stays meaningful on a loaded machine
/// (wall-clock slices would include the time other processes ran).
double cpuMicroseconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

/// Joint seeds for the start pose: the caller's, or for a six-joint arm a tool-down pose (for a
/// seven-joint one the joints' mid-range) and the same with the base turned half a turn (the
/// other shoulder side), turned with the base's yaw.
std::vector<Eigen::VectorXd> startSeeds(const model::RobotModel& robot,
                                        const HybridRunOptions& options) {
  const int dof = robot.dof();
  if (options.q_seed.size() == dof) return {options.q_seed};
  Eigen::VectorXd seed = Eigen::VectorXd::Zero(dof);
  if (dof == 6) seed << 0, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0;
  // A redundant arm: the posture of its null-space task, each joint's mid-range (the seed the IK
  // leaves least, so the run starts near the posture).
  for (int j = 0; dof > 6 && j < dof; ++j) {
    const model::Body& body = robot.bodies[j];
    if (std::isfinite(body.q_min) && std::isfinite(body.q_max))
      seed[j] = 0.5 * (body.q_min + body.q_max);
  }
  const Eigen::Matrix3d& Rb = options.T_world_base.linear();
  seed[0] += std::atan2(Rb(1, 0), Rb(0, 0));
  Eigen::VectorXd turned = seed;
  turned[0] += kPi;
  return {seed, turned};
}

/// The scene's options from the task: the payload, the plane, the hole or the crank.
CylinderSceneOptions sceneOptions(const task::HybridTask& task) {
  const task::SceneSettings& scene = task.settings.scene;
  CylinderSceneOptions o;
  o.plane_height = scene.plane.height;
  o.T_world_plane = scene.plane.pose();
  o.plane_friction = scene.plane.friction;
  o.plane_stiffness = scene.plane.stiffness.value_or(0.0);
  o.plane_damping = scene.plane.damping;
  o.radius = scene.payload.radius;
  o.height = scene.payload.height;
  o.sphere = scene.payload.shape == task::SceneSettings::Payload::Shape::kSphere;
  o.mass = scene.payload.mass;
  o.T_tool_payload = scene.payload.T_tool_payload;
  o.ring_spheres = scene.base_ring.spheres;
  o.sphere_radius = scene.base_ring.sphere_radius;
  addEnvironment(task, o);
  return o;
}

/// The arm's link that touches the environment at `q` (−1: none), found by Bullet's collision
/// pass in a throw-away world with the task's scene.
int startCollision(const model::RobotModel& arm_world, const CylinderSceneOptions& scene_options,
                   const Eigen::VectorXd& q, double dt) {
  WorldOptions world_options;
  world_options.dt = dt;
  World world(arm_world.gravity, world_options);
  RobotBody robot(world, arm_world);
  robot.setState(q, Eigen::VectorXd::Zero(arm_world.dof()));
  CylinderScene scene(world, robot, scene_options);
  addLinkColliders(robot, arm_world);
  return linkTouchingEnvironmentNow(world, robot);
}

/// The run's columns, added to its log in log.csv's order.
HybridLogColumns addColumns(HybridLog& log, const task::HybridTask& task, bool velocity_interface) {
  HybridLogColumns c;
  c.t = log.add("t");
  c.phase = log.add("phase");
  c.s = log.add("s");
  c.s_ref = log.add("s_ref");
  c.path_error = log.add("path_error");
  c.curvature = log.add("curvature");
  auto name = [](task::Quantity q, int i) {
    return std::string(task::quantityName(q, task::axisAt(i)));
  };
  for (int i = 0; i < 6; ++i) {
    c.twist[i] = log.add(name(task::Quantity::kTwist, i));
    c.twist_ref[i] = log.add(name(task::Quantity::kTwist, i) + "_ref");
  }
  for (int i = 0; i < 6; ++i) {
    c.wrench[i] = log.add(name(task::Quantity::kWrench, i));
    c.wrench_ref[i] = log.add(name(task::Quantity::kWrench, i) + "_ref");
  }
  c.f_z_avg10ms = log.add("f_z_avg10ms");
  for (int i = 0; i < 6; ++i)
    c.wrench_estimate[i] = log.add("est_" + name(task::Quantity::kWrench, i));
  c.contact_points = log.add("contact_points");
  c.cop_margin = log.add("cop_margin");
  c.tilt = log.add("tilt");
  c.contact_moment = log.add("contact_moment");
  c.path_error_est = log.add("path_error_est");
  if (!velocity_interface) c.payload_mass = log.add("payload_mass");
  if (task.settings.scene.hole) {
    c.depth = log.add("depth");
    c.axis_offset = log.add("axis_offset");
  }
  const int n = task.robot.dof();
  for (int j = 0; j < n; ++j) c.q.push_back(log.add("q" + std::to_string(j + 1)));
  for (int j = 0; j < n; ++j) c.tau.push_back(log.add("tau" + std::to_string(j + 1)));
  if (task.settings.controller.jointObserverOn()) {
    for (int j = 0; j < n; ++j) c.tau_d.push_back(log.add("tau_d" + std::to_string(j + 1)));
  }
  for (int i = 0; i < 6; ++i) c.sensor[i] = log.add("sensor_" + name(task::Quantity::kWrench, i));
  for (int j = 0; velocity_interface && j < n; ++j) {
    const std::string qd = "qd_cmd" + std::to_string(j + 1);
    c.qd_cmd.push_back(log.add(qd));
    // The robot file's speed limit as the report's band (docs/report.md: X_min, X_max).
    const bool limited = task.robot.bodies[j].qd_max > 0;
    c.qd_cmd_min.push_back(limited ? log.add(qd + "_min") : -1);
    c.qd_cmd_max.push_back(limited ? log.add(qd + "_max") : -1);
  }
  // A redundant arm: the null-space part of the posture error (rad; docs/hybrid-control.md).
  if (n > 6) c.posture_error = log.add("posture_error");
  c.dls_active = log.add("dls_active");
  c.saturated_joints = log.add("saturated_joints");
  return c;
}

}  // namespace

int HybridLogColumns::of(std::string_view quantity, bool judged) const {
  if (const std::optional<task::AxisQuantity> a = task::parseAxisQuantity(quantity)) {
    const int i = static_cast<int>(a->axis);
    if (a->quantity == task::Quantity::kTwist) return twist[i];
    return judged && i == 2 ? f_z_avg10ms : wrench[i];
  }
  if (quantity == "path_error") return path_error;
  if (quantity == "tilt") return tilt;
  if (quantity == "contact_moment") return contact_moment;
  if (quantity == "cop_margin") return cop_margin;
  return -1;
}

int HybridLogColumns::referenceOf(std::string_view quantity) const {
  const std::optional<task::AxisQuantity> a = task::parseAxisQuantity(quantity);
  if (!a) return -1;
  const int i = static_cast<int>(a->axis);
  return a->quantity == task::Quantity::kTwist ? twist_ref[i] : wrench_ref[i];
}

int HybridLog::add(const std::string& name) {
  names_.push_back(name);
  return static_cast<int>(names_.size()) - 1;
}

void HybridLog::reserve(std::size_t rows) { data_.reserve(rows * names_.size()); }

void HybridLog::beginRow() {
  row_start_ = data_.size();
  data_.resize(data_.size() + names_.size(), kNaN);
  ++rows_;
}

int HybridLog::find(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  return -1;
}

void HybridLog::write(const std::string& file, int phase_column,
                      const std::vector<std::string>& phase_names) const {
  std::ofstream out(file);
  for (std::size_t c = 0; c < names_.size(); ++c) out << (c ? "," : "") << names_[c];
  out << "\n" << std::setprecision(9);
  for (std::size_t r = 0; r < rows_; ++r) {
    for (std::size_t c = 0; c < names_.size(); ++c) {
      if (c) out << ',';
      const double v = at(r, static_cast<int>(c));
      if (static_cast<int>(c) == phase_column) {
        const int i = static_cast<int>(v);
        out << (i >= 0 && i < static_cast<int>(phase_names.size()) ? phase_names[i] : "");
      } else if (std::isfinite(v)) {
        out << v;
      }
    }
    out << '\n';
  }
}

namespace {

/// The refusal of a task whose start pose cannot be taken.
yaml::SpecError startRefusal(const task::HybridTask& task, const Eigen::Isometry3d& T_start,
                             const control::IkSolution& ik, int colliding_link) {
  const Eigen::Vector3d p = T_start.translation();
  std::ostringstream m;
  m << "the start pose (the payload's base centre at (" << p.x() << ", " << p.y() << ", " << p.z()
    << ") m, " << (task.path ? "above the path start" : "as the scene places it") << ") ";
  if (colliding_link >= 0) {
    m << "puts link '" << task.robot.bodies[colliding_link].name << "' into the environment";
  } else {
    m << "is out of reach (" << ik.position_error * 1000 << " mm away)";
  }
  return yaml::SpecError(task.path_mark, m.str());
}

/// The range of the wrench the task asks of the contact, task axes: the force references of every
/// phase in contact over the run's horizon (zero on motion axes: the contact models' natural
/// constraints; friction, when the plane has it, is left out).
control::WrenchBox forceReferenceBox(const task::HybridTask& task,
                                     std::array<yaml::Mark, 6>& marks) {
  control::WrenchBox box;
  for (const task::Phase& phase : task.phases) {
    if (!phase.in_contact) continue;
    for (int i = 0; i < 6; ++i) {
      const task::ArtificialConstraint& a = phase.artificial[i];
      if (a.quantity != task::Quantity::kWrench) continue;
      double lo = 0, hi = 0;
      a.reference.range(task.settings.sim.duration, 0, task.path_speed.speed(), lo, hi);
      if (lo < box.lo[i] || hi > box.hi[i]) marks[i] = a.mark;
      box.lo[i] = std::min(box.lo[i], lo);
      box.hi[i] = std::max(box.hi[i], hi);
    }
  }
  return box;
}

/// The refusal of a task whose force references need more than a joint's torque limit at `q`.
yaml::SpecError torqueRefusal(const task::HybridTask& task, const control::TorqueExcess& e,
                              const std::array<yaml::Mark, 6>& marks,
                              const std::optional<task::PathPoint>& where) {
  std::ostringstream m;
  m << std::setprecision(4) << "the arm cannot hold "
    << (e.axis >= 0 ? "the force references " : "its payload ");
  if (where) {
    m << "at path point s = " << where->s << " m (" << where->position.x() << ", "
      << where->position.y() << ")";
  } else {
    m << "at the start pose";
  }
  m << ": joint '" << task.robot.bodies[e.joint].name << "' would need " << e.torque
    << " N·m at rest (gravity " << e.gravity;
  if (e.axis >= 0)
    m << ", the rest mostly from "
      << task::quantityName(task::Quantity::kWrench, task::axisAt(e.axis));
  m << "), beyond its limit of " << e.torque_max << " N·m";
  return yaml::SpecError(e.axis >= 0 ? marks[e.axis] : task.path_mark, m.str());
}

}  // namespace

HybridStart planHybridStart(const task::HybridTask& task, const HybridRunOptions& options) {
  HybridStart start;
  const task::SceneSettings::Payload& payload_spec = task.settings.scene.payload;
  const control::GrippedPayload payload = control::grippedPayload(payload_spec);
  // The payload's base frame (base centre, payload axes) on the last body.
  const model::RobotModel arm_world = model::placedAt(task.robot, options.T_world_base);
  const Eigen::Isometry3d T_joint_payload = arm_world.T_last_tool * payload.T_tool_payload;
  const Eigen::Vector3d p_payload_base = payload_spec.basePoint();
  control::LastBodyFrame base_frame;
  base_frame.p_joint = T_joint_payload * p_payload_base;
  base_frame.R_joint = T_joint_payload.linear();
  start.T_world_base_face = startPose(task, options.start_clearance);
  const Eigen::Isometry3d& T_start = start.T_world_base_face;

  // The first seed that reaches the pose without a link in the environment wins.
  const CylinderSceneOptions scene_options = sceneOptions(task);
  control::IkSolution ik;
  int colliding_link = -1;
  for (const Eigen::VectorXd& seed : startSeeds(task.robot, options)) {
    ik = control::solveFramePose(arm_world, base_frame, T_start, seed);
    if (!ik.converged) continue;
    colliding_link = startCollision(arm_world, scene_options, ik.q, task.settings.sim.dt);
    if (colliding_link < 0) break;
  }
  if (!ik.converged || colliding_link >= 0) {
    start.refusal = startRefusal(task, T_start, ik, colliding_link);
    return start;
  }
  start.q = ik.q;
  // The task origin, a point fixed on the payload (for a world point: the one there at the start).
  const Eigen::Isometry3d T_world_payload_start = T_start * Eigen::Translation3d(-p_payload_base);
  start.p_payload_origin =
      control::taskOriginInPayload(task.task_frame, payload_spec, T_world_payload_start);

  // Every path point reachable, and the force references within the torque limits there.
  const model::RobotModel arm_loaded =
      model::placedAt(model::withPayload(task.robot, payload.inertial, payload.T_tool_payload),
                      options.T_world_base);
  model::Workspace ws(arm_loaded);
  const Eigen::Vector3d p_link_origin =
      model::toolPointInLastLink(arm_loaded, payload.T_tool_payload * start.p_payload_origin);
  std::array<yaml::Mark, 6> marks;
  const control::WrenchBox box = forceReferenceBox(task, marks);
  if (!task.path) {
    if (const auto e = control::staticTorqueExcess(arm_loaded, ws, start.q, p_link_origin,
                                                   task.task_frame.R_world_task, box))
      start.refusal = torqueRefusal(task, *e, marks, std::nullopt);
    return start;
  }
  const control::PathTrace trace =
      control::tracePath(arm_world, base_frame, *task.path, task.settings.scene.plane.pose(),
                         T_start.linear(), start.q);
  if (trace.unreachable) {
    const control::Unreachable& bad = *trace.unreachable;
    std::ostringstream m;
    m << "path point s = " << bad.s << " m at (" << bad.point.x() << ", " << bad.point.y()
      << ") is unreachable: " << bad.reason;
    start.refusal = yaml::SpecError(task.path_mark, m.str());
    return start;
  }
  for (const control::PathTrace::Sample& sample : trace.samples) {
    const Eigen::Matrix3d R_world_task = task.task_frame.rotationAt(sample.point);
    if (const auto e = control::staticTorqueExcess(arm_loaded, ws, sample.q, p_link_origin,
                                                   R_world_task, box)) {
      start.refusal = torqueRefusal(task, *e, marks, sample.point);
      return start;
    }
  }
  return start;
}

HybridRunResult runHybrid(const task::HybridTask& task, const HybridRunOptions& options,
                          ReplayRecorder* replay) {
  HybridRunResult result;
  const task::HybridSettings& settings = task.settings;
  const task::SceneSettings::Payload& payload_spec = settings.scene.payload;
  const double dt = settings.sim.dt;
  const double plane_z = settings.scene.plane.height;
  const Eigen::Isometry3d T_world_plane = settings.scene.plane.pose();
  const Eigen::Isometry3d T_plane_world = T_world_plane.inverse();

  control::GrippedPayload payload = control::grippedPayload(payload_spec);
  const HybridStart start = planHybridStart(task, options);
  if (start.refusal) {
    result.refusal = start.refusal;
    result.failure = start.refusal->message();
    return result;
  }
  result.q_start = start.q;
  const model::RobotModel arm_world = model::placedAt(task.robot, options.T_world_base);
  const Eigen::Isometry3d& T_start = start.T_world_base_face;
  const Eigen::Vector3d p_payload_base = payload_spec.basePoint();
  const Eigen::Isometry3d T_world_payload_start = T_start * Eigen::Translation3d(-p_payload_base);
  payload.p_payload_origin = start.p_payload_origin;
  CylinderSceneOptions scene_options = sceneOptions(task);

  // The plant.
  WorldOptions world_options;
  world_options.dt = dt;
  world_options.solver_iterations = task.settings.scene.solver_iterations;
  world_options.contact_erp = task.settings.scene.contact_erp;
  World world(arm_world.gravity, world_options);
  RobotBody robot(world, arm_world);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(task.robot.dof());
  robot.setState(start.q, zero);
  CylinderScene scene(world, robot, scene_options);
  addLinkColliders(robot, arm_world);
  WristSensor sensor(settings.sensor, dt, controlSteps(task));
  JointFriction joint_friction(arm_world, settings.scene.joint_friction);

  // The controller (no Bullet inside).
  const task::Path* path = task.path ? &*task.path : nullptr;
  // The controller's own model: the payload of `controller.model.payload` where the task gives
  // one (a model error the plant does not share).
  control::GrippedPayload model_payload =
      control::modelPayload(payload_spec, settings.controller.model_payload);
  model_payload.p_payload_origin = payload.p_payload_origin;
  control::HybridController controller(
      model::withLinkMassScale(task.robot, settings.controller.model_link_mass_scale),
      options.T_world_base, model_payload, settings.controller, task.task_frame, path,
      controlPeriod(task));
  // The velocity interface (issue 17): velocity motors, the controller at its rate.
  std::optional<VelocityInterface> velocity;
  if (settings.controller.interface == task::ControllerSettings::Interface::kVelocity)
    velocity.emplace(world, robot, controller, task);
  control::HybridPhases phases(task, dt);
  // Faults (issue 16): injected between plant and controller, detected on the controller's side.
  FaultInjector injector(task.faults, task.robot.dof(), dt);
  PlantFaults plant_faults(task.faults, dt);
  control::FaultMonitorOptions monitor_options = faultMonitorOptions(
      task.faults, settings.sensor.noise_force_sd > 0 || settings.sensor.noise_torque_sd > 0,
      std::max(task.contact.friction, settings.scene.plane.friction));
  // A compliant plane's stiffness, as the velocity interface's gain design takes it: the
  // controller's assumption about its contact (the slip check lets the contact's own sinking be).
  if (settings.scene.plane.stiffness)
    monitor_options.contact.normal_stiffness = *settings.scene.plane.stiffness;
  monitor_options.contact.period_steps = controlSteps(task);
  // A simulated plant waits for its controller: no deadline unless the caller sets one (a step
  // time measured here would also depend on the machine's load, docs/reliability.md).
  monitor_options.watchdog.step_time = options.watchdog_step_time >= 0
                                           ? options.watchdog_step_time
                                           : std::numeric_limits<double>::infinity();
  if (options.watchdog_joint_speed >= 0)
    monitor_options.watchdog.joint_speed = options.watchdog_joint_speed;
  // The robot file's joint limits (URDF, YAML q_min/q_max/qd_max) for the watchdog.
  const int dof = task.robot.dof();
  monitor_options.watchdog.q_min.resize(dof);
  monitor_options.watchdog.q_max.resize(dof);
  monitor_options.watchdog.qd_max.resize(dof);
  for (int j = 0; j < dof; ++j) {
    monitor_options.watchdog.q_min[j] = task.robot.bodies[j].q_min;
    monitor_options.watchdog.q_max[j] = task.robot.bodies[j].q_max;
    monitor_options.watchdog.qd_max[j] = task.robot.bodies[j].qd_max;
  }
  control::FaultMonitor monitor(monitor_options, dt);
  const HybridDisturbances disturbances = withTaskFaults(options.disturbances, task.faults);

  HybridLog& log = result.log;
  const HybridLogColumns& cols = result.columns = addColumns(log, task, velocity.has_value());
  const int n = task.robot.dof();
  const int max_steps = static_cast<int>(std::ceil(settings.sim.duration / dt - 1e-9));
  log.reserve(static_cast<std::size_t>(max_steps) + 1);

  for (const task::Phase& p : task.phases) result.phase_names.push_back(p.name);
  result.phase_names.push_back("hold");
  result.phase_names.push_back("done");
  const int hold_index = static_cast<int>(task.phases.size());

  if (replay) {
    replay->addRobot(arm_world);
    ReplayBody cyl;
    cyl.name = "payload";
    cyl.shape = scene_options.sphere ? ReplayShape::kSphere : ReplayShape::kCylinder;
    cyl.size = Eigen::Vector3d(payload_spec.radius, payload_spec.height, 0);
    replay->addBody(cyl);
    if (path) {
      std::vector<Eigen::Vector3d> pts;
      const int k = std::max(2, static_cast<int>(path->length() / 0.005));
      for (int i = 0; i <= k; ++i) {
        const task::PathPoint pp = path->at(path->length() * i / k);
        pts.push_back(T_world_plane * Eigen::Vector3d(pp.position.x(), pp.position.y(), 0));
      }
      replay->setPath(pts);
    }
    replay->reserve(settings.sim.duration);
  }
  const int payload_replay = replay ? static_cast<int>(replay->bodyCount()) - 1 : -1;
  const int environment_replay =
      replay ? scene.environment().draw(*replay, T_world_payload_start, p_payload_base) : -1;
  model::Workspace replay_ws(arm_world);

  Eigen::VectorXd q(n), qd(n), tau(n);
  result.saturated_per_joint.assign(n, 0);
  MovingAverage fz_average(MovingAverage::samplesIn(kContactAverageWindow, dt));
  double hold_until = -1;
  double controller_us = 0, bullet_us = 0, sensing_us = 0, logging_us = 0;

  robot.jointPositions(q);
  robot.jointVelocities(qd);
  Eigen::Matrix<double, 6, 1> exact = scene.weldWrenchTool();
  if (velocity) {
    velocity->reset(q, qd, sensor.read(exact));
  } else {
    controller.reset(q, qd, sensor.read(exact));
  }

  const Clock::time_point loop_start = Clock::now();
  const std::clock_t cpu_start = std::clock();
  long step = 0;
  for (; step < max_steps; ++step) {
    const double t = step * dt;
    const double t0 = cpuMicroseconds();
    robot.jointPositions(q);
    robot.jointVelocities(qd);
    const Eigen::Matrix<double, 6, 1>& reading = sensor.read(scene.weldWrenchTool());
    if (options.stop_time >= 0 && t >= options.stop_time - 0.5 * dt) break;
    const FaultInjector::Seen& seen = injector.apply(t, q, qd, reading);
    const Eigen::Matrix<double, 6, 1>& reading_used = monitor.sensor(t, seen.reading);
    const HybridDisturbances& d = disturbances;
    if (d.step_axis >= 0 && t >= d.step_time - 0.5 * dt) {
      phases.setReferenceOffset(d.step_axis, d.step_delta);
    }
    const control::AxisCommand& command = phases.update(t, controller);
    if (phases.finished()) break;
    if (phases.holding()) {
      if (hold_until < 0) {
        result.contact_lost = phases.contactLostAt() >= 0;  // else a fault's hold
        result.contact_lost_at = phases.contactLostAt();
        hold_until = t + kHoldShowTime;
      }
      if (t >= hold_until) break;
    }
    if (velocity) velocity->step(step, seen.q, seen.qd, reading_used, command);
    const control::JointVector& tau_command =
        velocity ? kZeroTorque : controller.step(seen.q, seen.qd, reading_used, command);
    const control::ControllerState& cs = controller.state();
    if (!cs.finite || !q.allFinite() || !qd.allFinite()) {
      result.diverged = true;
      result.failure =
          "the run diverged (non-finite state or torque) at t = " + std::to_string(t) + " s";
      break;
    }
    int saturated = 0;
    for (int j = 0; j < n; ++j) {
      const double limit = task.robot.bodies[j].tau_max;
      tau[j] = tau_command[j];
      if (limit > 0 && std::abs(tau[j]) > limit) {
        tau[j] = std::copysign(limit, tau[j]);
        ++saturated;
        ++result.saturated_per_joint[j];
      }
    }
    if (saturated) ++result.saturated_steps;
    const double t1 = cpuMicroseconds();
    monitor.afterStep(t, command, cs, seen.q, seen.qd, (t1 - t0) * 1e-6);
    if (monitor.holdRequested()) phases.requestHold();
    plant_faults.apply(t, scene);
    // The plant's unmodelled viscous joint friction (scene.joint_friction): after the motor's
    // saturation, it is the joint's, not the motor's; integrated implicitly (joint_friction.hpp).
    if (joint_friction.active()) tau += joint_friction.torque(q, qd, dt);
    robot.applyTorques(tau);
    // Disturbances.
    if (d.plane_drop_time >= 0 && result.plane_dropped_at < 0 &&
        t >= d.plane_drop_time - 0.5 * dt) {
      scene.setPlaneHeight(plane_z - d.plane_drop_depth);
      result.plane_dropped_at = t;
    }
    if (d.push_start >= 0 && t >= d.push_start - 0.5 * dt &&
        t < d.push_start + d.push_duration - 0.5 * dt) {
      scene.pushPayload(cs.T_world_task.linear() * d.push_force_task);
    }
    const Eigen::Vector3d origin_before = scene.payloadPose() * payload.p_payload_origin;
    const double t2 = cpuMicroseconds();
    world.step();
    const double t3 = cpuMicroseconds();

    // Ground truth in the task frame at the path point nearest to the true base centre.
    const ContactWrench contact = scene.contact(origin_before);
    const Eigen::Vector3d origin_now = scene.payloadPose() * payload.p_payload_origin;
    task::PathPoint gt_point;
    Eigen::Matrix3d R_wt = task.task_frame.R_world_task;
    if (path) {
      gt_point = path->closestPoint((T_plane_world * origin_now).head<2>(), cs.path_point.s, 0.05);
      R_wt = task.task_frame.rotationAt(gt_point);
    }
    Eigen::Matrix<double, 6, 1> twist_world = scene.payloadTwistAt(origin_now);
    Eigen::Matrix<double, 6, 1> twist_task, wrench_task;
    twist_task << R_wt.transpose() * twist_world.head<3>(),
        R_wt.transpose() * twist_world.tail<3>();
    wrench_task << R_wt.transpose() * contact.force_world, R_wt.transpose() * contact.moment_world;
    const Eigen::Isometry3d T_world_payload = scene.payloadPose();
    // The payload's axis against the plane's normal (the hole's or crank's axis in those scenes).
    const double tilt = std::acos(
        std::clamp(T_world_payload.linear().col(2).dot(T_start.linear().col(2)), -1.0, 1.0));
    const double fz_avg = fz_average.push(wrench_task[2]);
    const double t4 = cpuMicroseconds();

    log.beginRow();
    log.set(cols.t, t + dt);
    log.set(cols.phase, phases.holding() ? hold_index : phases.phaseIndex());
    log.set(cols.s, gt_point.s);
    log.set(cols.s_ref, command.follow_path ? command.s_ref : kNaN);
    log.set(cols.path_error, gt_point.lateral);
    log.set(cols.curvature, gt_point.curvature);
    for (int i = 0; i < 6; ++i) {
      log.set(cols.twist[i], twist_task[i]);
      log.set(cols.wrench[i], wrench_task[i]);
      if (command.force[i]) {
        log.set(cols.wrench_ref[i], command.wrench_ref[i]);
      } else {
        log.set(cols.twist_ref[i], command.twist_ref[i]);
      }
      log.set(cols.wrench_estimate[i], cs.wrench_task[i]);
      log.set(cols.sensor[i], reading[i]);
    }
    log.set(cols.f_z_avg10ms, fz_avg);
    log.set(cols.contact_points, contact.points);
    log.set(cols.cop_margin, contact.points > 0 ? contact.cop_margin : kNaN);
    log.set(cols.tilt, tilt);
    log.set(cols.contact_moment,
            contact.points > 0 ? std::hypot(wrench_task[3], wrench_task[4]) : kNaN);
    log.set(cols.path_error_est, cs.path_point.lateral);
    if (cols.payload_mass >= 0) log.set(cols.payload_mass, cs.payload_mass);
    if (cols.depth >= 0) {
      const task::SceneSettings::Hole& h = *task.settings.scene.hole;
      const Eigen::Vector3d r = T_world_payload * p_payload_base - h.center;
      log.set(cols.depth, -r.dot(h.axis));
      log.set(cols.axis_offset, (r - r.dot(h.axis) * h.axis).norm());
    }
    for (int j = 0; j < n; ++j) {
      log.set(cols.q[j], q[j]);
      log.set(cols.tau[j], tau[j]);
    }
    for (std::size_t j = 0; j < cols.tau_d.size(); ++j)
      log.set(cols.tau_d[j], controller.jointDisturbance()[j]);
    for (std::size_t j = 0; j < cols.qd_cmd.size(); ++j) {
      log.set(cols.qd_cmd[j], velocity->applied()[j]);
      if (cols.qd_cmd_max[j] >= 0) {
        log.set(cols.qd_cmd_min[j], -task.robot.bodies[j].qd_max);
        log.set(cols.qd_cmd_max[j], task.robot.bodies[j].qd_max);
      }
    }
    if (cols.posture_error >= 0) log.set(cols.posture_error, cs.posture_error);
    log.set(cols.dls_active, cs.dls_active ? 1 : 0);
    log.set(cols.saturated_joints, saturated);
    if (replay && replay->due(t)) {
      kinematics::forwardKinematics(arm_world, replay_ws, q);
      replay->beginFrame(t);
      replay->setRobotPoses(arm_world, replay_ws);
      replay->setPose(payload_replay, T_world_payload);
      if (environment_replay >= 0)
        replay->setPose(environment_replay,
                        scene_options.hole ? scene_options.hole->T_world_hole : T_world_payload);
      Eigen::Isometry3d T_task = Eigen::Isometry3d::Identity();
      T_task.linear() = R_wt;
      T_task.translation() = origin_now;
      replay->setTaskFrame(T_task);
      if (contact.points > 0) replay->setContact(contact.cop_world, contact.force_world);
    }
    const double t5 = cpuMicroseconds();
    controller_us += t1 - t0;
    bullet_us += t3 - t2;
    sensing_us += (t4 - t3) + (t2 - t1);
    logging_us += t5 - t4;
    // A link touching the environment stops the run (a real cell's protective stop).
    if (const int link = linkTouchingEnvironment(world, robot); link >= 0) {
      result.collision_link = link;
      result.collision_at = t + dt;
      std::ostringstream m;
      m << "link '" << task.robot.bodies[link].name << "' hit the environment at t = " << t + dt
        << " s";
      result.failure = m.str();
      ++step;
      break;
    }
  }
  const Clock::time_point loop_end = Clock::now();
  result.cpu_time = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  result.real_time_factor_cpu = result.cpu_time > 0 ? step * dt / result.cpu_time : 0;
  result.steps = step;
  result.sim_time = step * dt;
  phases.close(result.sim_time);
  result.phases = phases.timeline();
  result.completed = !result.diverged && result.collision_link < 0 &&
                     (phases.finished() || result.contact_lost || step >= max_steps);
  result.dls_steps = velocity ? velocity->controller().dlsSteps() : controller.dlsSteps();
  if (!velocity) {
    result.impact_hold_steps = controller.impactHoldSteps();
    result.payload_mass_model = model_payload.inertial.mass;
    result.payload_mass_identified = controller.state().payload_mass;
    result.payload_mass_weight = controller.massFit().weight();
  }
  if (velocity) result.velocity = velocity->report();
  result.faults = faultRecords(task.faults, monitor, result.contact_lost_at, result.fault_stop);
  result.wall_time = std::chrono::duration<double>(loop_end - loop_start).count();
  result.real_time_factor = result.wall_time > 0 ? result.sim_time / result.wall_time : 0;
  if (step > 0) {
    result.controller_step_us = controller_us / step;
    result.bullet_step_us = bullet_us / step;
    result.sensing_us = sensing_us / step;
    result.logging_us = logging_us / step;
  }
  return result;
}

}  // namespace taskframe::sim
