#include "taskframe/model/robot_reader.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "taskframe/model/urdf_reader.hpp"
#include "taskframe/yaml/reader.hpp"

namespace taskframe::model {
namespace {

using yaml::Reader;

Eigen::Isometry3d dhTail(double a, double alpha, double d) {
  // Standard DH: T = Rz(θ) Tz(d) Tx(a) Rx(α) (Siciliano et al., Robotics, eq. 2.52).
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0, 0, d));
  T.translate(Eigen::Vector3d(a, 0, 0));
  T.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  return T;
}

Eigen::Isometry3d rotZ(double angle) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
  return T;
}

Eigen::Matrix3d readInertia(const Reader& r, const YAML::Node& node) {
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  if (node.IsSequence()) {
    if (node.size() != 3) r.fail(node, "inertia must be a 3x3 matrix (three rows)");
    for (int i = 0; i < 3; ++i) I.row(i) = r.vector(node[i], "inertia row", 3).transpose();
    if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1 + I.cwiseAbs().maxCoeff())) {
      r.fail(node, "inertia matrix is not symmetric");
    }
  } else {
    r.expectKeys(node, "inertia", {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"});
    auto term = [&](const char* key) {
      auto v = r.optional(node, key);
      return v ? r.number(*v, std::string("inertia ") + key) : 0.0;
    };
    I << term("ixx"), term("ixy"), term("ixz"), term("ixy"), term("iyy"), term("iyz"), term("ixz"),
        term("iyz"), term("izz");
  }
  // A physical inertia has non-negative principal moments obeying the triangle inequality.
  const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  const double tol = 1e-12 * (1 + l.cwiseAbs().maxCoeff());
  if (l.minCoeff() < -tol) r.fail(node, "inertia is not positive semi-definite");
  if (l(0) + l(1) < l(2) - tol) {
    r.fail(node, "inertia violates the triangle inequality of principal moments (" +
                     std::to_string(l(0)) + " + " + std::to_string(l(1)) + " < " +
                     std::to_string(l(2)) + ")");
  }
  return I;
}

/// mass, com, inertia of a link or DH row, in the frame the file writes them in.
Inertial readInertial(const Reader& r, const YAML::Node& node, const std::string& what) {
  Inertial in;
  in.mass = r.nonNegative(r.require(node, "mass", what), what + " mass");
  if (auto com = r.optional(node, "com")) in.com = r.vector3(*com, what + " com");
  if (auto inertia = r.optional(node, "inertia")) in.inertia = readInertia(r, *inertia);
  return in;
}

/// tau_max, q_min, q_max, qd_max of a link or DH row (all optional).
void readLimits(const Reader& r, const YAML::Node& node, const std::string& what, Body& b) {
  if (auto limit = r.optional(node, "tau_max")) b.tau_max = r.positive(*limit, what + " tau_max");
  if (auto limit = r.optional(node, "qd_max")) b.qd_max = r.positive(*limit, what + " qd_max");
  if (auto limit = r.optional(node, "q_min")) b.q_min = r.number(*limit, what + " q_min");
  if (auto limit = r.optional(node, "q_max")) b.q_max = r.number(*limit, what + " q_max");
  if (b.q_min > b.q_max) r.fail(r.keyNode(node, "q_max"), what + " q_max is below q_min");
}

Inertial expressedIn(const Inertial& in, const Eigen::Isometry3d& T_joint_link) {
  Inertial out = in;
  out.com = T_joint_link * in.com;
  out.inertia = T_joint_link.linear() * in.inertia * T_joint_link.linear().transpose();
  return out;
}

std::vector<Body> readLinks(const Reader& r, const YAML::Node& links) {
  if (!links.IsSequence()) r.fail(links, "links must be a list");
  std::vector<Body> bodies;
  for (const auto& link : links) {
    r.expectKeys(
        link, "a link",
        {"name", "joint", "mass", "com", "inertia", "tau_max", "q_min", "q_max", "qd_max"});
    Body b;
    b.name = r.string(r.require(link, "name", "a link"), "link name");
    const std::string what = "link '" + b.name + "'";
    const YAML::Node joint = r.require(link, "joint", what);
    r.expectKeys(joint, what + " joint", {"type", "axis", "origin"});
    b.type = r.choice(r.require(joint, "type", what + " joint"), "joint type",
                      {"revolute", "prismatic"}) == "revolute"
                 ? JointType::kRevolute
                 : JointType::kPrismatic;
    const YAML::Node axis = r.require(joint, "axis", what + " joint");
    const Eigen::Vector3d a = r.vector3(axis, what + " joint axis");
    if (a.norm() < 1e-12) r.fail(axis, what + " joint axis is zero");
    b.axis = a.normalized();
    if (auto origin = r.optional(joint, "origin"))
      b.T_parent_joint = r.pose(*origin, what + " origin");
    b.inertial = readInertial(r, link, what);
    readLimits(r, link, what, b);
    bodies.push_back(b);
  }
  return bodies;
}

std::vector<Body> readDh(const Reader& r, const YAML::Node& rows) {
  if (!rows.IsSequence()) r.fail(rows, "dh must be a list of rows");
  std::vector<Body> bodies;
  Eigen::Isometry3d T_previous_joint_link = Eigen::Isometry3d::Identity();
  int index = 0;
  for (const auto& row : rows) {
    ++index;
    r.expectKeys(row, "a DH row",
                 {"name", "type", "a", "alpha", "d", "theta", "mass", "com", "inertia", "tau_max",
                  "q_min", "q_max", "qd_max"});
    Body b;
    auto name = r.optional(row, "name");
    b.name = name ? r.string(*name, "DH row name") : "link" + std::to_string(index);
    const std::string what = "DH row " + std::to_string(index);
    b.type = r.choice(r.require(row, "type", what), "joint type", {"revolute", "prismatic"}) ==
                     "revolute"
                 ? JointType::kRevolute
                 : JointType::kPrismatic;
    auto param = [&](const char* key) {
      auto v = r.optional(row, key);
      return v ? r.number(*v, what + " " + key) : 0.0;
    };
    const double a = param("a"), alpha = param("alpha"), d = param("d"), theta = param("theta");
    // The joint moves about/along z of DH frame i-1. For a revolute joint the joint frame is
    // frame i-1 and Rz(θ) Tz(d) Tx(a) Rx(α) follows the motion; for a prismatic one Rz(θ)
    // comes before the motion.
    b.axis = Eigen::Vector3d::UnitZ();
    if (b.type == JointType::kRevolute) {
      b.T_parent_joint = T_previous_joint_link;
      b.T_joint_link = rotZ(theta) * dhTail(a, alpha, d);
    } else {
      b.T_parent_joint = T_previous_joint_link * rotZ(theta);
      b.T_joint_link = dhTail(a, alpha, d);
    }
    b.inertial = expressedIn(readInertial(r, row, what), b.T_joint_link);
    readLimits(r, row, what, b);
    T_previous_joint_link = b.T_joint_link;
    bodies.push_back(b);
  }
  return bodies;
}

}  // namespace

