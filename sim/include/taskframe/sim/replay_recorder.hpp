#pragma once
/// @file Records a simulated run for the run report's 3D replay and writes DIR/replay.json
/// (docs/report.md, "replay.json"). Frames are kept at a fixed rate (default 50 Hz), not at every
/// physics step. The recorder knows nothing of Bullet: it takes world poses of bodies, so any
/// plant (or the library's own forward kinematics) can feed it.
///
/// Usage in a runner:
///   ReplayRecorder replay;                        // 50 Hz
///   replay.addRobot(robot);                       // one segment per link
///   const int cyl = replay.addBody("payload", ReplayShape::kCylinder, {0.04, 0.12, 0});
///   replay.setPlane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
///   replay.setPath(points_world);
///   replay.reserve(duration);                     // then the loop allocates nothing
///   for (each step) if (replay.due(t)) {
///     replay.beginFrame(t);
///     replay.setRobotPoses(robot, ws);            // after kinematics::forwardKinematics
///     replay.setPose(cyl, T_world_payload);
///     replay.setTaskFrame(T_world_task);
///     if (in_contact) replay.setContact(p_world_cop, f_world);
///   }
///   replay.write(dir / "replay.json");

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"

namespace taskframe::sim {

/// Shapes the replay draws. Sizes (m), in the shape's own frame:
/// box: full extents (x, y, z); cylinder: (radius, height, –), axis along local z, centred;
/// sphere: (radius, –, –); capsule: (radius, length of the straight part, –), axis along z.
enum class ReplayShape { kBox, kCylinder, kSphere, kCapsule };

/// A body drawn in the replay. `T_body_shape` places the shape in the body frame whose world
/// pose is recorded per frame (identity: the shape is centred on the body frame).
struct ReplayBody {
  std::string name;
  ReplayShape shape = ReplayShape::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< m, see ReplayShape
  Eigen::Isometry3d T_body_shape = Eigen::Isometry3d::Identity();
  std::string color;  ///< "#rrggbb"; empty: the viewer picks one
};

class ReplayRecorder {
 public:
  /// `rate_hz`: frames per simulated second kept (30–60 Hz is smooth; must be > 0).
  explicit ReplayRecorder(double rate_hz = 50.0);

  /// Adds a body; returns its index for setPose. Call before the first frame.
  int addBody(const ReplayBody& body);
  int addBody(const std::string& name, ReplayShape shape, const Eigen::Vector3d& size,
              const std::string& color = "");
  /// Adds a cylinder of `radius` (m) from point a to point b, both in the body frame.
  int addSegment(const std::string& name, double radius, const Eigen::Vector3d& p_body_a,
                 const Eigen::Vector3d& p_body_b, const std::string& color = "");
  /// Adds the robot's links: for each body a segment in its joint frame from its origin to the
  /// next joint frame's origin (the tool origin for the last body), plus a small sphere at each
  /// joint. Returns the index of the first body added; setRobotPoses fills them.
  int addRobot(const model::RobotModel& robot, double radius = 0.03);

  /// The plane: a point on it and its normal (world), drawn as a square of `half_size` (m).
  void setPlane(const Eigen::Vector3d& p_world, const Eigen::Vector3d& normal_world,
                double half_size = 0.5);
  /// The path (world points, m), drawn as a polyline.
  void setPath(std::vector<Eigen::Vector3d> points_world);
  /// Length (m) of the task frame's axes drawn (default 0.1).
  void setAxisLength(double length_m);

  /// Reserves memory for `duration_s` of simulated time so that recording allocates nothing.
  void reserve(double duration_s);

  /// True when a frame is due at simulated time t (s): the first call, then every 1/rate.
  bool due(double t) const;
  /// Starts a frame at time t (s). Bodies not set in this frame keep their previous pose
  /// (identity in the first frame); the task frame and the contact are absent unless set.
  void beginFrame(double t);
  /// World pose of body `index` (as returned by addBody) in the current frame.
  void setPose(int index, const Eigen::Isometry3d& T_world_body);
  /// Poses of the bodies added by addRobot, from the joint frames of `ws` (after
  /// kinematics::forwardKinematics) mapped to the world by T_world_base.
  void setRobotPoses(const model::RobotModel& robot, const model::Workspace& ws,
                     const Eigen::Isometry3d& T_world_base = Eigen::Isometry3d::Identity());
  /// The task frame in the world, in the current frame.
  void setTaskFrame(const Eigen::Isometry3d& T_world_task);
  /// The contact in the current frame: centre of pressure (world, m) and the force (world, N)
  /// that the payload applies to the environment (docs/design.md's sign: pushing down is −z). The
  /// viewer draws it as an arrow ending at the centre of pressure.
  void setContact(const Eigen::Vector3d& p_world_cop, const Eigen::Vector3d& f_world);

  std::size_t frameCount() const { return t_.size(); }
  std::size_t bodyCount() const { return bodies_.size(); }

  /// Writes the recording as JSON (docs/report.md, "replay.json"). Throws std::runtime_error
  /// when the file cannot be written.
  void write(const std::filesystem::path& file) const;
  /// The same JSON as a string.
  std::string json() const;

 private:
  static constexpr int kPoseSize = 7;     // x y z qx qy qz qw
  static constexpr int kContactSize = 6;  // cop xyz, force xyz
  double period_;
  double next_t_;
  double axis_length_ = 0.1;
  int robot_first_ = -1;
  int robot_count_ = 0;
  std::vector<ReplayBody> bodies_;
  bool has_plane_ = false;
  Eigen::Vector3d plane_point_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d plane_normal_ = Eigen::Vector3d::UnitZ();
  double plane_half_size_ = 0.5;
  std::vector<Eigen::Vector3d> path_;
  // Per frame: time; body poses (kPoseSize per body); task frame and contact with a flag.
  std::vector<double> t_;
  std::vector<double> poses_;
  std::vector<double> task_;
  std::vector<char> has_task_;
  std::vector<double> contact_;
  std::vector<char> has_contact_;
};

}  // namespace taskframe::sim
