#include "taskframe/sim/cylinder_scene.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <stdexcept>

#include "bullet_math.hpp"
#include "taskframe/model/payload.hpp"

namespace taskframe::sim {

using bullet::toBt;
using bullet::toEigen;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// A ring of `count` spheres of radius `r_sphere` touching the cylinder of radius `radius` from
/// inside, at height z of the payload frame.
void addSphereRing(World& world, btCompoundShape& compound, int count, double radius,
                   double r_sphere, double z) {
  auto* sphere = world.keep(std::make_unique<btSphereShape>(r_sphere));
  const double rho = radius - r_sphere;
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * kPi * k / count;
    btTransform child;
    child.setIdentity();
    child.setOrigin(btVector3(rho * std::cos(a), rho * std::sin(a), z));
    compound.addChildShape(child, sphere);
  }
}

}  // namespace

CylinderScene::CylinderScene(World& world, RobotBody& robot, const CylinderSceneOptions& options)
    : world_(world), robot_(robot), options_(options), plane_height_(options.plane_height) {
  if (options.ring_spheres < 3) throw std::invalid_argument("the sphere ring needs >= 3 spheres");
  environment_ = makeEnvironment(world, options_);

  // The payload: collision shape = ring of spheres on the base rim (and, for a peg, rings up its
  // side every centimetre), inertia = solid cylinder.
  auto* compound = world.keep(std::make_unique<btCompoundShape>());
  const Eigen::Vector3d p_base = basePoint();
  if (options.sphere) {
    auto* sphere = world.keep(std::make_unique<btSphereShape>(options.radius));
    btTransform centre;
    centre.setIdentity();
    compound->addChildShape(centre, sphere);
  } else {
    const double z_base = p_base.z() + options.sphere_radius;
    addSphereRing(world, *compound, options.ring_spheres, options.radius, options.sphere_radius,
                  z_base);
    if (environment_->touchesPayloadSide()) {
      constexpr int kSideSpheres = 16;  // the ring's polygon is within 2 % of the radius
      for (double z = z_base + 0.01; z < 0.5 * options.height - options.sphere_radius; z += 0.01)
        addSphereRing(world, *compound, kSideSpheres, options.radius, options.sphere_radius, z);
    }
  }
  const model::PayloadInertial inertial =
      options.sphere ? model::solidSphere(options.mass, options.radius)
                     : model::solidCylinder(options.mass, options.radius, options.height);
  btRigidBody::btRigidBodyConstructionInfo info(
      options.mass, nullptr, compound,
      btVector3(inertial.inertia(0, 0), inertial.inertia(1, 1), inertial.inertia(2, 2)));
  info.m_linearDamping = 0;
  info.m_angularDamping = 0;
  info.m_friction = 1.0;  // combined friction = plane's coefficient × 1
  info.m_rollingFriction = 0;
  info.m_spinningFriction = 0;
  payload_ = world.keep(std::make_unique<btRigidBody>(info));
  payload_->setActivationState(DISABLE_DEACTIVATION);
  // The payload collides with the environment only: never with the flange or the arm.
  world.addRigidBody(payload_, kGroupPayload, kGroupEnvironment);

  // The weld: pivot at the tool origin; angular rows along the payload axes (frame A = payload
  // orientation in the link, frame B = identity: Bullet 3.24 compares frameAᵀ·(frameBᵀ·R_B)).
  T_lastcom_tool_ = robot.T_lastcom_tool();
  placePayloadAtWeld();
  const Eigen::Vector3d pivot_in_b = options.T_tool_payload.inverse().translation();
  const Eigen::Matrix3d frame_in_a = T_lastcom_tool_.linear() * options.T_tool_payload.linear();
  weld_ = std::make_unique<btMultiBodyFixedConstraint>(
      robot.multiBody(), robot.lastLinkIndex(), payload_,
      toBt(Eigen::Vector3d(T_lastcom_tool_.translation())), toBt(pivot_in_b), toBt(frame_in_a),
      btMatrix3x3::getIdentity());
  weld_->setMaxAppliedImpulse(1e9);
  world.dynamicsWorld().addMultiBodyConstraint(weld_.get());

  environment_->attach(*payload_);
}

CylinderScene::~CylinderScene() {
  if (!released_) world_.dynamicsWorld().removeMultiBodyConstraint(weld_.get());
  for (btRigidBody* b : obstacles_) world_.dynamicsWorld().removeRigidBody(b);
  environment_.reset();  // its constraint on the payload and its bodies
  world_.dynamicsWorld().removeRigidBody(payload_);
}

