#include "taskframe/sim/environment.hpp"

#include <BulletDynamics/ConstraintSolver/btHingeConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "bullet_math.hpp"
#include "taskframe/sim/cylinder_scene.hpp"
#include "taskframe/sim/replay_recorder.hpp"

namespace taskframe::sim {

using bullet::toBt;
using bullet::toEigen;

namespace {

constexpr double kPi = 3.14159265358979323846;

// --- The plane ----------------------------------------------------------------------------

/// A static plane whose top face is the x–y plane of T_world_plane (normal its z), friction and
/// compliance from the task. The payload touches it through its base ring (or its sphere).
class PlaneEnvironment final : public Environment {
 public:
  PlaneEnvironment(World& world, const CylinderSceneOptions& options)
      : world_(world), options_(options) {
    auto* shape = world.keep(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0));
    plane_ = addStaticBody(world, shape, options.T_world_plane, options.plane_friction);
    // Compliant plane: each of the ring's N points gets k/N and c/N (Bullet adds the payload's
    // default contact damping, 0.1 N·s/m per point; btManifoldResult: stiffnesses in series).
    if (options.plane_stiffness > 0)
      plane_->setContactStiffnessAndDamping(options.plane_stiffness / options.ring_spheres,
                                            options.plane_damping / options.ring_spheres);
  }
  ~PlaneEnvironment() override { world_.dynamicsWorld().removeRigidBody(plane_); }

  ContactWrench contact(const PayloadState& payload,
                        const Eigen::Vector3d& p_world_o) const override {
    ContactWrench c = manifoldWrench(world_, *payload.body, p_world_o);
    if (c.points == 0 || c.normal_force <= 0 || options_.sphere) return c;
    // Margin inside the regular polygon of the sphere ring (inradius ρ cos(π/N)), measured in
    // the base face's axes.
    const Eigen::Vector3d r =
        payload.T_world_payload.linear().transpose() * (c.cop_world - payload.p_world_base);
    const int N = options_.ring_spheres;
    const double rho = options_.radius - options_.sphere_radius;
    double margin = 1e9;
    for (int k = 0; k < N; ++k) {
      const double a = (2.0 * k + 1.0) * kPi / N;
      margin =
          std::min(margin, rho * std::cos(kPi / N) - (r.x() * std::cos(a) + r.y() * std::sin(a)));
    }
    c.cop_margin = margin;
    return c;
  }

  bool setPlaneHeight(double height) override {
    Eigen::Isometry3d T = options_.T_world_plane;
    T.translation() += (height - options_.plane_height) * T.linear().col(2);
    plane_->setWorldTransform(toBt(T));
    world_.dynamicsWorld().updateSingleAabb(plane_);
    return true;
  }

  int draw(ReplayRecorder& replay, const Eigen::Isometry3d&,
           const Eigen::Vector3d&) const override {
    replay.setPlane(options_.T_world_plane.translation(), options_.T_world_plane.linear().col(2));
    return -1;
  }

