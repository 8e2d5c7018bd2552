#include "taskframe/sim/robot_body.hpp"

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <stdexcept>

namespace taskframe::sim {
namespace {

btVector3 toBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d fromBt(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

btQuaternion toBtQuaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

btTransform toBtTransform(const Eigen::Isometry3d& T) {
  return btTransform(toBtQuaternion(T.linear()), toBt(T.translation()));
}

/// Principal axes of a symmetric inertia: I = R diag(d) Rᵀ with R a proper rotation (columns
/// are the principal axes in the inertia's frame).
void principalAxes(const Eigen::Matrix3d& inertia, Eigen::Matrix3d& R, Eigen::Vector3d& d) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(0.5 * (inertia + inertia.transpose()));
  R = eigen.eigenvectors();
  d = eigen.eigenvalues().cwiseMax(0.0);  // round-off below zero for thin rods
  if (R.determinant() < 0) R.col(2) = -R.col(2);
}

}  // namespace

RobotBody::RobotBody(World& world, const model::RobotModel& robot, const RobotBodyOptions& options)
    : world_(world), robot_(robot), dof_(robot.dof()) {
  if (dof_ < 1) throw std::invalid_argument("RobotBody: the robot has no joints");
  if (robot_.theta_from_q.rows() != dof_) model::finalize(robot_);
  q_from_theta_ = robot_.theta_from_q.inverse();
  tau_theta_from_tau_q_ = q_from_theta_.transpose();
  theta_scratch_.setZero(dof_);
  tau_theta_scratch_.setZero(dof_);

  // Fixed base at the world origin; the base carries no mass of its own that matters.
  multibody_ = new btMultiBody(dof_, 0.0, btVector3(0, 0, 0), /*fixedBase=*/true,
                               /*canSleep=*/false);
  multibody_->setBaseWorldTransform(btTransform::getIdentity());

  // Per body: R_joint_com (principal axes in the joint frame), COM position in the joint frame.
  T_com_joint_.resize(dof_);
  Eigen::Matrix3d R_parentjoint_parentcom = Eigen::Matrix3d::Identity();
  Eigen::Vector3d com_parent_joint = Eigen::Vector3d::Zero();  // parent COM in parent joint frame
  for (int i = 0; i < dof_; ++i) {
    const model::Body& body = robot_.bodies[i];
    Eigen::Matrix3d R_joint_com;
    Eigen::Vector3d principal;
    principalAxes(body.inertial.inertia, R_joint_com, principal);
    const Eigen::Vector3d& com_joint = body.inertial.com;

    Eigen::Isometry3d T_joint_com = Eigen::Isometry3d::Identity();
    T_joint_com.linear() = R_joint_com;
    T_joint_com.translation() = com_joint;
    T_com_joint_[i] = T_joint_com.inverse();

    // Orientation of this COM frame in the parent COM frame at θ = 0:
    // R_pc_c = R_pc_pj · R_pj_j(0) · R_j_c; Bullet wants the inverse (parent → this).
    const Eigen::Matrix3d R_parentcom_com =
        R_parentjoint_parentcom.transpose() * body.T_parent_joint.linear() * R_joint_com;
    // Pivot: the joint frame's origin (on the joint axis). From the parent COM, in parent COM axes.
    const Eigen::Vector3d pivot_from_parentcom =
        R_parentjoint_parentcom.transpose() *
        (body.T_parent_joint.translation() - com_parent_joint);
    // From the pivot to this COM, in this COM frame's axes.
    const Eigen::Vector3d com_from_pivot = R_joint_com.transpose() * com_joint;
    const Eigen::Vector3d axis_com = R_joint_com.transpose() * body.axis;

    const btQuaternion rot_parent_to_this = toBtQuaternion(R_parentcom_com.transpose());
    if (body.type == model::JointType::kRevolute) {
      multibody_->setupRevolute(i, body.inertial.mass, toBt(principal), i - 1, rot_parent_to_this,
                                toBt(axis_com), toBt(pivot_from_parentcom), toBt(com_from_pivot),
                                /*disableParentCollision=*/true);
    } else {
      multibody_->setupPrismatic(i, body.inertial.mass, toBt(principal), i - 1, rot_parent_to_this,
                                 toBt(axis_com), toBt(pivot_from_parentcom), toBt(com_from_pivot),
                                 /*disableParentCollision=*/true);
    }
    R_parentjoint_parentcom = R_joint_com;
    com_parent_joint = com_joint;
  }
  multibody_->finalizeMultiDof();
  multibody_->setLinearDamping(0);
  multibody_->setAngularDamping(0);
  multibody_->setUseGyroTerm(true);
  multibody_->setMaxCoordinateVelocity(options.max_coordinate_velocity);
  multibody_->setHasSelfCollision(false);
  world_.dynamicsWorld().addMultiBody(multibody_);
  refreshPoses();
}

RobotBody::~RobotBody() {
  btMultiBodyDynamicsWorld& bt_world = world_.dynamicsWorld();
  for (btMultiBodyLinkCollider* collider : colliders_) {
    bt_world.removeCollisionObject(collider);
    delete collider;
  }
  bt_world.removeMultiBody(multibody_);
  delete multibody_;
}

void RobotBody::refreshPoses() {
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  multibody_->forwardKinematics(world_to_local, local_origin);
  multibody_->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

void RobotBody::setState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  if (q.size() != dof_ || qd.size() != dof_) {
    throw std::invalid_argument("RobotBody::setState: wrong vector size");
  }
  const Eigen::VectorXd theta = robot_.theta_from_q * q;
  const Eigen::VectorXd theta_dot = robot_.theta_from_q * qd;
  for (int i = 0; i < dof_; ++i) {
    multibody_->setJointPos(i, theta[i]);
    multibody_->setJointVel(i, theta_dot[i]);
  }
  refreshPoses();
}

void RobotBody::applyTorques(const Eigen::VectorXd& tau) {
  tau_theta_scratch_.noalias() = tau_theta_from_tau_q_ * tau;  // τ_θ = A⁻ᵀ τ_q
  for (int i = 0; i < dof_; ++i) multibody_->addJointTorque(i, tau_theta_scratch_[i]);
}

void RobotBody::jointPositions(Eigen::VectorXd& q) const {
  for (int i = 0; i < dof_; ++i) theta_scratch_[i] = multibody_->getJointPos(i);
  q.noalias() = q_from_theta_ * theta_scratch_;
}

void RobotBody::jointVelocities(Eigen::VectorXd& qd) const {
  for (int i = 0; i < dof_; ++i) theta_scratch_[i] = multibody_->getJointVel(i);
  qd.noalias() = q_from_theta_ * theta_scratch_;
}

Eigen::VectorXd RobotBody::jointPositions() const {
  Eigen::VectorXd q(dof_);
  jointPositions(q);
  return q;
}

Eigen::VectorXd RobotBody::jointVelocities() const {
  Eigen::VectorXd qd(dof_);
  jointVelocities(qd);
  return qd;
}

Eigen::VectorXd RobotBody::forwardDynamics(const Eigen::VectorXd& tau) {
  multibody_->clearForcesAndTorques();
  // Gravity as btMultiBodyDynamicsWorld::applyGravity does it: m g on every link's COM.
  const btVector3 gravity = toBt(world_.gravity());
  for (int i = 0; i < dof_; ++i) multibody_->addLinkForce(i, gravity * multibody_->getLinkMass(i));
  applyTorques(tau);
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  multibody_->computeAccelerationsArticulatedBodyAlgorithmMultiDof(
      /*dt=*/0, scratch_r, scratch_v, scratch_m, /*isConstraintPass=*/false,
      /*jointFeedbackInWorldSpace=*/false, /*jointFeedbackInJointFrame=*/false);
  multibody_->clearForcesAndTorques();
  // btMultiBody.cpp: the output (6 base + n joint accelerations) starts at scratch_r[n_dofs].
  Eigen::VectorXd theta_ddot(dof_);
  for (int i = 0; i < dof_; ++i) theta_ddot[i] = scratch_r[dof_ + 6 + i];
  return q_from_theta_ * theta_ddot;
}

Eigen::Isometry3d RobotBody::comFramePose(int body) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const btVector3 origin = multibody_->localPosToWorld(body, btVector3(0, 0, 0));
  const btMatrix3x3 R = multibody_->localFrameToWorld(body, btMatrix3x3::getIdentity());
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = R[r][c];
  }
  T.translation() = fromBt(origin);
  return T;
}

