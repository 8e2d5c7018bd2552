// Faults in the control loop (issue 16, second part): the `faults:` section, the injector between
// plant and controller, the controller-side detection and the responses (docs/reliability.md,
// "Faults"). Short runs of the README's task (hybrid_fixture.hpp) except one full run of
// tasks/cylinder_faults.yaml.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <iomanip>
#include <limits>
#include <string>
#include <vector>

#include "hybrid_fixture.hpp"
#include "support/taskframe_cli.hpp"
#include "taskframe/control/fault_monitor.hpp"
#include "taskframe/control/hybrid_controller.hpp"
#include "taskframe/sim/fault_injector.hpp"
#include "taskframe/task/faults.hpp"

using namespace taskframe;
using namespace hybrid_test;
using Vector6d = Eigen::Matrix<double, 6, 1>;

namespace {

constexpr double kDt = 0.001;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The README's task, made short as hybrid_fixture.hpp does (short path, short tare), with
/// `faults` (YAML flow text of the list) appended.
task::HybridTask shortTaskWithFaults(const std::string& faults) {
  std::string text = readText(taskFile());
  const std::string key = "points: [[";
  const std::size_t a = text.find(key);
  const std::size_t b = text.find("]]", a);
  std::ostringstream edited;
  edited << text.substr(0, a) << "points: [[0.45, -0.15], [0.45, 0.10]]" << text.substr(b + 2)
         << "\nfaults: " << faults << "\n";
  task::HybridTask task = task::readHybridTask(yaml::Reader::fromString(edited.str(), taskFile()));
  task.phases[0].until.threshold = 0.2;
  return task;
}

/// The slide's start on the short task (no faults), computed once.
double shortSlideStart() {
  static const double t = slideStart(sim::runHybrid(shortTaskWithFaults("[]"), shortOptions(1.0)));
  return t;
}

/// The fault record of `type`, or null.
const sim::FaultRecord* record(const sim::HybridRunResult& run, const std::string& type) {
  for (const sim::FaultRecord& r : run.faults)
    if (r.type == type) return &r;
  return nullptr;
}

/// Start of the first "hold" phase, or -1.
double holdStart(const sim::HybridRunResult& run) {
  for (const auto& p : run.phases)
    if (p.name == "hold") return p.start;
  return -1;
}

/// True when every logged joint torque is finite.
bool torquesFinite(const sim::HybridRunResult& run) {
  for (int j = 0; j < 6; ++j) {
    const int c = run.log.find("tau" + std::to_string(j + 1));
    if (c < 0) return false;
    for (std::size_t r = 0; r < run.log.rows(); ++r)
      if (!std::isfinite(run.log.at(r, c))) return false;
  }
  return true;
}

std::string at(double t) {
  std::ostringstream o;
  o << std::setprecision(6) << t;
  return o.str();
}

/// Reads a task whose `faults:` list is `faults` and returns the error message ("" if none).
std::string faultError(const std::string& faults) {
  std::ostringstream text;
  text << readText(taskFile()) << "\nfaults:\n" << faults;
  try {
    (void)task::readHybridTask(yaml::Reader::fromString(text.str(), taskFile()));
  } catch (const yaml::SpecError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// --- the task file's section ------------------------------------------------------------------

TEST_CASE("faults: every type of the contract is read with its fields") {
  const task::HybridTask task = shortTaskWithFaults(
      "[{type: sensor-dropout, at: 5.0, duration: 0.05}, {type: sensor-nan, at: 5.0, duration: "
      "0.003}, {type: sensor-spike, at: 5.0, value: [0, 0, 40, 0, 0, 0]}, {type: "
      "sensor-saturation, at: 0, limit: [20, 20, 20, 1, 1, 1]}, {type: delay, at: 0, cycles: 2}, "
      "{type: encoder-noise, at: 0, sd: 1e-5}, {type: payload-slip, at: 5.0}, {type: obstacle, "
      "at: 5.0, position: [0.45, 0, 0.01], size: [0.1, 0.02, 0.02]}, {type: plane-drop, at: 5.0, "
      "depth: 0.01}]");
  using T = task::FaultSpec::Type;
  REQUIRE(task.faults.size() == 9);
  const auto& f = task.faults;
  CHECK(f[0].type == T::kSensorDropout);
  CHECK(f[0].duration == 0.05);
  CHECK(f[1].type == T::kSensorNaN);
  CHECK(f[1].duration == 0.003);
  CHECK(f[2].type == T::kSensorSpike);
  CHECK(f[2].value[2] == 40);
  CHECK(f[3].type == T::kSensorSaturation);
  CHECK(f[3].limit[0] == 20);
  CHECK(f[3].limit[5] == 1);
  CHECK(f[4].type == T::kDelay);
  CHECK(f[4].cycles == 2);
  CHECK(f[5].type == T::kEncoderNoise);
  CHECK(f[5].sd == 1e-5);
  CHECK(f[6].type == T::kPayloadSlip);
  CHECK(f[6].at == 5.0);
  CHECK(f[7].type == T::kObstacle);
  CHECK(f[7].position.x() == 0.45);
  CHECK(f[7].size.y() == 0.02);
  CHECK(f[8].type == T::kPlaneDrop);
  CHECK(f[8].depth == 0.01);
}

TEST_CASE("faults: bad entries are errors at their line and column") {
  // The README task has 50 lines; the appended list starts on line 52.
  struct Case {
    const char* entry;
    const char* token;    // where the error points (its first occurrence in the entry)
    const char* message;  // a word the message has
  };
  const std::vector<Case> cases = {
      {"  - {type: sensor-drift, at: 1}\n", "sensor-drift", "fault type"},
      {"  - {type: sensor-nan, duration: 0.1}\n", "{", "at"},
      {"  - {type: sensor-spike, at: 1, value: [0, 0, 40]}\n", "[0, 0, 40]", "6"},
      {"  - {type: sensor-dropout, at: 1, duration: -0.1}\n", "-0.1", "duration"},
      {"  - {type: encoder-noise, at: 0, sd: -1e-5}\n", "-1e-5", "sd"},
      {"  - {type: delay, at: 0, cycles: -2}\n", "-2", "cycles"},
      {"  - {type: payload-slip, at: 5, grip: 0.5}\n", "grip", "grip"},
      {"  - {type: plane-drop, at: -1}\n", "-1", "at"},
      {"  - {type: obstacle, at: 1, position: [0, 0], size: [1, 1, 1]}\n", "[0, 0]", "position"},
  };
  const std::string main = readText(taskFile());
  // The list starts two lines after the file's last: "\nfaults:\n" is appended.
  const int line = static_cast<int>(std::count(main.begin(), main.end(), '\n')) + 3;
  for (const Case& c : cases) {
    const std::string e = faultError(c.entry);
    INFO(c.entry << " -> " << e);
    std::ostringstream where;
    where << ":" << line << ":" << std::string(c.entry).find(c.token) + 1 << ": error: ";
    CHECK(e.find(where.str()) != std::string::npos);
    CHECK(e.find(c.message) != std::string::npos);
  }
}

TEST_CASE("faults: check and run both refuse a bad entry with FILE:LINE:COL and exit 2") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "taskframe_faults";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "bad_fault.yaml";
  std::string text = readText(taskFile());
  const std::string robot = "robot: robots/ur5e.yaml";
  std::ostringstream robot_abs;
  robot_abs << "robot: " << TASKFRAME_SOURCE_DIR << "/tasks/robots/ur5e.yaml";
  text.replace(text.find(robot), robot.size(), robot_abs.str());
  std::ofstream(file) << text << "\nfaults:\n  - {type: sensor-drift, at: 1}\n";
  for (const char* command : {"check", "run"}) {
    std::ostringstream args;
    args << command << " '" << file.string() << "'";
    if (std::string(command) == "run")
      args << " --quiet --no-report --out '" << (dir / "out").string() << "'";
    const testing::CliResult r = testing::runTaskframe(args.str());
    INFO(command << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("bad_fault.yaml:") != std::string::npos);
    CHECK(r.err.find(": error: ") != std::string::npos);
    CHECK(r.err.find("fault type") != std::string::npos);
  }
}

// --- the injector, cycle by cycle (no physics) ------------------------------------------------

TEST_CASE("injector: dropout repeats, NaN replaces, a spike adds once, saturation clips") {
  std::vector<task::FaultSpec> faults(4);
  faults[0].type = task::FaultSpec::Type::kSensorDropout;
  faults[0].at = 0.010;
  faults[0].duration = 0.003;
  faults[1].type = task::FaultSpec::Type::kSensorNaN;
  faults[1].at = 0.020;
  faults[1].duration = 0.002;
  faults[2].type = task::FaultSpec::Type::kSensorSpike;
  faults[2].at = 0.030;
  faults[2].value << 0, 0, 40, 0, 0, 0;
  faults[3].type = task::FaultSpec::Type::kSensorSaturation;
  faults[3].at = 0.040;
  faults[3].limit << 20, 20, 20, 1, 1, 1;
  sim::FaultInjector injector(faults, 6, kDt);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(6), qd = Eigen::VectorXd::Zero(6);
  for (int k = 0; k < 50; ++k) {
    const double t = k * kDt;
    Vector6d reading;
    reading << k, -k, 25, 0.5 * k, 0, 0;  // a distinct packet every cycle
    const Vector6d seen = injector.apply(t, q, qd, reading).reading;
    INFO("cycle " << k);
    if (k >= 10 && k < 13) {
      CHECK(seen[0] == 9);  // the last packet before the dropout, repeated
    } else if (k >= 20 && k < 22) {
      CHECK(std::isnan(seen[0]));
      CHECK(std::isnan(seen[5]));
    } else if (k == 30) {
      CHECK(seen[2] == 25 + 40);
    } else if (k >= 40) {
      CHECK(seen[0] == std::min<double>(k, 20));
      CHECK(seen[2] == 20);
      CHECK(seen[3] == 1);
    } else {
      CHECK(seen == reading);
    }
  }
}

TEST_CASE("injector: a delay of k cycles hands over the samples of k cycles ago") {
  std::vector<task::FaultSpec> faults(1);
  faults[0].type = task::FaultSpec::Type::kDelay;
  faults[0].at = 0.005;
  faults[0].cycles = 2;
  sim::FaultInjector injector(faults, 6, kDt);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, k);
    const Eigen::VectorXd qd = Eigen::VectorXd::Constant(6, 10.0 * k);
    const Vector6d reading = Vector6d::Constant(100.0 * k);
    const sim::FaultInjector::Seen& seen = injector.apply(k * kDt, q, qd, reading);
    const int expected = k < 5 ? k : k - 2;
    INFO("cycle " << k);
    CHECK(seen.q[3] == expected);
    CHECK(seen.qd[0] == 10.0 * expected);
    CHECK(seen.reading[5] == 100.0 * expected);
  }
}