void CylinderScene::placePayloadAtWeld() {
  const Eigen::Isometry3d T_world_payload = robot_.toolPose() * options_.T_tool_payload;
  payload_->setWorldTransform(toBt(T_world_payload));
  payload_->setCenterOfMassTransform(toBt(T_world_payload));
  // Placed only while the arm is at rest (construction, start pose): so is the payload.
  payload_->setLinearVelocity(btVector3(0, 0, 0));
  payload_->setAngularVelocity(btVector3(0, 0, 0));
}

Eigen::Matrix<double, 6, 1> CylinderScene::weldWrenchTool() const {
  // Released: nothing hangs on the flange (the removed weld keeps its last impulses).
  if (released_) return Eigen::Matrix<double, 6, 1>::Zero();
  const Eigen::Isometry3d T_world_tool = robot_.toolPose();
  const Eigen::Matrix3d& R_world_tool = T_world_tool.linear();
  if (world_.time() == 0 && !environment_->holdsPayload()) {
    // Before the first step the solver has given the weld no impulse yet, but the payload hangs at
    // rest in the gripper (no crank holds it): the flange carries its weight at its centre of
    // mass, which is what a real sensor reads at the start. (A zero first reading made the arm
    // drop at the start and biased the tare by m g / tare samples: issue 13.)
    const Eigen::Vector3d weight = toEigen(payload_->getGravity()) / payload_->getInvMass();
    const Eigen::Vector3d r =
        toEigen(payload_->getCenterOfMassPosition()) - T_world_tool.translation();
    Eigen::Matrix<double, 6, 1> out;
    out.head<3>() = R_world_tool.transpose() * weight;
    out.tail<3>() = R_world_tool.transpose() * r.cross(weight);
    return out;
  }
  const double dt = world_.dt();
  const Eigen::Matrix3d R_world_payload = payloadPose().linear();
  Eigen::Vector3d f_world, m_payload;
  for (int i = 0; i < 3; ++i) {
    f_world[i] = weld_->getAppliedImpulse(i) / dt;
    m_payload[i] = weld_->getAppliedImpulse(3 + i) / dt;
  }
  Eigen::Matrix<double, 6, 1> out;
  out.head<3>() = R_world_tool.transpose() * f_world;
  out.tail<3>() = R_world_tool.transpose() * (R_world_payload * m_payload);
  return out;
}

ContactWrench CylinderScene::contact(const Eigen::Vector3d& p_world_o) const {
  PayloadState payload;
  payload.body = payload_;
  payload.T_world_payload = payloadPose();
  payload.p_world_base = baseCenter();
  return environment_->contact(payload, p_world_o);
}

Eigen::Vector3d CylinderScene::basePoint() const {
  return Eigen::Vector3d(0, 0, options_.sphere ? -options_.radius : -0.5 * options_.height);
}

Eigen::Isometry3d CylinderScene::payloadPose() const {
  const btTransform& T = payload_->getCenterOfMassTransform();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = toEigen(T.getBasis());
  out.translation() = toEigen(T.getOrigin());
  return out;
}

Eigen::Matrix<double, 6, 1> CylinderScene::payloadTwistAt(const Eigen::Vector3d& p_world) const {
  const Eigen::Vector3d w = toEigen(payload_->getAngularVelocity());
  const Eigen::Vector3d v_c = toEigen(payload_->getLinearVelocity());
  const Eigen::Vector3d c = toEigen(payload_->getCenterOfMassPosition());
  Eigen::Matrix<double, 6, 1> out;
  out.head<3>() = v_c + w.cross(p_world - c);
  out.tail<3>() = w;
  return out;
}

Eigen::Vector3d CylinderScene::baseCenter() const { return payloadPose() * basePoint(); }

void CylinderScene::setPlaneHeight(double height) {
  if (!environment_->setPlaneHeight(height))
    throw std::logic_error("setPlaneHeight: the scene has no plane");
  plane_height_ = height;
}

void CylinderScene::pushPayload(const Eigen::Vector3d& f_world) {
  payload_->applyCentralForce(toBt(f_world));
}

void CylinderScene::releasePayload() {
  if (released_) return;
  world_.dynamicsWorld().removeMultiBodyConstraint(weld_.get());
  released_ = true;
}

void CylinderScene::addObstacle(const Eigen::Vector3d& center, const Eigen::Vector3d& size) {
  auto* shape = world_.keep(std::make_unique<btBoxShape>(toBt(Eigen::Vector3d(0.5 * size))));
  obstacles_.push_back(addStaticBody(world_, shape, Eigen::Isometry3d(Eigen::Translation3d(center)),
                                     options_.plane_friction));
}

}  // namespace taskframe::sim