 private:
  World& world_;
  CylinderSceneOptions options_;
  btRigidBody* plane_ = nullptr;
};

/// What the payload applied through a joint to the fixed world in the last step (a single
/// point), moments about `p_world_o`. Bullet's feedback is the force on the payload (body A) and
/// the torque about its COM; the payload applies their opposite, moved to o:
/// m_o = −(τ_c + (c − o) × f).
ContactWrench jointWrench(const btJointFeedback& feedback, const PayloadState& payload,
                          const Eigen::Vector3d& p_world_o) {
  ContactWrench c;
  const Eigen::Vector3d f_on_payload = toEigen(feedback.m_appliedForceBodyA);
  const Eigen::Vector3d m_on_payload_com = toEigen(feedback.m_appliedTorqueBodyA);
  const Eigen::Vector3d p_com = toEigen(payload.body->getCenterOfMassPosition());
  c.force_world = -f_on_payload;
  c.moment_world = -(m_on_payload_com + (p_com - p_world_o).cross(f_on_payload));
  c.points = 1;
  return c;
}

// --- The block with a hole ----------------------------------------------------------------

/// A box of half extents `half` at `T` (in the compound's frame), with a 0.1 mm collision margin
/// (Bullet's default 4 cm would round the thin wall boxes away; btBoxShape keeps its outer size).
void addBox(World& world, btCompoundShape& compound, const Eigen::Vector3d& half,
            const Eigen::Isometry3d& T) {
  auto* box = world.keep(std::make_unique<btBoxShape>(toBt(half)));
  box->setMargin(1e-4);
  compound.addChildShape(toBt(T), box);
}

/// The block's walls, in the hole frame (mouth centre, z out of the hole): per sector a wall box
/// below the chamfer, a chamfer box at 45° and a top-plate box around it.
void addWalls(World& world, btCompoundShape& compound, const CylinderSceneOptions::Hole& h) {
  constexpr double t = 0.01;      // m, wall and chamfer thickness
  constexpr double plate = 0.03;  // m, width of the top plate around the chamfer
  const int n = h.segments;
  const double half_angle = kPi / n;
  // A box spanning the sector at outer radius r_out: half width r_out tan(π/n).
  auto sector = [&](double r_out) { return r_out * std::tan(half_angle) * 1.02; };
  const double wall_height = h.depth - h.chamfer;
  for (int k = 0; k < n; ++k) {
    const Eigen::AngleAxisd about_axis(2.0 * kPi * k / n, Eigen::Vector3d::UnitZ());
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = about_axis.toRotationMatrix();
    T.translation() =
        about_axis * Eigen::Vector3d(h.radius + 0.5 * t, 0, -h.chamfer - 0.5 * wall_height);
    addBox(world, compound, {0.5 * t, sector(h.radius + t), 0.5 * wall_height}, T);
    if (h.chamfer > 0) {
      // The cone r = radius + chamfer + z (z in [−chamfer, 0]); the box's inner face lies on it,
      // its thickness along the outward normal (1, −1)/√2 of the (r, z) plane.
      const double s2 = std::sqrt(0.5);
      Eigen::Isometry3d C = Eigen::Isometry3d::Identity();
      C.linear() =
          (about_axis * Eigen::AngleAxisd(0.25 * kPi, Eigen::Vector3d::UnitY())).toRotationMatrix();
      C.translation() = about_axis * Eigen::Vector3d(h.radius + 0.5 * h.chamfer + 0.5 * t * s2, 0,
                                                     -0.5 * h.chamfer - 0.5 * t * s2);
      addBox(world, compound, {0.5 * t, sector(h.radius + h.chamfer + t), h.chamfer * s2}, C);
    }
    Eigen::Isometry3d P = Eigen::Isometry3d::Identity();
    P.linear() = about_axis.toRotationMatrix();
    P.translation() = about_axis * Eigen::Vector3d(h.radius + h.chamfer + 0.5 * plate, 0, -0.5 * t);
    addBox(world, compound, {0.5 * plate, sector(h.radius + h.chamfer + plate), 0.5 * t}, P);
  }
}

/// The hole's floor box, in the hole frame.
void addFloor(World& world, btCompoundShape& compound, const CylinderSceneOptions::Hole& h) {
  constexpr double t = 0.01;  // m, floor thickness
  Eigen::Isometry3d F = Eigen::Isometry3d::Identity();
  F.translation() = Eigen::Vector3d(0, 0, -h.depth - 0.5 * t);
  addBox(world, compound, {h.radius + t, h.radius + t, 0.5 * t}, F);
}

/// A static, frictionless block (the peg-in-hole model's natural constraints) whose round hole
/// the peg enters; the peg touches it through rings of spheres on its base and side. A fitted
/// pair (the hole of the peg's radius) has walls no contact can simulate at zero clearance: they
/// let the peg through, and a cylindrical joint holds it on the axis from the start, free along
/// and about it (v_x = v_y = w_x = w_y = 0 exactly, the joint's reaction the walls'); the floor
/// still collides.
class HoleEnvironment final : public Environment {
 public:
  HoleEnvironment(World& world, const CylinderSceneOptions::Hole& hole)
      : world_(world), hole_(hole) {
    auto* walls = world.keep(std::make_unique<btCompoundShape>());
    addWalls(world, *walls, hole);
    if (!hole.fitted) {
      addFloor(world, *walls, hole);
      block_ = addStaticBody(world, walls, hole.T_world_hole, 0.0);
      return;
    }
    block_ = addStaticBody(world, walls, hole.T_world_hole, 0.0, kGroupRobot | kGroupTool);
    auto* floor = world.keep(std::make_unique<btCompoundShape>());
    addFloor(world, *floor, hole);
    floor_ = addStaticBody(world, floor, hole.T_world_hole, 0.0);
  }
  ~HoleEnvironment() override {
    if (joint_) world_.dynamicsWorld().removeConstraint(joint_.get());
    if (floor_) world_.dynamicsWorld().removeRigidBody(floor_);
    world_.dynamicsWorld().removeRigidBody(block_);
  }