TEST_CASE("injector: encoder noise has the file's standard deviation and a fixed seed") {
  std::vector<task::FaultSpec> faults(1);
  faults[0].type = task::FaultSpec::Type::kEncoderNoise;
  faults[0].sd = 1e-5;
  sim::FaultInjector a(faults, 6, kDt), b(faults, 6, kDt);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.3), qd = Eigen::VectorXd::Zero(6);
  const int n = 5000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd seen = a.apply(k * kDt, q, qd, Vector6d::Zero()).q;
    CHECK(seen == b.apply(k * kDt, q, qd, Vector6d::Zero()).q);  // same seed, same draws
    CHECK(a.apply(k * kDt, q, qd, Vector6d::Zero()).qd == qd);   // velocities untouched
    b.apply(k * kDt, q, qd, Vector6d::Zero());
    for (int j = 0; j < 6; ++j) {
      sum += seen[j] - 0.3;
      sum2 += (seen[j] - 0.3) * (seen[j] - 0.3);
    }
  }
  const double m = 6.0 * n;
  // Sample sd of m normal draws: relative standard error 1/sqrt(2 m) = 0.4 %; 3 % is 7 of them.
  CHECK(std::sqrt(sum2 / m) == Approx(1e-5).epsilon(0.03));
  CHECK(std::abs(sum / m) < 5 * 1e-5 / std::sqrt(m));
}

