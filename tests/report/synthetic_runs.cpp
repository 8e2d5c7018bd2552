#include "synthetic_runs.hpp"

#include <cmath>
#include <fstream>
#include <numbers>

#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/model/robot_reader.hpp"
#include "taskframe/sim/replay_recorder.hpp"

namespace taskframe::test {

void writeContactRun(const std::filesystem::path& dir, bool fail) {
  std::filesystem::create_directories(dir);
  const model::RobotModel robot =
      model::readRobot(std::filesystem::path(TASKFRAME_SOURCE_DIR) / "tasks/robots/ur5e.yaml");
  model::Workspace ws(robot);
  sim::ReplayRecorder replay(50);
  replay.addRobot(robot, 0.04);
  const int payload =
      replay.addBody("payload", sim::ReplayShape::kCylinder, {0.04, 0.12, 0}, "#d08770");
  const double dt = 0.001, duration = 3.0;
  replay.reserve(duration);

  std::ofstream log(dir / "log.csv");
  log << "t,phase,f_z,f_z_ref,f_z_min,f_z_max,v_x,v_x_ref,v_y,v_y_ref,path_error";
  for (int i = 1; i <= robot.dof(); ++i) log << ",q" << i;
  for (int i = 1; i <= robot.dof(); ++i) log << ",tau" << i;
  log << "\n";
  Eigen::VectorXd q0(robot.dof());
  q0 << 0.0, -1.2, 1.6, -1.97, -1.5708, 0.0;
  double plane_z = 0;
  std::vector<Eigen::Vector3d> path;
  double sum_sq = 0;
  int n_slide = 0;
  for (int k = 0; k <= static_cast<int>(std::lround(duration / dt)); ++k) {
    const double t = k * dt;
    const char* phase = t < 0.5 ? "tare" : t < 1.0 ? "approach" : t < 2.5 ? "slide" : "lift-off";
    Eigen::VectorXd q = q0;
    const double s = t < 1.0 ? 0.0 : std::min(t, 2.5) - 1.0;  // s of sliding time
    q[0] = 0.4 * s;                                           // sweeps the tool sideways
    q[1] += t > 2.5 ? -0.2 * (t - 2.5) : 0;                   // lifts off at the end
    kinematics::forwardKinematics(robot, ws, q);
    const Eigen::Isometry3d T_base_tool = kinematics::toolPose(robot, ws);
    // The payload hangs 0.12 m along the tool's z axis; the plane touches its base at t = 0.
    const Eigen::Vector3d z_tool = T_base_tool.linear().col(2);
    if (k == 0) plane_z = (T_base_tool.translation() + 0.12 * z_tool).z();
    const bool in_contact = t >= 0.8 && t < 2.5;
    // A force settling on −10 N with a 20 Hz ripple (−20 N mean offset when failing).
    const double f_ref = in_contact ? -10 : 0;
    const double f_z = in_contact ? f_ref * (1 - std::exp(-(t - 0.8) / 0.05)) +
                                        0.08 * std::sin(2 * std::numbers::pi * 20 * t) +
                                        (fail && t > 1.5 ? -2.0 : 0.0)
                                  : 0;
    if (t >= 1.3 && t < 2.5) sum_sq += (f_z - f_ref) * (f_z - f_ref), ++n_slide;
    const double v_x = t >= 1.0 && t < 2.5 ? 0.05 * (1 - std::exp(-(t - 1.0) / 0.03)) : 0;
    log << t << ',' << phase << ',' << f_z << ',' << f_ref << ',' << f_ref - 0.5 << ','
        << f_ref + 0.5 << ',' << v_x << ',' << (t >= 1.0 && t < 2.5 ? 0.05 : 0) << ','
        << 1e-4 * std::sin(7 * t) << ",0," << 2e-4 * std::sin(3 * t) * (t > 1.0);
    for (int i = 0; i < robot.dof(); ++i) log << ',' << q[i];
    for (int i = 0; i < robot.dof(); ++i) log << ',' << 10 * std::cos(t + i);
    log << "\n";
    if (t >= 1.0 && t <= 2.5 && k % 100 == 0) {
      Eigen::Vector3d p = T_base_tool.translation() + 0.12 * z_tool;
      p.z() = plane_z;
      path.push_back(p);
    }
    if (replay.due(t)) {
      replay.beginFrame(t);
      replay.setRobotPoses(robot, ws);
      Eigen::Isometry3d T_world_payload = T_base_tool;
      T_world_payload.translation() += 0.06 * z_tool;
      replay.setPose(payload, T_world_payload);
      Eigen::Isometry3d T_world_task = Eigen::Isometry3d::Identity();
      T_world_task.translation() = T_base_tool.translation() + 0.12 * z_tool;
      replay.setTaskFrame(T_world_task);
      if (in_contact) replay.setContact(T_world_task.translation(), Eigen::Vector3d(0, 0, f_z));
    }
  }
  replay.setPlane(Eigen::Vector3d(path.front().x(), path.front().y(), plane_z),
                  Eigen::Vector3d::UnitZ(), 0.3);
  replay.setPath(path);
  replay.write(dir / "replay.json");

  const double rms = std::sqrt(sum_sq / n_slide);
  const bool rms_ok = rms <= 0.5;
  std::ofstream summary(dir / "summary.json");
  summary << "{\n  \"name\": \"synthetic-contact" << (fail ? "-failed" : "") << "\",\n"
          << "  \"kind\": \"hybrid\",\n  \"ok\": " << (rms_ok ? "true" : "false") << ",\n"
          << "  \"phases\": [{\"name\": \"tare\", \"start\": 0, \"end\": 0.5}, {\"name\": "
             "\"approach\", \"start\": 0.5, \"end\": 1.0}, {\"name\": \"slide\", \"start\": 1.0, "
             "\"end\": 2.5}, {\"name\": \"lift-off\", \"start\": 2.5, \"end\": 3.0}],\n"
          << "  \"expectations\": [{\"quantity\": \"f_z\", \"phase\": \"slide\", \"rms\": " << rms
          << ", \"rms_limit\": 0.5, \"ok\": " << (rms_ok ? "true" : "false") << "},\n"
          << "    {\"quantity\": \"path_error\", \"max\": 0.0002, \"max_limit\": 0.0005, \"ok\": "
             "true}],\n"
          << "  \"real_time_factor\": 42.0\n}\n";
}

void writeKinematicRun(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream log(dir / "log.csv");
  log << "t,sigma1,sigma2,sigma3,e1,e2,qd1,qd2,qd3\n";
  const double t_singular = 3 * std::numbers::pi / 2;
  for (int k = 0; k <= 6000; ++k) {
    const double t = k * 0.001;
    log << t << ',' << 2 + std::cos(t) << ',' << 1 + 0.5 * std::sin(t) << ','
        << std::abs(std::sin(0.5 * (t - t_singular))) << ',' << 1e-6 * std::sin(t) << ','
        << 1e-6 * std::cos(t) << ',' << std::sin(t) << ',' << std::cos(t) << ",0\n";
  }
  // A second CSV file, as the kinematic runner's analysis.csv: plotted in its own section.
  std::ofstream analysis(dir / "analysis.csv");
  analysis << "t,reachable,max_sigma_min\n";
  for (int k = 0; k <= 60; ++k) {
    const double t = k * 0.1;
    analysis << t << ',' << (t < 4 ? 1 : 0) << ',' << std::abs(std::sin(0.5 * (t - t_singular)))
             << "\n";
  }
  std::ofstream summary(dir / "summary.json");
  summary << "{\"name\": \"synthetic-kinematic\", \"kind\": \"kinematic\", \"singularities\": "
             "[{\"t\": "
          << t_singular
          << ", \"kind\": \"algorithmic\", \"rank\": 2}], \"tracking_error_max\": 1e-6}\n";
}

}  // namespace taskframe::test