RobotModel readRobot(const std::filesystem::path& file) {
  if (isUrdfFile(file)) return readUrdf(file);
  const Reader reader = Reader::load(file);
  return readRobot(reader, reader.root());
}

RobotModel readRobot(const Reader& r, const YAML::Node& node) {
  r.expectKeys(node, "the robot",
               {"name", "source", "gravity", "base", "links", "dh", "tool", "coordinates"});
  RobotModel model;
  model.name = r.string(r.require(node, "name", "the robot"), "robot name");
  if (auto g = r.optional(node, "gravity")) model.gravity = r.vector3(*g, "gravity");

  auto links = r.optional(node, "links");
  auto dh = r.optional(node, "dh");
  if (links && dh) r.fail(r.keyNode(node, "dh"), "give either 'links' or 'dh', not both");
  if (!links && !dh) r.fail(node, "missing 'links' (or 'dh') in the robot");
  const YAML::Node chain = links ? *links : *dh;
  model.bodies = links ? readLinks(r, chain) : readDh(r, chain);
  if (model.bodies.empty()) r.fail(chain, "the robot has no links");

  if (auto base = r.optional(node, "base")) {
    model.bodies.front().T_parent_joint =
        r.pose(*base, "base") * model.bodies.front().T_parent_joint;
  }
  Eigen::Isometry3d T_link_tool = Eigen::Isometry3d::Identity();
  if (auto tool = r.optional(node, "tool")) T_link_tool = r.pose(*tool, "tool");
  model.T_last_tool = model.bodies.back().T_joint_link * T_link_tool;

  if (auto coordinates = r.optional(node, "coordinates")) {
    const bool absolute =
        r.choice(*coordinates, "coordinates", {"joint", "absolute"}) == "absolute";
    if (absolute) {
      model.coordinates = Coordinates::kAbsolute;
      // Absolute angles add up only when every revolute axis is parallel (a planar arm).
      Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
      std::optional<Eigen::Vector3d> first_axis;
      for (const Body& b : model.bodies) {
        R = R * b.T_parent_joint.linear();
        if (b.type != JointType::kRevolute) continue;
        const Eigen::Vector3d axis_base = R * b.axis;
        if (!first_axis) first_axis = axis_base;
        if (first_axis->cross(axis_base).norm() > 1e-9) {
          r.fail(*coordinates, "absolute coordinates need parallel revolute axes; link '" + b.name +
                                   "' is not parallel to the first revolute joint");
        }
      }
    }
  }
  finalize(model);
  return model;
}

RobotEntry readRobotEntry(const Reader& r, const YAML::Node& node) {
  RobotEntry entry;
  if (node.IsMap()) {
    r.expectKeys(node, "the robot", {"urdf", "base", "tool"});
    entry.file = r.relativePath(r.require(node, "urdf", "the robot"), "robot urdf");
    if (!isUrdfFile(entry.file)) {
      r.fail(node["urdf"], "robot urdf '" + entry.file.filename().string() +
                               "' is not a .urdf file (a YAML robot is written robot: FILE)");
    }
    UrdfChain chain;
    if (auto base = r.optional(node, "base")) chain.base = r.string(*base, "robot base link");
    if (auto tool = r.optional(node, "tool")) chain.tool = r.string(*tool, "robot tool link");
    entry.model = readUrdf(entry.file, chain);
    return entry;
  }
  if (!node.IsScalar()) {
    r.fail(node,
           "robot must be a file (robots/arm.yaml, robots/arm.urdf) or "
           "{urdf: FILE, base: LINK, tool: LINK}");
  }
  entry.file = r.relativePath(node, "robot");
  entry.model = readRobot(entry.file);
  return entry;
}

}  // namespace taskframe::model
