// The run report's C++ side: the replay recorder's geometry and rate, the page writer (data
// inlined, log decimation, missing files), and `taskframe report` / `run --no-report`.
// The page itself is tested in a real browser by browser_test.mjs (CTest "report: browser").
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "synthetic_runs.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/model/robot_reader.hpp"
#include "taskframe/sim/replay_recorder.hpp"

namespace fs = std::filesystem;
using taskframe::sim::ReplayRecorder;

namespace {

fs::path scratchDir(const std::string& name) {
  // Per process: ctest may run several of these programs at once.
  const fs::path dir = fs::temp_directory_path() /
                       ("taskframe-report-test-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Cli {
  int code;
  std::string out;
};

Cli runCli(const std::string& args) {
  const fs::path out = fs::temp_directory_path() /
                       ("taskframe-report-test-" + std::to_string(getpid()) + "-cli.txt");
  const std::string command =
      std::string("\"") + TASKFRAME_BINARY + "\" " + args + " > \"" + out.string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(out)};
}

/// The text of the page's <script id="ID"> block, with the writer's "<\/" escape undone.
std::string dataBlock(const std::string& page, const std::string& id) {
  const std::string open = "<script id=\"" + id + "\"";
  const std::size_t at = page.find(open);
  if (at == std::string::npos) return "";
  const std::size_t start = page.find('>', at) + 1;
  const std::size_t end = page.find("</script>", start);
  std::string text = page.substr(start, end - start);
  for (std::size_t p; (p = text.find("<\\/")) != std::string::npos;) text.replace(p, 3, "</");
  return text;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

Eigen::Vector3d vec3(const YAML::Node& n, int offset = 0) {
  return {n[offset].as<double>(), n[offset + 1].as<double>(), n[offset + 2].as<double>()};
}

Eigen::Isometry3d pose(const YAML::Node& n, int offset = 0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = vec3(n, offset);
  T.linear() = Eigen::Quaterniond(n[offset + 6].as<double>(), n[offset + 3].as<double>(),
                                  n[offset + 4].as<double>(), n[offset + 5].as<double>())
                   .toRotationMatrix();
  return T;
}

}  // namespace

TEST_CASE(
    "replay recorder: link segments end at the next joint of the library's forward kinematics") {
  // Expected: the joint-frame origins of kinematics::forwardKinematics (and toolPose for the
  // last link); the recorder only uses the model's joint offsets, so this checks that a drawn
  // link joins its neighbours in every frame.
  for (const char* file : {"planar-2r.yaml", "ur5e.yaml", "rail-3r.yaml"}) {
    const auto robot =
        taskframe::model::readRobot(fs::path(TASKFRAME_SOURCE_DIR) / "tasks/robots" / file);
    taskframe::model::Workspace ws(robot);
    ReplayRecorder replay(50);
    const int first = replay.addRobot(robot, 0.03);
    Eigen::VectorXd q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) q[i] = 0.3 + 0.2 * i;
    taskframe::kinematics::forwardKinematics(robot, ws, q);
    replay.beginFrame(0);
    replay.setRobotPoses(robot, ws);
    const YAML::Node json = YAML::Load(replay.json());
    REQUIRE(json["bodies"].size() == static_cast<std::size_t>(2 * robot.dof()));
    for (int i = 0; i < robot.dof(); ++i) {
      const YAML::Node body = json["bodies"][first + i];
      REQUIRE(body["shape"].as<std::string>() == "cylinder");
      const Eigen::Isometry3d T_world_shape =
          pose(json["frames"]["poses"][0], 7 * (first + i)) * pose(body["offset"]);
      const double half = 0.5 * body["size"][1].as<double>();
      const Eigen::Vector3d a = T_world_shape * Eigen::Vector3d(0, 0, -half);
      const Eigen::Vector3d b = T_world_shape * Eigen::Vector3d(0, 0, half);
      const Eigen::Vector3d a_expected = ws.T_world_body[i].translation();
      const Eigen::Vector3d b_expected =
          i + 1 < robot.dof() ? ws.T_world_body[i + 1].translation()
                              : taskframe::kinematics::toolPose(robot, ws).translation();
      INFO(file << " link " << i);
      // 6 significant digits in the file: 1e-5 m on arms of about 1 m.
      CHECK((a - a_expected).norm() < 1e-5);
      CHECK((b - b_expected).norm() < 1e-5);
    }
  }
}

