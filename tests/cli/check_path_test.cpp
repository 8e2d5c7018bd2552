// `taskframe check` on a task whose path has a curve the speed does not fit: it says which speed
// the curve holds and how long the path takes (docs/task-language.md, "Paths"). The numbers come
// from the library's SpeedProfile (itself checked against closed forms in
// tests/task/speed_profile_test.cpp); here the contract is that `check` prints them.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>

#include "support/taskframe_cli.hpp"
#include "taskframe/task/describe.hpp"
#include "taskframe/task/hybrid_task_reader.hpp"

namespace {

const std::filesystem::path kTasks = std::filesystem::path(TASKFRAME_SOURCE_DIR) / "tasks";

/// tasks/cylinder_slide.yaml with the robot's path made absolute and `path_line` in place of its
/// path, written to a temporary folder.
std::filesystem::path writeVariant(const std::string& name, const std::string& path_line) {
  std::string text = taskframe::testing::slurp(kTasks / "cylinder_slide.yaml");
  text = std::regex_replace(text, std::regex("robot: robots/"),
                            "robot: " + (kTasks / "robots").string() + "/");
  text = std::regex_replace(text, std::regex("path: \\{[^}]*\\}"), path_line);
  const auto dir = std::filesystem::temp_directory_path() / "taskframe-check-path";
  std::filesystem::create_directories(dir);
  const auto file = dir / name;
  std::ofstream(file) << text;
  return file;
}

}  // namespace

TEST_CASE("check prints the slowest curve's speed when a blend holds the path speed down",
          "[cli]") {
  // The blend (3 cm) at 0.25 m/s would need 2.1 m/s² of normal acceleration; accel 0.5 holds it
  // to √(0.5 · 0.03) = 0.122 m/s.
  const auto fast = writeVariant(
      "fast.yaml",
      "path: {type: polyline, points: [[0.45, -0.15], [0.45, 0.15], [0.30, 0.15]], blend: 0.03, "
      "speed: 0.25, accel: 0.5}");
  const taskframe::task::HybridTask task = taskframe::task::readHybridTask(fast.string());
  REQUIRE(task.path_speed.curveSpeed() == Approx(std::sqrt(0.5 * 0.03)).epsilon(1e-14));
  const auto r = taskframe::testing::runTaskframe("check '" + fast.string() + "'");
  CHECK(r.exit_code == 0);
  using taskframe::task::formatNumber;
  CHECK_THAT(r.out, Catch::Contains("(slowest curve " + formatNumber(task.path_speed.curveSpeed()) +
                                    " m/s: v² |κ| <= accel), traversed in " +
                                    formatNumber(task.path_speed.duration()) + " s"));
  // The shipped speed fits the blend (0.05² / 0.03 = 0.083 m/s² ≤ 0.25): nothing to say.
  const auto shipped =
      taskframe::testing::runTaskframe("check '" + (kTasks / "cylinder_slide.yaml").string() + "'");
  CHECK(shipped.exit_code == 0);
  CHECK_THAT(shipped.out, !Catch::Contains("slowest curve"));
  std::filesystem::remove_all(fast.parent_path());
}
