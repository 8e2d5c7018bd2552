#pragma once
/// @file Checked reading of one YAML file. Every accessor either returns a valid value or throws a
/// SpecError that points at the offending node. Readers of robots and tasks are built on this;
/// nothing past a reader sees YAML.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "taskframe/yaml/spec_error.hpp"

namespace taskframe::yaml {

class Reader {
 public:
  /// Parses `file`; a missing file or a syntax error throws SpecError with the parser's position.
  static Reader load(const std::filesystem::path& file);
  /// Parses `text` as if it were the contents of `file_name` (for tests and embedded specs).
  /// Paths written in it are relative to `base_dir` (default: the folder of `file_name`).
  static Reader fromString(const std::string& text, const std::string& file_name,
                           std::optional<std::filesystem::path> base_dir = std::nullopt);

  const YAML::Node& root() const { return root_; }
  const std::filesystem::path& path() const { return path_; }

  /// The position of `node` in this file (1-based).
  Mark mark(const YAML::Node& node) const;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const;

  /// `node` must be a map whose keys are all in `allowed` and appear once each.
  void expectKeys(const YAML::Node& node, std::string_view what,
                  std::initializer_list<std::string_view> allowed) const;
  void expectKeys(const YAML::Node& node, std::string_view what,
                  const std::vector<std::string>& allowed) const;
  /// `map[key]`, or an error at `map` saying which key is missing.
  YAML::Node require(const YAML::Node& map, std::string_view key, std::string_view what) const;
  /// `map[key]` when present and not null.
  std::optional<YAML::Node> optional(const YAML::Node& map, std::string_view key) const;
  /// The node at which a key of `map` is written (its key, not its value), for error positions.
  YAML::Node keyNode(const YAML::Node& map, std::string_view key) const;

  /// A finite number.
  double number(const YAML::Node& node, std::string_view what) const;
  double positive(const YAML::Node& node, std::string_view what) const;
  double nonNegative(const YAML::Node& node, std::string_view what) const;
  int integer(const YAML::Node& node, std::string_view what) const;
  bool boolean(const YAML::Node& node, std::string_view what) const;
  std::string string(const YAML::Node& node, std::string_view what) const;
  /// One of `choices`; the error lists them.
  std::string choice(const YAML::Node& node, std::string_view what,
                     std::initializer_list<std::string_view> choices) const;
  /// A sequence of finite numbers; `size` < 0 accepts any non-empty length.
  Eigen::VectorXd vector(const YAML::Node& node, std::string_view what, int size = -1) const;
  Eigen::Vector3d vector3(const YAML::Node& node, std::string_view what) const;
  /// A sequence of `cols`-vectors (a list of points).
  std::vector<Eigen::VectorXd> points(const YAML::Node& node, std::string_view what,
                                      int cols) const;
  /// `{xyz: [..], rpy: [..]}`, both optional (zero); rpy is roll-pitch-yaw about fixed x, y, z:
  /// R = Rz(yaw) Ry(pitch) Rx(roll) (the URDF convention).
  Eigen::Isometry3d pose(const YAML::Node& node, std::string_view what) const;
  /// A path written in this file, made relative to the file's folder (or fromString's base_dir).
  std::filesystem::path relativePath(const YAML::Node& node, std::string_view what) const;

 private:
  Reader(YAML::Node root, std::filesystem::path path, std::filesystem::path base_dir);
  YAML::Node root_;
  std::filesystem::path path_;
  std::filesystem::path base_dir_;  ///< where relative paths start
};

/// R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy);

}  // namespace taskframe::yaml
