#include "taskframe/sim/velocity_plant.hpp"

#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace taskframe::sim {
namespace {

/// Max impulse of a joint without a torque limit (N·m·s per N·m of limit), effectively none.
constexpr double kUnlimitedTorque = 1e6;

}  // namespace

JointVelocityServo::JointVelocityServo(World& world, RobotBody& robot)
    : world_(world), robot_(robot), theta_dot_(Eigen::VectorXd::Zero(robot.dof())) {
  const double dt = world.dt();
  // Bullet solves a joint motor only when the links it acts on are in a simulation island, and a
  // link is only in one with a collider (measured: with a collider on the first link alone, the
  // motors of joints 3–6 applied no impulse and those joints fell freely): every link gets a
  // collider that collides with nothing (mask 0).
  for (int j = 0; j < robot.dof(); ++j)
    robot.attachCollider(j, std::make_unique<btSphereShape>(1e-3), Eigen::Isometry3d::Identity(),
                         kGroupRobot, 0);
  for (int j = 0; j < robot.dof(); ++j) {
    const double tau_max = robot.model().bodies[j].tau_max;
    const double limit = tau_max > 0 ? tau_max : kUnlimitedTorque;
    auto* motor = new btMultiBodyJointMotor(robot.multiBody(), j, 0, 0.0, limit * dt);
    motor->finalizeMultiDof();
    world.dynamicsWorld().addMultiBodyConstraint(motor);
    motors_.push_back(motor);
    max_impulse_.push_back(limit * dt);
  }
  bound_per_joint_.assign(motors_.size(), 0);
}

int JointVelocityServo::countBoundImpulses() {
  // The solver clamps a motor row's impulse to ±max; "at the bound" within 0.1 % of it.
  int at_bound = 0;
  for (std::size_t j = 0; j < motors_.size(); ++j) {
    if (std::abs(motors_[j]->getAppliedImpulse(0)) >= 0.999 * max_impulse_[j]) {
      ++at_bound;
      ++bound_per_joint_[j];
    }
  }
  if (at_bound) ++bound_steps_;
  return at_bound;
}

JointVelocityServo::~JointVelocityServo() {
  for (btMultiBodyJointMotor* motor : motors_) {
    world_.dynamicsWorld().removeMultiBodyConstraint(motor);
    delete motor;
  }
}

void JointVelocityServo::setTargets(const Eigen::VectorXd& qd) {
  // Bullet's joints integrate θ = A q (docs: RobotBody, "Coordinates").
  theta_dot_.noalias() = robot_.model().theta_from_q * qd;
  for (std::size_t j = 0; j < motors_.size(); ++j) motors_[j]->setVelocityTarget(theta_dot_[j]);
}

control::Vector6d contactStiffness(const task::HybridTask& task) {
  const task::SceneSettings& scene = task.settings.scene;
  const double k =
      scene.plane.stiffness.value_or(task.settings.controller.admittance.rigid_stiffness);
  const double r = scene.payload.radius - scene.base_ring.sphere_radius;
  control::Vector6d stiffness = control::Vector6d::Zero();
  stiffness[2] = k;
  stiffness[3] = stiffness[4] = 0.5 * k * r * r;
  if (scene.hole || scene.crank) {
    // Rigid walls or a hinge: the same nominal stiffness on every translation, its moment over
    // the payload's radius on the rotations (no derivation: a default to start from).
    stiffness.head<3>().setConstant(k);
    stiffness.tail<3>().setConstant(0.5 * k * r * r);
  }
  return stiffness;
}

control::Vector6d payloadInertia(const task::HybridTask& task) {
  const task::SceneSettings::Payload& p = task.settings.scene.payload;
  const double m = p.mass, r = p.radius, h = p.height;
  // Solid cylinder about its centre: m (3r² + h²)/12 across, m r²/2 along the axis; the task
  // origin on the base face is h/2 from the centre along the axis (Steiner).
  const double across = m * (3 * r * r + h * h) / 12.0 + m * 0.25 * h * h;
  control::Vector6d inertia;
  inertia << m, m, m, across, across, 0.5 * m * r * r;
  return inertia;
}

