// The README's main command end to end: `taskframe run tasks/cylinder_slide.yaml`.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/taskframe_cli.hpp"

namespace {

/// The built CLI with `args`, through the tests' one runner.
int run(const std::string& args, std::string& out, std::string& err) {
  const taskframe::testing::CliResult r = taskframe::testing::runTaskframe(args);
  out = r.out;
  err = r.err;
  return r.exit_code;
}

}  // namespace

TEST_CASE(
    "taskframe run tasks/cylinder_slide.yaml meets its expectations and writes the contract") {
  const std::filesystem::path out_dir =
      std::filesystem::temp_directory_path() / "taskframe_hybrid_cli" / "run";
  std::string out, err;
  std::ostringstream args;  // a stream: GCC 12 -O3 warns falsely on chained string + (PR 105329)
  args << "run " << TASKFRAME_SOURCE_DIR << "/tasks/cylinder_slide.yaml --json --no-report --out "
       << out_dir.string();
  const int code = run(args.str(), out, err);
  INFO(err);
  CHECK(code == 0);
  const YAML::Node s = YAML::Load(out);  // JSON is YAML
  CHECK(s["ok"].as<bool>());
  for (const char* key : {"ok", "phases", "artificial", "natural", "path_error_max", "contact",
                          "real_time_factor", "controller_step_us"}) {
    INFO(key);
    CHECK(s[key]);
  }
  for (const char* key : {"lost_time", "tilt_max", "points_min", "cop_margin_min"}) {
    INFO(key);
    CHECK(s["contact"][key]);
  }
  REQUIRE(s["phases"].size() == 4);
  CHECK(s["phases"][2]["name"].as<std::string>() == "slide");
  CHECK(s["artificial"]["f_z"]["reference"].as<double>() == Approx(-10));
  CHECK(s["artificial"]["f_z"]["rms_error"].as<double>() <= 0.1);
  CHECK(s["artificial"]["f_z"]["max_error"].as<double>() <= 0.5);
  CHECK(s["path_error_max"].as<double>() <= 0.5e-3);
  CHECK(s["contact"]["lost_time"].as<double>() == 0);
  CHECK_FALSE(s["coupling"]);  // only when the task asks for it
  // The log has the task-frame quantities with their references and the phase column.
  std::ifstream log(out_dir / "log.csv");
  std::string header;
  std::getline(log, header);
  for (const char* column : {"t,", ",phase,", ",v_x,", ",v_x_ref,", ",f_z,", ",f_z_ref,", ",q1,",
                             ",tau1,", ",sensor_f_z,", ",path_error,", ",tilt,"}) {
    INFO(column);
    CHECK(header.find(column) != std::string::npos);
  }
}

TEST_CASE("an unreachable path exits 2 before simulating and names its first bad point") {
  std::string out, err;
  std::ostringstream args;
  args << "run " << TASKFRAME_SOURCE_DIR << "/tests/hybrid/data/unreachable_path.yaml"
       << " --quiet --no-report --out "
       << (std::filesystem::temp_directory_path() / "taskframe_hybrid_cli" / "bad").string();
  const int code = run(args.str(), out, err);
  CHECK(code == 2);
  INFO(err);
  // At the file's `path:` (line 15, column 7), as every refusal of a task's content.
  CHECK(err.find("unreachable_path.yaml:15:7: error: path point s = ") != std::string::npos);
  CHECK(err.find("is unreachable") != std::string::npos);
}

TEST_CASE("taskframe run tasks/cylinder_coupling.yaml reports the coupling matrix") {
  std::string out, err;
  std::ostringstream args;
  args << "run " << TASKFRAME_SOURCE_DIR
       << "/tasks/cylinder_coupling.yaml --json --no-report --out "
       << (std::filesystem::temp_directory_path() / "taskframe_hybrid_cli" / "coupling").string();
  const int code = run(args.str(), out, err);
  INFO(err);
  CHECK(code == 0);
  const YAML::Node s = YAML::Load(out);
  const YAML::Node c = s["coupling"];
  REQUIRE(c);
  for (const char* key : {"phase", "step_time", "observe", "solver_iterations", "quantities",
                          "steps", "response", "normalized", "max_off_diagonal", "max", "met"}) {
    INFO(key);
    CHECK(c[key]);
  }
  REQUIRE(c["quantities"].size() == 6);
  CHECK(c["quantities"][2].as<std::string>() == "f_z");
  CHECK(c["steps"][2].as<double>() == Approx(-2.0));
  REQUIRE(c["normalized"].size() == 6);
  double largest = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    REQUIRE(c["normalized"][i].size() == 6);
    CHECK(c["normalized"][i][i].as<double>() == Approx(1.0));
    for (std::size_t j = 0; j < 6; ++j)
      if (i != j) largest = std::max(largest, c["normalized"][i][j].as<double>());
  }
  CHECK(c["max_off_diagonal"].as<double>() == Approx(largest));
  CHECK(largest <= c["max"].as<double>());
  CHECK(c["met"].as<bool>());
  CHECK(s["ok"].as<bool>());
}
