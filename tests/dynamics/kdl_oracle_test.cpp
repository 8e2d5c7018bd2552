// The UR5e against Orocos KDL, an independent implementation of the same algorithms.
//
// The KDL chain is built here from the raw numbers of tasks/robots/ur5e.yaml (read with yaml-cpp,
// not with our robot reader), so our reader's DH → joint-frame conversion is under test too.
// KDL conventions this relies on (KDL 1.5 headers):
// - Segment(Joint(RotZ), Frame::DH(a, α, d, θ)): the joint turns about z of DH frame i−1, the tip
//   is DH frame i: Rz(q) Rz(θ) Tz(d) Tx(a) Rx(α) (standard DH, frames.hpp).
// - A segment's RigidBodyInertia is expressed in its tip frame (DH frame i), reference point at
//   the tip origin; the constructor takes the COM in that frame and the rotational inertia about
//   the COM (rigidbodyinertia.hpp). UR's COMs are given in DH frame i, as in our file.
// - ChainIdSolver_RNE and ChainDynParam take the gravity *vector* (0, 0, −9.81), like our file.
// - ChainJntToJacSolver: columns are twists [v; ω] in base axes with the reference point at the
//   chain tip (the tool origin here) — the same convention as our toolJacobian.
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <random>

#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/dynamics/rnea.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"
#include "taskframe/model/robot_reader.hpp"

namespace {

using namespace taskframe;

const std::string kUr5e = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/ur5e.yaml";

double value(const YAML::Node& map, const char* key) {
  return map[key] ? map[key].as<double>() : 0.0;
}

/// The KDL chain of a `dh:` robot file, read directly with yaml-cpp.
KDL::Chain kdlChainFromDhFile(const std::string& file, KDL::Vector& gravity) {
  const YAML::Node root = YAML::LoadFile(file);
  const YAML::Node g = root["gravity"];
  gravity = KDL::Vector(g[0].as<double>(), g[1].as<double>(), g[2].as<double>());
  KDL::Chain chain;
  for (const auto& row : root["dh"]) {
    REQUIRE(row["type"].as<std::string>() == "revolute");
    const YAML::Node com = row["com"];
    const YAML::Node I = row["inertia"];
    const KDL::RigidBodyInertia inertia(
        row["mass"].as<double>(),
        KDL::Vector(com[0].as<double>(), com[1].as<double>(), com[2].as<double>()),
        KDL::RotationalInertia(value(I, "ixx"), value(I, "iyy"), value(I, "izz"), value(I, "ixy"),
                               value(I, "ixz"), value(I, "iyz")));
    chain.addSegment(KDL::Segment(
        KDL::Joint(KDL::Joint::RotZ),
        KDL::Frame::DH(value(row, "a"), value(row, "alpha"), value(row, "d"), value(row, "theta")),
        inertia));
  }
  // The tool: a fixed segment (identity for the UR5e, but handled in general).
  const YAML::Node tool = root["tool"];
  KDL::Frame T_link_tool = KDL::Frame::Identity();
  if (tool && tool["xyz"]) {
    T_link_tool.p = KDL::Vector(tool["xyz"][0].as<double>(), tool["xyz"][1].as<double>(),
                                tool["xyz"][2].as<double>());
  }
  if (tool && tool["rpy"]) {
    T_link_tool.M = KDL::Rotation::RPY(tool["rpy"][0].as<double>(), tool["rpy"][1].as<double>(),
                                       tool["rpy"][2].as<double>());
  }
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), T_link_tool));
  return chain;
}

KDL::JntArray toKdl(const Eigen::VectorXd& v) {
  KDL::JntArray out(static_cast<unsigned>(v.size()));
  out.data = v;
  return out;
}

/// max |a − b| relative to max(1, max |b|).
double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

struct Oracle {
  model::RobotModel robot = model::readRobot(kUr5e);
  KDL::Vector gravity;
  KDL::Chain chain = kdlChainFromDhFile(kUr5e, gravity);
};

}  // namespace