// --- detection, cycle by cycle (no physics) ---------------------------------------------------

TEST_CASE("monitor: NaN and saturated readings at once, a stale sensor after 3 repeats") {
  control::SensorMonitorOptions o;
  o.limit << 20, 20, 20, 1, 1, 1;
  o.stale_cycles = 3;
  control::SensorMonitor m(o);
  Vector6d good;
  good << 1, 2, 3, 0.1, 0.2, 0.3;
  CHECK(m.check(good) == good);
  CHECK_FALSE(m.bad());
  Vector6d nan = good;
  nan[4] = kNaN;
  CHECK(m.check(nan) == good);  // the last good reading stands in
  CHECK(m.nonFinite());
  Vector6d over = good;
  over[2] = 20;  // at the range: saturated
  CHECK(m.check(over) == good);
  CHECK(m.saturated());
  Vector6d next = good;
  next[0] = 1.5;
  CHECK(m.check(next) == next);
  CHECK_FALSE(m.bad());
  for (int k = 1; k <= 3; ++k) {
    m.check(next);  // the same packet again: repeat k
    CHECK(m.stale() == (k >= 3));
  }
}

TEST_CASE("monitor: a force on a motion axis beyond friction + 3 N for 5 steps is an obstacle") {
  control::ContactMonitorOptions o;
  o.friction = 0.3;  // tasks/wipe_circle.yaml's table
  control::AxisCommand command;
  command.in_contact = true;
  command.force[2] = true;
  command.wrench_ref[2] = -15;
  control::ControllerState state;
  state.wrench_task[2] = -15;
  state.wrench_task[0] = 0.3 * 15 + 2.9;  // Coulomb friction μ |f_n| and 2.9 N more
  control::ContactMonitor friction_only(o, 0.001);
  for (int k = 0; k < 20; ++k) friction_only.check(command, state);
  CHECK_FALSE(friction_only.obstacle());
  state.wrench_task[0] = 0.3 * 15 + 3.1;
  control::ContactMonitor blocked(o, 0.001);
  for (int k = 0; k < 4; ++k) blocked.check(command, state);
  CHECK_FALSE(blocked.obstacle());
  blocked.check(command, state);
  CHECK(blocked.obstacle());  // the fifth step
  CHECK_FALSE(blocked.slip());
}

