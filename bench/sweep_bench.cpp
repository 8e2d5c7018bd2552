// Speed of campaigns (issue 12): a 40-sample campaign of the cylinder task run by
// `taskframe sweep` with --jobs 2 against --jobs 1 (target: ≥ 1.8× the throughput on two cores),
// and --jobs 1 against its peer, the same 40 task files run one after another by
// `taskframe run` (a user's shell loop): their ratio is the sweep's own per-sample cost (start,
// read, write; target ≤ 5 % of a sample's run). Wall-clock time: the samples are processes.
//   build/bench/sweep_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
const fs::path kSource = TASKFRAME_SOURCE_DIR;
const std::string kExe = TASKFRAME_BINARY;
constexpr int kSamples = 40;

/// A scratch folder with the campaign file and, for the loop, the 40 task files of its samples
/// beside a copy of tasks/robots (the samples' robot paths are relative to the base file).
const fs::path& workspace() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / "taskframe_sweep_bench";
    fs::remove_all(d);
    fs::create_directories(d);
    std::ofstream(d / "campaign.yaml")
        << "kind: campaign\nname: bench\nbase: "
        << (kSource / "tasks" / "cylinder_slide.yaml").string()
        << "\ndesign: latin-hypercube\nsamples: " << kSamples << "\nseed: 1\nvary:\n"
        << "  path.speed: {uniform: [0.04, 0.08]}\n  constraints.artificial.f_z: {uniform: [-14, "
           "-9]}\n";
    fs::copy(kSource / "tasks" / "robots", d / "robots");
    const std::string prepare = kExe + " sweep " + (d / "campaign.yaml").string() + " --out " +
                                (d / "prepared").string() + " >/dev/null 2>&1";
    if (std::system(prepare.c_str()) != 0) std::abort();
    for (int n = 1; n <= kSamples; ++n) {
      char name[16];
      std::snprintf(name, sizeof name, "%04d", n);
      fs::copy_file(d / "prepared" / "samples" / name / "task.yaml",
                    d / (std::string(name) + ".yaml"));
    }
    return d;
  }();
  return dir;
}

void BM_Sweep(benchmark::State& state) {
  const fs::path& d = workspace();
  const std::string cmd = kExe + " sweep " + (d / "campaign.yaml").string() + " --jobs " +
                          std::to_string(state.range(0)) + " --out " + (d / "sweep").string() +
                          " >/dev/null 2>&1";
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(d / "sweep");
    state.ResumeTiming();
    if (std::system(cmd.c_str()) != 0) state.SkipWithError("a sample failed");
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(kSamples, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Sweep)
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

/// The peer: the same samples by `taskframe run`, one process after another.
void BM_RunLoop(benchmark::State& state) {
  const fs::path& d = workspace();
  for (auto _ : state) {
    for (int n = 1; n <= kSamples; ++n) {
      char name[16];
      std::snprintf(name, sizeof name, "%04d", n);
      const std::string cmd = kExe + " run " + (d / (std::string(name) + ".yaml")).string() +
                              " --quiet --no-report --out " + (d / "loop" / name).string() +
                              " >/dev/null 2>&1";
      if (std::system(cmd.c_str()) != 0) state.SkipWithError("a sample failed");
    }
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(kSamples, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RunLoop)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
