#include "taskframe/sim/replay_recorder.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace taskframe::sim {
namespace {

const char* shapeName(ReplayShape shape) {
  switch (shape) {
    case ReplayShape::kBox:
      return "box";
    case ReplayShape::kCylinder:
      return "cylinder";
    case ReplayShape::kSphere:
      return "sphere";
    case ReplayShape::kCapsule:
      return "capsule";
  }
  return "box";
}

/// A finite number with 6 significant digits (sub-micrometre for positions of a few metres);
/// non-finite values become null, as JSON has no NaN.
void number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v == 0 ? 0.0 : v);
  out += buf;
}

void numbers(std::string& out, const double* v, int n) {
  out += '[';
  for (int i = 0; i < n; ++i) {
    if (i) out += ',';
    number(out, v[i]);
  }
  out += ']';
}

void vec3(std::string& out, const Eigen::Vector3d& v) { numbers(out, v.data(), 3); }

void quotedString(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  out += '"';
}

/// x y z qx qy qz qw of a pose.
void packPose(const Eigen::Isometry3d& T, double* out) {
  const Eigen::Quaterniond q(T.rotation());
  out[0] = T.translation().x();
  out[1] = T.translation().y();
  out[2] = T.translation().z();
  out[3] = q.x();
  out[4] = q.y();
  out[5] = q.z();
  out[6] = q.w();
}

}  // namespace

ReplayRecorder::ReplayRecorder(double rate_hz) {
  if (!(rate_hz > 0) || !std::isfinite(rate_hz)) {
    throw std::invalid_argument("ReplayRecorder: rate must be positive");
  }
  period_ = 1.0 / rate_hz;
  next_t_ = -INFINITY;
}

int ReplayRecorder::addBody(const ReplayBody& body) {
  if (!t_.empty()) throw std::logic_error("ReplayRecorder: addBody after the first frame");
  bodies_.push_back(body);
  return static_cast<int>(bodies_.size()) - 1;
}

int ReplayRecorder::addBody(const std::string& name, ReplayShape shape, const Eigen::Vector3d& size,
                            const std::string& color) {
  ReplayBody body;
  body.name = name;
  body.shape = shape;
  body.size = size;
  body.color = color;
  return addBody(body);
}

int ReplayRecorder::addSegment(const std::string& name, double radius,
                               const Eigen::Vector3d& p_body_a, const Eigen::Vector3d& p_body_b,
                               const std::string& color) {
  ReplayBody body;
  body.name = name;
  body.shape = ReplayShape::kCylinder;
  body.color = color;
  const Eigen::Vector3d d = p_body_b - p_body_a;
  body.size = Eigen::Vector3d(radius, d.norm(), 0);
  body.T_body_shape = Eigen::Isometry3d::Identity();
  body.T_body_shape.translation() = 0.5 * (p_body_a + p_body_b);
  if (d.norm() > 0) {
    body.T_body_shape.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  }
  return addBody(body);
}

int ReplayRecorder::addRobot(const model::RobotModel& robot, double radius) {
  const int first = static_cast<int>(bodies_.size());
  const int n = robot.dof();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p_next = i + 1 < n ? robot.bodies[i + 1].T_parent_joint.translation()
                                             : robot.T_last_tool.translation();
    addSegment(robot.bodies[i].name, radius, Eigen::Vector3d::Zero(), p_next, "#8a9bb0");
  }
  for (int i = 0; i < n; ++i) {
    addBody(robot.bodies[i].name + "-joint", ReplayShape::kSphere,
            Eigen::Vector3d(1.4 * radius, 0, 0), "#e0a030");
  }
  robot_first_ = first;
  robot_count_ = n;
  return first;
}

void ReplayRecorder::setPlane(const Eigen::Vector3d& p_world, const Eigen::Vector3d& normal_world,
                              double half_size) {
  has_plane_ = true;
  plane_point_ = p_world;
  plane_normal_ = normal_world.normalized();
  plane_half_size_ = half_size;
}

void ReplayRecorder::setPath(std::vector<Eigen::Vector3d> points_world) {
  path_ = std::move(points_world);
}

void ReplayRecorder::setAxisLength(double length_m) { axis_length_ = length_m; }

void ReplayRecorder::reserve(double duration_s) {
  const std::size_t frames = static_cast<std::size_t>(std::ceil(duration_s / period_)) + 2;
  t_.reserve(frames);
  poses_.reserve(frames * bodies_.size() * kPoseSize);
  task_.reserve(frames * kPoseSize);
  has_task_.reserve(frames);
  contact_.reserve(frames * kContactSize);
  has_contact_.reserve(frames);
}

bool ReplayRecorder::due(double t) const {
  // 1 ns of slack keeps the 1/rate spacing despite the rounding of t = k·dt.
  return t >= next_t_ - 1e-9;
}