Eigen::Isometry3d RobotBody::jointFramePose(int body) const {
  return comFramePose(body) * T_com_joint_[body];
}

Eigen::Isometry3d RobotBody::linkPose(int body) const {
  return jointFramePose(body) * robot_.bodies[body].T_joint_link;
}

Eigen::Isometry3d RobotBody::toolPose() const {
  return jointFramePose(dof_ - 1) * robot_.T_last_tool;
}

Eigen::Isometry3d RobotBody::T_lastcom_tool() const {
  return T_com_joint_[dof_ - 1] * robot_.T_last_tool;
}

btMultiBodyLinkCollider* RobotBody::attachCollider(int body,
                                                   std::unique_ptr<btCollisionShape> shape,
                                                   const Eigen::Isometry3d& T_joint_shape,
                                                   int group, int mask) {
  if (body < 0 || body >= dof_) throw std::out_of_range("RobotBody::attachCollider: no such body");
  btCollisionShape* raw_shape = world_.keep(std::move(shape));
  auto compound = std::make_unique<btCompoundShape>();
  compound->addChildShape(toBtTransform(T_com_joint_[body] * T_joint_shape), raw_shape);
  btCompoundShape* raw_compound = world_.keep(std::move(compound));

  auto* collider = new btMultiBodyLinkCollider(multibody_, body);
  collider->setCollisionShape(raw_compound);
  collider->setActivationState(DISABLE_DEACTIVATION);
  multibody_->getLink(body).m_collider = collider;
  world_.dynamicsWorld().addCollisionObject(collider, group, mask);
  colliders_.push_back(collider);
  refreshPoses();
  return collider;
}

}  // namespace taskframe::sim
