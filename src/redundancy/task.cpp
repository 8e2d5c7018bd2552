#include "taskframe/redundancy/task.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"
#include "taskframe/yaml/reader.hpp"

namespace taskframe::redundancy {
namespace {

constexpr const char* kAxisNames[] = {"x", "y", "z"};

Eigen::Vector3d pointPosition(const model::RobotModel& model, model::Workspace& ws,
                              const Task& task, const Eigen::VectorXd& q) {
  kinematics::forwardKinematics(model, ws, q);
  if (task.type == Task::Type::kPosition) return kinematics::toolPose(model, ws).translation();
  return kinematics::linkPose(model, ws, task.body) * task.point_link;
}

double linkAngle(const model::RobotModel& model, model::Workspace& ws, const Task& task,
                 const Eigen::VectorXd& q) {
  kinematics::forwardKinematics(model, ws, q);
  const Eigen::Matrix3d R = kinematics::linkPose(model, ws, task.body).linear();
  return std::atan2(R(1, 0), R(0, 0));
}

bool isAngle(const model::RobotModel& model, const Task& task) {
  return task.type == Task::Type::kLinkAngle ||
         (task.type == Task::Type::kJoint &&
          model.bodies[task.joint].type == model::JointType::kRevolute);
}

}  // namespace

double wrapAngle(double angle) {
  const double two_pi = 2 * std::numbers::pi;
  double a = std::fmod(angle, two_pi);
  if (a > std::numbers::pi) a -= two_pi;
  if (a <= -std::numbers::pi) a += two_pi;
  return a;
}

int dimension(const Task& task) {
  switch (task.type) {
    case Task::Type::kPosition:
    case Task::Type::kPoint:
      return static_cast<int>(task.components.size());
    case Task::Type::kJoint:
    case Task::Type::kLinkAngle:
      return 1;
    case Task::Type::kOrientation:
      return 3;
  }
  return 0;
}

std::vector<std::string> componentNames(const model::RobotModel& model, const Task& task) {
  switch (task.type) {
    case Task::Type::kPosition:
    case Task::Type::kPoint: {
      std::vector<std::string> names;
      for (int c : task.components) names.push_back(kAxisNames[c]);
      return names;
    }
    case Task::Type::kJoint: {
      std::string name = "q";
      name += std::to_string(task.joint + 1);
      return {name};
    }
    case Task::Type::kLinkAngle: {
      std::string name = "angle_";
      name += model.bodies[task.body].name;
      return {name};
    }
    case Task::Type::kOrientation:
      return {"wx", "wy", "wz"};
  }
  return {};
}

Eigen::VectorXd taskValue(const model::RobotModel& model, model::Workspace& ws, const Task& task,
                          const Eigen::VectorXd& q) {
  Eigen::VectorXd r(dimension(task));
  switch (task.type) {
    case Task::Type::kPosition:
    case Task::Type::kPoint: {
      const Eigen::Vector3d p = pointPosition(model, ws, task, q);
      for (std::size_t i = 0; i < task.components.size(); ++i) r(i) = p(task.components[i]);
      break;
    }
    case Task::Type::kJoint:
      r(0) = q(task.joint);
      break;
    case Task::Type::kLinkAngle:
      r(0) = linkAngle(model, ws, task, q);
      break;
    case Task::Type::kOrientation: {
      kinematics::forwardKinematics(model, ws, q);
      const Eigen::Matrix3d R = kinematics::toolPose(model, ws).linear();
      // R = Rz(yaw) Ry(pitch) Rx(roll): the reader's convention.
      r << std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
          std::atan2(R(1, 0), R(0, 0));
      break;
    }
  }
  return r;
}

Eigen::VectorXd taskError(const model::RobotModel& model, model::Workspace& ws, const Task& task,
                          const Eigen::VectorXd& q, const Eigen::VectorXd& r_d) {
  if (task.type == Task::Type::kOrientation) {
    kinematics::forwardKinematics(model, ws, q);
    const Eigen::Matrix3d R = kinematics::toolPose(model, ws).linear();
    const Eigen::AngleAxisd error(yaml::rotationFromRpy(r_d.head<3>()) * R.transpose());
    return error.angle() * error.axis();
  }
  Eigen::VectorXd e = r_d - taskValue(model, ws, task, q);
  if (isAngle(model, task)) e(0) = wrapAngle(e(0));
  return e;
}

Eigen::MatrixXd taskJacobian(const model::RobotModel& model, model::Workspace& ws, const Task& task,
                             const Eigen::VectorXd& q) {
  const int n = model.dof();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(dimension(task), n);
  switch (task.type) {
    case Task::Type::kPosition:
    case Task::Type::kPoint: {
      const Eigen::MatrixXd& J_full =
          task.type == Task::Type::kPosition
              ? kinematics::toolJacobian(model, ws, q)
              : kinematics::pointJacobian(model, ws, q, task.body, task.point_link);
      for (std::size_t i = 0; i < task.components.size(); ++i) {
        J.row(i) = J_full.row(task.components[i]);
      }
      break;
    }
    case Task::Type::kJoint:
      J(0, task.joint) = 1;
      break;
    case Task::Type::kLinkAngle:
      // The absolute angle's rate is ω_z of the link (planar chain about base z).
      J.row(0) = kinematics::pointJacobian(model, ws, q, task.body, Eigen::Vector3d::Zero()).row(5);
      break;
    case Task::Type::kOrientation:
      J = kinematics::toolJacobian(model, ws, q).bottomRows(3);
      break;
  }
  return J;
}

}  // namespace taskframe::redundancy