TEST_CASE(
    "monitor: a compliant contact sinking as Hooke says is no slip, the same speed at a constant "
    "force is") {
  // A plane of k = 1e4 N/m pressed from −2 N towards −10 N at ḟ_z = −250 N/s: the payload sinks
  // at v_z = ḟ_z / k = −2.5 cm/s (Hooke, z = z₀ + f_z / k), 25 % beyond the slip speed.
  control::ContactMonitorOptions o;
  o.normal_stiffness = 1e4;
  const double dt = 0.001;
  control::AxisCommand command;
  command.in_contact = true;
  command.force[2] = true;
  command.wrench_ref[2] = -10;
  control::ContactMonitor compliant(o, dt), rigid(control::ContactMonitorOptions{}, dt);
  control::ContactMonitor constant_force(o, dt);
  control::ControllerState sinking, stuck;
  const double f_dot = -250, v = f_dot / o.normal_stiffness;
  REQUIRE(std::abs(v) > o.slip_speed);
  for (int k = 0; k < 20; ++k) {
    sinking.wrench_task[2] = -2 + f_dot * k * dt;
    sinking.twist_task[2] = v;
    stuck.wrench_task[2] = -8;  // the same motion with the force standing still: the grip moves
    stuck.twist_task[2] = v;
    compliant.check(command, sinking);
    rigid.check(command, sinking);
    constant_force.check(command, stuck);
  }
  CHECK_FALSE(compliant.slip());
  CHECK(rigid.slip());  // a rigid contact holds v_z = 0: the same motion is a slip there
  CHECK(constant_force.slip());
}

TEST_CASE("controller: a NaN reading or a NaN joint state never yields a non-finite torque") {
  const task::HybridTask task = shortTaskWithFaults("[]");
  control::HybridController c(task.robot, Eigen::Isometry3d::Identity(),
                              control::grippedPayload(task.settings.scene.payload),
                              task.settings.controller, task.task_frame, &*task.path, kDt);
  Eigen::VectorXd q(6), qd = Eigen::VectorXd::Zero(6);
  q << 0, -1.2, 1.6, -1.9, -1.5708, 0;
  c.reset(q, qd, Vector6d::Zero());
  control::AxisCommand command;
  command.in_contact = true;
  command.force[2] = true;
  command.wrench_ref[2] = -10;
  Vector6d nan = Vector6d::Constant(kNaN);
  for (int k = 0; k < 20; ++k) {
    const Vector6d& tau = c.step(q, qd, k % 2 ? nan : Vector6d::Zero(), command);
    INFO("step " << k);
    CHECK(tau.allFinite());
    CHECK(c.state().finite);
    CHECK(c.state().wrench_task.allFinite());
  }
  Eigen::VectorXd q_nan = q;
  q_nan[1] = kNaN;
  CHECK(c.step(q_nan, qd, Vector6d::Zero(), command).allFinite());
  CHECK_FALSE(c.state().finite);  // the runner stops on it
}

