#include "taskframe/sim/arm_collision.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <memory>

namespace taskframe::sim {
namespace {

/// The link index of `object` when it is one of `robot`'s link colliders, else −1.
int robotLinkOf(const btCollisionObject* object, const RobotBody& robot) {
  const btMultiBodyLinkCollider* link = btMultiBodyLinkCollider::upcast(object);
  return link && link->m_multiBody == robot.multiBody() ? link->m_link : -1;
}

bool isEnvironment(const btCollisionObject* object) {
  const btBroadphaseProxy* proxy = object->getBroadphaseHandle();
  return proxy && (proxy->m_collisionFilterGroup & kGroupEnvironment);
}

}  // namespace

void addLinkColliders(RobotBody& robot, const model::RobotModel& arm, double radius) {
  const int n = arm.dof();
  for (int i = 1; i < n; ++i) {
    const Eigen::Vector3d p_next =
        i + 1 < n ? arm.bodies[i + 1].T_parent_joint.translation() : arm.T_last_tool.translation();
    const double length = p_next.norm();
    // A capsule whose caps end at both joint origins (a sphere when they are too close).
    Eigen::Isometry3d T_joint_shape = Eigen::Isometry3d::Identity();
    T_joint_shape.translation() = 0.5 * p_next;
    std::unique_ptr<btCollisionShape> shape;
    if (length > 2 * radius) {
      T_joint_shape.linear() =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), p_next).toRotationMatrix();
      shape = std::make_unique<btCapsuleShapeZ>(radius, length - 2 * radius);
    } else {
      shape = std::make_unique<btSphereShape>(radius);
    }
    robot.attachCollider(i, std::move(shape), T_joint_shape, kGroupRobot, kGroupEnvironment);
  }
}

int linkTouchingEnvironment(const World& world, const RobotBody& robot) {
  btDispatcher* dispatcher =
      const_cast<btMultiBodyDynamicsWorld&>(world.dynamicsWorld()).getDispatcher();
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
    const int link0 = robotLinkOf(m->getBody0(), robot), link1 = robotLinkOf(m->getBody1(), robot);
    const int link = link0 >= 0 && isEnvironment(m->getBody1())   ? link0
                     : link1 >= 0 && isEnvironment(m->getBody0()) ? link1
                                                                  : -1;
    if (link < 0) continue;
    for (int j = 0; j < m->getNumContacts(); ++j)
      if (m->getContactPoint(j).getDistance() <= 0) return link;
  }
  return -1;
}

int linkTouchingEnvironmentNow(World& world, const RobotBody& robot) {
  world.dynamicsWorld().performDiscreteCollisionDetection();
  return linkTouchingEnvironment(world, robot);
}

}  // namespace taskframe::sim