  /// A fitted pair's joint: the hole frame in the payload's COM frame and in the world, its
  /// translation along and rotation about z free (a lower limit above the upper one), the rest
  /// locked.
  void attach(btRigidBody& payload) override {
    if (!hole_.fitted) return;
    const btTransform T_world_hole = toBt(hole_.T_world_hole);
    const btTransform T_com_hole = payload.getCenterOfMassTransform().inverse() * T_world_hole;
    joint_ = std::make_unique<btGeneric6DofSpring2Constraint>(
        payload, btTypedConstraint::getFixedBody(), T_com_hole, T_world_hole);
    joint_->setLinearLowerLimit(btVector3(0, 0, 1));
    joint_->setLinearUpperLimit(btVector3(0, 0, -1));
    joint_->setAngularLowerLimit(btVector3(0, 0, 1));
    joint_->setAngularUpperLimit(btVector3(0, 0, -1));
    feedback_ = std::make_unique<btJointFeedback>();
    joint_->setJointFeedback(feedback_.get());
    joint_->enableFeedback(true);
    world_.dynamicsWorld().addConstraint(joint_.get(), true);
  }

  ContactWrench contact(const PayloadState& payload,
                        const Eigen::Vector3d& p_world_o) const override {
    ContactWrench c = manifoldWrench(world_, *payload.body, p_world_o);
    if (joint_) {
      const ContactWrench walls = jointWrench(*feedback_, payload, p_world_o);
      c.force_world += walls.force_world;
      c.moment_world += walls.moment_world;
      c.points += walls.points;
    }
    return c;
  }
  bool touchesPayloadSide() const override { return true; }

  /// A dark cylinder of the hole's radius (with its chamfer) and depth, below its mouth.
  int draw(ReplayRecorder& replay, const Eigen::Isometry3d&,
           const Eigen::Vector3d&) const override {
    ReplayBody body;
    body.name = "hole";
    body.shape = ReplayShape::kCylinder;
    body.size = Eigen::Vector3d(hole_.radius + hole_.chamfer, hole_.depth, 0);
    body.T_body_shape.translation() = Eigen::Vector3d(0, 0, -0.5 * hole_.depth);
    body.color = "#333333";
    return replay.addBody(body);
  }

 private:
  World& world_;
  CylinderSceneOptions::Hole hole_;
  btRigidBody* block_ = nullptr;
  btRigidBody* floor_ = nullptr;  // a fitted pair's floor, apart from its walls
  std::unique_ptr<btGeneric6DofSpring2Constraint> joint_;
  std::unique_ptr<btJointFeedback> feedback_;
};

// --- The crank ----------------------------------------------------------------------------

/// The payload is the crank's handle, hinged to the world about the axle (btHingeConstraint);
/// the hinge's motor at zero target speed with a bounded impulse is the axle's Coulomb friction,
/// and the hinge's reaction is the ground truth.
class CrankEnvironment final : public Environment {
 public:
  CrankEnvironment(World& world, const CylinderSceneOptions::Crank& crank)
      : world_(world), crank_(crank) {}
  ~CrankEnvironment() override {
    if (hinge_) world_.dynamicsWorld().removeConstraint(hinge_.get());
  }

  void attach(btRigidBody& payload) override {
    const btTransform T_com_world = payload.getCenterOfMassTransform().inverse();
    hinge_ = std::make_unique<btHingeConstraint>(payload, T_com_world * toBt(crank_.center),
                                                 T_com_world.getBasis() * toBt(crank_.axis));
    if (crank_.friction_torque > 0)
      hinge_->enableAngularMotor(true, 0.0, crank_.friction_torque * world_.dt());
    feedback_ = std::make_unique<btJointFeedback>();
    hinge_->setJointFeedback(feedback_.get());
    hinge_->enableFeedback(true);
    world_.dynamicsWorld().addConstraint(hinge_.get(), true);
  }

  ContactWrench contact(const PayloadState& payload,
                        const Eigen::Vector3d& p_world_o) const override {
    ContactWrench c = jointWrench(*feedback_, payload, p_world_o);
    c.cop_world = crank_.center;
    return c;
  }
  bool holdsPayload() const override { return true; }

  /// The crank arm: a segment from the handle's base to the axle, in the payload frame.
  int draw(ReplayRecorder& replay, const Eigen::Isometry3d& T_world_payload_start,
           const Eigen::Vector3d& p_payload_base) const override {
    const Eigen::Vector3d p_payload_axle = T_world_payload_start.inverse() * crank_.center;
    return replay.addSegment("crank arm", 0.008, p_payload_base, p_payload_axle, "#8a5a2b");
  }