void ReplayRecorder::beginFrame(double t) {
  const std::size_t nb = bodies_.size() * kPoseSize;
  if (t_.empty()) {
    const double identity[kPoseSize] = {0, 0, 0, 0, 0, 0, 1};
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      poses_.insert(poses_.end(), identity, identity + kPoseSize);
    }
  } else {
    const std::size_t start = poses_.size() - nb;
    for (std::size_t i = 0; i < nb; ++i) poses_.push_back(poses_[start + i]);
  }
  t_.push_back(t);
  task_.insert(task_.end(), kPoseSize, 0.0);
  has_task_.push_back(0);
  contact_.insert(contact_.end(), kContactSize, 0.0);
  has_contact_.push_back(0);
  next_t_ = (next_t_ == -INFINITY ? t : next_t_) + period_;
  if (next_t_ <= t) next_t_ = t + period_;
}

void ReplayRecorder::setPose(int index, const Eigen::Isometry3d& T_world_body) {
  if (t_.empty() || index < 0 || index >= static_cast<int>(bodies_.size())) {
    throw std::logic_error("ReplayRecorder: setPose without a frame or with a bad index");
  }
  const std::size_t frame_start = poses_.size() - bodies_.size() * kPoseSize;
  packPose(T_world_body, &poses_[frame_start + static_cast<std::size_t>(index) * kPoseSize]);
}

void ReplayRecorder::setRobotPoses(const model::RobotModel& robot, const model::Workspace& ws,
                                   const Eigen::Isometry3d& T_world_base) {
  if (robot_first_ < 0 || robot.dof() != robot_count_) {
    throw std::logic_error("ReplayRecorder: setRobotPoses without addRobot of this robot");
  }
  for (int i = 0; i < robot_count_; ++i) {
    const Eigen::Isometry3d T_world_joint =
        T_world_base * ws.T_world_body[static_cast<std::size_t>(i)];
    setPose(robot_first_ + i, T_world_joint);
    setPose(robot_first_ + robot_count_ + i, T_world_joint);
  }
}

void ReplayRecorder::setTaskFrame(const Eigen::Isometry3d& T_world_task) {
  if (t_.empty()) throw std::logic_error("ReplayRecorder: setTaskFrame without a frame");
  packPose(T_world_task, &task_[task_.size() - kPoseSize]);
  has_task_.back() = 1;
}

void ReplayRecorder::setContact(const Eigen::Vector3d& p_world_cop,
                                const Eigen::Vector3d& f_world) {
  if (t_.empty()) throw std::logic_error("ReplayRecorder: setContact without a frame");
  double* c = &contact_[contact_.size() - kContactSize];
  for (int i = 0; i < 3; ++i) {
    c[i] = p_world_cop[i];
    c[3 + i] = f_world[i];
  }
  has_contact_.back() = 1;
}

std::string ReplayRecorder::json() const {
  std::string out;
  out.reserve(256 + t_.size() * (bodies_.size() + 2) * kPoseSize * 10);
  out += "{\"format\":\"taskframe-replay\",\"version\":1,\"rate\":";
  number(out, 1.0 / period_);
  out += ",\"axis_length\":";
  number(out, axis_length_);
  out += ",\n\"bodies\":[";
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const ReplayBody& body = bodies_[b];
    out += b ? ",\n" : "\n";
    out += "{\"name\":";
    quotedString(out, body.name);
    out += ",\"shape\":\"";
    out += shapeName(body.shape);
    out += "\",\"size\":";
    vec3(out, body.size);
    double offset[kPoseSize];
    packPose(body.T_body_shape, offset);
    out += ",\"offset\":";
    numbers(out, offset, kPoseSize);
    if (!body.color.empty()) {
      out += ",\"color\":";
      quotedString(out, body.color);
    }
    out += '}';
  }
  out += "],\n\"plane\":";
  if (has_plane_) {
    out += "{\"point\":";
    vec3(out, plane_point_);
    out += ",\"normal\":";
    vec3(out, plane_normal_);
    out += ",\"half_size\":";
    number(out, plane_half_size_);
    out += '}';
  } else {
    out += "null";
  }
  out += ",\n\"path\":[";
  for (std::size_t i = 0; i < path_.size(); ++i) {
    if (i) out += ',';
    vec3(out, path_[i]);
  }
  out += "],\n\"frames\":{\"t\":";
  numbers(out, t_.data(), static_cast<int>(t_.size()));
  out += ",\n\"poses\":[";
  const std::size_t nb = bodies_.size() * kPoseSize;
  for (std::size_t f = 0; f < t_.size(); ++f) {
    out += f ? ",\n" : "\n";
    numbers(out, poses_.data() + f * nb, static_cast<int>(nb));
  }
  out += "],\n\"task_frame\":[";
  for (std::size_t f = 0; f < t_.size(); ++f) {
    if (f) out += ',';
    if (has_task_[f]) {
      numbers(out, task_.data() + f * kPoseSize, kPoseSize);
    } else {
      out += "null";
    }
  }
  out += "],\n\"contact\":[";
  for (std::size_t f = 0; f < t_.size(); ++f) {
    if (f) out += ',';
    if (has_contact_[f]) {
      numbers(out, contact_.data() + f * kContactSize, kContactSize);
    } else {
      out += "null";
    }
  }
  out += "]}}\n";
  return out;
}

void ReplayRecorder::write(const std::filesystem::path& file) const {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << json();
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace taskframe::sim