TEST_CASE("watchdog: step time over budget 3 times running, or a joint beyond its speed") {
  control::WatchdogOptions o;
  control::Watchdog w(o);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd slow = Eigen::VectorXd::Constant(6, 0.1);
  w.check(2 * o.step_time, q, slow);
  w.check(2 * o.step_time, q, slow);
  CHECK_FALSE(w.stepTimeTripped());
  w.check(0.5 * o.step_time, q, slow);  // one good step resets the count
  for (int k = 0; k < 3; ++k) w.check(2 * o.step_time, q, slow);
  CHECK(w.stepTimeTripped());
  CHECK_FALSE(w.jointSpeedTripped());
  Eigen::VectorXd fast = slow;
  fast[4] = -3.2;  // beyond π rad/s
  w.check(0, q, fast);
  CHECK(w.jointSpeedTripped());
  CHECK_FALSE(w.jointPositionTripped());
}

TEST_CASE("watchdog: the robot file's limits: a joint's own speed limit and position range") {
  control::WatchdogOptions o;
  o.q_min = Eigen::VectorXd::Constant(2, -1.0);
  o.q_max = Eigen::VectorXd::Constant(2, 1.0);
  o.qd_max = Eigen::Vector2d(0.5, 0);  // joint 2 has none: the default π rad/s
  control::Watchdog speed(o);
  speed.check(0, Eigen::Vector2d(0, 0), Eigen::Vector2d(0.4, 3.0));
  CHECK_FALSE(speed.jointSpeedTripped());
  speed.check(0, Eigen::Vector2d(0, 0), Eigen::Vector2d(0.6, 0));
  CHECK(speed.jointSpeedTripped());
  control::Watchdog position(o);
  position.check(0, Eigen::Vector2d(0.99, -0.99), Eigen::Vector2d::Zero());
  CHECK_FALSE(position.jointPositionTripped());
  position.check(0, Eigen::Vector2d(0.5, -1.01), Eigen::Vector2d::Zero());
  CHECK(position.jointPositionTripped());
}

TEST_CASE("watchdog: a joint leaving its position range stops the run in the safe hold") {
  // The slide turns the base joint as the payload moves along y: with the file's range of that
  // joint narrowed to ±0.05 rad about its start, the watchdog must stop it.
  task::HybridTask task = shortTaskWithFaults("[]");
  const sim::HybridRunResult free_run = sim::runHybrid(task, shortOptions(shortSlideStart() + 1.0));
  REQUIRE(free_run.q_start.size() == 6);
  const double q0 = free_run.q_start[0];
  const int c_q1 = free_run.log.find("q1");
  double swing = 0;
  for (std::size_t r = 0; r < free_run.log.rows(); ++r)
    swing = std::max(swing, std::abs(free_run.log.at(r, c_q1) - q0));
  REQUIRE(swing > 0.05);  // the unlimited run does go beyond the narrowed range
  task.robot.bodies[0].q_min = q0 - 0.05;
  task.robot.bodies[0].q_max = q0 + 0.05;
  const sim::HybridRunResult run = sim::runHybrid(task, shortOptions(shortSlideStart() + 1.0));
  CHECK(run.fault_stop.find("watchdog-joint-position") != std::string::npos);
  REQUIRE(holdStart(run) > 0);
  // Held: the base joint stopped within a few steps of the limit.
  const int c = run.log.find("q1");
  double beyond = 0;
  for (std::size_t r = 0; r < run.log.rows(); ++r)
    beyond = std::max(beyond, std::abs(run.log.at(r, c) - q0) - 0.05);
  CHECK(beyond <= 0.01);
}

// --- the loop, on short runs ------------------------------------------------------------------