 private:
  World& world_;
  CylinderSceneOptions::Crank crank_;
  std::unique_ptr<btHingeConstraint> hinge_;
  std::unique_ptr<btJointFeedback> feedback_;
};

/// A rotation whose z is `z` and whose x is `x` made perpendicular to it (world, unit).
Eigen::Matrix3d frameFromZX(const Eigen::Vector3d& z, const Eigen::Vector3d& x) {
  Eigen::Matrix3d R;
  R.col(2) = z.normalized();
  R.col(0) = (x - x.dot(R.col(2)) * R.col(2)).normalized();
  R.col(1) = R.col(2).cross(R.col(0));
  return R;
}

}  // namespace

Eigen::Isometry3d startPose(const task::HybridTask& task, double clearance) {
  const task::SceneSettings& scene = task.settings.scene;
  const Eigen::Vector3d x_task = task.task_frame.R_world_task.col(0);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (scene.hole) {
    const task::SceneSettings::Hole& h = *scene.hole;
    T.linear() = frameFromZX(h.axis, x_task);
    T.translation() =
        h.center + T.linear() * Eigen::Vector3d(h.misalignment.x(), h.misalignment.y(), clearance);
  } else if (scene.crank) {
    const task::SceneSettings::Crank& c = *scene.crank;
    T.linear() = frameFromZX(c.axis, x_task);
    T.translation() = c.center + c.radius * T.linear().col(0);
  } else {
    Eigen::Vector2d xy = Eigen::Vector2d::Zero(), tangent = Eigen::Vector2d::UnitX();
    if (task.path) {
      const task::PathPoint p0 = task.path->at(0.0);
      xy = p0.position;
      tangent = p0.tangent;
    }
    // In the plane frame P: x along the tangent, z the normal, `clearance` above (x, y).
    const Eigen::Isometry3d T_world_plane = scene.plane.pose();
    const Eigen::Matrix3d& R_wp = T_world_plane.linear();
    T.linear() = frameFromZX(R_wp.col(2), R_wp.col(0) * tangent.x() + R_wp.col(1) * tangent.y());
    T.translation() = T_world_plane * Eigen::Vector3d(xy.x(), xy.y(), clearance);
  }
  return T;
}

void addEnvironment(const task::HybridTask& task, CylinderSceneOptions& options) {
  const task::SceneSettings& scene = task.settings.scene;
  options.plane = !scene.hole && !scene.crank;
  if (scene.hole) {
    CylinderSceneOptions::Hole h;
    h.T_world_hole.linear() = frameFromZX(scene.hole->axis, task.task_frame.R_world_task.col(0));
    h.T_world_hole.translation() = scene.hole->center;
    h.radius = scene.hole->radius;
    h.depth = scene.hole->depth;
    h.chamfer = scene.hole->chamfer;
    h.fitted = scene.hole->fits(scene.payload.radius);
    options.hole = h;
  }
  if (scene.crank) {
    options.crank = CylinderSceneOptions::Crank{scene.crank->center, scene.crank->axis,
                                                scene.crank->friction_torque};
  }
}

btRigidBody* addStaticBody(World& world, btCollisionShape* shape, const Eigen::Isometry3d& T_world,
                           double friction, int collides_with) {
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
  info.m_startWorldTransform = toBt(T_world);
  info.m_friction = friction;
  info.m_rollingFriction = 0;
  info.m_spinningFriction = 0;
  btRigidBody* body = world.keep(std::make_unique<btRigidBody>(info));
  world.addRigidBody(body, kGroupEnvironment, collides_with);
  return body;
}

std::unique_ptr<Environment> makeEnvironment(World& world, const CylinderSceneOptions& options) {
  if (options.hole) return std::make_unique<HoleEnvironment>(world, *options.hole);
  if (options.crank) return std::make_unique<CrankEnvironment>(world, *options.crank);
  return std::make_unique<PlaneEnvironment>(world, options);
}

ContactWrench manifoldWrench(const World& world, const btRigidBody& payload,
                             const Eigen::Vector3d& p_world_o) {
  ContactWrench c;
  const double dt = world.dt();
  btDispatcher* dispatcher =
      const_cast<btMultiBodyDynamicsWorld&>(world.dynamicsWorld()).getDispatcher();
  double weighted_x = 0, weighted_y = 0, weighted_z = 0;
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
    const bool payload_is_a = m->getBody0() == &payload;
    if (!payload_is_a && m->getBody1() != &payload) continue;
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
      c.moment_world -= (p - p_world_o).cross(f_on_payload);
      c.normal_force += fn;
      weighted_x += fn * p.x();
      weighted_y += fn * p.y();
      weighted_z += fn * p.z();
      ++c.points;
    }
  }
  if (c.points > 0 && c.normal_force > 0)
    c.cop_world = Eigen::Vector3d(weighted_x, weighted_y, weighted_z) / c.normal_force;
  return c;
}

}  // namespace taskframe::sim