TEST_CASE("replay recorder: frames are kept at the recorder's rate, not at every step") {
  // Expected: 1 s at 50 Hz from t = 0 is t = 0, 0.02, …, 1.0: 51 frames, whatever the step.
  for (const double dt : {0.001, 0.0005, 0.004}) {
    ReplayRecorder replay(50);
    const int box = replay.addBody("box", taskframe::sim::ReplayShape::kBox, {0.1, 0.2, 0.3});
    int steps = static_cast<int>(std::lround(1.0 / dt));
    for (int k = 0; k <= steps; ++k) {
      const double t = k * dt;
      if (!replay.due(t)) continue;
      replay.beginFrame(t);
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation().x() = t;
      replay.setPose(box, T);
      if (k % 2 == 0) replay.setContact({t, 0, 0}, {0, 0, -10});
    }
    INFO("dt = " << dt);
    CHECK(replay.frameCount() == 51);
    const YAML::Node json = YAML::Load(replay.json());
    const YAML::Node t = json["frames"]["t"];
    REQUIRE(t.size() == 51);
    for (std::size_t i = 1; i < t.size(); ++i) {
      CHECK(t[i].as<double>() - t[i - 1].as<double>() == Approx(0.02).margin(1e-9));
    }
    // The pose recorded is the one set in that frame.
    CHECK(json["frames"]["poses"][25][0].as<double>() == Approx(t[25].as<double>()));
    CHECK(json["frames"]["task_frame"][3].IsNull());
  }
}

TEST_CASE("the page inlines summary, replay and the decimated log") {
  const fs::path dir = scratchDir("decimation");
  // 20 001 rows at 1 kHz with a one-sample spike and a phase change: the spike and both rows
  // around the change must survive decimation (that is the rule stated in report.hpp).
  {
    std::ofstream log(dir / "log.csv");
    log << "t,phase,x,x_ref\n";
    for (int k = 0; k <= 20000; ++k) {
      const double x = k == 12345 ? 7.5 : std::sin(k * 1e-3);
      log << k * 1e-3 << ',' << (k < 7001 ? "slide" : "lift</script>off") << ',' << x << ",0\n";
    }
    std::ofstream(dir / "summary.json") << "{\"ok\": true, \"note\": \"a </script> inside\"}\n";
  }
  const Cli cli = runCli("report \"" + dir.string() + "\"");
  INFO(cli.out);
  REQUIRE(cli.code == 0);
  CHECK(cli.out == "report: " + (dir / "report.html").string() + "\n");
  const std::string page = readText(dir / "report.html");
  // The data blocks cannot close early: exactly the template's own </script> pairs follow.
  CHECK(page.find("lift</script>off") == std::string::npos);
  const std::vector<std::string> rows = lines(dataBlock(page, "tf-log"));
  REQUIRE(rows.size() > 1);
  CHECK(rows.front() == "t,phase,x,x_ref");
  CHECK(rows.size() - 1 <= 4000 + 10);
  CHECK(rows.size() - 1 >= 3000);
  auto has = [&](const std::string& prefix) {
    for (const auto& r : rows)
      if (r.rfind(prefix, 0) == 0) return true;
    return false;
  };
  CHECK(has("12.345,lift</script>off,7.5,"));  // the spike
  CHECK(has("7,slide,"));                      // the last row before the phase change
  CHECK(has("7.001,lift</script>off,"));       // and the first after it
  CHECK(has("20,lift</script>off,"));          // the last row
  const YAML::Node summary = YAML::Load(dataBlock(page, "tf-summary"));
  CHECK(summary["note"].as<std::string>() == "a </script> inside");
  const YAML::Node meta = YAML::Load(dataBlock(page, "tf-meta"));
  CHECK(meta["log_rows"].as<int>() == 20001);
  CHECK(meta["log_rows_kept"].as<std::size_t>() == rows.size() - 1);
  CHECK(meta["missing"].size() == 1);
  CHECK(meta["missing"][0].as<std::string>() == "replay.json");
  CHECK(!meta["exit_code"]);
}

TEST_CASE("a folder with no files still gets a page, and a missing folder is an error") {
  const fs::path dir = scratchDir("empty");
  const Cli ok = runCli("report \"" + dir.string() + "\"");
  CHECK(ok.code == 0);
  const YAML::Node meta = YAML::Load(dataBlock(readText(dir / "report.html"), "tf-meta"));
  CHECK(meta["missing"].size() == 3);
  const Cli missing = runCli("report \"" + (dir / "nope").string() + "\"");
  CHECK(missing.code == 2);
  CHECK(missing.out == (dir / "nope").string() + ": error: not a run folder\n");
}

