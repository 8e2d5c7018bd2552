// Our URDF reader against two independent readers of the same files: ROS's kdl_parser (the URDF
// as an Orocos KDL tree, then KDL's solvers) and DART's URDF loader (a DART Skeleton). Both
// parse the XML with urdfdom, like ours, but build their own kinematic trees, keep every fixed
// joint as a segment or weld joint of its own instead of merging it, and run their own dynamics;
// so our conversion (frames, rpy, axes, merged inertials, tool frame) is what is under test.
//
// Frames and conventions relied on (KDL 1.5 and DART 6.12 headers):
// - KDL::Tree::getChain(base, tool): the segments from the base to the tool link, fixed ones
//   included (Joint::None); ChainJntToJacSolver gives [v; ω] in base axes with v the velocity of
//   the chain tip's origin (the tool link's), as our toolJacobian does. A Jacobian up to segment
//   k (JntToJac(q, J, k)) refers to that segment's tip origin; changeRefPoint moves it by a
//   base-axes offset.
// - ChainIdSolver_RNE, ChainDynParam take the gravity vector in the base frame, (0, 0, −9.81).
// - DART: RootJointType::FIXED welds the root link to the world; getMassMatrix() and
//   getCoriolisAndGravityForces() are in the Skeleton's generalized coordinates, which for a
//   chain of one-dof joints are the joint variables in chain order. A link without <inertial>
//   gets Options::mDefaultInertia, which we make massless like the URDF says.
#include <catch2/catch.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <random>

#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/dynamics/rnea.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"
#include "taskframe/model/urdf_reader.hpp"

namespace {

using namespace taskframe;

const std::string kSource = TASKFRAME_SOURCE_DIR;

struct Case {
  std::string file;
  std::string base, tool;  // the chain; the URDF's root and single leaf here
};

const Case kCases[] = {
    {kSource + "/tasks/robots/ur5e.urdf", "base_link", "tool0"},
    {kSource + "/tasks/robots/panda.urdf", "panda_link0", "panda_hand_tcp"},
    {kSource + "/tests/dynamics/data/oracle_chain.urdf", "world", "tcp"},
};

KDL::JntArray toKdl(const Eigen::VectorXd& v) {
  KDL::JntArray out(static_cast<unsigned>(v.size()));
  out.data = v;
  return out;
}

Eigen::Matrix4d toMatrix(const KDL::Frame& T) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) M(r, c) = T.M(r, c);
    M(r, 3) = T.p(r);
  }
  return M;
}

/// max |a − b| relative to max(1, max |b|).
double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  REQUIRE(a.rows() == b.rows());
  REQUIRE(a.cols() == b.cols());
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

struct State {
  Eigen::VectorXd q, qd, qdd;
};

