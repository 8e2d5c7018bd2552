#include "taskframe/sim/precision.hpp"

#include <btBulletCollisionCommon.h>

#include <stdexcept>

namespace taskframe::sim {

bool bulletLibraryIsDoublePrecision() {
  static_assert(sizeof(btScalar) == sizeof(double), "build with BT_USE_DOUBLE_PRECISION");
  // getAabb is out of line and virtual: it runs the library's code with the library's own
  // idea of btScalar. A float library reading double-sized vectors returns nonsense.
  btSphereShape sphere(0.5);
  const btCollisionShape* shape = &sphere;
  btTransform identity;
  identity.setIdentity();
  btVector3 min, max;
  shape->getAabb(identity, min, max);
  return max.x() == 0.5 && max.y() == 0.5 && max.z() == 0.5 && min.x() == -0.5;
}

void requireDoublePrecisionBullet() {
  if (!bulletLibraryIsDoublePrecision()) {
    throw std::runtime_error(
        "the linked Bullet library is not the double-precision (-float64) build");
  }
}

}  // namespace taskframe::sim
