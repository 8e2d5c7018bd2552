// Our inertia matrix (CRBA), inverse dynamics (RNEA) and tool Jacobian against Orocos KDL's
// ChainDynParam::JntToMass, ChainIdSolver_RNE::CartToJnt and ChainJntToJacSolver::JntToJac, on the
// UR5e (tasks/robots/ur5e.yaml), in one run. The KDL chain is built from the same file's DH rows
// as in tests/dynamics/kdl_oracle_test.cpp. Each iteration uses one of 64 random states so that
// no result can be hoisted out of the loop. Regenerate the table of docs/dynamics.md with
//   build/dynamics_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <yaml-cpp/yaml.h>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <random>
#include <vector>

#include "dynamics_peers.hpp"
#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/rnea.hpp"
#include "taskframe/kinematics/jacobian.hpp"
#include "taskframe/model/robot_reader.hpp"

namespace {

using namespace taskframe;

const std::string kUr5e = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/ur5e.yaml";

double value(const YAML::Node& map, const char* key) {
  return map[key] ? map[key].as<double>() : 0.0;
}

KDL::Chain kdlChain(KDL::Vector& gravity) {
  const YAML::Node root = YAML::LoadFile(kUr5e);
  gravity = KDL::Vector(root["gravity"][0].as<double>(), root["gravity"][1].as<double>(),
                        root["gravity"][2].as<double>());
  KDL::Chain chain;
  for (const auto& row : root["dh"]) {
    const YAML::Node com = row["com"], I = row["inertia"];
    chain.addSegment(KDL::Segment(
        KDL::Joint(KDL::Joint::RotZ),
        KDL::Frame::DH(value(row, "a"), value(row, "alpha"), value(row, "d"), value(row, "theta")),
        KDL::RigidBodyInertia(
            row["mass"].as<double>(),
            KDL::Vector(com[0].as<double>(), com[1].as<double>(), com[2].as<double>()),
            KDL::RotationalInertia(value(I, "ixx"), value(I, "iyy"), value(I, "izz"),
                                   value(I, "ixy"), value(I, "ixz"), value(I, "iyz")))));
  }
  return chain;
}

using bench::States;

const model::RobotModel& robot() {
  static const model::RobotModel r = model::readRobot(kUr5e);
  return r;
}
const States& states() {
  static const States s(robot().dof());
  return s;
}

void BM_taskframe_crba(benchmark::State& state) { bench::taskframeCrba(state, robot(), states()); }
void BM_kdl_JntToMass(benchmark::State& state) {
  KDL::Vector g;
  const KDL::Chain chain = kdlChain(g);
  bench::kdlJntToMass(state, chain, g, states());
}
void BM_taskframe_rnea(benchmark::State& state) { bench::taskframeRnea(state, robot(), states()); }
void BM_kdl_CartToJnt(benchmark::State& state) {
  KDL::Vector g;
  const KDL::Chain chain = kdlChain(g);
  bench::kdlCartToJnt(state, chain, g, states());
}
void BM_taskframe_toolJacobian(benchmark::State& state) {
  bench::taskframeToolJacobian(state, robot(), states());
}
void BM_kdl_JntToJac(benchmark::State& state) {
  KDL::Vector g;
  const KDL::Chain chain = kdlChain(g);
  bench::kdlJntToJac(state, chain, states());
}

}  // namespace

BENCHMARK(BM_taskframe_crba);
BENCHMARK(BM_kdl_JntToMass);
BENCHMARK(BM_taskframe_rnea);
BENCHMARK(BM_kdl_CartToJnt);
BENCHMARK(BM_taskframe_toolJacobian);
BENCHMARK(BM_kdl_JntToJac);

BENCHMARK_MAIN();