TEST_CASE("synthetic runs for the browser test") {
  // Writes the run folders that browser_test.mjs opens (in TASKFRAME_REPORT_FIXTURE_DIR when
  // set, else a scratch folder) and checks what the C++ side guarantees about them.
  const char* env = std::getenv("TASKFRAME_REPORT_FIXTURE_DIR");
  const fs::path root = env ? fs::path(env) : scratchDir("fixtures");
  taskframe::test::writeContactRun(root / "contact", false);
  taskframe::test::writeContactRun(root / "contact-failed", true);
  taskframe::test::writeKinematicRun(root / "kinematic");
  for (const char* name : {"contact", "contact-failed", "kinematic"}) {
    INFO(name);
    const Cli cli = runCli("report \"" + (root / name).string() + "\"");
    REQUIRE(cli.code == 0);
    const std::string page = readText(root / name / "report.html");
    const YAML::Node summary = YAML::Load(dataBlock(page, "tf-summary"));
    CHECK(summary["ok"].IsDefined() == (std::string(name) != "kinematic"));
  }
  const std::string failed = readText(root / "contact-failed" / "report.html");
  CHECK(YAML::Load(dataBlock(failed, "tf-summary"))["ok"].as<bool>() == false);
  CHECK(YAML::Load(dataBlock(readText(root / "contact" / "report.html"), "tf-summary"))["ok"]
            .as<bool>());
  // The replay: 3 s at 50 Hz plus the first frame.
  const YAML::Node replay = YAML::Load(dataBlock(failed, "tf-replay"));
  CHECK(replay["frames"]["t"].size() == 151);
  CHECK(dataBlock(readText(root / "kinematic" / "report.html"), "tf-replay").empty());
}

TEST_CASE("run writes the report and prints its path, with --no-report and --json") {
  // A real runner (kind: regulation, the exam's Exercise 5 task, the quickest kind with a log
  // under the sanitizers): the report comes from runCommand, whatever the kind.
  const fs::path task = fs::path(TASKFRAME_SOURCE_DIR) / "tasks/exam_regulation.yaml";
  const fs::path dir = scratchDir("run");
  const Cli plain = runCli("run \"" + task.string() + "\" --out \"" + dir.string() + "\"");
  INFO(plain.out);
  REQUIRE(plain.code == 0);
  const std::string report_line = "report: " + (dir / "report.html").string() + "\n";
  CHECK(plain.out.size() >= report_line.size());
  CHECK(plain.out.substr(plain.out.size() - report_line.size()) == report_line);
  const std::string page = readText(dir / "report.html");
  CHECK(YAML::Load(dataBlock(page, "tf-meta"))["exit_code"].as<int>() == 0);
  CHECK(!dataBlock(page, "tf-log").empty());

  fs::remove(dir / "report.html");
  const Cli none =
      runCli("run \"" + task.string() + "\" --out \"" + dir.string() + "\" --no-report --quiet");
  CHECK(none.code == 0);
  CHECK(none.out.empty());
  CHECK(!fs::exists(dir / "report.html"));

  const Cli json = runCli("run \"" + task.string() + "\" --out \"" + dir.string() + "\" --json");
  CHECK(json.code == 0);
  CHECK(json.out.find("report:") == std::string::npos);
  CHECK(YAML::Load(json.out).IsMap());  // stdout is the summary alone
  CHECK(fs::exists(dir / "report.html"));
}

TEST_CASE(
    "every kind's run record: the reason on stderr, the summary and the report of the folder") {
  // One failing run per kind, under --quiet: its one reason is all the command prints, and the
  // summary and the report (with the exit code) come from the same record, whatever the kind.
  const fs::path tasks = fs::path(TASKFRAME_SOURCE_DIR) / "tasks";
  struct Case {
    const char* file;
    const char* from;
    const char* to;
    const char* reason;  // how stderr starts
  };
  const Case cases[] = {
      // Stopped in the approach (a short run): the slide's expectations have no sample.
      {"cylinder_slide.yaml", "duration: 14.0}", "duration: 1.0}",
       "run finished, but an expectation failed: f_z: no sample in its window"},
      {"exam_time_scaling.yaml", "tau_max: [100, 20]", "tau_max: [1, 1]", ""},
      {"exam_regulation.yaml", "final_error: 1.0e-4", "final_error: 1.0e-30",
       "run finished, but an expectation of"},
  };
  for (const Case& c : cases) {
    std::string text = readText(tasks / c.file);
    const std::size_t at = text.find(c.from);
    REQUIRE(at != std::string::npos);
    text.replace(at, std::string(c.from).size(), c.to);
    const std::size_t robot = text.find("robot: robots/");
    REQUIRE(robot != std::string::npos);
    text.replace(robot, std::string("robot: ").size(), "robot: " + tasks.string() + "/");
    const fs::path dir = scratchDir(std::string("record-") + c.file);
    const fs::path file = dir / c.file;
    std::ofstream(file) << text;
    const fs::path out = dir / "out";
    const Cli cli = runCli("run \"" + file.string() + "\" --out \"" + out.string() + "\" --quiet");
    INFO(c.file << ": " << cli.out);
    CHECK(cli.code == 1);
    // The reason alone, one line or more, ending in a newline (stdout is empty with --quiet).
    const std::string reason =
        *c.reason ? std::string(c.reason) : file.string() + ": infeasible: gravity alone";
    CHECK(cli.out.rfind(reason, 0) == 0);
    CHECK(cli.out.back() == '\n');
    CHECK(YAML::LoadFile((out / "summary.json").string()).IsMap());
    const std::string page = readText(out / "report.html");
    CHECK(YAML::Load(dataBlock(page, "tf-meta"))["exit_code"].as<int>() == 1);
  }
}