TEST_CASE("sensor-nan: detected in its first cycle, the estimate held, every torque finite") {
  const double t_f = shortSlideStart() + 0.3;
  REQUIRE(t_f > 0.3);
  const sim::HybridRunResult run = sim::runHybrid(
      shortTaskWithFaults("[{type: sensor-nan, at: " + at(t_f) + ", duration: 0.003}]"),
      shortOptions(t_f + 0.3));
  CHECK_FALSE(run.diverged);
  CHECK(torquesFinite(run));
  const sim::FaultRecord* r = record(run, "sensor-nan");
  REQUIRE(r);
  CHECK(r->detected_at == Approx(t_f).margin(0.5 * kDt));
  CHECK(r->response == "hold-estimate");
  CHECK(holdStart(run) < 0);  // 3 ms is well inside the 50 ms ride-through
  CHECK(run.fault_stop.empty());
}

TEST_CASE("sensor-nan for 0.2 s: held for 50 ms, then the safe hold, and the torques stay finite") {
  const double t_f = shortSlideStart() + 0.3;
  const sim::HybridRunResult run = sim::runHybrid(
      shortTaskWithFaults("[{type: sensor-nan, at: " + at(t_f) + ", duration: 0.2}]"),
      shortOptions(t_f + 1.0));
  CHECK_FALSE(run.diverged);
  CHECK(torquesFinite(run));
  const sim::FaultRecord* r = record(run, "sensor-nan");
  REQUIRE(r);
  CHECK(r->detected_at == Approx(t_f).margin(0.5 * kDt));
  CHECK(r->response == "safe-hold");
  // Bad from t_f: the 51st bad cycle (t_f + 50 dt) is past 50 ms and asks for the hold, which
  // starts at the next control step.
  CHECK(holdStart(run) == Approx(t_f + 51 * kDt).margin(0.5 * kDt));
  CHECK(run.fault_stop.find("sensor-nan") != std::string::npos);
  const double t_end = run.sim_time;
  CHECK(maxAbs(run.log, "v_x", t_end - 0.05, t_end) <= 1e-3);  // at rest
}

TEST_CASE("sensor-dropout: a stale sensor is detected within 3 cycles and ridden through") {
  const double t_f = shortSlideStart() + 0.3;
  const sim::HybridRunResult run = sim::runHybrid(
      shortTaskWithFaults("[{type: sensor-dropout, at: " + at(t_f) + ", duration: 0.02}]"),
      shortOptions(t_f + 0.3));
  const sim::FaultRecord* r = record(run, "sensor-dropout");
  REQUIRE(r);
  REQUIRE(r->detected_at >= 0);
  // The first repeated packet is at t_f; the third repeat, 2 cycles later, makes it stale.
  CHECK(r->detected_at == Approx(t_f + 2 * kDt).margin(0.5 * kDt));
  CHECK(r->response == "hold-estimate");
  CHECK(holdStart(run) < 0);
  CHECK(torquesFinite(run));
}

TEST_CASE("sensor-dropout beyond 50 ms: the safe hold") {
  const double t_f = shortSlideStart() + 0.3;
  const sim::HybridRunResult run = sim::runHybrid(
      shortTaskWithFaults("[{type: sensor-dropout, at: " + at(t_f) + ", duration: 0.2}]"),
      shortOptions(t_f + 1.0));
  const sim::FaultRecord* r = record(run, "sensor-dropout");
  REQUIRE(r);
  CHECK(r->response == "safe-hold");
  // Stale from t_f + 2 dt, then as sensor-nan: the hold at t_f + 2 dt + 51 dt.
  CHECK(holdStart(run) == Approx(t_f + 53 * kDt).margin(0.5 * kDt));
}

TEST_CASE("sensor-spike: one cycle of 40 N is ridden through, not detected") {
  const double t_f = shortSlideStart() + 0.3;
  const sim::HybridRunResult run =
      sim::runHybrid(shortTaskWithFaults("[{type: sensor-spike, at: " + at(t_f) +
                                         ", value: [0, 0, 40, 0, 0, 0]}]"),
                     shortOptions(t_f + 0.4));
  const sim::FaultRecord* r = record(run, "sensor-spike");
  REQUIRE(r);
  CHECK(r->detected_at < 0);
  CHECK(r->response == "ride-through");
  CHECK(holdStart(run) < 0);
  CHECK(torquesFinite(run));
  // The estimate saw it (so it was injected) and the force is back on its reference after.
  CHECK(maxAbs(run.log, "est_f_z", t_f, t_f + 0.005, "f_z_ref") > 1.0);
  CHECK(maxAbs(run.log, "f_z_avg10ms", t_f + 0.2, t_f + 0.4, "f_z_ref") <= 0.5);
}

