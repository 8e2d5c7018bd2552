// Expectation bounds relative to the reference (`rms: {relative, at_least}`, issue 13's targets in
// tasks/campaigns/cylinder_envelope_base.yaml), end to end through `taskframe run`: the bound
// judged is max(at_least, relative · |f_z,ref|) with |f_z,ref| = 10 N, written to summary.json,
// and a failed one is named on stderr with its figure and bound.
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/taskframe_cli.hpp"

namespace {

namespace fs = std::filesystem;

/// The envelope campaign's base task with its f_z bounds replaced by `f_z_bounds` (flow YAML),
/// written to a scratch folder; returns the file.
fs::path baseWith(const std::string& f_z_bounds, const fs::path& dir) {
  const fs::path source = fs::path(TASKFRAME_SOURCE_DIR) / "tasks" / "campaigns";
  std::string text = taskframe::testing::slurp(source / "cylinder_envelope_base.yaml");
  const std::string robot = "robot: ../robots/";
  text.replace(text.find(robot), robot.size(), "robot: " + (source / "../robots/").string());
  const std::string from =
      "rms: {relative: 0.02, at_least: 0.05}, max: {relative: 0.10, at_least: 0.3}";
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), f_z_bounds);
  fs::create_directories(dir);
  const fs::path file = dir / "task.yaml";
  std::ofstream(file) << text;
  return file;
}

/// `taskframe run FILE FLAGS --no-report --out DIR/out`.
taskframe::testing::CliResult runTask(const fs::path& file, const fs::path& dir,
                                      const char* flags) {
  std::ostringstream args;
  args << "run '" << file.string() << "' " << flags << " --no-report --out '"
       << (dir / "out").string() << "'";
  return taskframe::testing::runTaskframe(args.str());
}

}  // namespace

TEST_CASE("a relative expectation bound is judged against the reference's magnitude") {
  const fs::path dir = fs::temp_directory_path() / "taskframe-relative-bounds";
  SECTION("2 % of 10 N, at least 0.05 N: 0.2 N, met") {
    const fs::path file = baseWith("rms: {relative: 0.02, at_least: 0.05}, max: 0.5", dir);
    const taskframe::testing::CliResult r = runTask(file, dir, "--json");
    INFO(r.err);
    CHECK(r.exit_code == 0);
    const YAML::Node s = YAML::Load(r.out);
    const YAML::Node f_z = s["expectations"][0];
    REQUIRE(f_z["quantity"].as<std::string>() == "f_z");
    CHECK(f_z["reference_scale"].as<double>() == Approx(10).epsilon(1e-12));
    CHECK(f_z["rms_bound"].as<double>() == Approx(0.2).epsilon(1e-12));
    CHECK(f_z["max_bound"].as<double>() == 0.5);
    CHECK(f_z["ok"].as<bool>());
  }
  SECTION("1e-6 of 10 N: 1e-5 N, failed and named on stderr") {
    const fs::path file = baseWith("rms: {relative: 1.0e-6}", dir);
    const taskframe::testing::CliResult r = runTask(file, dir, "--quiet");
    CHECK(r.exit_code == 1);
    INFO(r.err);
    CHECK(r.err.find("an expectation failed: f_z rms ") != std::string::npos);
    CHECK(r.err.find(" > 1e-05") != std::string::npos);
  }
  fs::remove_all(dir);
}
