// `taskframe dynamics ROBOT --q Q [--qd QD] [--json]` (docs/design.md, "Command line"), run as a
// process. Expected numbers come from the library (itself checked against the exam and KDL in
// tests/dynamics/); here the contract is checked: exit codes, messages, JSON keys and shapes.
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/taskframe_cli.hpp"
#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/model/robot_reader.hpp"

namespace {

using Result = taskframe::testing::CliResult;
using taskframe::testing::runTaskframe;

const std::string kRobots = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/";

}  // namespace

TEST_CASE("dynamics --json prints M, c, g that parse and match the library", "[cli]") {
  const Result r =
      runTaskframe("dynamics '" + kRobots + "planar-2r.yaml' --q 0.7854,0 --qd 0.5,-1 --json");
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  const YAML::Node json = YAML::Load(r.out);  // JSON is YAML
  REQUIRE(json["M"].IsSequence());
  REQUIRE(json["M"].size() == 2);
  REQUIRE(json["c"].size() == 2);
  REQUIRE(json["g"].size() == 2);

  const auto robot = taskframe::model::readRobot(kRobots + "planar-2r.yaml");
  taskframe::model::Workspace ws(robot);
  const Eigen::Vector2d q(0.7854, 0), qd(0.5, -1);
  const Eigen::MatrixXd M = taskframe::dynamics::crba(robot, ws, q);
  const Eigen::VectorXd c = taskframe::dynamics::coriolis(robot, ws, q, qd);
  const Eigen::VectorXd g = taskframe::dynamics::gravity(robot, ws, q);
  for (int i = 0; i < 2; ++i) {
    REQUIRE(json["M"][i].size() == 2);
    for (int j = 0; j < 2; ++j)
      CHECK(json["M"][i][j].as<double>() == Approx(M(i, j)).epsilon(1e-12));
    CHECK(json["c"][i].as<double>() == Approx(c[i]).epsilon(1e-12).margin(1e-12));
    CHECK(json["g"][i].as<double>() == Approx(g[i]).epsilon(1e-12));
  }
  // Exercise 4's g1 at q = (π/4, 0): 34.6836 N·m (0.7854 ≈ π/4 moves it by < 1e-4).
  CHECK(json["g"][0].as<double>() == Approx(34.6836).margin(1e-3));
}

TEST_CASE("dynamics --json prints the tool Jacobian and pose, the 2R arm's closed forms", "[cli]") {
  const Result r = runTaskframe("dynamics '" + kRobots + "planar-2r.yaml' --q 0.5,0.25 --json");
  REQUIRE(r.exit_code == 0);
  const YAML::Node json = YAML::Load(r.out);
  REQUIRE(json["J"].size() == 6);
  REQUIRE(json["T_base_tool"].size() == 4);
  // Planar 2R with l1 = l2 = 0.5 m in the x-y plane (Siciliano et al., Robotics, eq. 3.37): tip
  // p = (l c1 + l c12, l s1 + l s12), J = [[-l s1 - l s12, -l s12], [l c1 + l c12, l c12]],
  // ω_z = q̇1 + q̇2, tool x axis along the second link.
  const double l = 0.5, q1 = 0.5, q12 = 0.75;
  const double J[6][2] = {{-l * std::sin(q1) - l * std::sin(q12), -l * std::sin(q12)},
                          {l * std::cos(q1) + l * std::cos(q12), l * std::cos(q12)},
                          {0, 0},
                          {0, 0},
                          {0, 0},
                          {1, 1}};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 2; ++j)
      CHECK(json["J"][i][j].as<double>() == Approx(J[i][j]).margin(1e-15));
  const YAML::Node T = json["T_base_tool"];
  CHECK(T[0][3].as<double>() == Approx(l * std::cos(q1) + l * std::cos(q12)).margin(1e-15));
  CHECK(T[1][3].as<double>() == Approx(l * std::sin(q1) + l * std::sin(q12)).margin(1e-15));
  CHECK(T[0][0].as<double>() == Approx(std::cos(q12)).margin(1e-15));
  CHECK(T[1][0].as<double>() == Approx(std::sin(q12)).margin(1e-15));
  CHECK(T[3][3].as<double>() == 1.0);
}

TEST_CASE("dynamics prints a readable report by default", "[cli]") {
  const Result r = runTaskframe("dynamics '" + kRobots + "rail-3r.yaml' --q 1,0,0.5,-1");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("M(q)") != std::string::npos);
  CHECK(r.out.find("absolute coordinates") != std::string::npos);
  CHECK(r.out.find("g(q)") != std::string::npos);
}

TEST_CASE("dynamics rejects bad input with exit 2 and a clear message", "[cli]") {
  SECTION("a malformed robot file: FILE:LINE:COL") {
    const std::string file =
        std::string(TASKFRAME_SOURCE_DIR) + "/tests/model/data/negative_mass.yaml";
    const Result r = runTaskframe("dynamics '" + file + "' --q 0");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(file + ":5:11: error: link 'link1' mass must not be negative") !=
          std::string::npos);
    CHECK(r.out.empty());
  }
  SECTION("the wrong number of --q values") {
    const Result r = runTaskframe("dynamics '" + kRobots + "ur5e.yaml' --q 0,0,0");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("--q") != std::string::npos);
    CHECK(r.err.find("expected 6 comma-separated values (one per joint), got 3") !=
          std::string::npos);
  }
  SECTION("a value that is not a number") {
    const Result r = runTaskframe("dynamics '" + kRobots + "planar-2r.yaml' --q 0,abc");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("'abc' is not a finite number") != std::string::npos);
  }
  SECTION("a non-finite --qd value") {
    const Result r = runTaskframe("dynamics '" + kRobots + "planar-2r.yaml' --q 0,0 --qd 1,inf");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("--qd") != std::string::npos);
    CHECK(r.err.find("'inf' is not a finite number") != std::string::npos);
  }
  SECTION("a missing robot file") {
    const Result r = runTaskframe("dynamics /nonexistent/robot.yaml --q 0");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("cannot open the file") != std::string::npos);
  }
}
