// `taskframe sweep` end to end (apps/sweep_*.cpp): a campaign of each task kind, a failing sample,
// a sample invalid only once substituted, resume after Ctrl-C, shards against the whole, a sample
// re-run alone, and the campaign file's mistakes at their line and column.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = TASKFRAME_SOURCE_DIR;
const std::string kExe = TASKFRAME_BINARY;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("taskframe_sweep_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

struct Result {
  int exit = -1;
  std::string out, err;
};

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Result run(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd =
      kExe + " " + args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

/// A campaign file in `dir` over base `base` (a path in tasks/).
fs::path campaignFile(const fs::path& dir, const std::string& base, const std::string& rest) {
  const fs::path file = dir / "campaign.yaml";
  std::ofstream(file) << "kind: campaign\nname: test\nbase: " << (kSource / "tasks" / base).string()
                      << "\n"
                      << rest;
  return file;
}

/// results.csv as rows of column → cell, without the columns that measure the machine (wall
/// and CPU times, real-time factors, microseconds per step): those differ between any two runs.
std::vector<std::map<std::string, std::string>> results(const fs::path& dir) {
  std::ifstream in(dir / "results.csv");
  std::string line;
  std::vector<std::string> columns;
  std::vector<std::map<std::string, std::string>> rows;
  const auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : l) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        cells.push_back(cell), cell.clear();
      else
        cell += c;
    }
    cells.push_back(cell);
    return cells;
  };
  const auto timing = [](const std::string& c) {
    return c.find("timing.") == 0 || c.find("real_time_factor") != std::string::npos ||
           c.find("_us") != std::string::npos || c.find("wall") != std::string::npos ||
           c.find("cpu_time") != std::string::npos;
  };
  while (std::getline(in, line)) {
    const auto cells = split(line);
    if (columns.empty()) {
      columns = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < columns.size() && i < cells.size(); ++i) {
      if (!timing(columns[i])) row[columns[i]] = cells[i];
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("A campaign runs over each task kind and its samples equal a re-run of each alone") {
  struct Case {
    const char* base;
    const char* vary;
    const char* metric;  // one metric the kind's summary has
  };
  const Case cases[] = {
      {"exam_time_scaling.yaml", "  duration: {values: [3.0, 4.0]}\n", "k"},
      {"rail_circle.yaml", "  feedback_gain: {values: [0, 5]}\n  sim.duration: {values: [2]}\n",
       "tracking_error_max"},
      {"exam_regulation.yaml", "  goal.q.0: {values: [1.0, 1.2]}\n", "laws"},
      {"cylinder_slide.yaml", "  path.speed: {values: [0.1, 0.12]}\n", "path_error_max"},
  };
  for (const Case& c : cases) {
    INFO(c.base);
    const fs::path dir = scratch(std::string("kinds_") + c.base);
    const fs::path file = campaignFile(dir, c.base, std::string("design: grid\nvary:\n") + c.vary);
    const Result r =
        run("sweep " + file.string() + " --jobs 2 --out " + (dir / "out").string(), dir);
    INFO(r.err);
    REQUIRE((r.exit == 0 || r.exit == 1));
    const auto rows = results(dir / "out");
    REQUIRE(rows.size() == 2);
    for (const auto& row : rows) {
      CHECK(!row.at("exit").empty());
      CHECK(row.at("ok") == (row.at("exit") == "0" ? "true" : "false"));
    }
    // A metric of the kind's summary is a column (flattened with dots).
    bool has_metric = false;
    for (const auto& [k, v] : rows[0]) has_metric = has_metric || k.rfind(c.metric, 0) == 0;
    CHECK(has_metric);
    // Sample 2 alone, in another folder: the same metrics to the last digit.
    const Result again =
        run("sweep " + file.string() + " --sample 2 --out " + (dir / "again").string(), dir);
    CHECK(again.exit == std::stoi(rows[1].at("exit")));
    const auto alone = slurp(dir / "again" / "samples" / "0002" / "summary.json");
    const auto swept = slurp(dir / "out" / "samples" / "0002" / "summary.json");
    const auto strip = [](std::string s) {  // drop the lines with timing figures
      std::stringstream in(s), out;
      std::string l;
      while (std::getline(in, l)) {
        if (l.find("_us") == std::string::npos && l.find("wall") == std::string::npos &&
            l.find("cpu") == std::string::npos && l.find("real_time") == std::string::npos) {
          out << l << "\n";
        }
      }
      return out.str();
    };
    CHECK(!alone.empty());
    CHECK(strip(alone) == strip(swept));
  }
}

TEST_CASE("A failing sample and a sample invalid once substituted are recorded, the rest goes on") {
  const fs::path dir = scratch("failing");
  // A path far out of the arm's reach is known only when the run solves the start pose (exit 2);
  // a 1e-9 m path error bound cannot be met (exit 1); the shipped path runs (exit 0).
  const fs::path file = campaignFile(dir, "cylinder_slide.yaml",
                                     "design: grid\nvary:\n"
                                     "  path.points.0.0: {values: [0.45, 3.0]}\n"
                                     "  expect.path_error.max: {values: [0.0005, 1.0e-9]}\n");
  const Result r = run("sweep " + file.string() + " --jobs 2 --out " + (dir / "out").string(), dir);
  CHECK(r.exit == 1);
  const auto rows = results(dir / "out");
  REQUIRE(rows.size() == 4);
  CHECK(rows[0].at("exit") == "0");
  CHECK(rows[1].at("exit") == "1");
  CHECK(rows[2].at("exit") == "2");
  CHECK(rows[2].at("reason").find("out of reach") != std::string::npos);
  CHECK(rows[3].at("exit") == "2");
  // The failing samples keep their logs and get a run report linked from the campaign page.
  CHECK(fs::exists(dir / "out" / "samples" / "0002" / "log.csv"));
  CHECK(fs::exists(dir / "out" / "samples" / "0002" / "report.html"));
  CHECK(!fs::exists(dir / "out" / "samples" / "0001" / "log.csv"));
  CHECK(fs::exists(dir / "out" / "report.html"));
  const std::string summary = slurp(dir / "out" / "summary.json");
  CHECK(summary.find("\"failed\": 3") != std::string::npos);
  CHECK(summary.find("out of reach") != std::string::npos);
}

TEST_CASE("Interrupted with Ctrl-C, a sweep stops cleanly and a second one resumes") {
  const fs::path dir = scratch("resume");
  const fs::path file =
      campaignFile(dir, "exam_regulation.yaml",
                   "design: grid\nvary:\n  goal.q.0: {values: [0.8, 0.9, 1.0, 1.1, 1.2, 1.3]}\n");
  const fs::path out = dir / "out";
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(kExe.c_str(), kExe.c_str(), "sweep", file.c_str(), "--jobs", "1", "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Ctrl-C once the second sample has its record.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(out / "samples" / "0002" / "record.json") &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  std::size_t records = 0;
  for (int n = 1; n <= 6; ++n) {
    char name[16];
    std::snprintf(name, sizeof name, "%04d", n);
    records += fs::exists(out / "samples" / name / "record.json");
  }
  CHECK(records >= 2);
  CHECK(records < 6);
  CHECK(!fs::exists(out / "results.csv"));

  const Result resumed = run("sweep " + file.string() + " --jobs 2 --out " + out.string(), dir);
  CHECK(resumed.exit == 0);
  CHECK(resumed.err.find("resuming: " + std::to_string(records) + " of 6 samples already done") !=
        std::string::npos);
  const Result whole =
      run("sweep " + file.string() + " --jobs 2 --out " + (dir / "whole").string(), dir);
  CHECK(whole.exit == 0);
  CHECK(results(out) == results(dir / "whole"));
}

TEST_CASE("Shards run disjoint parts, and collected they equal the whole campaign") {
  const fs::path dir = scratch("shards");
  const fs::path file =
      campaignFile(dir, "exam_regulation.yaml",
                   "design: latin-hypercube\nsamples: 5\nseed: 3\nvary:\n"
                   "  goal.q.0: {uniform: [0.8, 1.4]}\n  goal.q.1: {uniform: [0.2, 0.8]}\n");
  const std::string shards = (dir / "shards").string();
  for (const char* s : {"1/3", "2/3", "3/3"}) {
    CHECK(run("sweep " + file.string() + " --shard " + s + " --out " + shards, dir).exit != 2);
  }
  CHECK(fs::exists(dir / "shards" / "samples" / "0001" / "record.json"));
  CHECK(!fs::exists(dir / "shards" / "results.csv"));  // only collect merges
  const Result collected = run("sweep collect " + shards, dir);
  CHECK(collected.exit != 2);
  const Result whole = run("sweep " + file.string() + " --out " + (dir / "whole").string(), dir);
  CHECK(whole.exit == collected.exit);
  const auto a = results(dir / "shards"), b = results(dir / "whole");
  REQUIRE(a.size() == 5);
  CHECK(a == b);
  // --shard 1/3 takes samples 1 and 4: a second run of it has nothing to do.
  const Result again = run("sweep " + file.string() + " --shard 1/3 --out " + shards, dir);
  CHECK(again.err.find("resuming: 2 of 2 samples already done") != std::string::npos);
}

TEST_CASE("A campaign's mistakes are FILE:LINE:COL errors, exit 2, for check and sweep alike") {
  const fs::path dir = scratch("errors");
  struct Case {
    std::string vary;
    std::string message;
  };
  // Line 6 is the first vary entry: kind, name, base, design, vary come first.
  const Case cases[] = {
      {"  scene.payload.weight: {values: [1]}\n",
       ":6:3: error: 'scene.payload.weight' is not a key path of a hybrid task (see `taskframe "
       "schema hybrid`)"},
      {"  scene.payload.mass: {values: [heavy]}\n",
       ":6:23: error: 'scene.payload.mass' cannot be heavy (it takes number > 0)"},
      {"  scene.payload.mass: {range: {from: -1, to: 1, steps: 3}}\n",
       ":6:23: error: 'scene.payload.mass' cannot be -1 (it takes number > 0)"},
      {"  scene.solver_iterations: {range: {from: 10, to: 20, steps: 4}}\n",
       ":6:28: error: 'scene.solver_iterations' cannot be 13.333333333333334 (it takes integer >= "
       "1 and <= 10000)"},
      {"  path.points.5.0: {values: [0.4]}\n",
       ":6:3: error: 'path.points' is a list of 3 in the base file, so '5' is not one of its "
       "indices"},
      {"  constraints.artificial.f_z: {values: [-10, 4]}\n",
       ":6:31: error: with constraints.artificial.f_z = 4 the task is invalid: f_z reference '4' "
       "reaches 4 N > 0, which would pull on the plane: a plane contact can only push (f_z ≤ 0; "
       "f_z "
       "< 0 presses along −z onto the plane)"},
  };
  for (const Case& c : cases) {
    const fs::path file =
        campaignFile(dir, "cylinder_slide.yaml", "design: grid\nvary:\n" + c.vary);
    for (const std::string& args : {"check " + file.string(), "sweep " + file.string() + " --out " +
                                                                  (dir / "out").string()}) {
      const Result r = run(args, dir);
      INFO(args << "\n" << c.vary << r.err);
      CHECK(r.exit == 2);
      CHECK(r.err == file.string() + c.message + "\n");
    }
  }
  // A continuous law crossing a bound of the language.
  const fs::path file = campaignFile(dir, "cylinder_slide.yaml",
                                     "design: random\nsamples: 4\nseed: 1\nvary:\n"
                                     "  sensor.noise.force_sd: {normal: {mean: 0.05, sd: 0.02}}\n");
  const Result r = run("check " + file.string(), dir);
  CHECK(r.exit == 2);
  CHECK(
      r.err.find(
          ":8:26: error: the law of 'sensor.noise.force_sd' takes values in [-inf, inf], "
          "which crosses the bound of the language (number >= 0); give the normal min: and max:") !=
      std::string::npos);
  // `run` of a campaign points at sweep.
  const Result as_task = run("run " + file.string(), dir);
  CHECK(as_task.exit == 2);
  CHECK(as_task.err.find("taskframe sweep") != std::string::npos);
}