namespace {

control::AdmittanceDesign admittanceFor(const task::HybridTask& task, double period) {
  return control::designAdmittance(task.settings.controller.admittance, contactStiffness(task),
                                   payloadInertia(task), period, task.settings.sim.dt,
                                   task.settings.controller.servo_delay);
}

/// The robot file's qd_max per joint (rad/s; 0: none), for the first six joints.
control::Vector6d jointSpeedLimits(const model::RobotModel& robot) {
  control::Vector6d qd_max = control::Vector6d::Zero();
  for (int j = 0; j < std::min(6, robot.dof()); ++j) qd_max[j] = robot.bodies[j].qd_max;
  return qd_max;
}

}  // namespace

int controlSteps(const task::HybridTask& task) {
  const task::ControllerSettings& c = task.settings.controller;
  if (c.interface != task::ControllerSettings::Interface::kVelocity || !c.rate) return 1;
  return std::max(1, static_cast<int>(std::lround(1.0 / (*c.rate * task.settings.sim.dt))));
}

double controlPeriod(const task::HybridTask& task) {
  return controlSteps(task) * task.settings.sim.dt;
}

VelocityInterface::VelocityInterface(World& world, RobotBody& robot,
                                     control::HybridController& estimator,
                                     const task::HybridTask& task)
    : servo_(world, robot),
      design_(admittanceFor(task, controlPeriod(task))),
      stiffness_(contactStiffness(task)),
      controller_(estimator, task.settings.controller, design_, controlPeriod(task),
                  jointSpeedLimits(task.robot)),
      steps_per_period_(controlSteps(task)),
      period_(steps_per_period_ * task.settings.sim.dt),
      delay_(task.settings.controller.servo_delay),
      applied_(Eigen::VectorXd::Zero(robot.dof())),
      gains_kp_(task.settings.controller.admittance.motion_kp),
      accel_max_(
          task.settings.controller.admittance.max_acceleration.value_or(control::Vector6d::Zero())),
      qd_max_(Eigen::VectorXd::Zero(robot.dof())) {
  for (int j = 0; j < robot.dof(); ++j) qd_max_[j] = robot.model().bodies[j].qd_max;
  for (auto& c : queue_) c.setZero();
}

void VelocityInterface::reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                              const control::Vector6d& sensor) {
  controller_.reset(q, qd, sensor);
  for (auto& c : queue_) c.setZero();
  ticks_ = 0;
  applied_.setZero();
  measured_speed_ratio_ = 0;
}

VelocityInterfaceReport VelocityInterface::report() const {
  VelocityInterfaceReport r;
  const control::VelocityHybridController& c = controller_;
  r.period = period_;
  r.servo_delay = delay_;
  r.loop_gain = design_.loop_gain;
  r.critical_gain = design_.critical_gain;
  r.stiffness = stiffness_;
  r.kf = design_.kf;
  r.kfi = design_.kfi;
  r.motion_kp = gains_kp_;
  for (control::AdmittanceDesign::Bound b : design_.bound) r.bound.push_back(boundName(b));
  r.qd_max = c.jointSpeedLimit();
  r.max_acceleration = accel_max_;
  r.periods = ticks_;
  r.speed_limited_periods = c.speedLimitedPeriods();
  for (int j = 0; j < 6; ++j) r.speed_limited_per_joint.push_back(c.speedLimitedPerJoint()[j]);
  r.peak_speed_ratio = c.peakSpeedRatio();
  r.measured_speed_ratio = measured_speed_ratio_;
  r.acceleration_limited_periods = c.accelerationLimitedPeriods();
  r.motor_bound_steps = servo_.boundSteps();
  r.motor_bound_per_joint = servo_.boundPerJoint();
  return r;
}

void VelocityInterface::step(long step, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const control::Vector6d& sensor, const control::AxisCommand& command) {
  // The impulses of the last physics step (none before the first).
  if (step > 0) servo_.countBoundImpulses();
  for (Eigen::Index j = 0; j < qd.size() && j < qd_max_.size(); ++j)
    if (qd_max_[j] > 0)
      measured_speed_ratio_ = std::max(measured_speed_ratio_, std::abs(qd[j]) / qd_max_[j]);
  if (step % steps_per_period_ != 0) return;  // the servo holds the command within the period
  const int size = static_cast<int>(queue_.size());
  queue_[ticks_ % size] = controller_.step(q, qd, sensor, command);
  // The command of `delay` periods ago reaches the motors now (zero before the first).
  const long due = ticks_ - delay_;
  if (due >= 0) {
    applied_ = queue_[due % size];
  } else {
    applied_.setZero();
  }
  ++ticks_;
  servo_.setTargets(applied_);
}

}  // namespace taskframe::sim
