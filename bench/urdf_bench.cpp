// The Franka Emika Panda read from tasks/robots/panda.urdf three ways, timed in one run: our
// reader and crba / rnea / toolJacobian; ROS's kdl_parser with KDL's ChainDynParam::JntToMass,
// ChainIdSolver_RNE::CartToJnt and ChainJntToJacSolver::JntToJac (fixed joints kept as
// segments, as kdl_parser builds them); DART's URDF loader with Skeleton::getMassMatrix,
// computeInverseDynamics and getWorldJacobian (each after setting the state, which is how DART
// is used). Each iteration uses one of 64 random states. After the run the program prints each
// library's time over ours (CPU time; the medians with --benchmark_repetitions):
//   build/bench/urdf_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <iomanip>
#include <iostream>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <map>
#include <random>
#include <vector>

#include "dynamics_peers.hpp"
#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/rnea.hpp"
#include "taskframe/kinematics/jacobian.hpp"
#include "taskframe/model/urdf_reader.hpp"

namespace {

using namespace taskframe;

const std::string kPanda = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/panda.urdf";
const char* kBase = "panda_link0";
const char* kTool = "panda_hand_tcp";

const model::RobotModel& robot() {
  static const model::RobotModel r = model::readUrdf(kPanda, {kBase, kTool});
  return r;
}

/// The URDF's gravity (−9.81 along the root's z), as KDL takes it.
const KDL::Vector kGravity(0, 0, -9.81);

KDL::Chain kdlChain() {
  KDL::Tree tree;
  KDL::Chain chain;
  if (!kdl_parser::treeFromFile(kPanda, tree) || !tree.getChain(kBase, kTool, chain)) {
    throw std::runtime_error("kdl_parser cannot read " + kPanda);
  }
  return chain;
}

dart::dynamics::SkeletonPtr dartSkeleton() {
  dart::utils::DartLoader::Options options;
  options.mDefaultRootJointType = dart::utils::DartLoader::RootJointType::FIXED;
  options.mDefaultInertia =
      dart::dynamics::Inertia(0.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero());
  dart::utils::DartLoader loader(options);
  dart::dynamics::SkeletonPtr skeleton = loader.parseSkeleton(kPanda);
  if (!skeleton) throw std::runtime_error("DART cannot read " + kPanda);
  return skeleton;
}

using bench::States;

const States& states() {
  static const States s(robot().dof());
  return s;
}

// --- inertia matrix
void BM_taskframe_crba(benchmark::State& state) { bench::taskframeCrba(state, robot(), states()); }
void BM_kdl_JntToMass(benchmark::State& state) {
  bench::kdlJntToMass(state, kdlChain(), kGravity, states());
}
void BM_dart_getMassMatrix(benchmark::State& state) {
  const dart::dynamics::SkeletonPtr skeleton = dartSkeleton();
  std::size_t k = 0;
  for (auto _ : state) {
    skeleton->setPositions(states().q[k++ & 63]);
    benchmark::DoNotOptimize(skeleton->getMassMatrix().data());
    benchmark::ClobberMemory();
  }
}

// --- inverse dynamics
void BM_taskframe_rnea(benchmark::State& state) { bench::taskframeRnea(state, robot(), states()); }
void BM_kdl_CartToJnt(benchmark::State& state) {
  bench::kdlCartToJnt(state, kdlChain(), kGravity, states());
}
void BM_dart_computeInverseDynamics(benchmark::State& state) {
  const dart::dynamics::SkeletonPtr skeleton = dartSkeleton();
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 63;
    skeleton->setPositions(states().q[i]);
    skeleton->setVelocities(states().qd[i]);
    skeleton->setAccelerations(states().qdd[i]);
    skeleton->computeInverseDynamics();
    benchmark::DoNotOptimize(skeleton->getForces().data());
    benchmark::ClobberMemory();
  }
}

// --- tool Jacobian
void BM_taskframe_toolJacobian(benchmark::State& state) {
  bench::taskframeToolJacobian(state, robot(), states());
}
void BM_kdl_JntToJac(benchmark::State& state) { bench::kdlJntToJac(state, kdlChain(), states()); }
void BM_dart_getWorldJacobian(benchmark::State& state) {
  const dart::dynamics::SkeletonPtr skeleton = dartSkeleton();
  const dart::dynamics::BodyNode* tool = skeleton->getBodyNode(kTool);
  std::size_t k = 0;
  for (auto _ : state) {
    skeleton->setPositions(states().q[k++ & 63]);
    benchmark::DoNotOptimize(skeleton->getWorldJacobian(tool).data());
    benchmark::ClobberMemory();
  }
}

/// The console's report, keeping every run's CPU time (the median's, with repetitions).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const bool aggregate = run.run_type == Run::RT_Aggregate;
      if (aggregate && run.aggregate_name != "median") continue;
      cpu_ns[run.run_name.function_name] = run.GetAdjustedCPUTime();
    }
  }
  std::map<std::string, double> cpu_ns;
};

}  // namespace

BENCHMARK(BM_taskframe_crba);
BENCHMARK(BM_kdl_JntToMass);
BENCHMARK(BM_dart_getMassMatrix);
BENCHMARK(BM_taskframe_rnea);
BENCHMARK(BM_kdl_CartToJnt);
BENCHMARK(BM_dart_computeInverseDynamics);
BENCHMARK(BM_taskframe_toolJacobian);
BENCHMARK(BM_kdl_JntToJac);
BENCHMARK(BM_dart_getWorldJacobian);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const char* rows[][3] = {
      {"M(q)", "BM_taskframe_crba", "BM_kdl_JntToMass"},
      {"RNEA", "BM_taskframe_rnea", "BM_kdl_CartToJnt"},
      {"tool Jacobian", "BM_taskframe_toolJacobian", "BM_kdl_JntToJac"},
  };
  const char* dart[] = {"BM_dart_getMassMatrix", "BM_dart_computeInverseDynamics",
                        "BM_dart_getWorldJacobian"};
  std::cout << "\nPanda (tasks/robots/panda.urdf), CPU time over taskframe's:\n";
  for (int r = 0; r < 3; ++r) {
    const auto& t = reporter.cpu_ns;
    if (!t.count(rows[r][1]) || !t.count(rows[r][2]) || !t.count(dart[r])) continue;
    const double ours = t.at(rows[r][1]);
    std::cout << "  " << std::left << std::setw(14) << rows[r][0] << std::right << std::fixed
              << std::setprecision(0) << " taskframe " << std::setw(6) << ours << " ns   KDL "
              << std::setw(6) << t.at(rows[r][2]) << " ns (" << std::setprecision(1)
              << t.at(rows[r][2]) / ours << "x)   DART " << std::setprecision(0) << std::setw(6)
              << t.at(dart[r]) << " ns (" << std::setprecision(1) << t.at(dart[r]) / ours << "x)\n";
  }
  benchmark::Shutdown();
  return 0;
}