TEST_CASE("UR5e M, RNEA, FK and Jacobians equal KDL's at 60 random states", "[dynamics][kdl]") {
  Oracle o;
  const int n = o.robot.dof();
  REQUIRE(n == 6);
  REQUIRE(static_cast<int>(o.chain.getNrOfJoints()) == n);
  model::Workspace ws(o.robot);

  KDL::ChainDynParam dyn_param(o.chain, o.gravity);
  KDL::ChainIdSolver_RNE id_solver(o.chain, o.gravity);
  KDL::ChainJntToJacSolver jac_solver(o.chain);
  KDL::ChainFkSolverPos_recursive fk_solver(o.chain);

  std::mt19937 rng(20200715);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-2.0, 2.0), accel(-5.0, 5.0);
  for (int trial = 0; trial < 60; ++trial) {
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) {
      q[i] = angle(rng);
      qd[i] = rate(rng);
      qdd[i] = accel(rng);
    }
    INFO("trial " << trial << ", q = " << q.transpose());

    // Inertia matrix: CRBA vs KDL's ChainDynParam::JntToMass.
    KDL::JntSpaceInertiaMatrix M_kdl(n);
    REQUIRE(dyn_param.JntToMass(toKdl(q), M_kdl) >= 0);
    CHECK(relativeError(dynamics::crba(o.robot, ws, q), M_kdl.data) <= 1e-9);

    // Inverse dynamics with gravity, no external wrenches.
    KDL::JntArray tau_kdl(n);
    KDL::Wrenches no_wrenches(o.chain.getNrOfSegments(), KDL::Wrench::Zero());
    REQUIRE(id_solver.CartToJnt(toKdl(q), toKdl(qd), toKdl(qdd), no_wrenches, tau_kdl) >= 0);
    CHECK(relativeError(dynamics::rnea(o.robot, ws, q, qd, qdd), tau_kdl.data) <= 1e-9);

    // Gravity and Coriolis separately (ChainDynParam).
    KDL::JntArray g_kdl(n), c_kdl(n);
    REQUIRE(dyn_param.JntToGravity(toKdl(q), g_kdl) >= 0);
    REQUIRE(dyn_param.JntToCoriolis(toKdl(q), toKdl(qd), c_kdl) >= 0);
    CHECK(relativeError(dynamics::gravity(o.robot, ws, q), g_kdl.data) <= 1e-9);
    CHECK(relativeError(dynamics::coriolis(o.robot, ws, q, qd), c_kdl.data) <= 1e-9);

    // Tool pose and tool Jacobian.
    KDL::Frame T_kdl;
    REQUIRE(fk_solver.JntToCart(toKdl(q), T_kdl) >= 0);
    kinematics::forwardKinematics(o.robot, ws, q);
    const Eigen::Isometry3d T_tool = kinematics::toolPose(o.robot, ws);
    Eigen::Matrix4d T_kdl_matrix = Eigen::Matrix4d::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) T_kdl_matrix(r, c) = T_kdl.M(r, c);
      T_kdl_matrix(r, 3) = T_kdl.p(r);
    }
    CHECK(relativeError(T_tool.matrix(), T_kdl_matrix) <= 1e-9);

    KDL::Jacobian J_kdl(n);
    REQUIRE(jac_solver.JntToJac(toKdl(q), J_kdl) >= 0);
    CHECK(relativeError(kinematics::toolJacobian(o.robot, ws, q), J_kdl.data) <= 1e-9);

    // Jacobian of a point on every link: KDL's Jacobian up to segment k+1 (the DH frame k+1 is
    // segment k's tip), moved to the point with changeRefPoint (base-axes offset).
    const Eigen::Vector3d point_link(0.03, -0.02, 0.05);
    for (int k = 0; k < n; ++k) {
      KDL::Jacobian J_segment(n);
      REQUIRE(jac_solver.JntToJac(toKdl(q), J_segment, k + 1) >= 0);
      KDL::Frame T_segment;
      REQUIRE(fk_solver.JntToCart(toKdl(q), T_segment, k + 1) >= 0);
      J_segment.changeRefPoint(T_segment.M *
                               KDL::Vector(point_link.x(), point_link.y(), point_link.z()));
      INFO("link " << k);
      CHECK(relativeError(kinematics::pointJacobian(o.robot, ws, q, k, point_link),
                          J_segment.data) <= 1e-9);
    }
  }
}