std::vector<State> randomStates(int n, unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-2.0, 2.0), accel(-5.0, 5.0);
  std::vector<State> out;
  for (int k = 0; k < count; ++k) {
    State s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
    for (int i = 0; i < n; ++i) {
      s.q[i] = angle(rng);
      s.qd[i] = rate(rng);
      s.qdd[i] = accel(rng);
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace

TEST_CASE("URDF robots: M, RNEA, g, c, FK and Jacobians equal KDL's (kdl_parser)",
          "[dynamics][kdl][urdf]") {
  for (const Case& c : kCases) {
    INFO(c.file);
    const model::RobotModel robot = model::readUrdf(c.file);
    REQUIRE(robot.base_link == c.base);
    REQUIRE(robot.tool_link == c.tool);
    KDL::Tree tree;
    REQUIRE(kdl_parser::treeFromFile(c.file, tree));
    KDL::Chain chain;
    REQUIRE(tree.getChain(c.base, c.tool, chain));
    const int n = robot.dof();
    REQUIRE(static_cast<int>(chain.getNrOfJoints()) == n);

    const KDL::Vector gravity(0, 0, -9.81);
    KDL::ChainDynParam dyn_param(chain, gravity);
    KDL::ChainIdSolver_RNE id_solver(chain, gravity);
    KDL::ChainJntToJacSolver jac_solver(chain);
    KDL::ChainFkSolverPos_recursive fk_solver(chain);
    model::Workspace ws(robot);

    // The KDL segment whose tip is body k's link (the child link of moving joint k).
    std::vector<unsigned> segment_of_body;
    for (int k = 0; k < n; ++k) {
      for (unsigned s = 0; s < chain.getNrOfSegments(); ++s) {
        if (chain.getSegment(s).getName() == robot.bodies[k].name) segment_of_body.push_back(s);
      }
    }
    REQUIRE(static_cast<int>(segment_of_body.size()) == n);

    int trial = 0;
    for (const State& s : randomStates(n, 20190401, 40)) {
      INFO("trial " << trial++ << ", q = " << s.q.transpose());
      KDL::JntSpaceInertiaMatrix M_kdl(n);
      REQUIRE(dyn_param.JntToMass(toKdl(s.q), M_kdl) >= 0);
      CHECK(relativeError(dynamics::crba(robot, ws, s.q), M_kdl.data) <= 1e-10);

      KDL::JntArray tau_kdl(n);
      KDL::Wrenches no_wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero());
      REQUIRE(id_solver.CartToJnt(toKdl(s.q), toKdl(s.qd), toKdl(s.qdd), no_wrenches, tau_kdl) >=
              0);
      CHECK(relativeError(dynamics::rnea(robot, ws, s.q, s.qd, s.qdd), tau_kdl.data) <= 1e-10);

      KDL::JntArray g_kdl(n), c_kdl(n);
      REQUIRE(dyn_param.JntToGravity(toKdl(s.q), g_kdl) >= 0);
      REQUIRE(dyn_param.JntToCoriolis(toKdl(s.q), toKdl(s.qd), c_kdl) >= 0);
      CHECK(relativeError(dynamics::gravity(robot, ws, s.q), g_kdl.data) <= 1e-10);
      CHECK(relativeError(dynamics::coriolis(robot, ws, s.q, s.qd), c_kdl.data) <= 1e-10);

      KDL::Frame T_kdl;
      REQUIRE(fk_solver.JntToCart(toKdl(s.q), T_kdl) >= 0);
      kinematics::forwardKinematics(robot, ws, s.q);
      CHECK(relativeError(kinematics::toolPose(robot, ws).matrix(), toMatrix(T_kdl)) <= 1e-10);

      KDL::Jacobian J_kdl(n);
      REQUIRE(jac_solver.JntToJac(toKdl(s.q), J_kdl) >= 0);
      CHECK(relativeError(kinematics::toolJacobian(robot, ws, s.q), J_kdl.data) <= 1e-10);

      // A point fixed in every body's link frame: KDL's Jacobian up to that link's segment
      // (reference point: the link origin, base axes), moved to the point.
      const Eigen::Vector3d point_link(0.03, -0.02, 0.05);
      for (int k = 0; k < n; ++k) {
        INFO("body " << robot.bodies[k].name);
        KDL::Jacobian J_link(n);
        REQUIRE(jac_solver.JntToJac(toKdl(s.q), J_link, segment_of_body[k] + 1) >= 0);
        KDL::Frame T_link;
        REQUIRE(fk_solver.JntToCart(toKdl(s.q), T_link, segment_of_body[k] + 1) >= 0);
        J_link.changeRefPoint(T_link.M *
                              KDL::Vector(point_link.x(), point_link.y(), point_link.z()));
        CHECK(relativeError(toMatrix(T_link), kinematics::linkPose(robot, ws, k).matrix()) <=
              1e-10);
        CHECK(relativeError(kinematics::pointJacobian(robot, ws, s.q, k, point_link),
                            J_link.data) <= 1e-10);
      }
    }
  }
}

// Not under AddressSanitizer: there Eigen allocates dynamic matrices with its own aligned
// malloc (it does not rely on glibc's alignment when __SANITIZE_ADDRESS__ is defined), while
// Debian's libdart, built without the sanitizer, returns vectors allocated by plain malloc; our
// code freeing them is then a heap-buffer-overflow that is not ours. The Release build runs it.
#ifndef __SANITIZE_ADDRESS__
TEST_CASE("URDF robots: M, Coriolis + gravity forces and inverse dynamics equal DART's",
          "[dynamics][dart][urdf]") {
  for (const Case& c : kCases) {
    INFO(c.file);
    const model::RobotModel robot = model::readUrdf(c.file);
    dart::utils::DartLoader::Options options;
    options.mDefaultRootJointType = dart::utils::DartLoader::RootJointType::FIXED;
    options.mDefaultInertia =
        dart::dynamics::Inertia(0.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero());
    dart::utils::DartLoader loader(options);
    const dart::dynamics::SkeletonPtr skeleton = loader.parseSkeleton(c.file);
    REQUIRE(skeleton);
    const int n = robot.dof();
    REQUIRE(static_cast<int>(skeleton->getNumDofs()) == n);
    for (int k = 0; k < n; ++k) {
      // The same joint order: DART's k-th degree of freedom moves body k's link.
      REQUIRE(skeleton->getDof(k)->getChildBodyNode()->getName() == robot.bodies[k].name);
    }
    REQUIRE(relativeError(skeleton->getGravity(), robot.gravity) <= 1e-15);
    model::Workspace ws(robot);

    int trial = 0;
    for (const State& s : randomStates(n, 20190402, 40)) {
      INFO("trial " << trial++ << ", q = " << s.q.transpose());
      skeleton->setPositions(s.q);
      skeleton->setVelocities(s.qd);
      CHECK(relativeError(dynamics::crba(robot, ws, s.q), skeleton->getMassMatrix()) <= 1e-10);
      // (copies: both return the workspace's torque vector)
      const Eigen::VectorXd c_ours = dynamics::coriolis(robot, ws, s.q, s.qd);
      const Eigen::VectorXd g_ours = dynamics::gravity(robot, ws, s.q);
      const Eigen::VectorXd cg = c_ours + g_ours;
      CHECK(relativeError(cg, skeleton->getCoriolisAndGravityForces()) <= 1e-10);
      // Inverse dynamics at q̈ = 0 is c + g too (DART's recursive Newton–Euler).
      skeleton->setAccelerations(Eigen::VectorXd::Zero(n));
      skeleton->computeInverseDynamics();
      CHECK(relativeError(cg, skeleton->getForces()) <= 1e-10);
      CHECK(relativeError(g_ours, skeleton->getGravityForces()) <= 1e-10);
    }
  }
}
#endif  // __SANITIZE_ADDRESS__
