// `taskframe dynamics ROBOT --symbolic [--json | --latex] [--parameters symbolic]`, run as a
// process: the usage errors, and the JSON strings read back with GiNaC's own parser and
// evaluated at random states against CRBA and RNEA (the oracles, checked in tests/dynamics/).
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "dynamics/test_robots.hpp"
#include "support/taskframe_cli.hpp"
#include "symbolic/symbolic_test_robots.hpp"
#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/dynamics/rnea.hpp"
#include "taskframe/model/robot_reader.hpp"
#include "taskframe/symbolic/variables.hpp"

namespace {

using Result = taskframe::testing::CliResult;
using taskframe::testing::runTaskframe;

const std::string kRobots = std::string(TASKFRAME_SOURCE_DIR) + "/tasks/robots/";

/// Reads the infix strings of a --json output back (GiNaC's parser, the names it lists).
class Reader {
 public:
  explicit Reader(const YAML::Node& json) {
    for (const char* key : {"q", "qd", "qdd"}) {
      for (const auto& name : json["variables"][key]) {
        GiNaC::realsymbol s(name.as<std::string>());
        table_[name.as<std::string>()] = s;
        variables_[key].push_back(s);
      }
    }
    for (const auto& p : json["parameters"]) {
      GiNaC::realsymbol s(p.first.as<std::string>());
      table_[p.first.as<std::string>()] = s;
      values_[s] = p.second.as<double>();
    }
  }

  /// The value of `text` at (q, q̇, q̈) with the parameters' values.
  double at(const YAML::Node& text, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
            const Eigen::VectorXd& qdd) {
    GiNaC::parser parse(table_, true);  // strict: a name not in the table is an error
    GiNaC::exmap values = values_;
    for (int j = 0; j < q.size(); ++j) {
      values[variables_["q"][j]] = q[j];
      values[variables_["qd"][j]] = qd[j];
      if (!variables_["qdd"].empty()) values[variables_["qdd"][j]] = qdd[j];
    }
    return taskframe::symbolic::evaluate(parse(text.as<std::string>()), values);
  }

 private:
  GiNaC::symtab table_;
  std::map<std::string, std::vector<GiNaC::ex>> variables_;
  GiNaC::exmap values_;
};

bool close(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); }

}  // namespace

TEST_CASE("dynamics --symbolic --json strings evaluate to CRBA and RNEA on every robot file",
          "[cli][symbolic]") {
  using namespace taskframe;
  for (const auto& file : testing::robotFiles()) {
    INFO(file);
    const Result r = runTaskframe("dynamics '" + file.string() + "' --symbolic --json");
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.empty());
    const YAML::Node json = YAML::Load(r.out);  // JSON is YAML
    const model::RobotModel robot = model::readRobot(file);
    const int n = robot.dof();
    REQUIRE(json["variables"]["q"].size() == static_cast<std::size_t>(n));
    REQUIRE(json["M"].size() == static_cast<std::size_t>(n));
    Reader reader(json);
    model::Workspace ws(robot);
    std::mt19937 rng(9);
    Eigen::VectorXd q, qd;
    for (int sample = 0; sample < 3; ++sample) {
      testing::randomState(robot, rng, q, qd);
      const Eigen::MatrixXd M = dynamics::crba(robot, ws, q);
      const Eigen::VectorXd c = dynamics::coriolis(robot, ws, q, qd);
      const Eigen::VectorXd g = dynamics::gravity(robot, ws, q);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) CHECK(close(reader.at(json["M"][i][j], q, qd, {}), M(i, j)));
        CHECK(close(reader.at(json["c"][i], q, qd, {}), c[i]));
        CHECK(close(reader.at(json["g"][i], q, qd, {}), g[i]));
      }
    }
  }
}

TEST_CASE("dynamics --symbolic --parameters symbolic --json: Y a equals RNEA", "[cli][symbolic]") {
  using namespace taskframe;
  const Result r = runTaskframe("dynamics '" + kRobots +
                                "rail-3r.yaml' --symbolic --parameters symbolic --json");
  REQUIRE(r.exit_code == 0);
  const YAML::Node json = YAML::Load(r.out);
  REQUIRE(json["coefficients"].size() == 7);  // tests/symbolic/regressor_test.cpp derives 7
  REQUIRE(json["Y"].size() == 4);
  const model::RobotModel robot = model::readRobot(kRobots + "rail-3r.yaml");
  Reader reader(json);
  model::Workspace ws(robot);
  std::mt19937 rng(4);
  Eigen::VectorXd q, qd, qdd, unused;
  for (int sample = 0; sample < 3; ++sample) {
    testing::randomState(robot, rng, q, qd);
    testing::randomState(robot, rng, unused, qdd, 2.0);
    const Eigen::VectorXd tau = dynamics::rnea(robot, ws, q, qd, qdd);
    for (int i = 0; i < 4; ++i) {
      double Ya = 0;
      int r = 0;
      for (const auto& a : json["coefficients"]) {
        Ya += reader.at(json["Y"][i][r++], q, qd, qdd) * reader.at(a.second, q, qd, qdd);
      }
      CHECK(close(Ya, tau[i]));
    }
  }
}

TEST_CASE("dynamics --symbolic prints text and LaTeX", "[cli][symbolic]") {
  const Result text = runTaskframe("dynamics '" + kRobots + "planar-2r.yaml' --symbolic");
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("M12 = ") != std::string::npos);
  CHECK(text.out.find("M21 = ") == std::string::npos);  // symmetric: entries i <= j only
  CHECK(text.out.find("g2 = ") != std::string::npos);
  const Result latex = runTaskframe("dynamics '" + kRobots + "planar-2r.yaml' --symbolic --latex");
  REQUIRE(latex.exit_code == 0);
  CHECK(latex.out.find("\\begin{pmatrix}") != std::string::npos);
  CHECK(latex.out.find("\\cos(q_{2})") != std::string::npos);
}

TEST_CASE("dynamics --symbolic usage errors exit 2 with a clear message", "[cli][symbolic]") {
  const std::string robot = "dynamics '" + kRobots + "planar-2r.yaml' ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--symbolic --q 0,0", "--q excludes --symbolic"},
      {"--symbolic --qd 0,0", "--qd excludes --symbolic"},
      {"--latex --q 0,0", "--latex requires --symbolic"},
      {"--symbolic --json --latex", "excludes"},
      {"--symbolic --parameters exact", "--parameters: exact not in {numeric,symbolic}"},
      {"--parameters symbolic --q 0,0", "--parameters requires --symbolic"},
      {"", "--q (or --symbolic) is required"}};
  for (const auto& [arguments, message] : cases) {
    INFO(arguments);
    const Result r = runTaskframe(robot + arguments);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(message) != std::string::npos);
  }
}

TEST_CASE("dynamics --symbolic prints the same text on every run", "[cli][symbolic]") {
  // GiNaC orders a sum's terms by hashes that depend on memory addresses; the output must not.
  const std::string command =
      "dynamics '" + kRobots + "ur5e.yaml' --symbolic --parameters symbolic --json";
  const Result first = runTaskframe(command);
  REQUIRE(first.exit_code == 0);
  for (int run = 0; run < 2; ++run) CHECK(runTaskframe(command).out == first.out);
}
