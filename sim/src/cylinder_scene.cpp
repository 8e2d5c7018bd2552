#include "taskframe/sim/cylinder_scene.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <stdexcept>

#include "taskframe/model/payload.hpp"

namespace taskframe::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

btVector3 toBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d toEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btMatrix3x3 toBt(const Eigen::Matrix3d& R) {
  return btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                     R(2, 2));
}
Eigen::Matrix3d toEigen(const btMatrix3x3& m) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = m[i][j];
  return R;
}
btTransform toBt(const Eigen::Isometry3d& T) {
  return btTransform(toBt(Eigen::Matrix3d(T.linear())), toBt(Eigen::Vector3d(T.translation())));
}

}  // namespace

CylinderScene::CylinderScene(World& world, RobotBody& robot, const CylinderSceneOptions& options)
    : world_(world), robot_(robot), options_(options), plane_height_(options.plane_height) {
  if (options.ring_spheres < 3) throw std::invalid_argument("the sphere ring needs >= 3 spheres");
  // The plane: a static body whose top face is at plane_height, normal +z.
  auto* plane_shape = world.keep(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0));
  btRigidBody::btRigidBodyConstructionInfo plane_info(0.0, nullptr, plane_shape);
  plane_info.m_startWorldTransform.setIdentity();
  plane_info.m_startWorldTransform.setOrigin(btVector3(0, 0, plane_height_));
  plane_info.m_friction = options.plane_friction;
  plane_info.m_rollingFriction = 0;
  plane_info.m_spinningFriction = 0;
  plane_ = world.keep(std::make_unique<btRigidBody>(plane_info));
  world.addRigidBody(plane_, kGroupEnvironment, kGroupPayload | kGroupRobot | kGroupTool);

  // The payload: collision shape = ring of spheres on the base rim, inertia = solid cylinder.
  auto* compound = world.keep(std::make_unique<btCompoundShape>());
  auto* sphere = world.keep(std::make_unique<btSphereShape>(options.sphere_radius));
  const double rho = options.radius - options.sphere_radius;
  const double z = -0.5 * options.height + options.sphere_radius;
  for (int k = 0; k < options.ring_spheres; ++k) {
    const double a = 2.0 * kPi * k / options.ring_spheres;
    btTransform child;
    child.setIdentity();
    child.setOrigin(btVector3(rho * std::cos(a), rho * std::sin(a), z));
    compound->addChildShape(child, sphere);
  }
  const model::PayloadInertial inertial =
      model::solidCylinder(options.mass, options.radius, options.height);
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
}

CylinderScene::~CylinderScene() {
  world_.dynamicsWorld().removeMultiBodyConstraint(weld_.get());
  world_.dynamicsWorld().removeRigidBody(payload_);
  world_.dynamicsWorld().removeRigidBody(plane_);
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
  const double dt = world_.dt();
  const Eigen::Matrix3d R_world_tool = robot_.toolPose().linear();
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

ContactWrench CylinderScene::contact(const Eigen::Vector3d& p_world_base) const {
  ContactWrench c;
  const double dt = world_.dt();
  btDispatcher* dispatcher =
      const_cast<btMultiBodyDynamicsWorld&>(world_.dynamicsWorld()).getDispatcher();
  double weighted_x = 0, weighted_y = 0, weighted_z = 0;
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
    const bool payload_is_a = m->getBody0() == payload_;
    if (!payload_is_a && m->getBody1() != payload_) continue;
    for (int j = 0; j < m->getNumContacts(); ++j) {
      const btManifoldPoint& pt = m->getContactPoint(j);
      const double fn = pt.getAppliedImpulse() / dt;
      if (fn <= 0) continue;
      // The solver applies the normal impulse and the friction impulses (along the point's
      // lateral directions) to body A with these signs and to body B with the opposite ones.
      const Eigen::Vector3d n = toEigen(pt.m_normalWorldOnB);
      const Eigen::Vector3d f_on_a =
          fn * n + (pt.m_appliedImpulseLateral1 / dt) * toEigen(pt.m_lateralFrictionDir1) +
          (pt.m_appliedImpulseLateral2 / dt) * toEigen(pt.m_lateralFrictionDir2);
      const Eigen::Vector3d f_on_payload = (payload_is_a ? 1.0 : -1.0) * f_on_a;
      const Eigen::Vector3d p =
          toEigen(payload_is_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
      c.force_world -= f_on_payload;
      c.moment_world -= (p - p_world_base).cross(f_on_payload);
      c.normal_force += fn;
      weighted_x += fn * p.x();
      weighted_y += fn * p.y();
      weighted_z += fn * p.z();
      ++c.points;
    }
  }
  if (c.points > 0 && c.normal_force > 0) {
    c.cop_world = Eigen::Vector3d(weighted_x, weighted_y, weighted_z) / c.normal_force;
    // Margin inside the regular polygon of the sphere ring (inradius ρ cos(π/N)), measured in
    // the base face's axes.
    const Eigen::Matrix3d R = payloadPose().linear();
    const Eigen::Vector3d r = R.transpose() * (c.cop_world - p_world_base);
    const int N = options_.ring_spheres;
    const double rho = options_.radius - options_.sphere_radius;
    double margin = 1e9;
    for (int k = 0; k < N; ++k) {
      const double a = (2.0 * k + 1.0) * kPi / N;
      margin =
          std::min(margin, rho * std::cos(kPi / N) - (r.x() * std::cos(a) + r.y() * std::sin(a)));
    }
    c.cop_margin = margin;
  }
  return c;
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

Eigen::Vector3d CylinderScene::baseCenter() const {
  return payloadPose() * Eigen::Vector3d(0, 0, -0.5 * options_.height);
}

void CylinderScene::setPlaneHeight(double height) {
  plane_height_ = height;
  btTransform T;
  T.setIdentity();
  T.setOrigin(btVector3(0, 0, height));
  plane_->setWorldTransform(T);
  world_.dynamicsWorld().updateSingleAabb(plane_);
}

void CylinderScene::pushPayload(const Eigen::Vector3d& f_world) {
  payload_->applyCentralForce(toBt(f_world));
}

}  // namespace taskframe::sim
