// URDF robots on the command line: `taskframe dynamics FILE.urdf [--base LINK] [--tool LINK]`
// and `taskframe check FILE.urdf` (docs/design.md, "Command line"). Expected numbers: the same
// robot as YAML (tasks/robots/ur5e.yaml) through the library; here the contract is checked.
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "support/taskframe_cli.hpp"

namespace {

using Result = taskframe::testing::CliResult;
using Catch::Matchers::Contains;
using taskframe::testing::runTaskframe;

const std::string kRobots = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/";
const std::string kQ = "--q 0.1,-1.2,1.3,-0.4,0.5,0.6 --qd 0.3,-0.2,0.1,0.4,-0.5,0.6";

}  // namespace

TEST_CASE("dynamics FILE.urdf --json equals the YAML robot's", "[cli][urdf]") {
  const Result urdf = runTaskframe("dynamics '" + kRobots + "ur5e.urdf' " + kQ + " --json");
  const Result yaml = runTaskframe("dynamics '" + kRobots + "ur5e.yaml' " + kQ + " --json");
  REQUIRE(urdf.exit_code == 0);
  REQUIRE(yaml.exit_code == 0);
  const YAML::Node a = YAML::Load(urdf.out), b = YAML::Load(yaml.out);
  for (const char* key : {"M", "J", "T_base_tool"}) {
    INFO(key);
    REQUIRE(a[key].size() == b[key].size());
    for (std::size_t i = 0; i < a[key].size(); ++i) {
      for (std::size_t j = 0; j < a[key][i].size(); ++j) {
        CHECK(a[key][i][j].as<double>() == Approx(b[key][i][j].as<double>()).margin(1e-12));
      }
    }
  }
  for (const char* key : {"c", "g"}) {
    for (std::size_t i = 0; i < 6; ++i) {
      CHECK(a[key][i].as<double>() == Approx(b[key][i].as<double>()).margin(1e-12));
    }
  }
}

TEST_CASE("dynamics FILE.urdf --base/--tool picks the chain", "[cli][urdf]") {
  const Result r =
      runTaskframe("dynamics '" + kRobots +
                   "panda.urdf' --base panda_link0 --tool panda_link4 --q 0.1,0.2,0.3,-1 "
                   "--json");
  REQUIRE(r.exit_code == 0);
  CHECK(YAML::Load(r.out)["M"].size() == 4);
  const Result bad =
      runTaskframe("dynamics '" + kRobots + "panda.urdf' --tool hand --q 0,0,0,0,0,0,0");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Contains("panda.urdf: error: no link 'hand' (the tool)"));
  const Result yaml_tool =
      runTaskframe("dynamics '" + kRobots + "ur5e.yaml' --tool tool0 --q 0,0,0,0,0,0");
  CHECK(yaml_tool.exit_code == 2);
  CHECK_THAT(yaml_tool.err, Contains("--tool: error: only a URDF robot"));
}

TEST_CASE("check FILE.urdf prints the chain, joints, limits and masses", "[cli][urdf]") {
  const Result r = runTaskframe("check '" + kRobots + "panda.urdf'");
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("robot 'panda', 7 joints"));
  CHECK_THAT(r.out, Contains("chain: panda_link0 -> panda_link1 -> panda_link2"));
  CHECK_THAT(r.out, Contains("-> panda_link7 -> panda_hand_tcp (tool)"));
  CHECK_THAT(r.out, Contains("panda_link4: joint 'panda_joint4', revolute"));
  CHECK_THAT(r.out, Contains("q in [-3.0718, -0.0698] rad, |qd| <= 2.175 rad/s, |tau| <= 87 N·m"));
  CHECK_THAT(r.out, Contains("(links panda_link7 panda_link8 panda_hand panda_hand_tcp)"));
}

TEST_CASE("a broken URDF exits 2 with FILE:LINE: error", "[cli][urdf]") {
  const auto dir = std::filesystem::temp_directory_path() / "taskframe-urdf-cli";
  std::filesystem::create_directories(dir);
  const auto file = dir / "broken.urdf";
  std::ofstream(file) << "<?xml version=\"1.0\"?>\n<robot name=\"x\">\n  <link name=\"a\">\n"
                         "</robot>\n";
  for (const char* command : {"check", "dynamics"}) {
    const Result r = runTaskframe(std::string(command) + " '" + file.string() + "'" +
                                  (std::string(command) == "dynamics" ? " --q 0" : ""));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(file.string() + ":"));
    CHECK_THAT(r.err, Contains("error: broken XML"));
  }
  std::filesystem::remove_all(dir);
}