TEST_CASE("sensor-saturation: a reading at the range is detected at once, then the safe hold") {
  const double t_f = shortSlideStart() + 0.3;
  // In the slide the sensor's z force reads about 2.7 N (bias included): a 1 N range clips it.
  const sim::HybridRunResult run =
      sim::runHybrid(shortTaskWithFaults("[{type: sensor-saturation, at: " + at(t_f) +
                                         ", limit: [20, 20, 1, 1, 1, 1]}]"),
                     shortOptions(t_f + 1.0));
  const sim::FaultRecord* r = record(run, "sensor-saturation");
  REQUIRE(r);
  CHECK(r->detected_at == Approx(t_f).margin(0.5 * kDt));
  CHECK(r->response == "safe-hold");
  CHECK(holdStart(run) == Approx(t_f + 51 * kDt).margin(0.5 * kDt));  // as sensor-nan
  CHECK(torquesFinite(run));
}

TEST_CASE("sensor-saturation [20, 20, 20, 1, 1, 1]: reached by the approach's impact alone") {
  // On the README task's plant (30 solver iterations) the rigid impact at 1 cm/s gives the
  // sensor one step of about 27 N and 1.2 N·m (measured; 16 N at 10 iterations, where the
  // unconverged solve spreads the impulse): the range is reached there and nowhere else.
  const double t_f = shortSlideStart();
  const sim::HybridRunResult run = sim::runHybrid(
      shortTaskWithFaults("[{type: sensor-saturation, at: 0, limit: [20, 20, 20, 1, 1, 1]}]"),
      shortOptions(t_f + 0.5));
  const sim::FaultRecord* r = record(run, "sensor-saturation");
  REQUIRE(r);
  CHECK(r->detected_at == Approx(t_f).margin(0.005));
  // A range above the impact's peak is never reached.
  const sim::HybridRunResult wide = sim::runHybrid(
      shortTaskWithFaults("[{type: sensor-saturation, at: 0, limit: [40, 40, 40, 2, 2, 2]}]"),
      shortOptions(t_f + 0.5));
  const sim::FaultRecord* w = record(wide, "sensor-saturation");
  REQUIRE(w);
  CHECK(w->detected_at < 0);
  CHECK(holdStart(wide) < 0);
}

TEST_CASE("payload-slip: detected by the motion it causes, then the safe hold") {
  const double t_f = shortSlideStart() + 0.3;
  const sim::HybridRunResult run = sim::runHybrid(
      shortTaskWithFaults("[{type: payload-slip, at: " + at(t_f) + "}]"), shortOptions(t_f + 1.0));
  CHECK(torquesFinite(run));
  const sim::FaultRecord* r = record(run, "payload-slip");
  REQUIRE(r);
  REQUIRE(r->detected_at >= 0);
  CHECK(r->detected_at > t_f);
  CHECK(r->detected_at - t_f <= 0.100);
  CHECK(r->response == "safe-hold");
  CHECK(holdStart(run) > t_f);
  CHECK(run.fault_stop.find("payload-slip") != std::string::npos);
  // The plant let go: the wrist sensor reads only its bias and noise.
  CHECK(maxAbs(run.log, "sensor_f_z", t_f + 0.01, t_f + 0.1) <= 0.5 + 5 * 0.05);
}

TEST_CASE("obstacle: a box on the path stops the path before the payload passes it") {
  const double t_f = shortSlideStart() + 0.3;
  // The path runs along +y at x = 0.45; the payload (radius 4 cm) is near y = -0.14 at t_f. The
  // box's near face is at y = -0.09, 2 cm tall, standing on the plane.
  const sim::HybridRunResult run = sim::runHybrid(
      shortTaskWithFaults("[{type: obstacle, at: " + at(t_f) +
                          ", position: [0.45, -0.08, 0.01], size: [0.2, 0.02, 0.02]}]"),
      shortOptions(t_f + 2.0));
  CHECK(torquesFinite(run));
  const sim::FaultRecord* r = record(run, "obstacle");
  REQUIRE(r);
  REQUIRE(r->detected_at > t_f);
  CHECK(r->response == "stop-path");
  CHECK(holdStart(run) > 0);
  CHECK(run.fault_stop.find("obstacle") != std::string::npos);
  // Stopped against the box: the base centre never passes its face minus the radius (+ 5 mm).
  const int c_s = run.log.find("s");
  double s_max = 0;
  for (std::size_t k = 0; k < run.log.rows(); ++k) s_max = std::max(s_max, run.log.at(k, c_s));
  CHECK(s_max <= (-0.09 - 0.04 + 0.15) + 0.005);
}

