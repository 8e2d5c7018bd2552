// Every key of the velocity interface does what it says, or `check` and `run` both refuse it
// with FILE:LINE:COL: error: … and exit 2 (issue 17).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "velocity_fixture.hpp"

using namespace velocity_test;

namespace {

struct Outcome {
  int code = -1;
  std::string err;
};

Outcome invoke(const std::string& verb, const std::filesystem::path& file) {
  // Outputs go to a temporary folder of their own, never next to a shipped file.
  // Per case and per process: every case's file is task.yaml in a folder named after the case,
  // and test programs run in parallel.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "taskframe_velocity_refusal" /
      (file.parent_path().filename().string() + "-" + std::to_string(::getpid()) + "-" + verb);
  std::filesystem::create_directories(dir);
  const std::filesystem::path err = dir / "stderr";
  std::ostringstream command;
  command << TASKFRAME_BINARY << " " << verb << " " << file.string();
  if (verb == "run") command << " --quiet --no-report --out " << (dir / "out").string();
  command << " >/dev/null 2>" << err.string();
  const int status = std::system(command.str().c_str());
  Outcome o;
  o.code = WEXITSTATUS(status);
  o.err = readText(err.string());
  return o;
}

/// tasks/cylinder_slide_velocity.yaml with `from` replaced by `to`, written next to it in a
/// temporary folder (the robot path is made absolute so the copy still finds it).
std::filesystem::path variant(const std::string& name, const std::string& from,
                              const std::string& to) {
  std::string text = readText(sourceFile("tasks/cylinder_slide_velocity.yaml"));
  std::ostringstream robot;
  robot << "robot: " << sourceFile("tasks/robots/ur5e.yaml");
  text = replaced(text, "robot: robots/ur5e.yaml", robot.str());
  const std::string edited = replaced(text, from, to);
  REQUIRE(edited != text);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "taskframe_velocity_refusal" / name;
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "task.yaml";
  std::ofstream(file) << edited;
  return file;
}

void refused(const std::filesystem::path& file, int line, const std::string& words) {
  for (const char* verb : {"check", "run"}) {
    const Outcome o = invoke(verb, file);
    INFO(verb << ": " << o.err);
    CHECK(o.code == 2);
    std::ostringstream where;
    where << file.string() << ":" << line << ":[0-9]+: error: .*" << words;
    CHECK(std::regex_search(o.err, std::regex(where.str())));
  }
}

/// The line of the `controller:` entry in the shipped file (1-based).
int controllerLine() {
  const std::string text = readText(sourceFile("tasks/cylinder_slide_velocity.yaml"));
  const std::size_t at = text.find("controller: {interface: velocity");
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

const std::string kController = "controller: {interface: velocity, rate: 500, servo_delay: 1}";

}  // namespace

TEST_CASE("the shipped velocity task checks") {
  const Outcome o = invoke("check", sourceFile("tasks/cylinder_slide_velocity.yaml"));
  INFO(o.err);
  CHECK(o.code == 0);
}

TEST_CASE("a torque law on the velocity interface is refused") {
  refused(variant("law", kController,
                  "controller: {interface: velocity, law: jacobian-transpose, rate: 500}"),
          controllerLine(), "interface velocity needs law admittance");
  refused(variant("impedance", kController, "controller: {interface: velocity, law: impedance}"),
          controllerLine(), "interface velocity needs law admittance");
}

TEST_CASE("the admittance law on the torque interface is refused") {
  refused(variant("admittance", kController, "controller: {law: admittance}"), controllerLine(),
          "needs interface velocity");
}

TEST_CASE("a rate that does not divide the physics rate is refused") {
  refused(variant("rate", kController, "controller: {interface: velocity, rate: 300}"),
          controllerLine(), "does not divide the physics rate");
  refused(variant("rate-fast", kController, "controller: {interface: velocity, rate: 2000}"),
          controllerLine(), "does not divide the physics rate");
}

TEST_CASE("velocity-interface keys on the torque interface are refused") {
  refused(variant("torque-rate", kController, "controller: {interface: torque, rate: 500}"),
          controllerLine(), "belongs to interface velocity");
  refused(variant("torque-delay", kController, "controller: {servo_delay: 2}"), controllerLine(),
          "belongs to interface velocity");
}

TEST_CASE("the decoupled law's keys under another law are refused") {
  // disturbance compensation and the friction feed-forward are terms of the decoupled torque law.
  refused(variant("comp-admittance", kController,
                  "controller: {interface: velocity, rate: 500, disturbance_compensation: true}"),
          controllerLine(),
          "disturbance_compensation belongs to law decoupled \\(this task's law is "
          "admittance\\)");
  refused(variant("ff-admittance", kController,
                  "controller: {interface: velocity, friction_feedforward: false}"),
          controllerLine(), "friction_feedforward belongs to law decoupled");
  refused(variant("observer-impedance", kController,
                  "controller: {law: impedance, joint_observer_hz: 2.5}"),
          controllerLine(),
          "joint_observer_hz belongs to law decoupled \\(this task's law is impedance\\)");
  refused(variant("filter-impedance", kController,
                  "controller: {law: impedance, disturbance_filter_hz: 10}"),
          controllerLine(),
          "disturbance_filter_hz belongs to law decoupled \\(this task's law is "
          "impedance\\)");
}

TEST_CASE("a servo delay out of range and a damping without stiffness are refused") {
  refused(variant("delay", kController, "controller: {interface: velocity, servo_delay: 11}"),
          controllerLine(), "servo_delay must be in 0..10");
  const std::string text = readText(sourceFile("tasks/cylinder_slide_velocity.yaml"));
  const std::size_t at = text.find("plane: {height: 0.0");
  const int plane_line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  refused(variant("damping", "plane: {height: 0.0, friction: 0.0}",
                  "plane: {height: 0.0, friction: 0.0, damping: 50}"),
          plane_line, "plane damping needs a plane stiffness");
}

TEST_CASE("a negative or mis-sized acceleration bound is refused") {
  refused(variant("accel-negative", kController,
                  "controller: {interface: velocity, admittance: {max_acceleration: -1}}"),
          controllerLine(), "max_acceleration must not be negative");
  refused(variant("accel-size", kController,
                  "controller: {interface: velocity, admittance: {max_acceleration: [1, 2, 3]}}"),
          controllerLine(), "max_acceleration");
}
