// The cost of the closed forms of taskframe_symbolic against the number of joints: the UR5e's
// first n joints (tasks/robots/ur5e.yaml, its DH rows cut after row n), n = 1 … 6. Each
// iteration starts from the robot model: joint symbols, exact parameters, the expansion and
// the trigonometric form. Regenerate the table of docs/dynamics.md with
//   build/bench/symbolic_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "taskframe/model/robot_reader.hpp"
#include "taskframe/symbolic/dynamics.hpp"
#include "taskframe/symbolic/regressor.hpp"

namespace {

using namespace taskframe;

/// The UR5e's first `n` joints.
model::RobotModel ur5eJoints(int n) {
  model::RobotModel robot =
      model::readRobot(std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/ur5e.yaml");
  robot.bodies.resize(n);
  model::finalize(robot);
  return robot;
}

/// M(q) alone, in the trigonometric form (the target: six joints in ≤ 5 s).
void BM_SymbolicInertiaMatrix(benchmark::State& state) {
  const model::RobotModel robot = ur5eJoints(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const symbolic::JointVariables vars = symbolic::jointVariables(robot);
    const GiNaC::matrix M = symbolic::toTrig(
        vars, symbolic::inertiaMatrixLaurent(robot, vars, symbolic::fileParameters(robot)));
    benchmark::DoNotOptimize(M.nops());
  }
}

/// M, c (Christoffel symbols) and g, as `taskframe dynamics --symbolic` prints them.
void BM_SymbolicClosedForms(benchmark::State& state) {
  const model::RobotModel robot = ur5eJoints(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const symbolic::JointVariables vars = symbolic::jointVariables(robot);
    const symbolic::SymbolicDynamics d =
        symbolic::symbolicDynamics(robot, vars, symbolic::fileParameters(robot));
    benchmark::DoNotOptimize(d.c.nops());
  }
}

/// The dynamic coefficients and the regressor Y (`--parameters symbolic`).
void BM_LinearParametrization(benchmark::State& state) {
  const model::RobotModel robot = ur5eJoints(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const symbolic::JointVariables vars = symbolic::jointVariables(robot);
    const symbolic::LinearParametrization lp =
        symbolic::linearParametrization(robot, vars, symbolic::physicalParameters(robot));
    benchmark::DoNotOptimize(lp.Y.nops());
  }
}

}  // namespace

BENCHMARK(BM_SymbolicInertiaMatrix)->DenseRange(1, 6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SymbolicClosedForms)->DenseRange(1, 6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LinearParametrization)->DenseRange(1, 6)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