TEST_CASE("plane-drop from the task file: the contact loss, detected within 50 ms") {
  const double t_f = shortSlideStart() + 0.6;
  const sim::HybridRunResult run =
      sim::runHybrid(shortTaskWithFaults("[{type: plane-drop, at: " + at(t_f) + ", depth: 0.01}]"),
                     shortOptions(t_f + 1.0));
  REQUIRE(run.plane_dropped_at == Approx(t_f).margin(0.5 * kDt));
  const sim::FaultRecord* r = record(run, "plane-drop");
  REQUIRE(r);
  REQUIRE(r->detected_at >= 0);
  CHECK(r->detected_at - t_f <= 0.050);
  CHECK(r->response == "safe-hold");
  CHECK(run.contact_lost);
}

TEST_CASE("watchdog in the loop: a joint speed beyond the limit asks for the safe hold") {
  const double t_f = shortSlideStart();
  sim::HybridRunOptions o = shortOptions(t_f + 1.0);
  o.watchdog_joint_speed = 0.05;  // rad/s: below what the slide needs (about 0.1 rad/s)
  const sim::HybridRunResult run = sim::runHybrid(shortTaskWithFaults("[]"), o);
  const sim::FaultRecord* r = record(run, "watchdog-joint-speed");
  REQUIRE(r);
  CHECK(r->response == "safe-hold");
  CHECK(holdStart(run) > 0);
  CHECK(run.fault_stop.find("watchdog-joint-speed") != std::string::npos);
}

TEST_CASE("watchdog in the loop: a step-time budget the controller cannot meet trips it") {
  sim::HybridRunOptions o = shortOptions(0.5);
  o.watchdog_step_time = 1e-9;  // s: no step is that fast
  const sim::HybridRunResult run = sim::runHybrid(shortTaskWithFaults("[]"), o);
  const sim::FaultRecord* r = record(run, "watchdog-step-time");
  REQUIRE(r);
  CHECK(r->detected_at == Approx(2 * kDt).margin(0.5 * kDt));  // the third step
  CHECK(holdStart(run) > 0);
}

// --- the example task, in full ----------------------------------------------------------------

TEST_CASE(
    "tasks/cylinder_faults.yaml: 2-cycle delay, 1e-5 rad encoder noise and a dropout "
    "still meet the main task's expectations") {
  std::ostringstream file;
  file << TASKFRAME_SOURCE_DIR << "/tasks/cylinder_faults.yaml";
  const task::HybridTask task = task::readHybridTask(yaml::Reader::load(file.str()));
  REQUIRE(task.faults.size() == 3);
  // The expectations are tasks/cylinder_slide.yaml's own.
  const task::HybridTask main = task::readHybridTask(yaml::Reader::load(taskFile()));
  REQUIRE(task.expect.size() == main.expect.size());
  for (std::size_t i = 0; i < main.expect.size(); ++i) {
    CHECK(task.expect[i].quantity == main.expect[i].quantity);
    CHECK(task.expect[i].rms == main.expect[i].rms);
    CHECK(task.expect[i].max == main.expect[i].max);
  }
  const sim::HybridRunResult run = sim::runHybrid(task);
  const sim::HybridEvaluation ev = sim::evaluateHybrid(task, run);
  CHECK(run.completed);
  CHECK_FALSE(run.contact_lost);
  CHECK(run.fault_stop.empty());
  for (const auto& e : ev.expectations) {
    INFO(e.expectation.quantity << ": rms " << e.rms << ", max " << e.max);
    CHECK(e.ok);
  }
  const sim::FaultRecord* dropout = record(run, "sensor-dropout");
  REQUIRE(dropout);
  // Stale after 3 identical packets (2 cycles after the first), seen 2 cycles late (the delay).
  CHECK(dropout->detected_at == Approx(5.0 + (2 + 2) * kDt).margin(0.5 * kDt));
  CHECK(dropout->response == "hold-estimate");
  REQUIRE(record(run, "delay"));
  CHECK(record(run, "delay")->response == "ride-through");
}
